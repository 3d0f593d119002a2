#version 330 core
// silclip — the stencil pass writes no colour (masked); the full-screen fill writes u_color.
uniform vec4 u_color;
out vec4 frag_color;
void main() { frag_color = u_color; }
