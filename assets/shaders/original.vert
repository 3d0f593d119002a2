#version 330 core
// silclip — the original (dense) mesh, Phong-shaded in eye space. See original.frag.

layout(location = 0) in vec3 a_position;  // relative to MeshBuffers::origin
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;        // the atlas (coarse hull with a normal map), else unused

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;  // inverse transpose of mat3(u_model_view)

out vec3 v_position_eye;
out vec3 v_normal_eye;
out vec2 v_uv;

void main() {
  vec4 p = u_model_view * vec4(a_position, 1.0);
  v_position_eye = p.xyz;
  v_normal_eye = u_normal_matrix * a_normal;
  v_uv = a_uv;
  gl_Position = u_projection * p;
}
