#version 330 core
// silclip — the nesting inspector's surfaces: a colour per vertex (the gap map, the wrong side
// in red), lit by a headlight, optionally translucent. See inspect.frag.

layout(location = 0) in vec3 a_position;  // relative to MeshBuffers::origin
layout(location = 1) in vec3 a_normal;
layout(location = 3) in vec4 a_color;     // linear RGB, alpha

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;

out vec3 v_position_eye;
out vec3 v_normal_eye;
out vec4 v_color;

void main() {
  vec4 p = u_model_view * vec4(a_position, 1.0);
  v_position_eye = p.xyz;
  v_normal_eye = u_normal_matrix * a_normal;
  v_color = a_color;
  gl_Position = u_projection * p;
}
