// silclip — the baked normal map in tangent space, for glTF (io/baked_hull_gltf.h).
//
// The bake (bake/bake_maps.h) stores object-space normals, as the paper's renderer reads them
// (§4: the coarse mesh is drawn with the original's normals looked up per texel). glTF knows
// only tangent-space normal textures: a viewer reconstructs n = x·T + y·B + z·N from the texel
// (x, y, z) = 2·rgb − 1 and the vertex attributes NORMAL = N and TANGENT = (T, w), with
// B = cross(N, T)·w (glTF 2.0 §3.7.2.1). The export gives every face its own three corners with
// one frame, so the frame is constant over the face and each texel is converted exactly:
//   N  the face's unit normal (counter-clockwise from outside);
//   T  dP/du of the face's affine map to its tile, made orthogonal to N and unit;
//   w  chosen so that B = cross(N, T)·w points along −dP/dv, toward the image's top row:
//      glTF's normal textures have "+X right, +Y up" in the image as viewed, and its uv has v
//      growing downward (the convention Blender's exporter and the Khronos test models follow).
// Texel (x, y, z) = (n·T, n·B, n·N). A viewer that uses TANGENT reconstructs n exactly
// whatever w is. This frame is MikkTSpace's for one triangle (T = dP/du orthogonalised, w the
// side dP/dv' falls on, v' = 1 − v), which is what a tool that computes MikkTSpace tangents
// finds on these unshared corners. A viewer that ignores TANGENT and derives a frame from the uv
// itself (three.js: T' ∝ ∇u, B' ∝ ∇v along the face, not orthogonalised, y negated for glTF)
// agrees with this one in handedness only: it reconstructs n exactly where the tile is similar
// to the face (a rotation and uniform scale of it, mirrored or not), and elsewhere turns it by
// up to tens of degrees on the skewed tiles of an ordinary hull (tests/test_tangent_frames.cpp;
// in three.js itself, scripts/export-table.sh): keep TANGENT.
#pragma once
#include <cstdint>
#include <vector>

#include "bake/atlas_layout.h"
#include "mesh/raw_mesh.h"

namespace silclip {

struct FaceTangentFrames {
  std::vector<float> normal;   // 3 per face: N
  std::vector<float> tangent;  // 4 per face: T, w
};

// The frames of the coarse mesh's faces in the layout's uv (corners_uv, origin top left as in
// glTF). A face whose area or tile is degenerate gets an arbitrary orthonormal frame.
FaceTangentFrames face_tangent_frames(const RawMesh& coarse, const AtlasLayout& layout);

// The object-space normals (3 floats per texel, x + y·width; zero where the bake wrote nothing)
// as a tangent-space RGBA8 map, rows top first: each owned texel through its face's frame,
// unit length, rgb = unorm8(0.5·c + 0.5), alpha 255; texels nobody owns or the bake left empty
// hold the unperturbed normal (0, 0, 1).
std::vector<std::uint8_t> tangent_space_normal_map(const AtlasLayout& layout, const std::vector<float>& normals,
                                                   const FaceTangentFrames& frames);

}  // namespace silclip
