#pragma once
// PRIVATE to the io module. Node transforms: validation, TRS decomposition, the node tree and the
// world matrices, all of which refuse broken input with a message naming the node.
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "core/status.h"
#include "core/types.h"

namespace untangle::io {

struct NodeTrs {
  Vec3 translation = Vec3::Zero();
  Quat rotation = Quat::Identity();
  Vec3 scale = Vec3::Ones();
};

// Every node: TRS/matrix arrays of the right sizes, finite, rotation not zero. Run before anything
// else reads node transforms.
Status check_node_values(const tinygltf::Model& model, const std::string& path);

// The local transform of a node as TRS; a `matrix` is decomposed (refused when it is not affine,
// mirrors, or shears: a bone frame has none of those).
StatusOr<NodeTrs> node_trs(const tinygltf::Model& model, int node, const std::string& path);

// The local matrix of a node as written (TRS composed, or its matrix), for nodes checked above.
Mat4 node_matrix(const tinygltf::Node& node);

// Parent of every node (-1 for scene roots). Refuses children out of range, a node with two
// parents and cycles.
StatusOr<std::vector<int>> node_parents(const tinygltf::Model& model, const std::string& path);

// World matrix of every node (product of local matrices from its top ancestor down).
std::vector<Mat4> world_matrices(const tinygltf::Model& model, const std::vector<int>& parents);

// Rotation, uniform scale and translation of an affine matrix; refused (with `what` in the message)
// when its scale is not uniform, it shears or mirrors.
struct Similarity {
  Mat3 rotation = Mat3::Identity();
  double scale = 1.0;
  Vec3 translation = Vec3::Zero();
};
StatusOr<Similarity> decompose_similarity(const Mat4& m, const std::string& path, const std::string& what);

// The rotation nearest to m (polar decomposition), for bind matrices that carry scale or rounding.
Mat3 nearest_rotation(const Mat3& m);

// Whether a scale vector is uniform (relative tolerance, for float data).
bool is_uniform_scale(const Vec3& s);

}  // namespace untangle::io
