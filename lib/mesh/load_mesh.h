// silclip — the one way every command gets its mesh: a file or a built-in, cleaned, judged,
// optionally closed, turned right side out, with everything that was done counted.
//
// Order: read (or generate) → clean_mesh → analyze_topology → refuse a non-manifold edge, an
// inconsistent orientation or a non-manifold vertex (InputError naming the first offender) →
// split non-manifold vertices when asked → close holes when asked → refuse an open mesh when a closed one is required → flip an
// inside-out closed mesh (a notice says so).
#pragma once
#include <string>
#include <vector>

#include "mesh/clean_mesh.h"
#include "mesh/mesh_measures.h"
#include "mesh/mesh_topology.h"
#include "mesh/raw_mesh.h"

namespace silclip {

struct LoadOptions {
  bool close_holes = false;
  bool require_closed = false;  // the technique's commands need a closed surface
  bool split_vertices = false;  // give each fan at a non-manifold vertex its own copy
  double weld_epsilon = 0.0;    // see CleanOptions
  // A glTF's embedded base-colour image is decoded only when true; a command that never uses
  // the texture (info) passes false and gets its size alone (ReadOptions::decode_textures).
  bool decode_textures = true;
};

struct MeshReport {
  std::string source;                 // the path or builtin name given
  CleanReport clean;
  std::size_t polygons_triangulated = 0;
  std::size_t holes_closed = 0, faces_added = 0;
  std::size_t vertices_split = 0;     // copies added at non-manifold vertices
  std::vector<std::size_t> input_boundary_loop_lengths;  // before --close-holes
  bool flipped = false;               // an inside-out mesh was turned right side out
  TopologyReport topology;            // of the final mesh
  BoundingBox bbox;
  double volume = 0;                  // signed; meaningful only when closed
  double area = 0;
  double time_s = 0;
  std::vector<std::string> notices;   // human remarks for stderr
};

struct LoadedMesh {
  RawMesh mesh;
  MeshReport report;
};

LoadedMesh load_mesh(const std::string& model, const LoadOptions& options = {});

// "5 boundary loops (22, 42, 39, 40, 80 edges)"
std::string describe_boundary_loops(const std::vector<std::size_t>& lengths);

}  // namespace silclip
