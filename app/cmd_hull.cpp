// silclip hull: the coarse progressive hull with N faces (paper §3).
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "command_cache.h"
#include "commands.h"
#include "io/cached_preprocessing.h"
#include "json_output.h"
#include "hull/nesting_check.h"
#include "hull/progressive_hull.h"
#include "core/input_error.h"
#include "mesh/load_mesh.h"
#include "mesh/mesh_measures.h"
#include "mesh/self_intersections.h"
#include "mesh/write_mesh.h"

namespace silclip {

namespace {

nlohmann::ordered_json refusals_json(const HullRefusals& r) {
  return {{"link_condition", r.link_condition}, {"infeasible", r.infeasible}, {"box_limited", r.box_limited},
          {"rounding", r.rounding},             {"degenerate", r.degenerate}, {"intersection", r.intersection},
          {"valence", r.valence},               {"normal_change", r.normal_change}};
}

}  // namespace

const char* const kHullHelp =
    "usage: silclip hull MODEL --faces N [--inner] [--close-holes] [--split-vertices] [--verify]\n"
    "                    [--no-intersection-check] [--max-valence K] [--max-normal-change DEG]\n"
    "                    [--no-cache] -o OUT.obj|OUT.ply [--json]\n"
    "\n"
    "Writes the progressive hull of MODEL with N faces (paper section 3): edge collapses by\n"
    "increasing volume, each merged vertex placed on or outside every face plane around it,\n"
    "so the hull encloses the original (or, with --inner, is enclosed by it).\n"
    "\n"
    "  --faces N                 the face count to reach (it stops earlier only if no valid\n"
    "                            collapse is left, and says so; an odd N gives N - 1, each\n"
    "                            collapse removing two faces)\n"
    "  --inner                   the inner hull instead of the outer one\n"
    "  --close-holes             close boundary loops first (the hull needs a closed mesh)\n"
    "  --split-vertices          give each fan at a non-manifold vertex its own vertex\n"
    "  --verify                  check the nesting independently (winding numbers and edge\n"
    "                            crossings); exit status 1 if it does not hold\n"
    "  --no-intersection-check   skip the local self-intersection test of each collapse\n"
    "  --max-valence K           refuse collapses that make a vertex of valence > K (default 0:\n"
    "                            no limit)\n"
    "  --max-normal-change DEG   refuse collapses that turn a face by more than DEG degrees\n"
    "                            (default 0: no limit)\n"
    "  --no-cache                neither read nor write the preprocessing cache (silclip cache\n"
    "                            --help); a sequence read back from it is said on stderr and\n"
    "                            as \"cache\": \"hit\"\n"
    "  -o FILE                   the hull, .obj or .ply, written atomically\n"
    "  --json                    print one JSON object: time_s, faces, vertices, volume,\n"
    "                            original_volume, collapses, refused, self_intersections,\n"
    "                            verified, peak_rss_mb\n";

int cmd_hull(const Args& argv) {
  const CliArgs a = parse_model_args(
      "hull", argv,
      {{"--faces", true}, {"--inner", false}, {"--close-holes", false}, {"--split-vertices", false},
       {"--verify", false}, {"--output", true}, {"--json", false}, {"--no-intersection-check", false},
       {"--max-valence", true}, {"--max-normal-change", true}, {"--no-cache", false}});
  if (!a.has("--faces")) throw InputError("hull needs --faces N (the hull's face count); see silclip hull --help");
  if (!a.has("--output")) throw InputError("hull needs -o OUT.obj (or .ply); see silclip hull --help");
  // Refused before the work, not after it.
  const std::string out = output_file_option(a, "--output", {".obj", ".ply"}, "cannot write this format; use .obj or .ply");
  CommandCache cache(a);
  const LoadedMesh lm = cache.load_closed_model(a);
  const std::size_t n_faces = lm.mesh.face_count();
  const std::size_t input_pairs = count_self_intersections(lm.mesh.positions.data(), lm.mesh.vertex_count(),
                                                           lm.mesh.triangles.data(), n_faces,
                                                           kReportedSelfIntersections);
  if (input_pairs)  // deferred like the load's notices: a bad --faces below stays one line
    defer_notice("warning: " + lm.report.source + " intersects itself (" + std::to_string(input_pairs) +
                 (input_pairs == kReportedSelfIntersections ? " or more" : "") +
                 " face pairs): enclosure is not defined there");
  const long long target = a.integer("--faces", 0, 4, static_cast<long long>(n_faces));

  HullOptions ho;
  ho.target_faces = static_cast<std::size_t>(target);
  ho.inner = a.flag("--inner");
  ho.outer = !ho.inner;
  ho.check_intersections = !a.flag("--no-intersection-check");
  ho.max_valence = static_cast<std::size_t>(a.integer("--max-valence", 0, 0, 100000));
  ho.max_normal_change_deg = a.number("--max-normal-change", 0, 0, 180);
  bool hull_hit = false;
  ProgressiveHull hull = build_hull_cached(cache.store(), lm.mesh, ho, &hull_hit);
  cache.count(hull_hit, "the hull sequence");
  cache.note_hits();
  hull.set_level(hull.level_for_faces(ho.target_faces, ho.inner));
  const RawMesh coarse = hull.mesh();
  const HullBuildStats& st = ho.inner ? hull.inner_stats() : hull.outer_stats();
  if (coarse.face_count() > ho.target_faces)
    std::fprintf(stderr, "silclip: note: stopped at %zu faces: no further collapse is valid (%zu refusals)\n",
                 coarse.face_count(), st.refused.total());
  else if (coarse.face_count() < ho.target_faces)  // a closed mesh's face count is even
    std::fprintf(stderr, "silclip: note: %zu faces, not %zu: each collapse removes two faces\n", coarse.face_count(),
                 ho.target_faces);
  write_mesh_file(out, coarse);

  nlohmann::ordered_json j;
  j["model"] = lm.report.source;
  j["direction"] = ho.inner ? "inner" : "outer";
  j["time_s"] = st.time_s;
  j["faces"] = coarse.face_count();
  j["vertices"] = coarse.vertex_count();
  j["volume"] = signed_volume(coarse);
  j["original_volume"] = lm.report.volume;
  j["volume_ratio"] = signed_volume(coarse) / lm.report.volume;
  j["collapses"] = st.collapses;
  j["evaluations"] = st.evaluations;
  j["refused"] = refusals_json(st.refused);
  // Pairs of output faces that intersect, less the pairs the input already had (an upper bound
  // on those inherited: faces of an intersecting input may survive unchanged).
  const std::size_t output_pairs = count_self_intersections(coarse.positions.data(), coarse.vertex_count(),
                                                            coarse.triangles.data(), coarse.face_count());
  j["self_intersections"] = output_pairs > input_pairs ? output_pairs - input_pairs : 0;
  j["output_self_intersections"] = output_pairs;
  j["input_self_intersections"] = input_pairs;
  if (a.flag("--verify")) {
    const NestingReport nr = ho.inner ? check_enclosure(lm.mesh, coarse) : check_enclosure(coarse, lm.mesh);
    j["verified"] = nr.nested();
    j["verify"] = {{"message", nr.message()},
                   {"points_tested", nr.points_tested},
                   {"points_outside", nr.points_outside},
                   {"edges_tested", nr.edges_tested},
                   {"edges_crossing", nr.edges_crossing}};
  }
  j["output"] = out;
  j["cache"] = cache.state();
  j["peak_rss_mb"] = peak_rss_mb();
  if (a.flag("--json")) {
    print_json(j);
  } else {
    std::printf("%s hull of %s: %zu faces, %zu vertices, volume %.6g (original %.6g, ratio %.4f), %zu collapses in %.3f s -> %s\n",
                ho.inner ? "inner" : "outer", lm.report.source.c_str(), coarse.face_count(), coarse.vertex_count(),
                signed_volume(coarse), lm.report.volume, signed_volume(coarse) / lm.report.volume, st.collapses,
                st.time_s, out.c_str());
    if (j.contains("verified"))
      std::printf("  verify: %s\n", j["verified"].get<bool>() ? "nested" : "NOT NESTED");
  }
  if (j.contains("verified") && !j["verified"].get<bool>()) return 1;
  return 0;
}

}  // namespace silclip
