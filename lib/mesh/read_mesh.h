// silclip — reading mesh files into a RawMesh.
//
// Each reader checks what it reads as it reads it: sizes declared in a header are compared with
// the file's length before anything is allocated, indices are range-checked, polygons are fanned
// into triangles, and every failure is an InputError whose one line names the file, what is
// wrong and where (line or element number). A reader never returns an empty mesh: a file with
// no faces is an error.
#pragma once
#include <string>

#include "mesh/raw_mesh.h"

namespace silclip {

// Dispatches on the extension (case-insensitive): .obj .ply .off .stl .gltf .glb
RawMesh read_mesh_file(const std::string& path);

RawMesh read_obj(const std::string& path);   // tinyobjloader; per-corner uv, vertex colours, map_Kd
RawMesh read_ply(const std::string& path);   // ASCII and binary little/big endian
RawMesh read_off(const std::string& path);   // OFF, COFF
RawMesh read_stl(const std::string& path);   // ASCII and binary; corners are not shared (weld later)
RawMesh read_gltf(const std::string& path);  // .gltf and .glb through tinygltf

}  // namespace silclip
