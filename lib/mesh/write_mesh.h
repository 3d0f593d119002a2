// silclip — writing meshes, atomically (a temporary file renamed over the destination).
//
// OBJ: positions with 17 significant digits (doubles round-trip exactly), vertex colours as the
// common "v x y z r g b" extension, per-corner texture coordinates as vt. PLY: binary little
// endian with double positions (round-trips exactly) and uchar colours; optional comment lines
// in its header (a colour map's scale, say).
#pragma once
#include <string>
#include <vector>

#include "mesh/raw_mesh.h"

namespace silclip {

void write_obj(const std::string& path, const RawMesh& mesh);
// comments: one header line each ("comment " + text; line breaks become spaces).
void write_ply(const std::string& path, const RawMesh& mesh, const std::vector<std::string>& comments = {});
// Dispatches on the extension (.obj or .ply); anything else is an InputError.
void write_mesh_file(const std::string& path, const RawMesh& mesh);

}  // namespace silclip
