# Toolchain file: Linux on 64-bit ARM with Debian's cross compiler (g++-aarch64-linux-gnu) and its sysroot
# /usr/aarch64-linux-gnu (libc6-dev-arm64-cross, libstdc++-12-dev-arm64-cross). Tests run under qemu-user.
#   cmake -S . -B build-aarch64 -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-linux-gnu.cmake -DSEAMLESS_BUILD_OFFLINE_TOOL=OFF
# scripts/cross-test does this and runs the runtime's tests.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(SEAMLESS_CROSS_TRIPLE aarch64-linux-gnu)
set(CMAKE_C_COMPILER ${SEAMLESS_CROSS_TRIPLE}-gcc)
set(CMAKE_CXX_COMPILER ${SEAMLESS_CROSS_TRIPLE}-g++)
set(CMAKE_FIND_ROOT_PATH /usr/${SEAMLESS_CROSS_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# ctest (and gtest_discover_tests) run the target's programs through qemu-user with the sysroot's loader.
find_program(SEAMLESS_QEMU_AARCH64 NAMES qemu-aarch64 qemu-aarch64-static)
if(SEAMLESS_QEMU_AARCH64)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${SEAMLESS_QEMU_AARCH64} -L /usr/${SEAMLESS_CROSS_TRIPLE})
endif()
