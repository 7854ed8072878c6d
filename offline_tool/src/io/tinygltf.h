// tinygltf.h: the one way the offline tool includes tinygltf (Debian's libtinygltf-dev ships the header;
// tinygltf_impl.cpp compiles its implementation). The options below change the inline parts of the
// header, so every file must see the same ones: include this, never <tiny_gltf.h> directly.
// Images are neither decoded nor read from disk: the baker takes only geometry from a glTF file and
// writes its own image through a buffer view, so stb_image and stb_image_write are left out.
#pragma once

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
