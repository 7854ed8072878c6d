# The Qt Quick module (qt/) in a real window under Xvfb with Mesa: frames against seamless-play's, errors,
# the demo's click and docs/runtime.md's QML snippet, read from the docs (qt_item_test.cpp, driven by
# run_qt_test.sh). Needs the module, the baker and seamless-play.
if(NOT TARGET seamless_qtplugin OR NOT TARGET seamless-bake OR NOT TARGET seamless-play)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(qt_item_tests qt_item_test.cpp)
target_link_libraries(qt_item_tests PRIVATE Qt6::Quick Qt6::Test GTest::gtest)
target_include_directories(qt_item_tests PRIVATE ${PROJECT_SOURCE_DIR}/qt)
add_dependencies(qt_item_tests seamless_qtplugin)
target_compile_definitions(qt_item_tests PRIVATE SEAMLESS_QT_DEMO_QML="${PROJECT_SOURCE_DIR}/qt/demo/Main.qml"
  SEAMLESS_QML_IMPORT_DIR="${SEAMLESS_QML_IMPORT_DIR}" SEAMLESS_RUNTIME_DOC="${PROJECT_SOURCE_DIR}/docs/runtime.md")
add_test(NAME qt.item
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_qt_test.sh $<TARGET_FILE:seamless-bake> $<TARGET_FILE:seamless-play>
          $<TARGET_FILE:qt_item_tests> $<TARGET_FILE:seamless-qt-demo> ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(qt.item PROPERTIES TIMEOUT 300 LABELS window)
