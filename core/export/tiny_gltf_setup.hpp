#pragma once
// tinygltf (Debian libtinygltf-dev) as GAC uses it: no images, so no stb; the one
// implementation is compiled in tiny_gltf_implementation.cpp. Include this, never
// <tiny_gltf.h> directly, so every file sees the same configuration.

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
