# Every suite is a GoogleTest executable under ctest. Each subfolder proves one part against its spec.
find_package(GTest REQUIRED)
include(GoogleTest)

foreach(suite format solver bake gltf runtime render fuzz)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt")
    add_subdirectory(${suite})
  endif()
endforeach()
