# The folders' walls (walls.cmake): the repository's includes, and a file that crosses them, refused.
add_test(NAME layout.walls COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/walls.cmake)
add_test(NAME layout.walls_refuse_a_crossing
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DEXTRA_FILE=${CMAKE_CURRENT_SOURCE_DIR}/crossing.cpp
                 -DEXTRA_AS=offline_tool/src/vap -P ${CMAKE_CURRENT_SOURCE_DIR}/walls.cmake)
set_tests_properties(layout.walls_refuse_a_crossing PROPERTIES WILL_FAIL FALSE
  PASS_REGULAR_EXPRESSION "crossing.cpp: #include \"bake/bake.h\".*crossing.cpp: #include <opencv2...>")
