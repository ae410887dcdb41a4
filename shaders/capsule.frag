#version 330 core
// Key light + sky/ground ambient + a soft rim: enough shape cues to read limb depth without
// shadows.
in vec3 v_normal;
in vec3 v_world;

uniform vec3 u_color;
uniform vec3 u_eye;
uniform vec3 u_light_direction;  // unit, towards the light, world space
uniform float u_alpha;           // < 1 for ghosts
// Skinned meshes: normals are derived from triangle winding, which files do not always get
// right; facing the normal toward the eye lights either winding (0, the default, for capsules).
uniform int u_two_sided;

out vec4 frag_color;

void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = normalize(u_eye - v_world);
  if (u_two_sided == 1 && dot(n, to_eye) < 0.0) n = -n;
  float sky = 0.5 + 0.5 * n.y;  // world +Y is up (glTF)
  vec3 ambient = mix(vec3(0.16, 0.15, 0.14), vec3(0.34, 0.37, 0.42), sky);
  float diffuse = max(dot(n, u_light_direction), 0.0);
  vec3 half_vector = normalize(u_light_direction + to_eye);
  float specular = diffuse > 0.0 ? pow(max(dot(n, half_vector), 0.0), 40.0) : 0.0;
  float rim = pow(1.0 - max(dot(n, to_eye), 0.0), 3.0);
  vec3 color = u_color * (ambient + 0.75 * diffuse) + vec3(0.22) * specular + vec3(0.12) * rim;
  frag_color = vec4(clamp(color, 0.0, 1.0), u_alpha);
}
