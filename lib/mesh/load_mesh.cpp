#include "mesh/load_mesh.h"

#include <chrono>

#include "mesh/builtin_models.h"
#include "mesh/close_holes.h"
#include "core/input_error.h"
#include "mesh/read_mesh.h"
#include "mesh/split_vertices.h"

namespace silclip {

std::string describe_boundary_loops(const std::vector<std::size_t>& lengths) {
  std::string s = std::to_string(lengths.size()) + (lengths.size() == 1 ? " boundary loop (" : " boundary loops (");
  for (std::size_t i = 0; i < lengths.size() && i < 12; ++i) s += (i ? ", " : "") + std::to_string(lengths[i]);
  if (lengths.size() > 12) s += ", ...";
  return s + " edges)";
}

LoadedMesh load_mesh(const std::string& model, const LoadOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  LoadedMesh out;
  MeshReport& r = out.report;
  r.source = model;
  try {
    ReadOptions ro;
    ro.decode_textures = options.decode_textures;
    out.mesh = is_builtin_model(model) ? make_builtin_model(model) : read_mesh_file(model, ro);
    r.polygons_triangulated = out.mesh.polygons_triangulated;
    r.clean = clean_mesh(out.mesh, CleanOptions{options.weld_epsilon});
  } catch (const InputError& e) {
    const std::string what = e.what();
    // Readers already name the file; the cleaner does not.
    if (what.rfind(model, 0) == 0) throw;
    throw InputError(model + ": " + what);
  }
  TopologyReport topo = analyze_topology(out.mesh);
  if (!topo.edge_manifold())
    throw InputError(model + ": not manifold: " + topo.first_non_manifold_edge + " (" +
                     std::to_string(topo.non_manifold_edges) + " such edges); repair the mesh first");
  if (!topo.oriented())
    throw InputError(model + ": inconsistent orientation: " + topo.first_misoriented_edge + " (" +
                     std::to_string(topo.misoriented_edges) + " such edges); reorient the faces consistently");
  if (!topo.vertex_manifold() && options.split_vertices) {
    r.vertices_split = split_nonmanifold_vertices(out.mesh);
    r.notices.push_back("split " + std::to_string(topo.non_manifold_vertices) + " non-manifold vertices (" +
                        std::to_string(r.vertices_split) + " copies added)");
    topo = analyze_topology(out.mesh);
  }
  if (!topo.vertex_manifold())
    throw InputError(model + ": not manifold: " + topo.first_non_manifold_vertex + " (" +
                     std::to_string(topo.non_manifold_vertices) +
                     " such vertices); pass --split-vertices to give each fan its own vertex");
  r.input_boundary_loop_lengths = topo.boundary_loop_lengths();
  if (options.close_holes && !topo.closed()) {
    r.holes_closed = topo.boundary_loops.size();
    r.faces_added = close_holes(out.mesh, topo.boundary_loops);
    topo = analyze_topology(out.mesh);
    r.notices.push_back("closed " + describe_boundary_loops(r.input_boundary_loop_lengths) + " with " +
                        std::to_string(r.faces_added) + " faces");
  }
  if (options.require_closed && !topo.closed())
    throw InputError(model + ": open mesh: " + describe_boundary_loops(topo.boundary_loop_lengths()) +
                     "; pass --close-holes");
  r.bbox = bounding_box(out.mesh);
  r.volume = signed_volume(out.mesh);
  if (topo.closed() && r.volume < 0) {
    flip_orientation(out.mesh);
    r.volume = -r.volume;
    r.flipped = true;
    r.notices.push_back("the mesh was inside out (negative volume); its faces were flipped");
  }
  r.area = surface_area(out.mesh);
  r.topology = std::move(topo);
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace silclip
