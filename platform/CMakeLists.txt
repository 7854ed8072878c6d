# platform/: headless EGL + GLES offscreen rendering, readback and PNG I/O, and the preview renderer
# (contact sheets). Used by the render tests, seamless-play and seamless-bake --preview; not shipped.
# The easing names the tools take (easing_name.h, header-only) are a target of their own, in every
# configuration; the rest only with SEAMLESS_BUILD_PLATFORM (EGL).
add_library(seamless_easing_names INTERFACE)
target_include_directories(seamless_easing_names INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(seamless_easing_names INTERFACE seamless::runtime)
add_library(seamless::easing_names ALIAS seamless_easing_names)
if(NOT SEAMLESS_BUILD_PLATFORM)
  return()
endif()

find_path(SEAMLESS_EGL_INCLUDE_DIR EGL/egl.h REQUIRED)
find_library(SEAMLESS_EGL_LIBRARY EGL REQUIRED)

add_library(seamless_platform STATIC
  src/headless_gl.cpp
  src/image_io.cpp
  src/preview.cpp
  src/preview_camera.cpp
)
target_include_directories(seamless_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(seamless_platform SYSTEM PRIVATE ${SEAMLESS_STB_INCLUDE_DIR} PUBLIC ${SEAMLESS_EGL_INCLUDE_DIR})
target_link_libraries(seamless_platform PUBLIC seamless::runtime_gles ${SEAMLESS_EGL_LIBRARY})
add_library(seamless::platform ALIAS seamless_platform)
