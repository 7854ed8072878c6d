# seamless::runtime: what ships on devices. Standard library, GLES, stb_image and GLM only.
set(SEAMLESS_RUNTIME_SOURCES
  src/seam_reader.cpp
)

function(seamless_runtime_target name kind)
  add_library(${name} ${kind} ${SEAMLESS_RUNTIME_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
  set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden C_VISIBILITY_PRESET hidden
                                           VISIBILITY_INLINES_HIDDEN ON OUTPUT_NAME seamless)
endfunction()

seamless_runtime_target(seamless_runtime STATIC)
seamless_runtime_target(seamless_runtime_shared SHARED)
add_library(seamless::runtime ALIAS seamless_runtime)
add_library(seamless::runtime_shared ALIAS seamless_runtime_shared)
