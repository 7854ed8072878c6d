# Example programs: seamless-play (frames of a .seam to PNG, headless) and the host loop.
add_executable(seamless-play seamless_play/seamless_play.cpp)
target_link_libraries(seamless-play PRIVATE seamless::platform)

add_executable(seamless_host_loop host_loop/host_loop.c)
target_link_libraries(seamless_host_loop PRIVATE seamless::runtime)
