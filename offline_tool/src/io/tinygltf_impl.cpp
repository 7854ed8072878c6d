// tinygltf_impl.cpp: tinygltf's implementation, compiled once, with the options of io/tinygltf.h.
#define TINYGLTF_IMPLEMENTATION
#include "io/tinygltf.h"
