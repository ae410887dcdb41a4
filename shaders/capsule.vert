#version 330 core
// One unit-capsule mesh serves every capsule: each vertex is a unit direction in the capsule's
// own frame (z along the axis) plus which end's hemisphere it belongs to. Placing it here, from
// the two axis end points and the radius, keeps normals exact for any length and radius.
layout(location = 0) in vec3 a_direction;
layout(location = 1) in float a_end;  // 0: around u_p0, 1: around u_p1

uniform mat4 u_view_projection;
uniform vec3 u_p0;
uniform vec3 u_p1;
uniform float u_radius;

out vec3 v_normal;
out vec3 v_world;

void main() {
  vec3 axis = u_p1 - u_p0;
  float len = length(axis);
  vec3 w = len > 1e-9 ? axis / len : vec3(0.0, 0.0, 1.0);
  // Any basis around the axis will do (the mesh is round); this one is stable and deterministic.
  vec3 helper = abs(w.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  vec3 u = normalize(cross(helper, w));
  vec3 v = cross(w, u);
  vec3 n = u * a_direction.x + v * a_direction.y + w * a_direction.z;
  vec3 world = mix(u_p0, u_p1, a_end) + u_radius * n;
  v_normal = n;
  v_world = world;
  gl_Position = u_view_projection * vec4(world, 1.0);
}
