// silclip — reading mesh files into a RawMesh.
//
// Each reader checks what it reads as it reads it: sizes declared in a header are compared with
// the file's length before anything is allocated, indices are range-checked, polygons are fanned
// into triangles, and every failure is an InputError whose one line names the file, what is
// wrong and where (line or element number). A reader never returns an empty mesh: a file with
// no faces is an error.
//
// Every file a model names (a glTF buffer or image, an OBJ material library) is read through
// core/bounded_file.h: regular files only, size-capped before reading. The limits below bound
// what a small hostile file can make a reader do (docs/hostile_input.md).
#pragma once
#include <cstdint>
#include <string>

#include "mesh/raw_mesh.h"

namespace silclip {

// glTF: the deepest nesting of JSON arrays and objects (checked on the raw bytes, before the
// JSON parser, which recurses once per level); a glTF document needs fewer than 10 levels,
// extras a few more.
constexpr std::size_t kMaxJsonNesting = 128;
// glTF: the deepest node hierarchy, and the most node visits of the scene walk (a node may be
// listed as a child any number of times, so depth alone does not bound the walk).
constexpr int kMaxGltfNodeDepth = 256;
constexpr std::uint64_t kMaxGltfNodeVisits = 100000;
// glTF: the vertices and indices the scene may instance, beyond one per byte of its buffers.
constexpr std::uint64_t kMinGltfElementBudget = std::uint64_t(1) << 24;

struct ReadOptions {
  // A glTF's base-colour image is decoded only when true; when false only its size is read
  // (the texture's width, height and channels are set, its pixels are left empty).
  bool decode_textures = true;
};

// Dispatches on the extension (case-insensitive): .obj .ply .off .stl .gltf .glb
RawMesh read_mesh_file(const std::string& path, const ReadOptions& options = {});

RawMesh read_obj(const std::string& path);   // tinyobjloader; per-corner uv, vertex colours, map_Kd
RawMesh read_ply(const std::string& path);   // ASCII and binary little/big endian
RawMesh read_off(const std::string& path);   // OFF, COFF
RawMesh read_stl(const std::string& path);   // ASCII and binary; corners are not shared (weld later)
RawMesh read_gltf(const std::string& path, const ReadOptions& options = {});  // .gltf and .glb (tinygltf)

}  // namespace silclip
