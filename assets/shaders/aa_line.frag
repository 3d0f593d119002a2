#version 330 core
// silclip — analytic coverage of a line of width 2·u_half_width by a 1-px box filter.
in float v_distance;
in vec4 v_color;
uniform float u_half_width;
out vec4 frag_color;
void main() {
  float coverage = clamp(u_half_width + 0.5 - abs(v_distance), 0.0, 1.0);
  frag_color = vec4(v_color.rgb, v_color.a * coverage);
}
