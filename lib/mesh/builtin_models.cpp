// OpenMesh's headers come first, so that the standard headers are first read under their
// warning suppression (mesh/openmesh_headers.h).
#include "mesh/openmesh_headers.h"

#include "mesh/builtin_models.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/input_error.h"

namespace silclip {

namespace {

constexpr double kPi = 3.14159265358979323846;

const char* const kValidNames =
    "builtin:knot[?along=16..16384&around=3..1024], builtin:holes3[?level=0..6] or builtin:sphere[?level=0..8]";

// The name as it may be echoed in a one-line message.
std::string printable(std::string s) {
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return s;
}

void push_vertex(RawMesh& m, const glm::dvec3& p) {
  m.positions.push_back(p.x);
  m.positions.push_back(p.y);
  m.positions.push_back(p.z);
}

glm::dvec3 vertex(const RawMesh& m, std::uint32_t v) {
  return {m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
}

// Quad a b c d (counter-clockwise from outside) as two triangles cut along its shorter diagonal:
// the split that keeps both triangles fatter and folds the quad the least.
void push_quad(RawMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  const glm::dvec3 ac = vertex(m, c) - vertex(m, a), bd = vertex(m, d) - vertex(m, b);
  if (glm::dot(ac, ac) <= glm::dot(bd, bd))
    m.triangles.insert(m.triangles.end(), {a, b, c, a, c, d});
  else
    m.triangles.insert(m.triangles.end(), {a, b, d, b, c, d});
}

// ---------------------------------------------------------------------------------------------
// Knot.
//
// Centre line c(t) = ((R + r cos 3t) cos 2t, (R + r cos 3t) sin 2t, r sin 3t), t in [0, 2pi): on
// the torus of radii R, r. Its thickness (min of the smallest radius of curvature, ~0.738, and
// half the smallest doubly-critical self-distance, ~0.447 — the strands passing through the
// torus hole) peaks near r/R = 0.45; the tube radius 0.3 is 0.67 of it. tests/test_builtin_models
// measures both on the generated mesh.
constexpr double kKnotR = 1.0, kKnotr = 0.45, kKnotTube = 0.3;
constexpr double kKnotScale = 1.0 / (kKnotR + kKnotr + kKnotTube);  // |c| <= R + r: unit ball

glm::dvec3 knot_point(double t) {
  const double a = kKnotR + kKnotr * std::cos(3 * t);
  return {a * std::cos(2 * t), a * std::sin(2 * t), kKnotr * std::sin(3 * t)};
}

glm::dvec3 knot_derivative(double t) {
  const double a = kKnotR + kKnotr * std::cos(3 * t), da = -3 * kKnotr * std::sin(3 * t);
  return {da * std::cos(2 * t) - 2 * a * std::sin(2 * t), da * std::sin(2 * t) + 2 * a * std::cos(2 * t),
          3 * kKnotr * std::cos(3 * t)};
}

// Parameters t_i of `n` points evenly spaced in arc length (i/n of the length each): the speed
// |c'| varies by a factor ~1.5 along the knot, and even spacing keeps the quads alike. The length
// is integrated on a polyline 16 times finer, with t linear in between.
std::vector<double> knot_arc_length_parameters(int n) {
  const int fine = 16 * n;
  std::vector<double> s(fine + 1, 0.0);
  glm::dvec3 prev = knot_point(0);
  for (int k = 1; k <= fine; ++k) {
    const glm::dvec3 p = knot_point(2 * kPi * k / fine);
    s[k] = s[k - 1] + glm::length(p - prev);
    prev = p;
  }
  std::vector<double> t(n);
  int k = 0;
  for (int i = 0; i < n; ++i) {
    const double target = s[fine] * i / n;
    while (s[k + 1] < target) ++k;
    const double f = (target - s[k]) / (s[k + 1] - s[k]);
    t[i] = 2 * kPi * (k + f) / fine;
  }
  return t;
}

}  // namespace

RawMesh make_torus_knot(int along, int around) {
  // Below 16 rings the chords between rings cut corners enough for the tube to cut itself.
  if (along < 16 || around < 3)
    throw InputError("torus knot needs at least 16 rings of at least 3 vertices (asked for " +
                     std::to_string(along) + " x " + std::to_string(around) + ")");
  const std::vector<double> t = knot_arc_length_parameters(along);
  std::vector<glm::dvec3> centre(along + 1), tangent(along + 1), normal(along + 1);
  for (int i = 0; i <= along; ++i) {
    const double ti = i < along ? t[i] : 2 * kPi;  // ring `along` is ring 0 again
    centre[i] = knot_point(ti);
    tangent[i] = glm::normalize(knot_derivative(ti));
  }
  // Rotation-minimising frame by double reflection: reflect (normal, tangent) in the bisector
  // plane of the chord, then in the plane that maps the reflected tangent onto the next tangent.
  // c(0) = (R + r, 0, 0) and c'(0) has no x component, so x is a normal there.
  normal[0] = {1, 0, 0};
  for (int i = 0; i < along; ++i) {
    const glm::dvec3 v1 = centre[i + 1] - centre[i];
    const double c1 = glm::dot(v1, v1);
    const glm::dvec3 nl = normal[i] - (2 / c1) * glm::dot(v1, normal[i]) * v1;
    const glm::dvec3 tl = tangent[i] - (2 / c1) * glm::dot(v1, tangent[i]) * v1;
    const glm::dvec3 v2 = tangent[i + 1] - tl;
    const double c2 = glm::dot(v2, v2);
    const glm::dvec3 n = c2 > 0 ? nl - (2 / c2) * glm::dot(v2, nl) * v2 : nl;
    // Re-orthonormalise against the exact tangent so rounding does not accumulate.
    normal[i + 1] = glm::normalize(n - glm::dot(n, tangent[i + 1]) * tangent[i + 1]);
  }
  // The transported frame comes back turned by the holonomy angle about the tangent; undo it
  // evenly, ring i turned back by i/along of it, so ring `along` meets ring 0 exactly.
  const glm::dvec3 n0 = normal[0], nend = normal[along];
  const double holonomy = std::atan2(glm::dot(glm::cross(n0, nend), tangent[0]), glm::dot(n0, nend));

  RawMesh m;
  m.positions.reserve(3 * static_cast<std::size_t>(along) * around);
  m.triangles.reserve(6 * static_cast<std::size_t>(along) * around);
  std::vector<double> cos_around(around), sin_around(around);
  for (int j = 0; j < around; ++j) {
    cos_around[j] = std::cos(2 * kPi * j / around);
    sin_around[j] = std::sin(2 * kPi * j / around);
  }
  for (int i = 0; i < along; ++i) {
    const double back = -holonomy * i / along;
    const glm::dvec3 b0 = glm::cross(tangent[i], normal[i]);
    const glm::dvec3 n = std::cos(back) * normal[i] + std::sin(back) * b0;
    const glm::dvec3 b = glm::cross(tangent[i], n);
    for (int j = 0; j < around; ++j)
      push_vertex(m, kKnotScale * (centre[i] + kKnotTube * (cos_around[j] * n + sin_around[j] * b)));
  }
  // Vertex j turns positively about the tangent (from n towards b = tangent x n), so the outward
  // normal is d/dj x d/di: (i,j) (i,j+1) (i+1,j+1) (i+1,j) is counter-clockwise from outside.
  const auto id = [&](int i, int j) {
    return static_cast<std::uint32_t>((i % along) * around + (j % around));
  };
  for (int i = 0; i < along; ++i)
    for (int j = 0; j < around; ++j)
      push_quad(m, id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j));
  return m;
}

// ---------------------------------------------------------------------------------------------
// Holes3.

namespace {

struct DoubleTraits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<DoubleTraits>;

// The plate: columns along x, rows along y, one layer in z, in cell units. The holes sit in the
// middle row at columns 2, 4 and 6, 1.6 x 1.6 wide, with bars of 1.0 between them: big holes,
// rims and bars of similar section, and a thickness of 1.5 make the limit surface read as a
// three-holed torus rather than a slab with holes. The solid runs are 2 | 1 | 1 | 3 columns — no
// layout of 10 columns is mirror-symmetric — so the right end is three narrow columns where the
// left is two, their widths fitted (coordinate descent at 4 levels) so that the surface mirrored in
// the middle hole's centre plane is within 0.11% of its length of itself, RMS (0.6% at worst, on
// the flat top next to the first hole; tests/test_builtin_models.cpp measures it).
constexpr int kPlateColumns = 10, kPlateRows = 3;
constexpr std::array<int, 3> kPlateHoles = {2, 4, 6};
constexpr int kPlateMiddleHole = 4;
constexpr std::array<double, kPlateColumns> kColumnWidth = {0.6, 0.6,  1.6,  1.0, 1.6,
                                                            1.0, 1.6, 0.36, 0.35, 0.46};
constexpr std::array<double, kPlateRows> kRowWidth = {1.0, 1.6, 1.0};
constexpr double kPlateThickness = 1.5;

bool plate_solid(int column, int row) {
  if (column < 0 || column >= kPlateColumns || row < 0 || row >= kPlateRows) return false;
  if (row == 1)
    for (int h : kPlateHoles)
      if (column == h) return false;
  return true;
}

// The plate's boundary as a quad mesh: one quad per face between a solid cell and an empty one
// (outside or hole), corners counter-clockwise seen from the empty side. Lattice points are
// shared, so the quad mesh is closed and manifold (holes never touch each other or the rim).
PolyMesh voxel_plate_boundary() {
  // Cell walls on each axis, scaled to a length of 2 in x. The mirror plane of the plate (the
  // middle hole's centre) is x = 0; y and z are centred.
  double length = 0, before_middle = 0.5 * kColumnWidth[kPlateMiddleHole];
  for (int k = 0; k < kPlateColumns; ++k) {
    length += kColumnWidth[k];
    if (k < kPlateMiddleHole) before_middle += kColumnWidth[k];
  }
  const double scale = 2.0 / length;
  std::array<std::vector<double>, 3> lattice;
  const auto walls = [&](const double* width, int n, double start) {
    std::vector<double> x(1, start * scale);
    for (int k = 0; k < n; ++k) x.push_back(x.back() + width[k] * scale);
    return x;
  };
  const auto half = [](const double* width, int n) {
    double total = 0;
    for (int k = 0; k < n; ++k) total += width[k];
    return 0.5 * total;
  };
  lattice[0] = walls(kColumnWidth.data(), kPlateColumns, -before_middle);
  lattice[1] = walls(kRowWidth.data(), kPlateRows, -half(kRowWidth.data(), kPlateRows));
  lattice[2] = walls(&kPlateThickness, 1, -0.5 * kPlateThickness);
  const int nx = kPlateColumns + 1, ny = kPlateRows + 1, nz = 2;

  PolyMesh mesh;
  std::vector<PolyMesh::VertexHandle> handle(static_cast<std::size_t>(nx) * ny * nz);
  const auto lattice_vertex = [&](const std::array<int, 3>& p) {
    PolyMesh::VertexHandle& h = handle[p[0] + nx * (p[1] + ny * p[2])];
    if (!h.is_valid())
      h = mesh.add_vertex(PolyMesh::Point(lattice[0][p[0]], lattice[1][p[1]], lattice[2][p[2]]));
    return h;
  };
  for (int row = 0; row < kPlateRows; ++row)
    for (int col = 0; col < kPlateColumns; ++col) {
      if (!plate_solid(col, row)) continue;
      const std::array<int, 3> cell = {col, row, 0};
      for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
          std::array<int, 3> next = cell;
          next[axis] += side ? 1 : -1;
          if (axis < 2 && plate_solid(next[0], next[1])) continue;  // interior wall
          // Tangent axes u, v with e_u x e_v = outward normal: (a+1, a+2) for +a, swapped for -a.
          const int u = side ? (axis + 1) % 3 : (axis + 2) % 3;
          const int v = side ? (axis + 2) % 3 : (axis + 1) % 3;
          std::array<int, 3> p = cell;
          p[axis] += side;
          std::array<PolyMesh::VertexHandle, 4> quad;
          quad[0] = lattice_vertex(p);
          ++p[u];
          quad[1] = lattice_vertex(p);
          ++p[v];
          quad[2] = lattice_vertex(p);
          --p[u];
          quad[3] = lattice_vertex(p);
          mesh.add_face(quad[0], quad[1], quad[2], quad[3]);
        }
    }
  return mesh;
}

}  // namespace

RawMesh make_holes3(int levels) {
  if (levels < 0 || levels > 6)
    throw InputError("holes3 takes 0..6 subdivision levels (asked for " + std::to_string(levels) + ")");
  PolyMesh mesh = voxel_plate_boundary();
  if (levels > 0) {
    OpenMesh::Subdivider::Uniform::CatmullClarkT<PolyMesh, double> catmull_clark;
    catmull_clark.attach(mesh);
    catmull_clark(static_cast<std::size_t>(levels));
    catmull_clark.detach();
  }
  RawMesh m;
  m.positions.reserve(3 * mesh.n_vertices());
  m.triangles.reserve(6 * mesh.n_faces());
  for (const auto vh : mesh.vertices()) {
    const PolyMesh::Point& p = mesh.point(vh);
    push_vertex(m, {p[0], p[1], p[2]});
  }
  for (const auto fh : mesh.faces()) {
    // The plate and every Catmull-Clark step are all quads, walked in the face's own order.
    std::uint32_t q[4];
    int k = 0;
    for (const auto vh : mesh.fv_range(fh))
      if (k < 4) q[k++] = static_cast<std::uint32_t>(vh.idx());
    push_quad(m, q[0], q[1], q[2], q[3]);
  }
  return m;
}

// ---------------------------------------------------------------------------------------------
// Icosphere.

RawMesh make_icosphere(int level) {
  if (level < 0 || level > 8)
    throw InputError("icosphere takes level 0..8 (asked for " + std::to_string(level) + ")");
  // The icosahedron: the 12 cyclic permutations of (0, +-1, +-phi), counter-clockwise from outside.
  const double phi = (1 + std::sqrt(5.0)) / 2;
  const double base[12][3] = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                              {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                              {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  RawMesh m;
  m.positions.reserve(3 * (10 * (std::size_t(1) << (2 * level)) + 2));
  for (const auto& p : base) push_vertex(m, glm::normalize(glm::dvec3(p[0], p[1], p[2])));
  m.triangles = {0, 11, 5, 0, 5,  1,  0,  1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                 4, 11, 10, 2, 10, 7, 6, 7,  1, 8, 3, 9,  4, 3,  4,  2, 3, 2, 6, 3,
                 6, 8, 3, 8,  9, 4,  9,  5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
  std::unordered_map<std::uint64_t, std::uint32_t> midpoint;  // edge (lo << 32 | hi) -> vertex
  for (int l = 0; l < level; ++l) {
    std::vector<std::uint32_t> next;
    next.reserve(4 * m.triangles.size());
    midpoint.clear();
    midpoint.reserve(m.triangles.size() / 2);
    const auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const std::uint64_t key = a < b ? (std::uint64_t(a) << 32 | b) : (std::uint64_t(b) << 32 | a);
      const auto [it, fresh] = midpoint.try_emplace(key, static_cast<std::uint32_t>(m.vertex_count()));
      if (fresh) push_vertex(m, glm::normalize(vertex(m, a) + vertex(m, b)));
      return it->second;
    };
    for (std::size_t f = 0; f < m.triangles.size(); f += 3) {
      const std::uint32_t a = m.triangles[f], b = m.triangles[f + 1], c = m.triangles[f + 2];
      const std::uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.insert(next.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    }
    m.triangles.swap(next);
  }
  return m;
}

// ---------------------------------------------------------------------------------------------

bool is_builtin_model(const std::string& name) { return name.rfind("builtin:", 0) == 0; }

namespace {

// One "key=value" of a built-in's parameters: a decimal integer without sign or leading zero
// (so that one model has one name), within [lo, hi].
// The knot's two sizes multiply: 2^24 faces (about 0.8 GB as a RawMesh) at most.
constexpr long kMaxKnotFaces = 1L << 24;

bool parse_parameter_value(const std::string& text, int lo, int hi, int* out) {
  if (text.empty() || text.size() > 9 || (text.size() > 1 && text[0] == '0')) return false;
  long v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    v = 10 * v + (c - '0');
  }
  if (v < lo || v > hi) return false;
  *out = static_cast<int>(v);
  return true;
}

}  // namespace

RawMesh make_builtin_model(const std::string& name) {
  const std::size_t q = name.find('?');
  const std::string base = name.substr(0, q);
  struct Parameter {
    const char* key;
    int lo, hi, value;
    bool given;
  };
  std::array<Parameter, 2> params{};
  std::size_t count = 0;
  if (base == "builtin:knot")
    params = {{{"along", 16, 16384, 1452, false}, {"around", 3, 1024, 64, false}}}, count = 2;
  else if (base == "builtin:holes3")
    params[0] = {"level", 0, 6, 5, false}, count = 1;
  else if (base == "builtin:sphere")
    params[0] = {"level", 0, 8, 4, false}, count = 1;
  else
    throw InputError("unknown built-in model '" + printable(name) + "': use " + kValidNames);
  if (q != std::string::npos) {
    const std::string query = name.substr(q + 1);
    std::size_t at = 0;
    do {
      const std::size_t amp = query.find('&', at);
      const std::string item = query.substr(at, amp == std::string::npos ? std::string::npos : amp - at);
      const std::size_t eq = item.find('=');
      const std::string key = item.substr(0, eq);
      Parameter* p = nullptr;
      for (std::size_t i = 0; i < count; ++i)
        if (key == params[i].key) p = &params[i];
      if (eq == std::string::npos || p == nullptr || p->given ||
          !parse_parameter_value(item.substr(eq + 1), p->lo, p->hi, &p->value))
        throw InputError("bad parameter '" + printable(item) + "' in built-in model '" + printable(name) +
                         "': use " + kValidNames);
      p->given = true;
      at = amp == std::string::npos ? std::string::npos : amp + 1;
    } while (at != std::string::npos);
  }
  if (base == "builtin:knot") {
    const long faces = 2L * params[0].value * params[1].value;
    if (faces > kMaxKnotFaces)
      throw InputError("built-in model '" + printable(name) + "' would have " + std::to_string(faces) +
                       " faces; at most " + std::to_string(kMaxKnotFaces) + " (2 x along x around)");
    return make_torus_knot(params[0].value, params[1].value);
  }
  if (base == "builtin:holes3") return make_holes3(params[0].value);
  return make_icosphere(params[0].value);
}

}  // namespace silclip
