#version 330 core
// Linear-blend skinning on the GPU: each vertex is carried by up to four joints, each joint's
// matrix being world(q) * world(bind)^-1 (rigid), so the upper 3x3 also turns the normal.
layout(location = 0) in vec3 a_position;  // bind pose, world space
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_joints;    // joint indices as floats (exact below 2^24)
layout(location = 3) in vec4 a_weights;

const int kMaxBones = 128;
uniform mat4 u_bones[kMaxBones];
uniform mat4 u_view_projection;

out vec3 v_normal;
out vec3 v_world;

void main() {
  mat4 skin = a_weights.x * u_bones[int(a_joints.x)] + a_weights.y * u_bones[int(a_joints.y)] +
              a_weights.z * u_bones[int(a_joints.z)] + a_weights.w * u_bones[int(a_joints.w)];
  vec4 world = skin * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = mat3(skin) * a_normal;
  gl_Position = u_view_projection * world;
}
