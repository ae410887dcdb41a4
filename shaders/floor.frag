#version 330 core
in vec3 v_world;

uniform vec3 u_center;
uniform float u_extent;
uniform float u_spacing;  // metres between minor lines; every fifth line is a major one
uniform vec3 u_floor_color;
uniform vec3 u_line_color;
uniform vec3 u_background;

out vec4 frag_color;

// 1 on a grid line, falling to 0 one pixel away (fwidth measures a pixel in grid units).
float grid_line(vec2 p) {
  vec2 width = max(fwidth(p), vec2(1e-6));
  vec2 distance_in_pixels = abs(fract(p - 0.5) - 0.5) / width;
  return 1.0 - min(min(distance_in_pixels.x, distance_in_pixels.y), 1.0);
}

void main() {
  vec2 p = v_world.xz / u_spacing;
  float minor = grid_line(p);
  float major = grid_line(p / 5.0);
  vec3 color = mix(u_floor_color, u_line_color, max(0.45 * minor, major));
  // Fade into the background towards the square's edge, so the floor has no visible border
  // and far lines (which would alias) disappear.
  float r = length(v_world.xz - u_center.xz) / u_extent;
  color = mix(color, u_background, smoothstep(0.45, 0.95, r));
  frag_color = vec4(color, 1.0);
}
