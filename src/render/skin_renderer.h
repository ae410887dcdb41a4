#pragma once
// The character's own mesh, skinned on the GPU (linear-blend skinning, shaders/skin.vert) and lit
// like the capsules. Skinning matrix of joint j: world(q) · world(bind)^-1; the loader's rest pose
// (q = 0) is the bind pose, so world(bind) is forward kinematics at q = 0.
#include <memory>
#include <vector>

#include "core/status.h"
#include "core/types.h"
#include "render/gl_api.h"
#include "render/scene_renderer.h"
#include "rig/forward_kinematics.h"
#include "rig/skeleton.h"
#include "rig/skin.h"

namespace untangle::render {

// The most joints the shader's matrix array holds; a bigger skeleton falls back to capsules.
constexpr int kMaxSkinJoints = 128;

// #joints 4x4 column-major skinning matrices: world(q) · world(bind)^-1.
std::vector<Eigen::Matrix4f> skinning_matrices(const rig::JointFrames& bind, const rig::JointFrames& posed);

class SkinRenderer {
 public:
  // The context `gl` was loaded from must be current here and for every later call.
  static StatusOr<std::unique_ptr<SkinRenderer>> create(const GlApi& gl);
  ~SkinRenderer();
  SkinRenderer(const SkinRenderer&) = delete;
  SkinRenderer& operator=(const SkinRenderer&) = delete;

  // Uploads a mesh (replacing the previous one), with per-vertex normals from its triangles.
  // Fails when the skeleton has more joints than kMaxSkinJoints.
  Status upload(const rig::SkinMesh& mesh, int joint_count);
  bool has_mesh() const { return index_count_ > 0; }

  // Draws the uploaded mesh into the current frame (after SceneRenderer::begin_frame).
  void draw(const std::vector<Eigen::Matrix4f>& skinning, const OrbitCamera& camera, const SceneStyle& style,
            int width, int height, const Vec3& color, double alpha);

 private:
  explicit SkinRenderer(const GlApi& gl) : gl_(gl) {}
  GlApi gl_;
  GLuint program_ = 0, vao_ = 0, vbo_ = 0, ibo_ = 0;
  GLsizei index_count_ = 0;
};

}  // namespace untangle::render
