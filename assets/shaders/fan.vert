#version 330 core
// silclip — the stencil pass's fan triangles (paper §6) and the full-screen fill: position only.
layout(location = 0) in vec3 a_position;  // relative to the fans' origin
uniform mat4 u_mvp;
uniform int u_fullscreen;  // 1: a full-screen triangle from gl_VertexID, no attributes read
void main() {
  if (u_fullscreen == 1) {
    vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
    gl_Position = vec4(p, 0.0, 1.0);
  } else {
    gl_Position = u_mvp * vec4(a_position, 1.0);
  }
}
