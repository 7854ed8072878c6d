# The host loop as a project of its own, against an installed seamless (docs/runtime.md, "A complete host
# project"):
#   cmake -S examples/host_loop -B build-host -DCMAKE_PREFIX_PATH=/where/seamless/is/installed
#   cmake --build build-host && build-host/host_loop build-host/cross.seam
# The Cross is baked as part of the build; a second build does nothing.
cmake_minimum_required(VERSION 3.20)
project(seamless_host_loop C)

find_package(seamless 0.1 CONFIG REQUIRED)

add_executable(host_loop host_loop.c)
target_link_libraries(host_loop PRIVATE seamless::runtime)
seamless_add_transition(host_loop OUTPUT cross.seam IMAGE ../cross/cross.png MESH ../cross/cross.obj
                        ALGO greedy ls-best SEED 1 QUANTIZE)
