# MeshoptimizerSource.cmake: meshoptimizer 0.18's sources as Debian packages them (the orig tarball of
# Debian's meshoptimizer 0.18+dfsg-2, from its archive, checked by SHA-256), for the runtime's compact-layout
# decoders (runtime/src/meshopt_codecs.cpp). Debian ships meshoptimizer as a shared library only; the runtime
# compiles the two decoders in (under its own names) so that it needs no other library on a device. Sets
# SEAMLESS_MESHOPT_SOURCE_DIR to the tarball's src/. SEAMLESS_MESHOPT_TARBALL may name a local copy.
set(seamless_meshopt_url "http://deb.debian.org/debian/pool/main/m/meshoptimizer/meshoptimizer_0.18+dfsg.orig.tar.xz")
set(seamless_meshopt_sha256 "881ea2cc687f1fef5ce70484e0ca6504e13856dd856677749f3763bc685956d3")
set(SEAMLESS_MESHOPT_TARBALL "" CACHE FILEPATH "meshoptimizer_0.18+dfsg.orig.tar.xz (default: downloaded from Debian's archive)")
set(seamless_meshopt_root "${CMAKE_BINARY_DIR}/_deps/meshoptimizer")
set(SEAMLESS_MESHOPT_SOURCE_DIR "${seamless_meshopt_root}/meshoptimizer-0.18/src" CACHE INTERNAL "meshoptimizer's src/")
if(NOT EXISTS "${SEAMLESS_MESHOPT_SOURCE_DIR}/vertexcodec.cpp")
  set(tarball "${SEAMLESS_MESHOPT_TARBALL}")
  if(NOT tarball)
    set(tarball "${seamless_meshopt_root}/meshoptimizer_0.18+dfsg.orig.tar.xz")
    file(DOWNLOAD "${seamless_meshopt_url}" "${tarball}" EXPECTED_HASH SHA256=${seamless_meshopt_sha256} STATUS status)
    list(GET status 0 code)
    if(NOT code EQUAL 0)
      message(FATAL_ERROR "cannot download meshoptimizer's sources from ${seamless_meshopt_url}: ${status} "
                          "(set SEAMLESS_MESHOPT_TARBALL to a local copy of that file)")
    endif()
  else()
    file(SHA256 "${tarball}" actual)
    if(NOT actual STREQUAL seamless_meshopt_sha256)
      message(FATAL_ERROR "${tarball}: SHA-256 ${actual}, expected ${seamless_meshopt_sha256}")
    endif()
  endif()
  file(ARCHIVE_EXTRACT INPUT "${tarball}" DESTINATION "${seamless_meshopt_root}"
       PATTERNS meshoptimizer-0.18/src/vertexcodec.cpp meshoptimizer-0.18/src/indexcodec.cpp
                meshoptimizer-0.18/src/meshoptimizer.h meshoptimizer-0.18/LICENSE.md)
endif()
