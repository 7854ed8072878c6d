# A device project that consumes an installed seamless: two lines to find it and bake at build time.
# Configured by tests/consumer (outside the seamless source tree) with CMAKE_PREFIX_PATH = the install prefix.
cmake_minimum_required(VERSION 3.20)
project(seamless_consumer C)

find_package(seamless 0.1 CONFIG REQUIRED)
find_library(EGL_LIBRARY EGL REQUIRED)

set(CONSUMER_ALGO "ls-best" CACHE STRING "the algorithms the transition is baked with")

add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE seamless::runtime_gles ${EGL_LIBRARY})
seamless_add_transition(consumer OUTPUT transitions/cross.seam IMAGE cross.png MESH cross.obj
                        ALGO greedy ${CONSUMER_ALGO} SEED 7 EMBED_IMAGE)

# A second transition of the same target, so that the tests can see one rebake without the other.
seamless_add_transition(consumer OUTPUT transitions/cross_quantized.seam IMAGE cross.png MESH cross.obj
                        QUANTIZE EMBED_IMAGE)
