// tinygltf's parser and writer, compiled from Debian's header (which holds the implementation) into
// the programs instead of loaded from libtinygltf.so: one shared object fewer for the dynamic loader
// at every start of untangle-cli, and libstb with it. Built with TINYGLTF_NO_STB_IMAGE(_WRITE): io
// hands tinygltf its own image callbacks (document_read.cc, gltf_write.cc), which keep images
// encoded, so Untangle never decodes or encodes one.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
