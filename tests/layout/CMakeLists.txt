# The folders' walls (walls.cmake): the repository's includes, and a file that crosses them, refused.
add_test(NAME layout.walls COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/walls.cmake)
add_test(NAME layout.walls_refuse_a_crossing
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DEXTRA_FILE=${CMAKE_CURRENT_SOURCE_DIR}/crossing.cpp
                 -DEXTRA_AS=offline_tool/src/vap -P ${CMAKE_CURRENT_SOURCE_DIR}/walls.cmake)
set_tests_properties(layout.walls_refuse_a_crossing PROPERTIES WILL_FAIL FALSE
  PASS_REGULAR_EXPRESSION "crossing.cpp: #include \"bake/bake.h\".*crossing.cpp: #include <opencv2...>")
# The build enforces the walls too: compiled with the solver's include root (what vap/ files see), the same
# crossing file does not find bake/.
if(TARGET seamless_vap)
  add_test(NAME layout.walls_stop_the_compiler
           COMMAND ${CMAKE_CXX_COMPILER} -fsyntax-only -std=c++17
                   "-I$<JOIN:$<TARGET_PROPERTY:seamless_vap,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
                   ${CMAKE_CURRENT_SOURCE_DIR}/crossing.cpp
           COMMAND_EXPAND_LISTS)
  set_tests_properties(layout.walls_stop_the_compiler PROPERTIES PASS_REGULAR_EXPRESSION "bake/bake.h: No such file")
endif()
