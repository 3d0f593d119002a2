// silclip silhouette: forest build and extraction statistics against brute force, or the
// silhouette of one view as OBJ polylines (paper §5).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_args.h"
#include "command_cache.h"
#include "commands.h"
#include "io/cached_preprocessing.h"
#include "json_output.h"
#include "hull/progressive_hull.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "mesh/load_mesh.h"
#include "silhouette_statistics.h"
#include "silhouette/adversarial_views.h"
#include "silhouette/brute_force.h"
#include "silhouette/flat_clusters.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_builder.h"
#include "silhouette/frustum_culling.h"
#include "silhouette/random_views.h"

namespace silclip {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The close-ups' aspect: a 1600 x 1000 viewport.
constexpr double kCloseUpAspect = 1.6;

// One close-up: the eye (model coordinates) and its frustum.
struct CloseUp {
  double eye[3];
  ViewFrustum frustum;
  double fov_y_deg;
};

// K close-ups in which the frustum's cross-section at the target holds the fraction F of the
// bounding sphere's cross-section: the eye uniform on the sphere of 3R (random_view_eyes, seeded),
// looking at a vertex drawn from the same seed, at kCloseUpAspect; the vertical field of view
// from 4·D²·tan_x·tan_y = F·π·R² at the target's distance D.
std::vector<CloseUp> close_up_views(const SilhouetteMesh& sm, const RawMesh& mesh, double fraction, std::size_t count,
                                    std::uint64_t seed) {
  const std::vector<double> eyes = random_view_eyes(sm.centre, sm.radius, count, seed);
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ull);
  std::vector<CloseUp> views(count);
  for (std::size_t i = 0; i < count; ++i) {
    CloseUp& v = views[i];
    const double* target = &mesh.positions[3 * static_cast<std::size_t>(rng() % mesh.vertex_count())];
    double f[3], d2 = 0;
    for (int k = 0; k < 3; ++k) v.eye[k] = eyes[3 * i + k], f[k] = target[k] - v.eye[k], d2 += f[k] * f[k];
    const double dist = std::sqrt(d2);
    const double tan_y = sm.radius / dist * std::sqrt(fraction * 3.14159265358979323846 / (4.0 * kCloseUpAspect));
    v.fov_y_deg = 2.0 * std::atan(tan_y) * 180.0 / 3.14159265358979323846;
    const double y_up[3] = {0, 1, 0}, x_up[3] = {1, 0, 0};
    const double* up = std::fabs(f[1]) > 0.99 * dist ? x_up : y_up;
    v.frustum = make_view_frustum(sm.centre, v.eye, target, up, v.fov_y_deg, kCloseUpAspect);
  }
  return views;
}

// `silhouette --close-up F`: the culled extraction against the whole silhouette on the same
// close-ups, timed in turns of 64 views (as time_views does), and checked against brute force
// in the frustum. Fills j; returns the exit status.
// With spatial chunks, chunk_roots gives the bounds their chunk records (empty: none) and
// `unchunked` is the forest without chunks, whose whole silhouette is timed in the same turns.
int run_close_ups(const CliArgs& a, const RawMesh& mesh, const SilhouetteMesh& sm, const FlatForest& flat,
                  const std::vector<std::uint32_t>& chunk_roots, const FlatForest* unchunked,
                  BruteForceSilhouette& brute, double fraction, std::size_t count, std::uint64_t seed,
                  nlohmann::ordered_json& j) {
  const auto t_bounds = Clock::now();
  const FrustumBounds bounds = build_frustum_bounds(flat, mesh, sm.centre, 0, chunk_roots);
  const double bounds_s = seconds_since(t_bounds);
  const std::vector<CloseUp> views = close_up_views(sm, mesh, fraction, count, seed);
  std::vector<std::uint64_t> buffer(sm.edge_count() + 1), ref(sm.edge_count() + 1);
  std::vector<double> culled_ns, whole_ns, unchunked_ns, fovs;
  double found = 0, found_whole = 0, tested = 0, tested_whole = 0, nodes = 0, nodes_whole = 0, culled_nodes = 0,
         culled_subtrees = 0, segment_tests = 0, culled_chunks = 0;
  std::vector<float> local(3 * count);
  for (std::size_t i = 0; i < count; ++i) eye_to_local(sm, views[i].eye, &local[3 * i]), fovs.push_back(views[i].fov_y_deg);
  constexpr std::size_t kTurn = 64;
  for (std::size_t begin = 0; begin < count; begin += kTurn) {
    const std::size_t end = std::min(count, begin + kTurn);
    for (std::size_t i = begin; i < end; ++i) {
      ExtractionStats st;
      FrustumCullStats cs;
      const auto t = Clock::now();
      extract_silhouette_in_frustum(flat, bounds, views[i].frustum, mesh, sm.centre, &local[3 * i], buffer.data(), &st, &cs);
      culled_ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t).count());
      found += static_cast<double>(st.silhouette_edges), tested += static_cast<double>(st.tested_edges);
      nodes += static_cast<double>(st.tested_nodes), culled_nodes += static_cast<double>(cs.culled_nodes);
      culled_subtrees += static_cast<double>(cs.culled_subtrees), segment_tests += static_cast<double>(cs.segment_tests);
      culled_chunks += static_cast<double>(cs.culled_chunks);
    }
    for (std::size_t i = begin; i < end; ++i) {
      ExtractionStats st;
      const auto t = Clock::now();
      extract_silhouette(flat, &local[3 * i], buffer.data(), &st);
      whole_ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t).count());
      found_whole += static_cast<double>(st.silhouette_edges), tested_whole += static_cast<double>(st.tested_edges);
      nodes_whole += static_cast<double>(st.tested_nodes);
    }
    if (unchunked)
      for (std::size_t i = begin; i < end; ++i) {
        const auto t = Clock::now();
        extract_silhouette(*unchunked, &local[3 * i], buffer.data());
        unchunked_ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t).count());
      }
  }
  // The same close-ups as consecutive frames of one view see them: each extracted twice in a
  // row, the second timed, so what it reads is in the caches (turns as above).
  std::vector<double> culled_warm_ns, whole_warm_ns;
  for (std::size_t begin = 0; begin < count; begin += kTurn) {
    const std::size_t end = std::min(count, begin + kTurn);
    for (std::size_t i = begin; i < end; ++i) {
      extract_silhouette_in_frustum(flat, bounds, views[i].frustum, mesh, sm.centre, &local[3 * i], buffer.data());
      const auto t = Clock::now();
      extract_silhouette_in_frustum(flat, bounds, views[i].frustum, mesh, sm.centre, &local[3 * i], buffer.data());
      culled_warm_ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t).count());
    }
    for (std::size_t i = begin; i < end; ++i) {
      extract_silhouette(flat, &local[3 * i], buffer.data());
      const auto t = Clock::now();
      extract_silhouette(flat, &local[3 * i], buffer.data());
      whole_warm_ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t).count());
    }
  }
  // Brute force in the frustum: its edges that pass the same segment test.
  std::size_t mismatched = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t n = extract_silhouette_in_frustum(flat, bounds, views[i].frustum, mesh, sm.centre, &local[3 * i],
                                                        buffer.data());
    const std::size_t nb = brute.extract(&local[3 * i], ref.data());
    std::size_t kept = 0;
    for (std::size_t e = 0; e < nb; ++e) {
      double p[3], q[3];
      local_point(mesh, sm.centre, directed_source(ref[e]), p);
      local_point(mesh, sm.centre, directed_target(ref[e]), q);
      if (segment_in_frustum(views[i].frustum, p, q)) ref[kept++] = ref[e];
    }
    std::sort(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(n));
    std::sort(ref.begin(), ref.begin() + static_cast<std::ptrdiff_t>(kept));
    mismatched += n != kept || !std::equal(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(n), ref.begin());
  }
  const double k = static_cast<double>(count), culled_med = median(culled_ns), whole_med = median(whole_ns);
  const double ratio = culled_med > 0 ? whole_med / culled_med : 0.0;
  const double culled_warm = median(culled_warm_ns), whole_warm = median(whole_warm_ns);
  const double warm_ratio = culled_warm > 0 ? whole_warm / culled_warm : 0.0;
  j["views"] = count;
  j["seed"] = seed;
  j["close_up"] = {{"fraction", fraction},
                   {"aspect", kCloseUpAspect},
                   {"eye_distance_radii", 3.0},
                   {"fov_y_deg_median", median(fovs)},
                   {"bounds_build_s", bounds_s},
                   {"bounds_mb", static_cast<double>(bounds.bytes()) / (1024.0 * 1024.0)},
                   {"culled_ns_per_view", culled_med},
                   {"whole_ns_per_view", whole_med},
                   {"time_ratio", ratio},
                   {"culled_repeat_ns_per_view", culled_warm},
                   {"whole_repeat_ns_per_view", whole_warm},
                   {"repeat_time_ratio", warm_ratio},
                   {"silhouette_edges_avg", found / k},
                   {"whole_silhouette_edges_avg", found_whole / k},
                   {"tested_edges_avg", tested / k},
                   {"whole_tested_edges_avg", tested_whole / k},
                   {"tested_nodes_avg", nodes / k},
                   {"whole_tested_nodes_avg", nodes_whole / k},
                   {"culled_subtrees_avg", culled_subtrees / k},
                   {"culled_nodes_avg", culled_nodes / k},
                   {"segment_tests_avg", segment_tests / k},
                   {"mismatched_views", mismatched}};
  if (!chunk_roots.empty()) {
    j["close_up"]["chunk_records"] = bounds.chunks.size();
    j["close_up"]["culled_chunks_avg"] = culled_chunks / k;
  }
  double unchunked_med = 0;
  if (unchunked) {
    unchunked_med = median(unchunked_ns);
    j["close_up"]["unchunked_whole_ns_per_view"] = unchunked_med;
    j["close_up"]["unchunked_nodes"] = unchunked->nodes;
    j["close_up"]["time_ratio_to_unchunked_whole"] = culled_med > 0 ? unchunked_med / culled_med : 0.0;
  }
  j["peak_rss_mb"] = peak_rss_mb();
  if (a.flag("--json")) {
    print_json(j);
  } else {
    std::printf("%s: %zu faces, %zu edges; forest of %zu nodes; node spheres in %.3f s\n", j["model"].get<std::string>().c_str(),
                sm.face_count(), sm.edge_count(), flat.nodes, bounds_s);
    std::printf("%zu close-ups holding %g of the bounding sphere's cross-section (eye at 3R, vertical fov %.1f deg median, aspect %g):\n",
                count, fraction, median(fovs), kCloseUpAspect);
    std::printf("  culled  %.1f us per view (median): %.0f silhouette edges in the frustum, %.0f edges and %.0f nodes tested, %.0f nodes culled\n",
                culled_med / 1e3, found / k, tested / k, nodes / k, culled_nodes / k);
    std::printf("  whole   %.1f us per view (median): %.0f silhouette edges, %.0f edges and %.0f nodes tested\n",
                whole_med / 1e3, found_whole / k, tested_whole / k, nodes_whole / k);
    std::printf("  %.2fx less extraction time; views where the culled set differs from brute force in the frustum: %zu of %zu\n",
                ratio, mismatched, count);
    if (unchunked)
      std::printf("  the whole silhouette by the forest without chunks: %.1f us per view (median), %.2fx the culled time\n",
                  unchunked_med / 1e3, culled_med > 0 ? unchunked_med / culled_med : 0.0);
    std::printf("  each view again at once (its data in the caches, as the next frame of a close-up): culled %.1f us, whole %.1f us, %.2fx\n",
                culled_warm / 1e3, whole_warm / 1e3, warm_ratio);
  }
  return mismatched == 0 ? 0 : 1;
}

}  // namespace

const char* const kSilhouetteHelp =
    "usage: silclip silhouette MODEL [--views K] [--seed S] [--orbit] [--adversarial A] [--faces N]\n"
    "                          [--close-holes] [--split-vertices] [--cluster-faces C]\n"
    "                          [--cone-estimate E] [--probability P] [--edge-cost K]\n"
    "                          [--compare-edge-cost K2] [--spatial-chunks C] [--threads T] [--no-cache]\n"
    "                          [--json]\n"
    "       silclip silhouette MODEL --eye x,y,z -o EDGES.obj [--faces N] [--close-holes] [--json]\n"
    "       silclip silhouette MODEL --close-up F [--spatial-chunks C [--no-chunk-records]] [--views K] [--seed S]\n"
    "                          [--faces N] [--close-holes] [--json]\n"
    "\n"
    "Builds the search forest of anchored cones over MODEL's edges (paper section 5) and\n"
    "extracts the silhouette for K random views (eye uniform on the sphere of 3 bounding\n"
    "radii, seeded), against brute force and against flat clusters of C faces. Reports the\n"
    "forest build, silhouette edges, tested edges and nodes, time per view and speed-up, and\n"
    "the views on which the forest's set differs from brute force (exit status 1 if any).\n"
    "With --eye, writes the silhouette of one view as OBJ polylines instead. With --close-up,\n"
    "measures view-frustum culling on close-ups instead (below).\n"
    "\n"
    "  --views K          random views (default 1000)\n"
    "  --seed S           the views' seed (default 1)\n"
    "  --orbit            the K views one after the other on one great circle at 3R, a turn in\n"
    "                     K steps (what an interactive session sees), instead of random\n"
    "  --adversarial A    about A extra views built to be hard (on face planes, a hair off\n"
    "                     the surface, very far, on cone boundaries); checked, not timed\n"
    "                     (default 1000)\n"
    "  --faces N          use the outer progressive hull with N faces instead of MODEL\n"
    "  --cluster-faces C  faces per flat cluster in the comparison (default 128)\n"
    "  --cone-estimate E  how the build bounds a join's normal cone: support (default; a\n"
    "                     few extreme normals per node) or merged (the cone of two cones)\n"
    "  --probability P    the build's chance that a node is not culled: farfield (default;\n"
    "                     from its normal cone's angle) or sampled (128 eyes, exact cones)\n"
    "  --edge-cost K      the build's cost of an edge test, a node's cone test costing 4\n"
    "                     (default 0.25, what this code measures; the paper's ratio is 3):\n"
    "                     higher tests fewer edges and more nodes\n"
    "  --compare-edge-cost K2  also build the forest with edge cost K2 (3: the paper's) and\n"
    "                     time it in the same turns: JSON compared{nodes, tested_edges_avg,\n"
    "                     tested_nodes_avg, ns_per_view, speedup, mismatched_views, ...}\n"
    "  --spatial-chunks C cut the edges into C spatial chunks (boxes of equal edge counts, a\n"
    "                     k-d split of their midpoints) and build each chunk's forest by itself\n"
    "                     (default 0 or 1: one forest over all edges). With --close-up, the\n"
    "                     frustum tests each chunk's sphere first, and the forest without chunks\n"
    "                     is built too and its whole silhouette timed in the same turns: JSON\n"
    "                     close_up{unchunked_whole_ns_per_view, time_ratio_to_unchunked_whole,\n"
    "                     chunk_records, culled_chunks_avg}\n"
    "  --no-chunk-records with --spatial-chunks and --close-up: no chunk records, the traversal\n"
    "                     starts at the chunks' roots\n"
    "  --threads T        threads for the cones (default 0: all cores)\n"
    "  --no-cache         build the model's forest (and hull) even when the preprocessing cache\n"
    "                     has them, and store nothing (silclip cache --help); build_s is then\n"
    "                     the build's, else the time to read the forest back on a hit\n"
    "  --eye x,y,z        one view: the eye point, in the model's coordinates\n"
    "  --close-up F       K close-ups whose frustum holds the fraction F (0 < F <= 1) of the\n"
    "                     bounding sphere's cross-section at the target (eye at 3R looking at a\n"
    "                     random vertex, aspect 1.6): the culled extraction's median time per\n"
    "                     view against the whole silhouette's in the same run, edges found and\n"
    "                     tested by both, nodes culled, and the views where the culled set\n"
    "                     differs from brute force's edges in the frustum (exit status 1 if any);\n"
    "                     JSON close_up{culled_ns_per_view, whole_ns_per_view, time_ratio, ...};\n"
    "                     also each view extracted again at once, the second timed (its data\n"
    "                     in the caches, as the next frame of a close-up): repeat_time_ratio\n"
    "  -o EDGES.obj       with --eye: 'v' records, one 'l source target' per directed edge\n"
    "                     (left face front-facing), written atomically\n"
    "  --json             print one JSON object: build_s, forest{nodes, memory_mb, ...},\n"
    "                     silhouette_edges_avg, tested_edges_avg, tested_nodes_avg,\n"
    "                     tree_ns_per_view, brute_ns_per_view (medians), speedup,\n"
    "                     mismatched_views, adversarial_mismatched, flat{...}, peak_rss_mb\n";

int cmd_silhouette(const Args& argv) {
  const CliArgs a = parse_model_args("silhouette", argv,
                                     {{"--views", true}, {"--seed", true}, {"--close-holes", false},
                                      {"--split-vertices", false}, {"--json", false}, {"--faces", true},
                                      {"--eye", true}, {"--output", true}, {"--adversarial", true},
                                      {"--cluster-faces", true}, {"--threads", true}, {"--cone-estimate", true}, {"--probability", true},
                                      {"--edge-cost", true}, {"--compare-edge-cost", true},
                                      {"--orbit", false}, {"--close-up", true}, {"--spatial-chunks", true},
                                      {"--no-chunk-records", false}, {"--no-cache", false}});
  const bool one_view = a.has("--eye");
  if (one_view && !a.has("--output")) throw InputError("silhouette --eye needs -o EDGES.obj; see silclip silhouette --help");
  if (!one_view && a.has("--output")) throw InputError("silhouette -o needs --eye x,y,z (one view); see silclip silhouette --help");
  if (one_view && a.has("--views")) throw InputError("silhouette takes either --eye or --views, not both");
  if (one_view && a.flag("--orbit")) throw InputError("silhouette --orbit is for --views K (one turn in K steps), not --eye");
  // The options of the statistics over many views have nothing to act on in one view.
  for (const char* o : {"--seed", "--adversarial", "--cluster-faces"})
    if (one_view && a.has(o)) throw InputError(std::string("silhouette ") + o + " is for --views K, not --eye");
  // Close-ups: F in (0, 1], checked before anything is built.
  const bool close_up = a.has("--close-up");
  const double fraction = a.number("--close-up", 0.1, -1e300, 1e300);
  if (close_up && !(fraction > 0 && fraction <= 1))
    throw InputError("--close-up F is the fraction of the bounding sphere's cross-section in the frustum, above 0 and at most 1; got " +
                     a.value("--close-up"));
  if (close_up)
    for (const char* o : {"--eye", "--orbit", "--adversarial", "--cluster-faces", "--compare-edge-cost"})
      if (a.has(o) || a.flag(o)) throw InputError(std::string("silhouette ") + o + " is not for --close-up F");
  double eye[3] = {0, 0, 0};
  if (one_view) parse_xyz("--eye", a.value("--eye"), eye);
  const std::string out =
      one_view ? output_file_option(a, "--output", {".obj"}, "silhouette edges are written as .obj polylines") : "";
  const long long views = a.integer("--views", 1000, 1, 100000000);
  const long long seed = a.integer("--seed", 1, 0, (1LL << 62));
  const long long adversarial = a.integer("--adversarial", 1000, 0, 100000000);
  const long long cluster_faces = a.integer("--cluster-faces", 128, 1, 1 << 24);
  const long long threads = a.integer("--threads", 0, 0, 1024);

  // The build's options, checked before the model is loaded (a hull of --faces can take seconds).
  ForestBuildOptions fo;
  // k_e against the cone test's k_a = 4 (the paper's 4/3 is 3): the trade of tested nodes
  // against tested edges that the build's greedy cost makes.
  fo.k_e = a.number("--edge-cost", fo.k_e, 0.01, 64.0);
  // A second forest built with another edge cost, timed in the same turns (the paper's ratio is 3).
  const bool compare = a.has("--compare-edge-cost");
  if (compare && one_view) throw InputError("silhouette --compare-edge-cost is for --views K, not --eye");
  const double compare_k_e = a.number("--compare-edge-cost", 3.0, 0.01, 64.0);
  fo.spatial_chunks = static_cast<std::size_t>(a.integer("--spatial-chunks", 0, 0, 1 << 20));
  if (one_view && a.has("--spatial-chunks")) throw InputError("silhouette --spatial-chunks is for --views K or --close-up F, not --eye");
  if (a.flag("--no-chunk-records") && !(close_up && fo.spatial_chunks > 1))
    throw InputError("silhouette --no-chunk-records is for --close-up F with --spatial-chunks C (C > 1)");
  const std::string estimate = a.value("--cone-estimate", "support");
  if (estimate == "merged")
    fo.estimate = ConeEstimate::MergedCones;
  else if (estimate != "support")
    throw InputError("--cone-estimate is support or merged, got '" + estimate + "'");
  const std::string probability = a.value("--probability", "farfield");
  if (probability == "sampled")
    fo.probability = ProbabilityModel::SampledViews;
  else if (probability != "farfield")
    throw InputError("--probability is farfield or sampled, got '" + probability + "'");

  CommandCache cache(a);
  LoadedMesh lm = cache.load_closed_model(a);
  RawMesh mesh = std::move(lm.mesh);
  if (a.has("--faces")) {
    const long long target = a.integer("--faces", 0, 4, static_cast<long long>(mesh.face_count()));
    mesh = cache.outer_hull_mesh(mesh, static_cast<std::size_t>(target));
  }

  nlohmann::ordered_json j;
  j["model"] = lm.report.source;
  const SilhouetteMesh sm = make_silhouette_mesh(mesh);
  j["faces"] = sm.face_count();
  j["edges"] = sm.edge_count();

  const auto t_build = Clock::now();
  bool forest_hit = false;
  const ForestParts built = build_forest_cached(cache.store(), mesh, fo, &forest_hit, static_cast<unsigned>(threads));
  cache.count(forest_hit, "the forest");
  cache.note_hits();
  const ForestBuildStats& bs = built.stats;
  const FlatForest& flat = built.forest;
  const double build_s = seconds_since(t_build);
  BruteForceSilhouette brute(sm);
  std::vector<std::uint64_t> buffer(sm.edge_count() + 1);

  j["build_s"] = build_s;
  j["cache"] = cache.state();
  j["forest"] = {{"heap_s", bs.build_s},
                 {"cones_s", flat.cones_s},
                 {"nodes", flat.nodes},
                 {"roots", flat.roots},
                 {"max_depth", flat.max_depth},
                 {"nodes_without_cones", flat.nodes_without_cones},
                 {"parents", bs.parents},
                 {"adoptions", bs.adoptions},
                 {"merges", bs.merges},
                 {"probability", probability},
                 {"cone_estimate", estimate},
                 {"edge_cost", fo.k_e},
                 {"cone_cost", fo.k_a},
                 {"exact_evaluations", bs.exact_evaluations},
                 {"predicted_cost", bs.predicted_cost},
                 {"predicted_cost_brute", bs.predicted_cost_leaves},
                 {"spatial_chunks", built.chunk_roots.empty() ? 1 : built.chunk_roots.size() - 1},
                 {"memory_mb", static_cast<double>(flat.bytes()) / (1024.0 * 1024.0)}};

  if (close_up) {
    FlatForest unchunked;
    if (!built.chunk_roots.empty()) {
      ForestBuildOptions uo = fo;
      uo.spatial_chunks = 0;
      unchunked = flatten_forest(sm, build_silhouette_forest(sm, uo), static_cast<unsigned>(threads));
    }
    const std::vector<std::uint32_t> no_records;
    return run_close_ups(a, mesh, sm, flat, a.flag("--no-chunk-records") ? no_records : built.chunk_roots,
                         built.chunk_roots.empty() ? nullptr : &unchunked, brute, fraction,
                         static_cast<std::size_t>(views), static_cast<std::uint64_t>(seed), j);
  }

  if (one_view) {
    float e[3];
    eye_to_local(sm, eye, e);
    ExtractionStats st;
    const std::size_t n = extract_silhouette(flat, e, buffer.data(), &st);
    std::vector<std::uint64_t> got(buffer.begin(), buffer.begin() + n), ref(sm.edge_count() + 1);
    const std::size_t nb = brute.extract(e, ref.data());
    std::vector<std::uint64_t> s1 = got;
    std::sort(s1.begin(), s1.end());
    std::sort(ref.begin(), ref.begin() + nb);
    const bool same = nb == n && std::equal(s1.begin(), s1.end(), ref.begin());
    // OBJ polylines: the vertices used, one `l source target` per directed edge (1-based).
    std::vector<std::int64_t> index(mesh.vertex_count(), -1);
    std::string text = "# silclip silhouette of " + lm.report.source + ": " + std::to_string(n) +
                       " directed edges (left face front-facing, source first)\n";
    std::vector<std::uint32_t> order;
    for (std::uint64_t d : got)
      for (std::uint32_t v : {directed_source(d), directed_target(d)})
        if (index[v] < 0) index[v] = static_cast<std::int64_t>(order.size()) + 1, order.push_back(v);
    char line[128];
    for (std::uint32_t v : order) {
      std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", mesh.positions[3 * v], mesh.positions[3 * v + 1],
                    mesh.positions[3 * v + 2]);
      text += line;
    }
    for (std::uint64_t d : got) {
      std::snprintf(line, sizeof line, "l %lld %lld\n", static_cast<long long>(index[directed_source(d)]),
                    static_cast<long long>(index[directed_target(d)]));
      text += line;
    }
    write_text_atomically(out, text);
    j["eye"] = {eye[0], eye[1], eye[2]};
    j["silhouette_edges"] = n;
    j["tested_edges"] = st.tested_edges;
    j["tested_nodes"] = st.tested_nodes;
    j["matches_brute_force"] = same;
    j["output"] = out;
    j["peak_rss_mb"] = peak_rss_mb();
    if (a.flag("--json"))
      print_json(j);
    else
      std::printf("%zu silhouette edges (%zu edges and %zu nodes tested, %s brute force) -> %s\n", n, st.tested_edges,
                  st.tested_nodes, same ? "same as" : "DIFFERENT FROM", out.c_str());
    return same ? 0 : 1;
  }

  const bool orbit = a.flag("--orbit");
  const std::vector<double> eyes =
      orbit ? orbit_view_eyes(sm.centre, sm.radius, static_cast<std::size_t>(views), static_cast<std::uint64_t>(seed))
            : random_view_eyes(sm.centre, sm.radius, static_cast<std::size_t>(views), static_cast<std::uint64_t>(seed));
  const auto t_flat = Clock::now();
  const FlatForest clusters = flatten_forest(sm, build_flat_clusters(sm, static_cast<std::size_t>(cluster_faces)),
                                             static_cast<unsigned>(threads));
  const double flat_build_s = seconds_since(t_flat);
  FlatForest other;
  double other_build_s = 0;
  if (compare) {
    const auto t_other = Clock::now();
    ForestBuildOptions oo = fo;
    oo.k_e = compare_k_e;
    other = flatten_forest(sm, build_silhouette_forest(sm, oo), static_cast<unsigned>(threads));
    other_build_s = seconds_since(t_other);
  }
  std::vector<Extractor> extractors = {
      [&](const float* e, std::uint64_t* o, ExtractionStats* s) { return extract_silhouette(flat, e, o, s); },
      [&](const float* e, std::uint64_t* o, ExtractionStats* s) { return brute.extract(e, o, s); },
      [&](const float* e, std::uint64_t* o, ExtractionStats*) { return brute.extract_per_edge(e, o); },
      [&](const float* e, std::uint64_t* o, ExtractionStats* s) { return extract_silhouette(clusters, e, o, s); }};
  if (compare)
    extractors.push_back([&](const float* e, std::uint64_t* o, ExtractionStats* s) { return extract_silhouette(other, e, o, s); });
  const std::vector<Run> runs = time_views(sm, eyes, buffer.data(), extractors);
  const Run &tree = runs[0], &bf = runs[1], &bf_edge = runs[2], &fl = runs[3];
  const std::vector<double> hard =  // "about A": 0 is none
      adversarial == 0 ? std::vector<double>{}
                       : adversarial_view_eyes(sm, flat, static_cast<std::size_t>(adversarial), static_cast<std::uint64_t>(seed));
  const std::size_t mismatched = count_mismatches(sm, eyes, flat, brute);
  const std::size_t hard_mismatched = count_mismatches(sm, hard, flat, brute);
  const std::size_t flat_mismatched = count_mismatches(sm, eyes, clusters, brute) + count_mismatches(sm, hard, clusters, brute);
  std::size_t other_mismatched = 0;
  if (compare) {
    // Its own adversarial views: the cone boundaries and apexes are its nodes'.
    const std::vector<double> other_hard =
        adversarial == 0 ? std::vector<double>{}
                         : adversarial_view_eyes(sm, other, static_cast<std::size_t>(adversarial), static_cast<std::uint64_t>(seed));
    other_mismatched = count_mismatches(sm, eyes, other, brute) + count_mismatches(sm, other_hard, other, brute);
  }

  const double tree_ns = median(tree.ns), brute_ns = median(bf.ns), flat_ns = median(fl.ns);
  j["views"] = views;
  j["seed"] = seed;
  j["view_path"] = orbit ? "orbit" : "random";
  put_table2_fields(j, tree, bf);
  // The paper's brute force (each edge tests both its planes), for comparison with its Table 2.
  j["brute_per_edge_ns_per_view"] = median(bf_edge.ns);
  j["speedup_over_per_edge"] = tree_ns > 0 ? median(bf_edge.ns) / tree_ns : 0.0;
  j["mismatched_views"] = mismatched;
  j["adversarial_views"] = hard.size() / 3;
  j["adversarial_mismatched"] = hard_mismatched;
  j["flat"] = {{"cluster_faces", cluster_faces},
               {"build_s", flat_build_s},
               {"nodes", clusters.nodes},
               {"nodes_without_cones", clusters.nodes_without_cones},
               {"tested_edges_avg", fl.tested_edges},
               {"tested_nodes_avg", fl.tested_nodes},
               {"ns_per_view", flat_ns},
               {"speedup", flat_ns > 0 ? brute_ns / flat_ns : 0.0},
               {"mismatched_views", flat_mismatched}};
  if (compare) {
    const Run& ot = runs[4];
    const double other_ns = median(ot.ns);
    j["compared"] = {{"edge_cost", compare_k_e},
                     {"build_s", other_build_s},
                     {"nodes", other.nodes},
                     {"memory_mb", static_cast<double>(other.bytes()) / (1024.0 * 1024.0)},
                     {"silhouette_edges_avg", ot.silhouette},
                     {"tested_edges_avg", ot.tested_edges},
                     {"tested_nodes_avg", ot.tested_nodes},
                     {"tested_per_silhouette_edge", ot.silhouette > 0 ? ot.tested_edges / ot.silhouette : 0.0},
                     {"ns_per_view", other_ns},
                     {"speedup", other_ns > 0 ? brute_ns / other_ns : 0.0},
                     {"mismatched_views", other_mismatched}};
  }
  j["peak_rss_mb"] = peak_rss_mb();
  if (a.flag("--json")) {
    print_json(j);
  } else {
    std::printf("%s: %zu faces, %zu edges; forest of %zu nodes (%zu roots) built in %.2f s, %.1f MB\n",
                lm.report.source.c_str(), sm.face_count(), sm.edge_count(), flat.nodes, flat.roots, build_s,
                static_cast<double>(flat.bytes()) / (1024.0 * 1024.0));
    std::printf("%lld views: %.0f silhouette edges, %.0f edges and %.0f nodes tested (%.2f per silhouette edge)\n",
                views, tree.silhouette, tree.tested_edges, tree.tested_nodes,
                tree.silhouette > 0 ? tree.tested_edges / tree.silhouette : 0.0);
    std::printf("  forest %.1f us, brute force %.1f us per view (median): %.2fx; flat clusters %.1f us (%.2fx)\n",
                tree_ns / 1e3, brute_ns / 1e3, tree_ns > 0 ? brute_ns / tree_ns : 0.0, flat_ns / 1e3,
                flat_ns > 0 ? brute_ns / flat_ns : 0.0);
    std::printf("  views where the forest differs from brute force: %zu of %lld %s, %zu of %zu adversarial\n",
                mismatched, views, orbit ? "on the orbit" : "random", hard_mismatched, hard.size() / 3);
    if (compare) {
      const Run& ot = runs[4];
      std::printf("  with edge cost %g: %zu nodes, %.0f edges and %.0f nodes tested, %.1f us (%.2fx), %zu views differ\n",
                  compare_k_e, other.nodes, ot.tested_edges, ot.tested_nodes, median(ot.ns) / 1e3,
                  median(ot.ns) > 0 ? brute_ns / median(ot.ns) : 0.0, other_mismatched);
    }
  }
  return mismatched + hard_mismatched + flat_mismatched + other_mismatched == 0 ? 0 : 1;
}

}  // namespace silclip
