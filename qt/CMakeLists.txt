# qt/: the Qt Quick module "Seamless" (SeamlessTransition, seamless_transition.h) and its demo, built when
# Qt 6 Quick is found (SEAMLESS_BUILD_QT=AUTO|ON|OFF). Draws through seamless::runtime_gles on the OpenGL
# backend of Qt's RHI; frames as seamless-play does through platform's preview_camera.cpp.
qt_standard_project_setup()
qt_add_qml_module(seamless_qt
  URI Seamless
  VERSION 1.0
  STATIC
  PLUGIN_TARGET seamless_qtplugin
  SOURCES seamless_transition.h seamless_transition.cpp ${PROJECT_SOURCE_DIR}/platform/src/preview_camera.cpp
  OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/qml/Seamless)
target_include_directories(seamless_qt PRIVATE ${PROJECT_SOURCE_DIR}/platform/include)
target_link_libraries(seamless_qt PRIVATE Qt6::Quick seamless::runtime_gles)

# The demo: a grid of icons that turn into their meshes on click and back (qt/demo/Main.qml).
qt_add_executable(seamless-qt-demo demo/main.cpp)
qt_add_qml_module(seamless-qt-demo URI SeamlessDemo VERSION 1.0 QML_FILES demo/Main.qml NO_RESOURCE_TARGET_PATH)
target_link_libraries(seamless-qt-demo PRIVATE Qt6::Quick seamless_qtplugin)
