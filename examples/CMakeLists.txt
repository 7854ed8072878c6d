# Example programs: the host loop (runtime only; also a project of its own against the installed package,
# examples/host_loop/CMakeLists.txt) and seamless-play (frames of a .seam to PNG, headless; needs platform/).
add_executable(seamless_host_loop host_loop/host_loop.c)
target_link_libraries(seamless_host_loop PRIVATE seamless::runtime)
if(TARGET seamless::bake)
  # The Cross baked as part of this build, as a device project would (build/examples/cross.seam).
  seamless_add_transition(seamless_host_loop OUTPUT cross.seam IMAGE cross/cross.png MESH cross/cross.obj
                          ALGO greedy ls-best SEED 1 QUANTIZE)
  if(SEAMLESS_BUILD_TESTS)
    add_test(NAME examples.host_loop COMMAND seamless_host_loop ${CMAKE_CURRENT_BINARY_DIR}/cross.seam)
    set_tests_properties(examples.host_loop PROPERTIES PASS_REGULAR_EXPRESSION "settled")
  endif()
endif()

if(TARGET seamless::platform)
  add_executable(seamless-play seamless_play/seamless_play.cpp)
  target_link_libraries(seamless-play PRIVATE seamless::platform)
endif()
