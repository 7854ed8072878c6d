# Every suite is a GoogleTest executable under ctest. Each subfolder proves one part against its spec.
# The runtime's suites (format, runtime, fuzz replay) and the solver's need no offline dependency and run
# in every configuration, cross builds included; bake/ and render/ need the offline tool.
if(CMAKE_CROSSCOMPILING)
  # GoogleTest built for the target from the sources Debian's libgtest-dev ships.
  set(SEAMLESS_GTEST_SOURCE_DIR "/usr/src/googletest" CACHE PATH "GoogleTest sources for cross builds")
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(${SEAMLESS_GTEST_SOURCE_DIR} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL SYSTEM)
  if(NOT TARGET GTest::gtest_main)
    add_library(GTest::gtest_main ALIAS gtest_main)
  endif()
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)
# Under the sanitizers every process start costs about a second (ASan's set-up, the instrumented code), so
# there each GoogleTest executable is one ctest test running all its cases in one process (scripts/sanitize)
# instead of one test per case.
if(SEAMLESS_SANITIZE)
  function(gtest_discover_tests target)
    add_test(NAME ${target} COMMAND ${target})
  endfunction()
endif()

# Test support that needs only the standard library and the .seam writer.
add_library(seamless_test_support STATIC support/prism_mesh.cpp)
target_include_directories(seamless_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(seamless_test_support PUBLIC seamless_seam_writer seamless::runtime)

# Prism cases with their images (OpenCV) for the suites that bake.
if(TARGET seamless_bake_core)
  add_library(seamless_test_prism_case STATIC support/prism_case.cpp)
  target_link_libraries(seamless_test_prism_case PUBLIC seamless_test_support PRIVATE seamless_bake_core)  # OpenCV
endif()

# Case makers for drawn images and maps (map_case.h) and seamless-make-case (OpenCV).
if(TARGET seamless_bake_core)
  add_subdirectory(support)
endif()

foreach(suite layout format solver bake corners gltf runtime render web qt fuzz consumer)
  # The consumer projects build against the installed package without the sanitizers' flags: they test
  # the packaging, in the plain build only; the walls are the sources', checked once, there too.
  if((suite STREQUAL "consumer" OR suite STREQUAL "layout") AND (SEAMLESS_SANITIZE OR CMAKE_CROSSCOMPILING))
    continue()
  endif()
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt")
    add_subdirectory(${suite})
  endif()
endforeach()
