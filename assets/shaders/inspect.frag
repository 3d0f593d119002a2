#version 330 core
// silclip — the nesting inspector's surfaces: the vertex colour, diffuse under a headlight (both
// sides lit: a translucent hull shows its far side too), times u_alpha; u_flat 1 takes the
// colour as it is (the planes of a collapse's linear program). Gamma-encoded output.

in vec3 v_position_eye;
in vec3 v_normal_eye;
in vec4 v_color;

uniform float u_alpha;
uniform int u_flat;

out vec4 frag_color;

void main() {
  vec3 n = dot(v_normal_eye, v_normal_eye) > 1e-20 ? normalize(v_normal_eye) : vec3(0.0, 0.0, 1.0);
  vec3 v = normalize(-v_position_eye);
  float d = abs(dot(n, v));
  vec3 c = u_flat == 1 ? v_color.rgb : v_color.rgb * (0.3 + 0.7 * d);
  frag_color = vec4(pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)), clamp(v_color.a * u_alpha, 0.0, 1.0));
}
