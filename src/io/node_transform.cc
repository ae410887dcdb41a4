#include "io/node_transform.h"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "io/document.h"

namespace untangle::io {

namespace {

bool all_finite(const std::vector<double>& v) {
  for (const double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// Far beyond any real scene (1e12 m), and small enough that squares and products stay finite.
constexpr double kMaxMagnitude = 1e12;

Status check_array(const tinygltf::Model& model, int n, const std::vector<double>& v, size_t size,
                   const char* name, const std::string& path) {
  if (!v.empty() && v.size() != size)
    return file_error(path, node_label(model, n) + " has a " + name + " of " + std::to_string(v.size()) +
                                " numbers (glTF wants " + std::to_string(size) + ")");
  if (!all_finite(v)) return file_error(path, node_label(model, n) + " has a NaN or infinite " + name);
  for (const double x : v)
    if (std::abs(x) > kMaxMagnitude)
      return file_error(path, node_label(model, n) + " has an absurdly large " + name + " (" + std::to_string(x) + ")");
  return Status::ok();
}

Mat4 to_matrix(const std::vector<double>& m) {
  Mat4 out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out(r, c) = m[4 * c + r];  // glTF matrices are column-major
  return out;
}

// Skin joints and every node above one: the nodes whose frames make up a skeleton. Out-of-range
// children and cycles are left for node_parents to name.
std::vector<bool> skeleton_frames(const tinygltf::Model& model) {
  const int count = static_cast<int>(model.nodes.size());
  std::vector<int> parent(count, -1);
  for (int p = 0; p < count; ++p)
    for (const int c : model.nodes[p].children)
      if (c >= 0 && c < count && parent[c] < 0) parent[c] = p;
  std::vector<bool> marked(count, false);
  for (const tinygltf::Skin& skin : model.skins)
    for (const int joint : skin.joints)
      for (int a = joint; a >= 0 && a < count && !marked[a]; a = parent[a]) marked[a] = true;
  return marked;
}

}  // namespace

Status check_node_values(const tinygltf::Model& model, const std::string& path) {
  const std::vector<bool> in_skeleton = skeleton_frames(model);
  for (int n = 0; n < static_cast<int>(model.nodes.size()); ++n) {
    const tinygltf::Node& node = model.nodes[n];
    for (const Status& s : {check_array(model, n, node.translation, 3, "translation", path),
                            check_array(model, n, node.rotation, 4, "rotation", path),
                            check_array(model, n, node.scale, 3, "scale", path),
                            check_array(model, n, node.matrix, 16, "matrix", path)})
      if (!s.is_ok()) return s;
    // A negative scale on a bone frame mirrors it (or, two at a time, turns it in disguise): no
    // joint rotation makes either, and the bone lengths would take the scale's sign.
    if (in_skeleton[n] && node.scale.size() == 3 && (node.scale[0] < 0.0 || node.scale[1] < 0.0 || node.scale[2] < 0.0)) {
      const bool joint = std::any_of(model.skins.begin(), model.skins.end(), [&](const tinygltf::Skin& s) {
        return std::find(s.joints.begin(), s.joints.end(), n) != s.joints.end();
      });
      return file_error(path, node_label(model, n) + (joint ? " (a joint)" : " (above the skeleton's joints)") +
                                  " has a negative scale (" + std::to_string(node.scale[0]) + ", " +
                                  std::to_string(node.scale[1]) + ", " + std::to_string(node.scale[2]) +
                                  "): Untangle needs positive scales on joints and the nodes above them");
    }
    if (node.rotation.size() == 4) {
      const double norm = Vec4(node.rotation[0], node.rotation[1], node.rotation[2], node.rotation[3]).norm();
      if (norm < 1e-6) return file_error(path, node_label(model, n) + " has a zero rotation quaternion");
      // glTF wants unit quaternions; far off unit is not rounding but a broken writer.
      if (std::abs(norm - 1.0) > 0.1)
        return file_error(path, node_label(model, n) + " has a rotation that is not a unit quaternion (norm " +
                                    std::to_string(norm) + ")");
    }
  }
  return Status::ok();
}

Mat3 nearest_rotation(const Mat3& m) {
  const Eigen::JacobiSVD<Mat3> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 u = svd.matrixU();
  const Mat3 v = svd.matrixV();
  // A mirrored input still gets a proper rotation: flip the axis of the smallest singular value.
  if ((u * v.transpose()).determinant() < 0.0) u.col(2) *= -1.0;
  return u * v.transpose();
}

bool is_uniform_scale(const Vec3& s) {
  const double mean = (std::abs(s.x()) + std::abs(s.y()) + std::abs(s.z())) / 3.0;
  return mean > 0.0 && (s.cwiseAbs().array() - mean).abs().maxCoeff() <= 1e-5 * mean;
}

StatusOr<Similarity> decompose_similarity(const Mat4& m, const std::string& path, const std::string& what) {
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-6)
    return file_error(path, what + " is not an affine transform (projective last row)");
  const Mat3 a = m.topLeftCorner<3, 3>();
  const Vec3 s(a.col(0).norm(), a.col(1).norm(), a.col(2).norm());
  if (s.minCoeff() < 1e-12) return file_error(path, what + " has a zero scale");
  if (a.determinant() < 0.0) return file_error(path, what + " mirrors (a negative scale), which a skeleton cannot do");
  const Mat3 r = a * s.cwiseInverse().asDiagonal();
  if ((r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-4)
    return file_error(path, what + " shears, which Untangle cannot fold into a skeleton");
  if (!is_uniform_scale(s))
    return file_error(path, what + " has a non-uniform scale (" + std::to_string(s.x()) + ", " + std::to_string(s.y()) +
                                ", " + std::to_string(s.z()) + "): Untangle needs uniform scales above and on joints");
  Similarity out;
  out.rotation = nearest_rotation(r);
  out.scale = s.mean();
  out.translation = m.topRightCorner<3, 1>();
  return out;
}

StatusOr<NodeTrs> node_trs(const tinygltf::Model& model, int n, const std::string& path) {
  const tinygltf::Node& node = model.nodes[n];
  NodeTrs out;
  if (node.matrix.size() == 16) {
    const Mat4 m = to_matrix(node.matrix);
    if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-6)
      return file_error(path, node_label(model, n) + " has a matrix that is not affine");
    const Mat3 a = m.topLeftCorner<3, 3>();
    const Vec3 s(a.col(0).norm(), a.col(1).norm(), a.col(2).norm());
    if (s.minCoeff() < 1e-12 || a.determinant() < 0.0)
      return file_error(path, node_label(model, n) + " has a matrix with a zero or negative scale");
    const Mat3 r = a * s.cwiseInverse().asDiagonal();
    if ((r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-4)
      return file_error(path, node_label(model, n) + " has a matrix that shears");
    out.translation = m.topRightCorner<3, 1>();
    out.rotation = Quat(nearest_rotation(r)).normalized();
    out.scale = s;
    return out;
  }
  if (node.translation.size() == 3) out.translation = Vec3(node.translation[0], node.translation[1], node.translation[2]);
  if (node.rotation.size() == 4)  // glTF order x, y, z, w; Eigen's constructor takes w first
    out.rotation = Quat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]).normalized();
  if (node.scale.size() == 3) out.scale = Vec3(node.scale[0], node.scale[1], node.scale[2]);
  return out;
}

Mat4 node_matrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return to_matrix(node.matrix);
  Vec3 t = Vec3::Zero(), s = Vec3::Ones();
  Quat r = Quat::Identity();
  if (node.translation.size() == 3) t = Vec3(node.translation[0], node.translation[1], node.translation[2]);
  if (node.rotation.size() == 4) r = Quat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]).normalized();
  if (node.scale.size() == 3) s = Vec3(node.scale[0], node.scale[1], node.scale[2]);
  Mat4 m = Mat4::Identity();
  m.topLeftCorner<3, 3>() = r.toRotationMatrix() * s.asDiagonal();
  m.topRightCorner<3, 1>() = t;
  return m;
}

StatusOr<std::vector<int>> node_parents(const tinygltf::Model& model, const std::string& path) {
  const int n = static_cast<int>(model.nodes.size());
  std::vector<int> parent(n, -1);
  for (int p = 0; p < n; ++p) {
    for (const int c : model.nodes[p].children) {
      if (c < 0 || c >= n)
        return file_error(path, node_label(model, p) + " has child " + std::to_string(c) + ", which does not exist");
      if (c == p) return file_error(path, node_label(model, p) + " is its own child");
      if (parent[c] >= 0)
        return file_error(path, node_label(model, c) + " is a child of both " + node_label(model, parent[c]) +
                                    " and " + node_label(model, p));
      parent[c] = p;
    }
  }
  // Every node has at most one parent, so a cycle is a chain up from a node that comes back to
  // itself. Each node is walked once (a long chain of nodes costs its length, not its square).
  enum : char { kUnseen, kOnThisChain, kReachesARoot };
  std::vector<char> state(n, kUnseen);
  for (int start = 0; start < n; ++start) {
    int j = start;
    while (j >= 0 && state[j] == kUnseen) {
      state[j] = kOnThisChain;
      j = parent[j];
    }
    if (j >= 0 && state[j] == kOnThisChain) return file_error(path, node_label(model, j) + " lies on a cycle of parent links");
    for (int k = start; k >= 0 && state[k] == kOnThisChain; k = parent[k]) state[k] = kReachesARoot;
  }
  return parent;
}

std::vector<Mat4> world_matrices(const tinygltf::Model& model, const std::vector<int>& parents) {
  const int n = static_cast<int>(model.nodes.size());
  std::vector<Mat4> world(n);
  std::vector<bool> done(n, false);
  std::vector<int> chain;
  for (int start = 0; start < n; ++start) {
    // Walk up to the first finished ancestor, then fill the chain top-down.
    chain.clear();
    for (int j = start; j >= 0 && !done[j]; j = parents[j]) chain.push_back(j);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const int j = *it;
      const Mat4 local = node_matrix(model.nodes[j]);
      world[j] = parents[j] >= 0 ? Mat4(world[parents[j]] * local) : local;
      done[j] = true;
    }
  }
  return world;
}

}  // namespace untangle::io
