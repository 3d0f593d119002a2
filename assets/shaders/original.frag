#version 330 core
// silclip — the original (dense) mesh: Blinn-Phong with a key headlight (attached to the
// camera, a little above and to the left of the eye), a dim cool fill light from the lower
// right, a sky/ground hemisphere ambient and a subtle Fresnel-like rim. Lighting is linear;
// the output is gamma-encoded here because the default framebuffer is not sRGB.
//
// The albedo is u_base_color, or the colour map's texel (the original's texture, the hull's baked
// colour map), lit the same way; the normal the vertex normal, or the normal map's texel.
//
// u_mode 0: the shaded surface. Back faces (visible through holes of an open mesh) are
// tinted so they stand out. u_mode 1: the wireframe overlay, a flat colour with alpha.

in vec3 v_position_eye;
in vec3 v_normal_eye;
in vec2 v_uv;

uniform int u_mode;          // 0 surface, 1 wireframe lines
uniform int u_flat;          // 1: face normals from screen-space derivatives
uniform vec3 u_base_color;   // linear albedo of front faces
uniform vec3 u_back_color;   // linear albedo of back faces
uniform vec4 u_wire_color;   // gamma-encoded colour and coverage of the overlay
uniform int u_normal_mapped; // 1: the normal is the object-space normal map's (paper §4)
uniform sampler2D u_normal_map;
uniform int u_color_mapped;  // 1: the front faces' albedo is the colour map's (sRGB-encoded)
uniform sampler2D u_color_map;
uniform mat3 u_normal_matrix;

out vec4 frag_color;

const vec3 kKeyDir = normalize(vec3(-0.35, 0.525, 0.93));
const vec3 kFillDir = normalize(vec3(0.7, -0.25, 0.5));
const vec3 kKeyColor = vec3(1.00, 0.97, 0.92);
const vec3 kFillColor = vec3(0.55, 0.65, 0.85);
const vec3 kSky = vec3(0.16, 0.17, 0.19);
const vec3 kGround = vec3(0.05, 0.045, 0.04);
const vec3 kRimColor = vec3(0.65, 0.75, 0.95);

void main() {
  if (u_mode == 1) {
    frag_color = u_wire_color;
    return;
  }
  // right x up (gl_FragCoord y points up) faces the viewer for every face, front or back.
  vec3 face_n = cross(dFdx(v_position_eye), dFdy(v_position_eye));
  face_n = dot(face_n, face_n) > 0.0 ? normalize(face_n) : vec3(0.0, 0.0, 1.0);
  vec3 n = face_n;
  if (u_flat == 0 && u_normal_mapped == 1) {
    vec3 m = texture(u_normal_map, v_uv).xyz * 2.0 - 1.0;
    n = normalize(u_normal_matrix * m);
    if (!gl_FrontFacing) n = -n;
  } else if (u_flat == 0 && dot(v_normal_eye, v_normal_eye) > 1e-20) {
    n = normalize(v_normal_eye);
    if (!gl_FrontFacing) n = -n;
  }
  vec3 albedo = gl_FrontFacing ? u_base_color : u_back_color;
  if (gl_FrontFacing && u_color_mapped == 1) albedo = pow(texture(u_color_map, v_uv).rgb, vec3(2.2));
  vec3 v = normalize(-v_position_eye);

  float ndk = dot(n, kKeyDir);
  float diffuse_key = max(ndk, 0.0);
  float diffuse_fill = max(dot(n, kFillDir), 0.0);
  vec3 h = normalize(kKeyDir + v);
  float spec = ndk > 0.0 ? pow(max(dot(n, h), 0.0), 56.0) : 0.0;
  float ndv = clamp(dot(n, v), 0.0, 1.0);
  float rim = pow(1.0 - ndv, 4.0);
  vec3 ambient = mix(kGround, kSky, 0.5 + 0.5 * n.y);

  vec3 c = albedo * (ambient + 0.85 * diffuse_key * kKeyColor + 0.22 * diffuse_fill * kFillColor) +
           0.35 * spec * kKeyColor + 0.16 * rim * kRimColor;
  // A soft shoulder instead of a hard clip for the few over-bright highlight texels.
  c = c / (1.0 + 0.15 * c);
  frag_color = vec4(pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
