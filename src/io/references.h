#pragma once
// PRIVATE to the io module. What the document declares and refers to, checked before anything is
// read from it: the glTF version and the extensions it requires (check_declarations), and the
// references between its objects (scenes to nodes, nodes to meshes, skins and cameras, primitives
// to materials, materials to textures, textures to images and samplers), each to name an object
// the file has (check_references). Untangle reads few of them but writes all of them back: a
// broken one is refused when the file is read, naming it, instead of being carried into the files
// Untangle writes. (Accessors are checked by check_accessor_uses, the skeleton's nodes and joints
// where the skeleton is read.)
#include <string>

#include <tiny_gltf.h>

#include "core/status.h"

namespace untangle::io {

Status check_declarations(const tinygltf::Model& model, const std::string& path);
Status check_references(const tinygltf::Model& model, const std::string& path);

}  // namespace untangle::io
