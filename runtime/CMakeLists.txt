# seamless::runtime: what ships on devices. Standard library, GLES, stb_image and GLM only.
#
# Two libraries, each static and shared:
#   seamless_runtime      (seamless::runtime,      libseamless)       reader, playback, CPU path, camera: GL-free
#   seamless_runtime_gles (seamless::runtime_gles, libseamless_gles)  the GLES renderer; links libGLESv2 and the core
set(SEAMLESS_RUNTIME_SOURCES
  src/seam_reader.cpp
  src/easing.cpp
  src/player.cpp
  src/stagger.cpp
  src/interpolate.cpp
  src/camera.cpp
)
set(SEAMLESS_RUNTIME_GLES_SOURCES
  src/gles_renderer.cpp
  src/render_geometry.cpp
  src/stb_image_impl.c
)

find_path(SEAMLESS_STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
find_path(SEAMLESS_GLES_INCLUDE_DIR GLES3/gl3.h REQUIRED)
find_library(SEAMLESS_GLESV2_LIBRARY GLESv2 REQUIRED)

function(seamless_runtime_target name kind sources output)
  add_library(${name} ${kind} ${sources})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
  set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden C_VISIBILITY_PRESET hidden
                                           VISIBILITY_INLINES_HIDDEN ON OUTPUT_NAME ${output})
  if(NOT "${kind}" STREQUAL "STATIC")
    target_link_libraries(${name} PRIVATE m)
  endif()
endfunction()

seamless_runtime_target(seamless_runtime STATIC "${SEAMLESS_RUNTIME_SOURCES}" seamless)
seamless_runtime_target(seamless_runtime_shared SHARED "${SEAMLESS_RUNTIME_SOURCES}" seamless)
target_link_libraries(seamless_runtime PUBLIC m)
add_library(seamless::runtime ALIAS seamless_runtime)
add_library(seamless::runtime_shared ALIAS seamless_runtime_shared)

seamless_runtime_target(seamless_runtime_gles STATIC "${SEAMLESS_RUNTIME_GLES_SOURCES}" seamless_gles)
seamless_runtime_target(seamless_runtime_gles_shared SHARED "${SEAMLESS_RUNTIME_GLES_SOURCES}" seamless_gles)
foreach(t seamless_runtime_gles seamless_runtime_gles_shared)
  target_include_directories(${t} SYSTEM PRIVATE ${SEAMLESS_STB_INCLUDE_DIR})
  target_include_directories(${t} SYSTEM PUBLIC ${SEAMLESS_GLES_INCLUDE_DIR})
  target_link_libraries(${t} PUBLIC ${SEAMLESS_GLESV2_LIBRARY})
endforeach()
target_link_libraries(seamless_runtime_gles PUBLIC seamless_runtime)
target_link_libraries(seamless_runtime_gles_shared PUBLIC seamless_runtime_shared)
add_library(seamless::runtime_gles ALIAS seamless_runtime_gles)
add_library(seamless::runtime_gles_shared ALIAS seamless_runtime_gles_shared)
