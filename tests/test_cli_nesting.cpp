// `silclip nesting` as a user meets it: verdicts and exit status on built, shrunk, dented and
// swapped hulls; the same verdicts at scales 1e-4 and 1e4 and far from the origin; the JSON
// contract; the coloured PLY; exit status 2 with one line naming the file for bad input.
#include <gtest/gtest.h>

#include <array>
#include <cfloat>
#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "hull/progressive_hull.h"
#include "mesh/builtin_models.h"
#include "mesh/load_mesh.h"
#include "mesh/write_mesh.h"
#include "test_support.h"

using silclip::RawMesh;
using silclip_test::run_silclip;
using silclip_test::temp_dir;
using silclip_test::write_file;

namespace {

RawMesh mapped(const RawMesh& m, double scale, double offset) {
  RawMesh out = m;
  for (std::size_t i = 0; i < out.positions.size(); ++i) out.positions[i] = out.positions[i] * scale + offset;
  return out;
}

RawMesh scaled_about_centroid(const RawMesh& m, double s) {
  RawMesh out = m;
  double c[3] = {0, 0, 0};
  for (std::size_t v = 0; v < m.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) c[k] += m.positions[3 * v + k] / static_cast<double>(m.vertex_count());
  for (std::size_t v = 0; v < m.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) out.positions[3 * v + k] = c[k] + s * (m.positions[3 * v + k] - c[k]);
  return out;
}

// The meshes of one test folder: the sphere, its 200-face outer hull (by `silclip hull`), the
// hull shrunk by 2 % about its centroid, the hull with its +x-most vertex pushed to 70 % of its
// radius, and the 200-face inner hull.
struct Files {
  std::string dir, original, outer, shrunk, dented, inner;
  std::array<double, 3> dent{0, 0, 0};
};

Files make_files(const std::string& name) {
  Files f;
  f.dir = temp_dir(name);
  f.original = f.dir + "/sphere.obj";
  silclip::write_obj(f.original, silclip::make_icosphere(3));
  f.outer = f.dir + "/outer.obj";
  const auto r = run_silclip("hull " + f.original + " --faces 200 -o " + f.outer);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const RawMesh hull = silclip::load_mesh(f.outer).mesh;
  f.shrunk = f.dir + "/shrunk.obj";
  silclip::write_obj(f.shrunk, scaled_about_centroid(hull, 0.98));
  // The dent is made in the hull grown by 1 % (a margin everywhere else, which the rounding of
  // the scaled and moved copies below cannot cross).
  RawMesh dented = scaled_about_centroid(hull, 1.01);
  std::size_t best = 0;
  for (std::size_t v = 1; v < dented.vertex_count(); ++v)
    if (dented.positions[3 * v] > dented.positions[3 * best]) best = v;
  for (int k = 0; k < 3; ++k) {
    f.dent[k] = dented.positions[3 * best + k];
    dented.positions[3 * best + k] *= 0.7;
  }
  f.dented = f.dir + "/dented.obj";
  silclip::write_obj(f.dented, dented);
  f.inner = f.dir + "/inner.obj";
  const auto ri = run_silclip("hull " + f.original + " --inner --faces 200 -o " + f.inner);
  EXPECT_EQ(ri.exit_code, 0) << ri.err;
  return f;
}

nlohmann::json run_json(const std::string& args, int expected_status) {
  const auto r = run_silclip("nesting " + args + " --json");
  EXPECT_EQ(r.exit_code, expected_status) << args << "\n" << r.err;
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST(CliNesting, TheJsonContract) {
  const Files f = make_files("cli_nesting_json");
  const auto j = run_json(f.original + " --outer " + f.outer + " --inner " + f.inner, 0);
  ASSERT_TRUE(j.is_object());
  ASSERT_TRUE(j["original"].is_object());
  EXPECT_TRUE(j["original"]["faces"].is_number_integer());
  EXPECT_TRUE(j["original"]["diagonal"].is_number());
  EXPECT_TRUE(j["time_s"].is_number());
  for (const char* side : {"outer", "inner"}) {
    SCOPED_TRACE(side);
    const auto& h = j[side];
    ASSERT_TRUE(h.is_object());
    EXPECT_TRUE(h["nested"].is_boolean());
    EXPECT_EQ(h["nested"], true);
    EXPECT_TRUE(h["message"].is_string());
    EXPECT_TRUE(h["regions"].is_array());
    EXPECT_TRUE(h["region_count"].is_number_integer());
    for (const char* k : {"vertices_wrong_side", "hull_vertices_wrong_side", "edges_crossing", "self_intersections",
                          "faces", "vertices"})
      EXPECT_TRUE(h[k].is_number_integer()) << k;
    for (const char* k : {"max_gap", "mean_gap", "max_gap_rel", "mean_gap_rel", "max_excursion", "max_excursion_rel",
                          "volume_ratio", "volume", "time_s"})
      EXPECT_TRUE(h[k].is_number()) << k;
    EXPECT_TRUE(h["self_intersections_capped"].is_boolean());
    ASSERT_TRUE(h["steps"].is_object());
    for (const char* k : {"check_s", "sides_s", "regions_s", "distances_s", "self_intersections_s"})
      EXPECT_TRUE(h["steps"][k].is_number()) << k;
    EXPECT_TRUE(h["check"].is_object());
    EXPECT_EQ(h["vertices_wrong_side"], 0);
    EXPECT_EQ(h["self_intersections"], 0);
    EXPECT_GT(h["max_gap"].get<double>(), 0);
  }
  EXPECT_GT(j["outer"]["volume_ratio"].get<double>(), 1);
  EXPECT_LT(j["inner"]["volume_ratio"].get<double>(), 1);
  // Human text on stdout without --json, and the same exit status.
  const auto text = run_silclip("nesting " + f.original + " --outer " + f.outer);
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("outer hull"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("nested"), std::string::npos) << text.out;
}

TEST(CliNesting, AShrunkHullIsNotNestedWithRegions) {
  const Files f = make_files("cli_nesting_shrunk");
  const auto j = run_json(f.original + " --outer " + f.shrunk, 1);
  const auto& h = j["outer"];
  EXPECT_EQ(h["nested"], false);
  EXPECT_GT(h["vertices_wrong_side"].get<int>(), 0);
  ASSERT_GT(h["regions"].size(), 0u);
  const auto& g = h["regions"][0];
  for (const char* k : {"faces", "area", "max_excursion", "max_excursion_rel", "point"}) EXPECT_TRUE(g.contains(k)) << k;
  EXPECT_TRUE(g["faces"].is_number_integer());
  ASSERT_TRUE(g["point"].is_array());
  ASSERT_EQ(g["point"].size(), 3u);
  EXPECT_GT(g["max_excursion"].get<double>(), 0);
  // The point is where the original pokes out: on the unit sphere (within its facets' sag).
  const double x = g["point"][0], y = g["point"][1], z = g["point"][2];
  const double r = std::sqrt(x * x + y * y + z * z);
  EXPECT_GT(r, 0.98);
  EXPECT_LE(r, 1 + 1e-9);
  EXPECT_DOUBLE_EQ(h["max_excursion"].get<double>(), g["max_excursion"].get<double>());
  for (std::size_t i = 1; i < h["regions"].size(); ++i)
    EXPECT_GE(h["regions"][i - 1]["max_excursion"].get<double>(), h["regions"][i]["max_excursion"].get<double>());
}

TEST(CliNesting, OneVertexPushedInsideGivesOneRegionAtIt) {
  const Files f = make_files("cli_nesting_dent");
  const auto j = run_json(f.original + " --outer " + f.dented, 1);
  const auto& h = j["outer"];
  ASSERT_EQ(h["regions"].size(), 1u);
  EXPECT_EQ(h["region_count"], 1);
  const auto& p = h["regions"][0]["point"];
  const double dx = p[0].get<double>() - f.dent[0], dy = p[1].get<double>() - f.dent[1],
               dz = p[2].get<double>() - f.dent[2];
  EXPECT_LT(std::sqrt(dx * dx + dy * dy + dz * dz), 0.3);
  EXPECT_EQ(h["hull_vertices_wrong_side"], 1);
}

TEST(CliNesting, HullsGivenAsTheOtherSideAreNotNested) {
  const Files f = make_files("cli_nesting_swapped");
  const auto j = run_json(f.original + " --outer " + f.inner + " --inner " + f.outer, 1);
  EXPECT_EQ(j["outer"]["nested"], false);
  EXPECT_EQ(j["inner"]["nested"], false);
  EXPECT_GT(j["outer"]["vertices_wrong_side"].get<int>(), 0);
  EXPECT_GT(j["inner"]["vertices_wrong_side"].get<int>(), 0);
  EXPECT_GT(j["outer"]["regions"].size(), 0u);
  EXPECT_GT(j["inner"]["regions"].size(), 0u);
  // A hull that misses the original altogether is reported, not refused.
  RawMesh away = silclip::load_mesh(f.outer).mesh;
  for (std::size_t v = 0; v < away.vertex_count(); ++v) away.positions[3 * v] += 10;
  silclip::write_obj(f.dir + "/away.obj", away);
  const auto a = run_json(f.original + " --outer " + f.dir + "/away.obj", 1);
  EXPECT_EQ(a["outer"]["nested"], false);
  EXPECT_EQ(a["outer"]["vertices_wrong_side"], a["original"]["vertices"]);
  EXPECT_EQ(a["outer"]["region_count"], 1);
  // One wrong hull among right ones is enough for exit status 1.
  run_json(f.original + " --outer " + f.outer + " --inner " + f.outer, 1);
}

// A built hull touches the original, and rounding the mapped coordinates moves its vertices
// off the hull's faces either way: the hulls are built again from each mapped sphere; the
// shrunk and dented ones keep their defects far above that rounding.
TEST(CliNesting, ScaleAndOffsetKeepTheVerdicts) {
  const Files f = make_files("cli_nesting_scales");
  const auto base_shrunk = run_json(f.original + " --outer " + f.shrunk, 1);
  const auto base_dent = run_json(f.original + " --outer " + f.dented, 1);
  int k = 0;
  for (const auto& scale_offset : {std::pair{1e-4, 0.0}, std::pair{1e4, 0.0}, std::pair{1.0, 1e6},
                                   std::pair{1e-4, 1e6}, std::pair{1e4, -1e6}}) {
    const double scale = scale_offset.first, offset = scale_offset.second;  // named: a lambda captures them
    SCOPED_TRACE(std::to_string(scale) + " " + std::to_string(offset));
    const std::string d = f.dir + "/m" + std::to_string(k++);
    // The map's rounding of the coordinates, relative to the diagonal (~2 x scale).
    const double tol = 1e-9 + 16 * DBL_EPSILON * (std::fabs(offset) + scale) / (2 * scale);
    auto put = [&](const std::string& from, const std::string& name) {
      silclip::write_obj(d + name, mapped(silclip::load_mesh(from).mesh, scale, offset));
      return d + name;
    };
    const std::string o = put(f.original, "o.obj"), shrunk = put(f.shrunk, "s.obj"), dented = put(f.dented, "d.obj");
    const std::string outer = d + "h.obj", inner = d + "i.obj";
    ASSERT_EQ(run_silclip("hull " + o + " --faces 200 -o " + outer).exit_code, 0);
    ASSERT_EQ(run_silclip("hull " + o + " --faces 200 --inner -o " + inner).exit_code, 0);
    const auto good = run_json(o + " --outer " + outer + " --inner " + inner, 0);
    EXPECT_EQ(good["outer"]["nested"], true);
    EXPECT_EQ(good["inner"]["nested"], true);
    const auto s = run_json(o + " --outer " + shrunk, 1);
    EXPECT_EQ(s["outer"]["vertices_wrong_side"], base_shrunk["outer"]["vertices_wrong_side"]);
    EXPECT_EQ(s["outer"]["region_count"], base_shrunk["outer"]["region_count"]);
    EXPECT_NEAR(s["outer"]["max_excursion_rel"].get<double>(), base_shrunk["outer"]["max_excursion_rel"].get<double>(),
                tol);
    const auto dd = run_json(o + " --outer " + dented, 1);
    EXPECT_EQ(dd["outer"]["region_count"], 1);
    EXPECT_NEAR(dd["outer"]["max_excursion_rel"].get<double>(), base_dent["outer"]["max_excursion_rel"].get<double>(),
                tol);
    run_json(o + " --outer " + inner + " --inner " + outer, 1);
  }
}

TEST(CliNesting, TheBunnyAtScalesAndFarAway) {
  SILCLIP_REQUIRE_SHARED(bunny, "stanford-bunny.obj");
  const std::string dir = temp_dir("cli_nesting_bunny");
  silclip::LoadOptions lo;
  lo.close_holes = true;
  const RawMesh original = silclip::load_mesh(bunny, lo).mesh;
  int k = 0;
  for (const auto& [scale, offset] : {std::pair{1.0, 0.0}, std::pair{1e-4, 0.0}, std::pair{1e4, 1e6}}) {
    SCOPED_TRACE(std::to_string(scale) + " " + std::to_string(offset));
    const std::string d = dir + "/m" + std::to_string(k++);
    silclip::write_obj(d + "o.obj", mapped(original, scale, offset));
    const auto h = run_silclip("hull " + d + "o.obj --faces 500 -o " + d + "h.obj");
    ASSERT_EQ(h.exit_code, 0) << h.err;
    const auto good = run_json(d + "o.obj --outer " + d + "h.obj", 0);
    EXPECT_EQ(good["outer"]["nested"], true);
    EXPECT_EQ(good["outer"]["vertices_wrong_side"], 0);
    silclip::write_obj(d + "s.obj", scaled_about_centroid(silclip::load_mesh(d + "h.obj").mesh, 0.98));
    const auto bad = run_json(d + "o.obj --outer " + d + "s.obj", 1);
    EXPECT_GT(bad["outer"]["region_count"].get<int>(), 0);
    EXPECT_GT(bad["outer"]["max_excursion_rel"].get<double>(), 1e-4);
  }
}

TEST(CliNesting, TheColouredPly) {
  const Files f = make_files("cli_nesting_ply");
  const std::string out = f.dir + "/marked.ply";
  const auto j = run_json(f.original + " --outer " + f.shrunk + " -o " + out, 1);
  ASSERT_TRUE(j.contains("output"));
  EXPECT_EQ(j["output"]["hull"], "outer");
  EXPECT_EQ(j["output"]["mark"], "hull");
  EXPECT_GT(j["output"]["scale"].get<double>(), 0);
  std::ifstream in(out, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(bytes.find("comment silclip nesting: the outer hull coloured by its distance"), std::string::npos);
  EXPECT_NE(bytes.find("binary_little_endian"), std::string::npos);
  const RawMesh m = silclip::load_mesh(out).mesh;
  ASSERT_TRUE(m.has_colors());
  std::size_t red = 0;
  for (std::size_t v = 0; v < m.vertex_count(); ++v)
    red += m.colors[4 * v] == 1.0f && m.colors[4 * v + 1] == 0.0f && m.colors[4 * v + 2] == 0.0f;
  EXPECT_EQ(red, j["outer"]["hull_vertices_wrong_side"].get<std::size_t>());
  // The original marked: red where it is on the wrong side.
  const std::string out2 = f.dir + "/original.ply";
  const auto j2 = run_json(f.original + " --outer " + f.shrunk + " -o " + out2 + " --mark original", 1);
  const RawMesh m2 = silclip::load_mesh(out2).mesh;
  ASSERT_TRUE(m2.has_colors());
  red = 0;
  for (std::size_t v = 0; v < m2.vertex_count(); ++v)
    red += m2.colors[4 * v] == 1.0f && m2.colors[4 * v + 1] == 0.0f && m2.colors[4 * v + 2] == 0.0f;
  EXPECT_EQ(red, j2["outer"]["vertices_wrong_side"].get<std::size_t>());
  // Both hulls: the outer one is written, and said.
  const auto both = run_silclip("nesting " + f.original + " --outer " + f.outer + " --inner " + f.inner + " -o " + out);
  EXPECT_EQ(both.exit_code, 0) << both.err;
  EXPECT_NE(both.out.find("the outer hull coloured"), std::string::npos) << both.out;
}

TEST(CliNesting, HelpAndTheGlobalList) {
  const auto help = run_silclip("nesting --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_EQ(help.out.rfind("usage: silclip nesting ORIGINAL", 0), 0u) << help.out;
  const auto all = run_silclip("--help");
  EXPECT_NE(all.out.find("  nesting "), std::string::npos) << all.out;
}

TEST(CliNesting, AHullMuchFinerThanTheOriginalIsSaid) {
  const std::string dir = temp_dir("cli_nesting_fine");
  const std::string original = dir + "/coarse.obj", fine = dir + "/fine.obj";
  silclip::write_obj(original, silclip::make_icosphere(1));            // 80 faces
  silclip::write_obj(fine, mapped(silclip::make_icosphere(4), 1.2, 0));  // 5,120 faces around it
  const auto r = run_silclip("nesting " + original + " --outer " + fine + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("more than 10 times"), std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["outer"]["nested"], true);
}

TEST(CliNesting, BadInputIsOneLineNamingTheFile) {
  const Files f = make_files("cli_nesting_bad");
  const std::string open = write_file(f.dir, "open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n");
  // Two tetrahedra sharing the edge (1, 2) fourfold: a non-manifold edge.
  const std::string nonmanifold = write_file(f.dir, "nonmanifold.obj",
                                             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0 -1 0\nv 0 0 -1\n"
                                             "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
                                             "f 1 2 5\nf 1 6 2\nf 1 5 6\nf 2 6 5\n");
  const std::string inside_out = write_file(f.dir, "inside_out.obj",
                                            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n");
  // Two tetrahedra sharing one vertex: closed, every edge manifold, the vertex not.
  const std::string bowtie = write_file(f.dir, "bowtie.obj",
                                        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv -1 0 0\nv 0 -1 0\nv 0 0 -1\n"
                                        "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
                                        "f 1 5 6\nf 1 7 5\nf 1 6 7\nf 5 7 6\n");
  const std::string empty = write_file(f.dir, "empty.obj", "");
  using silclip_test::expect_one_line_error;
  expect_one_line_error("nesting " + f.original + " --outer " + open, open + ": open hull");
  expect_one_line_error("nesting " + f.original + " --inner " + nonmanifold, nonmanifold + ": not manifold");
  expect_one_line_error("nesting " + f.original + " --outer " + inside_out, inside_out + ": the hull (--outer) is inside out");
  expect_one_line_error("nesting " + f.original + " --outer " + bowtie, "a hull must be manifold");
  expect_one_line_error("nesting " + f.original + " --outer " + bowtie, bowtie + ": not manifold");
  expect_one_line_error("nesting " + f.original + " --outer " + empty, empty);
  expect_one_line_error("nesting " + f.original + " --outer " + f.dir + "/missing.obj", "missing.obj");
  expect_one_line_error("nesting " + open + " --outer " + f.outer, "pass --close-holes");
  expect_one_line_error("nesting " + f.original, "--outer HULL or --inner HULL");
  expect_one_line_error("nesting --outer " + f.outer, "exactly one ORIGINAL");
  expect_one_line_error("nesting " + f.original + " --outer " + f.outer + " -o " + f.dir + "/x.obj", "writes .ply");
  expect_one_line_error("nesting " + f.original + " --outer " + f.outer + " -o " + f.dir + "/x.ply --mark both",
                        "use hull or original");
  expect_one_line_error("nesting " + f.original + " --outer " + f.outer + " --mark original", "--mark needs -o");
}
