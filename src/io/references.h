#pragma once
// PRIVATE to the io module. What the document declares and refers to, checked before anything is
// read from it: the glTF version and the extensions it requires (check_declarations), and the
// references between its objects (scenes to nodes, nodes to meshes, skins and cameras, primitives
// to materials, materials to textures, textures to images and samplers), each to name an object
// the file has (check_references). Untangle reads few of them but writes all of them back: a
// broken one is refused when the file is read, naming it, instead of being carried into the files
// Untangle writes. (Accessors are checked by check_accessor_uses, the skeleton's nodes and joints
// where the skeleton is read.)
#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "core/status.h"

namespace untangle::io {

Status check_declarations(const tinygltf::Model& model, const std::string& path);
Status check_references(const tinygltf::Model& model, const std::string& path);
// A skin's joints must share a root node, and its `skeleton` must name their closest common root
// or a node above it. Joints that share none are refused. Readers take `skeleton` as advice (the
// joints' own hierarchy places them), so one that is not above every joint is mended rather than
// refused: it becomes the joints' closest common root, and a note says so. Otherwise the validator
// would fail every file written from it. `parents`: node_parents of the model.
Status mend_skin_roots(tinygltf::Model& model, const std::vector<int>& parents, const std::string& path,
                       std::vector<std::string>& notes);

}  // namespace untangle::io
