// The one translation unit that compiles tinygltf's implementation (header-only library).
#define TINYGLTF_IMPLEMENTATION
#include "core/export/tiny_gltf_setup.hpp"
