# qt/: the Qt Quick module "Seamless" (SeamlessTransition, seamless_transition.h) and its demo, built when
# Qt 6 Quick is found (SEAMLESS_BUILD_QT=AUTO|ON|OFF). The module is a QML plugin (a shared library with its
# qmldir) in ${CMAKE_BINARY_DIR}/qml/Seamless, installed to ${CMAKE_INSTALL_LIBDIR}/qt6/qml/Seamless: an
# application imports it with that folder's parent on its QML import path. Draws through
# seamless::runtime_gles on the OpenGL backend of Qt's RHI, framed as seamless-play frames (preview_camera).
qt_standard_project_setup()
qt_add_library(seamless_qtplugin MODULE)
qt_add_qml_module(seamless_qtplugin
  URI Seamless
  VERSION 1.0
  PLUGIN_TARGET seamless_qtplugin
  SOURCES seamless_transition.h seamless_transition.cpp ${PROJECT_SOURCE_DIR}/platform/src/preview_camera.cpp
  OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/qml/Seamless)
target_include_directories(seamless_qtplugin PRIVATE ${PROJECT_SOURCE_DIR}/platform/include)
target_link_libraries(seamless_qtplugin PRIVATE Qt6::Quick seamless::runtime_gles)
set(SEAMLESS_QML_IMPORT_DIR ${CMAKE_BINARY_DIR}/qml CACHE INTERNAL "where the built QML module is imported from")
install(TARGETS seamless_qtplugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/qt6/qml/Seamless COMPONENT qt)
install(FILES ${CMAKE_BINARY_DIR}/qml/Seamless/qmldir ${CMAKE_BINARY_DIR}/qml/Seamless/seamless_qtplugin.qmltypes
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/qt6/qml/Seamless COMPONENT qt)

# The demo: a grid of icons that turn into their meshes on click and back (qt/demo/Main.qml).
qt_add_executable(seamless-qt-demo demo/main.cpp)
qt_add_qml_module(seamless-qt-demo URI SeamlessDemo VERSION 1.0 QML_FILES demo/Main.qml NO_RESOURCE_TARGET_PATH)
target_link_libraries(seamless-qt-demo PRIVATE Qt6::Quick)
target_include_directories(seamless-qt-demo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # seamless_graphics.h
target_compile_definitions(seamless-qt-demo PRIVATE SEAMLESS_QML_BUILD_DIR="${SEAMLESS_QML_IMPORT_DIR}"
  SEAMLESS_QML_INSTALL_DIR="${CMAKE_INSTALL_LIBDIR}/qt6/qml")
add_dependencies(seamless-qt-demo seamless_qtplugin)
install(TARGETS seamless-qt-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT qt)
install(FILES seamless_graphics.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/seamless COMPONENT qt)
