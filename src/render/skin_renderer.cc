#include "render/skin_renderer.h"

#include <string>

#include "render/gl_program.h"
#include "render/shaders/capsule_frag.h"
#include "render/shaders/skin_vert.h"

namespace untangle::render {
namespace {

Eigen::Matrix4d world_of(const rig::JointFrames& frames, int j) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = frames.rotation[j];
  m.block<3, 1>(0, 3) = frames.position[j];
  return m;
}

Eigen::Matrix4d rigid_inverse(const Eigen::Matrix4d& m) {
  Eigen::Matrix4d inv = Eigen::Matrix4d::Identity();
  inv.block<3, 3>(0, 0) = m.block<3, 3>(0, 0).transpose();
  inv.block<3, 1>(0, 3) = -inv.block<3, 3>(0, 0) * m.block<3, 1>(0, 3);
  return inv;
}

}  // namespace

std::vector<Eigen::Matrix4f> skinning_matrices(const rig::JointFrames& bind, const rig::JointFrames& posed) {
  std::vector<Eigen::Matrix4f> out(posed.position.size());
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j] = (world_of(posed, int(j)) * rigid_inverse(world_of(bind, int(j)))).cast<float>();
  }
  return out;
}

StatusOr<std::unique_ptr<SkinRenderer>> SkinRenderer::create(const GlApi& gl) {
  std::unique_ptr<SkinRenderer> self(new SkinRenderer(gl));
  StatusOr<GLuint> program = link_program(gl, shaders::kSkinVert, shaders::kCapsuleFrag, "skin");
  if (!program.is_ok()) return program.status();
  self->program_ = *program;
  gl.gen_vertex_arrays(1, &self->vao_);
  gl.gen_buffers(1, &self->vbo_);
  gl.gen_buffers(1, &self->ibo_);
  return self;
}

SkinRenderer::~SkinRenderer() {
  const GLuint buffers[] = {vbo_, ibo_};
  gl_.delete_buffers(2, buffers);
  gl_.delete_vertex_arrays(1, &vao_);
  if (program_ != 0) gl_.delete_program(program_);
}

Status SkinRenderer::upload(const rig::SkinMesh& mesh, int joint_count) {
  index_count_ = 0;
  if (mesh.empty()) return Status::ok();
  if (joint_count > kMaxSkinJoints) {
    return invalid_input("The skeleton has " + std::to_string(joint_count) + " joints; the mesh view draws at most " +
                         std::to_string(kMaxSkinJoints) + ", so only the capsules are shown.");
  }
  // Area-weighted vertex normals of the bind pose (the skin carries none).
  std::vector<Vec3> normals(mesh.positions.size(), Vec3::Zero());
  for (const auto& t : mesh.triangles) {
    const Vec3 n = (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    for (int k : t) normals[k] += n;
  }
  std::vector<float> vertices;
  vertices.reserve(mesh.positions.size() * 14);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Vec3 n = normals[i].norm() > 0 ? normals[i].normalized() : Vec3::UnitY();
    for (int k = 0; k < 3; ++k) vertices.push_back(float(mesh.positions[i][k]));
    for (int k = 0; k < 3; ++k) vertices.push_back(float(n[k]));
    for (int k = 0; k < 4; ++k) vertices.push_back(float(mesh.joints[i][k] < 0 ? 0 : mesh.joints[i][k]));
    for (int k = 0; k < 4; ++k) vertices.push_back(float(mesh.weights[i][k]));
  }
  std::vector<GLuint> indices;
  indices.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles) indices.insert(indices.end(), {GLuint(t[0]), GLuint(t[1]), GLuint(t[2])});

  gl_.bind_vertex_array(vao_);
  gl_.bind_buffer(GL_ARRAY_BUFFER, vbo_);
  gl_.buffer_data(GL_ARRAY_BUFFER, vertices.size() * sizeof(float), vertices.data(), GL_STATIC_DRAW);
  gl_.bind_buffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  gl_.buffer_data(GL_ELEMENT_ARRAY_BUFFER, indices.size() * sizeof(GLuint), indices.data(), GL_STATIC_DRAW);
  const GLsizei stride = 14 * sizeof(float);
  const int sizes[] = {3, 3, 4, 4};
  std::size_t offset = 0;
  for (GLuint a = 0; a < 4; ++a) {
    gl_.vertex_attrib_pointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
    gl_.enable_vertex_attrib_array(a);
    offset += sizes[a] * sizeof(float);
  }
  gl_.bind_vertex_array(0);
  index_count_ = static_cast<GLsizei>(indices.size());
  return check_gl(gl_, "SkinRenderer::upload");
}

void SkinRenderer::draw(const std::vector<Eigen::Matrix4f>& skinning, const OrbitCamera& camera,
                        const SceneStyle& style, int width, int height, const Vec3& color, double alpha) {
  if (index_count_ == 0 || skinning.empty() || int(skinning.size()) > kMaxSkinJoints) return;
  const Eigen::Matrix4f view_projection = (camera.projection(double(width) / height) * camera.view()).cast<float>();
  begin_translucent(gl_, alpha);
  gl_.use_program(program_);
  auto at = [&](const char* name) { return gl_.get_uniform_location(program_, name); };
  gl_.uniform_matrix4fv(at("u_view_projection"), 1, GL_FALSE, view_projection.data());
  gl_.uniform_matrix4fv(at("u_bones"), GLsizei(skinning.size()), GL_FALSE, skinning.front().data());
  const Eigen::Vector3f eye = camera.eye().cast<float>(), light = style.light_direction.normalized().cast<float>();
  const Eigen::Vector3f c = color.cast<float>();
  gl_.uniform3fv(at("u_eye"), 1, eye.data());
  gl_.uniform3fv(at("u_light_direction"), 1, light.data());
  gl_.uniform3fv(at("u_color"), 1, c.data());
  gl_.uniform1f(at("u_alpha"), float(alpha));
  gl_.uniform1i(at("u_two_sided"), 1);
  gl_.bind_vertex_array(vao_);
  gl_.draw_elements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  gl_.bind_vertex_array(0);
  gl_.use_program(0);
  end_translucent(gl_);
}

}  // namespace untangle::render
