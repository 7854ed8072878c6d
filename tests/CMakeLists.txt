# Every suite is a GoogleTest executable under ctest. Each subfolder proves one part against its spec.
find_package(GTest REQUIRED)
include(GoogleTest)
# Under the sanitizers every process start costs about a second (ASan's set-up, the instrumented code), so
# there each GoogleTest executable is one ctest test running all its cases in one process (scripts/sanitize)
# instead of one test per case.
if(SEAMLESS_SANITIZE)
  function(gtest_discover_tests target)
    add_test(NAME ${target} COMMAND ${target})
  endfunction()
endif()

foreach(suite format solver bake runtime render fuzz)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt")
    add_subdirectory(${suite})
  endif()
endforeach()
