#version 330 core
in vec4 v_color;
uniform int u_round_points;  // 1 while drawing GL_POINTS: cut the square sprite to a disc
out vec4 frag_color;

void main() {
  if (u_round_points == 1) {
    vec2 d = gl_PointCoord - vec2(0.5);
    float r = length(d);
    if (r > 0.5) discard;
    // A dark rim keeps light joints readable over light skin.
    frag_color = vec4(mix(v_color.rgb, vec3(0.05), smoothstep(0.32, 0.42, r)), v_color.a);
    return;
  }
  frag_color = v_color;
}
