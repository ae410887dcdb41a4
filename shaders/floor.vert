#version 330 core
// A square of the floor plane (y = u_center.y) around the character; the grid itself is drawn
// per fragment so its lines stay one pixel wide at any distance.
layout(location = 0) in vec2 a_corner;  // in [-1, 1]^2

uniform mat4 u_view_projection;
uniform vec3 u_center;
uniform float u_extent;  // half the square's side, metres

out vec3 v_world;

void main() {
  v_world = u_center + vec3(a_corner.x * u_extent, 0.0, a_corner.y * u_extent);
  gl_Position = u_view_projection * vec4(v_world, 1.0);
}
