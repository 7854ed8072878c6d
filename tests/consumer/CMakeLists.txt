# The consumer test (docs/runtime.md, "Integrating"): installs this build into a prefix in the build tree,
# copies the tiny project of project/ (and the Cross's image and mesh) out of the source tree, and there
# builds and runs it against the installed package both ways: the CMake package (seamless_add_transition
# bakes at build time; a second build must do nothing; a rebuild is byte-identical; a changed option
# rebakes; Ninja), examples/host_loop as its own project, and pkg-config (the shared libraries). Needs the
# baker and headless EGL.
if(NOT TARGET seamless-bake OR NOT TARGET seamless::platform)
  return()
endif()
set(consumer_dir ${CMAKE_BINARY_DIR}/consumer)
# The headers an install must hold, no more: the runtime's, and the Qt module's when it is built.
set(public_headers seamless/seam_format.h seamless/seamless.h seamless/seamless.hpp)
if(TARGET seamless_qtplugin)
  list(APPEND public_headers seamless/seamless_graphics.h)
endif()
string(REPLACE ";" "," public_headers "${public_headers}")
set(consumer_args -DPUBLIC_HEADERS=${public_headers}
  -DSEAMLESS_BUILD_DIR=${CMAKE_BINARY_DIR} -DCONSUMER_DIR=${consumer_dir}
  -DPROJECT_TEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/project -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples -DC_COMPILER=${CMAKE_C_COMPILER})
foreach(step install cmake_package host_loop pkg_config)
  add_test(NAME consumer.${step} COMMAND ${CMAKE_COMMAND} ${consumer_args} -DSTEP=${step}
                                         -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
endforeach()
set_tests_properties(consumer.install PROPERTIES FIXTURES_SETUP seamless_installed)
set_tests_properties(consumer.cmake_package consumer.host_loop consumer.pkg_config PROPERTIES
                     FIXTURES_REQUIRED seamless_installed)
