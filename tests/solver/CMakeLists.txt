# The VAP solver against docs/vap.md: objective, incremental evaluation, algorithms.
if(NOT TARGET seamless_vap)
  return()
endif()
add_executable(solver_tests objective_test.cpp evaluator_test.cpp algorithms_test.cpp algorithm_table_test.cpp
  coverage_test.cpp view_test.cpp view_search_test.cpp multilevel_test.cpp pair_bins_test.cpp)
target_include_directories(solver_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(solver_tests PRIVATE seamless_vap GTest::gtest_main)
gtest_discover_tests(solver_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS solver)
