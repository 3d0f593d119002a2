#version 330 core
// silclip — line coverage by a 1-px box filter.
//  u_side 0: a line of width 2·u_half_width, coverage clamp(u_half_width + 0.5 − |d|).
//  u_side 1 / 2: the silhouette's antialiasing (paper §6), as coverage of the pixel by the
//    silhouette's interior, 0.5 + t at signed distance t towards the interior. u_mask holds 1
//    where the stencil is non-zero; the interior side is the one the mask says is inside, one
//    pixel across the edge. An edge with the interior on both sides (a contour hidden inside
//    the silhouette) or on neither is not an outline and draws nothing. u_side 1 keeps the
//    fragments outside (t < 0, blended with MAX over alpha 0), u_side 2 those inside (t >= 0,
//    blended with MIN over the interior's alpha 1).
noperspective in float v_distance;
flat in vec2 v_normal;
in vec4 v_color;
uniform float u_half_width;
uniform int u_side;
uniform sampler2D u_mask;
out vec4 frag_color;

float inside(vec2 p) {
  ivec2 size = textureSize(u_mask, 0);
  ivec2 q = ivec2(floor(p));
  if (q.x < 0 || q.y < 0 || q.x >= size.x || q.y >= size.y) return 0.0;
  return texelFetch(u_mask, q, 0).r;
}

void main() {
  if (u_side == 0) {
    float coverage = clamp(u_half_width + 0.5 - abs(v_distance), 0.0, 1.0);
    frag_color = vec4(v_color.rgb, v_color.a * coverage);
    return;
  }
  vec2 on_edge = gl_FragCoord.xy - v_normal * v_distance;
  bool plus = inside(on_edge + v_normal) > 0.5, minus = inside(on_edge - v_normal) > 0.5;
  if (plus == minus) discard;
  float t = plus ? v_distance : -v_distance;
  if ((u_side == 1) != (t < 0.0)) discard;
  frag_color = vec4(0.0, 0.0, 0.0, clamp(0.5 + t, 0.0, 1.0));
}
