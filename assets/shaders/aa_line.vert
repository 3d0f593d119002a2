#version 330 core
// silclip — a silhouette edge as a screen-space quad (core profile has no wide or smooth lines):
// each corner is an endpoint moved in window space by (half width + 1) px across the edge and
// beyond the endpoint along it, so the fragment shader can ramp the coverage analytically.
layout(location = 0) in vec3 a_p0;      // the edge's endpoints (relative to the origin)
layout(location = 1) in vec3 a_p1;
layout(location = 2) in vec2 a_corner;  // x: 0 at p0, 1 at p1; y: -1 or +1, the side
layout(location = 3) in vec4 a_color;
uniform mat4 u_mvp;
uniform vec2 u_viewport;     // pixels
uniform float u_half_width;  // pixels
noperspective out float v_distance;  // signed distance across the edge, pixels (window-linear)
flat out vec2 v_normal;              // the edge's unit normal in window space
out vec4 v_color;
void main() {
  vec4 c0 = u_mvp * vec4(a_p0, 1.0);
  vec4 c1 = u_mvp * vec4(a_p1, 1.0);
  vec2 s0 = (c0.xy / c0.w * 0.5 + 0.5) * u_viewport;
  vec2 s1 = (c1.xy / c1.w * 0.5 + 0.5) * u_viewport;
  vec2 d = s1 - s0;
  float len = length(d);
  d = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 n = vec2(-d.y, d.x);
  float reach = u_half_width + 1.0;
  bool at_p1 = a_corner.x > 0.5;
  vec4 c = at_p1 ? c1 : c0;
  vec2 s = (at_p1 ? s1 + d * reach : s0 - d * reach) + n * (a_corner.y * reach);
  v_distance = a_corner.y * reach;
  v_normal = n;
  v_color = a_color;
  gl_Position = vec4((s / u_viewport * 2.0 - 1.0) * c.w, c.z, c.w);
}
