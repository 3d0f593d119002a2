// silclip — the coarse hull with its baked maps as binary glTF 2.0 (`silclip export`).
//
// One mesh, one primitive, one material: every face has its own three corners (flat frames, so
// the tangent-space normal map converts the bake exactly: bake/tangent_space_map.h), with
// POSITION, NORMAL, TANGENT and TEXCOORD_0 (the atlas's uv, origin top left as glTF has it); the
// normal map as the material's normalTexture and, when the bake has one, the colour map as its
// baseColorTexture (metallic 0, roughness 0.7: a matte surface); both PNG inside the GLB's
// binary chunk, sampled linearly and clamped, without mipmaps (the atlas pads its tiles for
// bilinear filtering of the full-size image only: bake/atlas_layout.h). Positions are stored
// relative to the hull's bounding-box centre, which becomes the node's translation (in double),
// so a model far from the origin keeps float precision.
#pragma once
#include <string>

#include "bake/bake_maps.h"
#include "mesh/raw_mesh.h"

namespace silclip {

// The GLB file's bytes. name: the mesh's and node's name (bytes outside printable ASCII become
// '_', so any file name will do). Throws InputError when the
// bake does not belong to this hull (another face count, maps of another size) or a PNG cannot
// be encoded.
std::string baked_hull_glb(const RawMesh& coarse, const BakeResult& bake, const std::string& name);

// The same, written atomically to path (core/atomic_file.h).
void write_baked_hull_glb(const std::string& path, const RawMesh& coarse, const BakeResult& bake,
                          const std::string& name);

}  // namespace silclip
