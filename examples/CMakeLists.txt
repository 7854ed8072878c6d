# Example programs: the host loop (runtime only; also a project of its own against the installed package,
# examples/host_loop/CMakeLists.txt) and seamless-play (frames of a .seam to PNG, headless; needs platform/).
add_executable(seamless_host_loop host_loop/host_loop.c)
target_link_libraries(seamless_host_loop PRIVATE seamless::runtime)

if(TARGET seamless::platform)
  add_executable(seamless-play seamless_play/seamless_play.cpp)
  target_link_libraries(seamless-play PRIVATE seamless::platform)
endif()
