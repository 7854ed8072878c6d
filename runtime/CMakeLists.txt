# seamless::runtime: what ships on devices. libc and libm, GLES, stb_image and meshoptimizer's
# decoders (Debian's meshoptimizer 0.18 sources, cmake/MeshoptimizerSource.cmake, compiled in by
# src/meshopt_codecs.cpp) only.
#
# Two libraries, each static and shared (the shared ones export the SEAM_API functions only, with a SONAME
# of the major version: libseamless.so.0):
#   seamless_runtime      (seamless::runtime,      libseamless)       reader, playback, CPU path, camera: GL-free
#   seamless_runtime_gles (seamless::runtime_gles, libseamless_gles)  the GLES renderer; links libGLESv2 and the core
set(SEAMLESS_RUNTIME_SOURCES
  src/seam_reader.cpp
  src/crc32.cpp
  src/version.cpp
  src/easing.cpp
  src/player.cpp
  src/stagger.cpp
  src/interpolate.cpp
  src/camera.cpp
  src/meshopt_codecs.cpp
)
set(SEAMLESS_RUNTIME_GLES_SOURCES
  src/gles_renderer.cpp
  src/render_geometry.cpp
  src/stb_image_impl.c
)

find_path(SEAMLESS_STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
find_path(SEAMLESS_GLES_INCLUDE_DIR GLES3/gl3.h REQUIRED)
if(CMAKE_CROSSCOMPILING)
  # A cross sysroot may have the Khronos headers but not the target's libGLESv2: the renderer is then built
  # unlinked against it, and the application links libGLESv2 (its -lGLESv2 comes with the package).
  find_library(SEAMLESS_GLESV2_LIBRARY GLESv2)
else()
  find_library(SEAMLESS_GLESV2_LIBRARY GLESv2 REQUIRED)
endif()

# The reader decodes the same floats on every target: without this, AArch64 compilers fuse QPOS's
# min + code * scale into one FMA, which rounds differently (and can turn an overflow into a finite value).
set_source_files_properties(src/seam_reader.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# meshoptimizer's codecs as upstream wrote them (no warnings of ours); each function in its own section, so
# that the linker drops the encoders nothing calls.
include(${PROJECT_SOURCE_DIR}/cmake/MeshoptimizerSource.cmake)
set_source_files_properties(src/meshopt_codecs.cpp PROPERTIES COMPILE_OPTIONS "-w;-ffunction-sections;-fdata-sections")
set_source_files_properties(src/meshopt_codecs.cpp PROPERTIES INCLUDE_DIRECTORIES "${SEAMLESS_MESHOPT_SOURCE_DIR}")

function(seamless_runtime_target name kind sources output)
  add_library(${name} ${kind} ${sources})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  # No exceptions, so no unwind tables either (they are for unwinding through C++ frames; debuggers use the
  # debug information): 5 KB of the core's 64 KB first page on AArch64 (docs/runtime.md, "Measured numbers").
  target_compile_options(${name} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-asynchronous-unwind-tables -fno-unwind-tables>)
  set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden C_VISIBILITY_PRESET hidden
                                           VISIBILITY_INLINES_HIDDEN ON OUTPUT_NAME ${output})
  if("${kind}" STREQUAL "SHARED")
    set_target_properties(${name} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
    target_link_libraries(${name} PRIVATE m)
    target_link_options(${name} PRIVATE LINKER:--gc-sections)
    # Every symbol a shared runtime needs from elsewhere is named at link time (not under the sanitizers:
    # their runtime is linked into the executables only, so a sanitized library has undefined references).
    if(NOT SEAMLESS_SANITIZE)
      target_link_options(${name} PRIVATE LINKER:--no-undefined)
    endif()
  endif()
endfunction()

seamless_runtime_target(seamless_runtime STATIC "${SEAMLESS_RUNTIME_SOURCES}" seamless)
seamless_runtime_target(seamless_runtime_shared SHARED "${SEAMLESS_RUNTIME_SOURCES}" seamless)
target_link_libraries(seamless_runtime PUBLIC m)
add_library(seamless::runtime ALIAS seamless_runtime)
add_library(seamless::runtime_shared ALIAS seamless_runtime_shared)

seamless_runtime_target(seamless_runtime_gles STATIC "${SEAMLESS_RUNTIME_GLES_SOURCES}" seamless_gles)
seamless_runtime_target(seamless_runtime_gles_shared SHARED "${SEAMLESS_RUNTIME_GLES_SOURCES}" seamless_gles)
if(SEAMLESS_GLESV2_LIBRARY)
  set(seamless_glesv2 $<BUILD_INTERFACE:${SEAMLESS_GLESV2_LIBRARY}>)
else()
  set_target_properties(seamless_runtime_gles_shared PROPERTIES LINK_OPTIONS "")  # libGLESv2 comes with the app
  set(seamless_glesv2 "")
endif()
foreach(t seamless_runtime_gles seamless_runtime_gles_shared)
  target_include_directories(${t} SYSTEM PRIVATE ${SEAMLESS_STB_INCLUDE_DIR})
  target_include_directories(${t} SYSTEM PUBLIC $<BUILD_INTERFACE:${SEAMLESS_GLES_INCLUDE_DIR}>)
  # Installed: plain -lGLESv2, found where the consumer's toolchain finds it.
  target_link_libraries(${t} PUBLIC ${seamless_glesv2} $<INSTALL_INTERFACE:GLESv2>)
endforeach()
target_link_libraries(seamless_runtime_gles PUBLIC seamless_runtime)
target_link_libraries(seamless_runtime_gles_shared PUBLIC seamless_runtime_shared)
add_library(seamless::runtime_gles ALIAS seamless_runtime_gles)
add_library(seamless::runtime_gles_shared ALIAS seamless_runtime_gles_shared)
