# web/: the runtime compiled to WebAssembly (WebGL 2 or 1) as the npm package seamless-transition, built by
# scripts/build-web with Emscripten into ${CMAKE_BINARY_DIR}/web/package. Its browser test is tests/web.
if(NOT SEAMLESS_EMCC)  # found (or not) by the top-level CMakeLists.txt
  message(FATAL_ERROR "SEAMLESS_BUILD_WEB needs Emscripten's emcc (scripts/setup installs Debian's emscripten)")
endif()
file(GLOB seamless_web_inputs CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/runtime/src/* ${PROJECT_SOURCE_DIR}/runtime/include/seamless/*
  ${PROJECT_SOURCE_DIR}/platform/src/preview_camera.cpp ${PROJECT_SOURCE_DIR}/platform/include/seamless_platform/preview.h
  ${CMAKE_CURRENT_SOURCE_DIR}/src/* ${CMAKE_CURRENT_SOURCE_DIR}/package/*)
set(SEAMLESS_WEB_PACKAGE_DIR ${CMAKE_BINARY_DIR}/web/package CACHE INTERNAL "the built npm package")
add_custom_command(
  OUTPUT ${SEAMLESS_WEB_PACKAGE_DIR}/seamless_wasm.wasm ${SEAMLESS_WEB_PACKAGE_DIR}/seamless_wasm.mjs
  COMMAND ${CMAKE_COMMAND} -E env SEAMLESS_WEB_BUILD_DIR=${CMAKE_BINARY_DIR}/web
          SEAMLESS_MESHOPT_SOURCE_DIR=${SEAMLESS_MESHOPT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/scripts/build-web
  DEPENDS ${seamless_web_inputs} ${PROJECT_SOURCE_DIR}/scripts/build-web
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Building the web package (Emscripten)"
  VERBATIM)
add_custom_target(seamless_web_package ALL DEPENDS ${SEAMLESS_WEB_PACKAGE_DIR}/seamless_wasm.wasm)
