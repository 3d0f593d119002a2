// silclip — OriginalSampler: normal shooting and closest point on the original (Sander et al.
// 2000, §4; Cignoni et al. 1998). See original_sampler.h.
#include "bake/original_sampler.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "geom/parallel_for.h"
#include "geom/point_triangle.h"

namespace silclip {

namespace {

constexpr std::uint32_t kNoFace = 0xffffffffu;
constexpr int kPacket = 16;                  // rays per rtcIntersect16 call
constexpr std::size_t kShootChunk = 1024;    // query points per unit of work handed to a thread
constexpr std::size_t kClosestChunk = 1024;
constexpr double kInf = std::numeric_limits<double>::infinity();

inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline void sub3(const double* a, const double* b, double* r) {
  r[0] = a[0] - b[0], r[1] = a[1] - b[1], r[2] = a[2] - b[2];
}
inline void cross3(const double* a, const double* b, double* r) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}
inline bool finite3(const float* p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

}  // namespace

struct OriginalSampler::Scene {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  double centre[3] = {0, 0, 0};
  double diagonal = 0;
  std::vector<double> positions;         // relative to centre
  std::vector<std::uint32_t> triangles;  // faces with an index out of range become (0, 0, 0)
  std::vector<std::uint8_t> usable;      // per face: indices in range and corners finite
  std::size_t faces = 0;                 // usable faces (0: every query answers "none")
  double seed_point[3] = {0, 0, 0};      // a point on the surface (first corner of a usable face)
  double slack = 0;                      // absolute widening of point-query radii (float rounding)

  ~Scene() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  const double* corner(std::uint32_t f, int k) const {
    return &positions[3 * std::size_t(triangles[3 * std::size_t(f) + k])];
  }

  // The point (1-u-v)·p0 + u·p1 + v·p2 of face f, relative, in double.
  void surface_point(std::uint32_t f, double u, double v, double* q) const {
    const double *a = corner(f, 0), *b = corner(f, 1), *c = corner(f, 2);
    for (int k = 0; k < 3; ++k) q[k] = a[k] + u * (b[k] - a[k]) + v * (c[k] - a[k]);
  }

  // Fills `out` from a face and barycentrics, finishing position and distance in double.
  void write(const double* p, std::uint32_t f, double u, double v, std::uint8_t fallback, SampleHit& out) const {
    double q[3], d[3];
    surface_point(f, u, v, q);
    sub3(q, p, d);
    out.face = f;
    out.u = static_cast<float>(u);
    out.v = static_cast<float>(v);
    for (int k = 0; k < 3; ++k) out.position[k] = static_cast<float>(q[k] + centre[k]);
    out.distance = static_cast<float>(std::sqrt(dot3(d, d)));
    out.fallback = fallback;
  }

  void write_none(const float* p_abs, std::uint8_t fallback, SampleHit& out) const {
    out.face = kNoFace;
    out.u = out.v = 0;
    for (int k = 0; k < 3; ++k) out.position[k] = p_abs[k];
    out.distance = std::numeric_limits<float>::infinity();
    out.fallback = fallback;
  }

  // The query point relative to the centre, in double (exact subtraction of a float from the centre,
  // rounded once).
  void relative(const float* p_abs, double* p) const {
    for (int k = 0; k < 3; ++k) p[k] = static_cast<double>(p_abs[k]) - centre[k];
  }

  // The point query's state, handed to the callback through userPtr.
  struct ClosestQuery {
    const Scene* scene;
    double p[3];
    double best_d2;
    std::uint32_t face;
    double u, v;
  };

  // Widened radius for a squared distance: never below the true distance after float rounding of
  // the query point and of Embree's bounds.
  float radius_for(double d2) const {
    const double r = std::sqrt(d2) * (1 + 1e-6) + slack;
    const float rf = static_cast<float>(r);
    return static_cast<double>(rf) >= r ? rf : std::nextafter(rf, std::numeric_limits<float>::infinity());
  }

  static bool point_query_callback(RTCPointQueryFunctionArguments* args) {
    auto* cq = static_cast<ClosestQuery*>(args->userPtr);
    const Scene& s = *cq->scene;
    const std::uint32_t f = args->primID;
    if (f >= s.usable.size() || !s.usable[f]) return false;
    double u, v;
    const double *a = s.corner(f, 0), *b = s.corner(f, 1), *c = s.corner(f, 2);
    closest_point_on_triangle(cq->p, a, b, c, u, v);
    double d[3];
    for (int k = 0; k < 3; ++k) d[k] = a[k] + u * (b[k] - a[k]) + v * (c[k] - a[k]) - cq->p[k];
    const double d2 = dot3(d, d);
    if (!(d2 < cq->best_d2)) return false;
    cq->best_d2 = d2, cq->face = f, cq->u = u, cq->v = v;
    const float r = s.radius_for(d2);
    if (r < args->query->radius) {
      args->query->radius = r;  // shrink the search as better points are found
      return true;
    }
    return false;
  }

  // Closest point to p (relative, double). seed_d2: a squared distance known not to be below the
  // answer (the distance to some point of the surface), or +inf. Returns false when no face was found.
  bool closest_one(const double* p, double seed_d2, std::uint32_t& face, double& u, double& v) const {
    ClosestQuery cq{this, {p[0], p[1], p[2]}, kInf, kNoFace, 0, 0};
    RTCPointQueryContext context;
    for (int attempt = 0; attempt < 2; ++attempt) {
      RTCPointQuery query;
      query.x = static_cast<float>(p[0]);
      query.y = static_cast<float>(p[1]);
      query.z = static_cast<float>(p[2]);
      query.time = 0;
      query.radius = (attempt == 0 && std::isfinite(seed_d2)) ? radius_for(seed_d2)
                                                              : std::numeric_limits<float>::infinity();
      rtcInitPointQueryContext(&context);
      rtcPointQuery(scene, &query, &context, &Scene::point_query_callback, &cq);
      if (cq.face != kNoFace) break;
      if (!std::isfinite(seed_d2)) break;  // already searched everywhere
      seed_d2 = kInf;
    }
    face = cq.face, u = cq.u, v = cq.v;
    return face != kNoFace;
  }

  // An upper bound on the squared distance from p to the surface: the distance to `q`, a point on it.
  static double bound_d2(const double* p, const double* q) {
    double d[3];
    sub3(p, q, d);
    return dot3(d, d);
  }

  // Closest point for one absolute query, with seed bookkeeping; q_last: a point on the surface
  // (relative) or nullptr.
  void closest_into(const float* p_abs, std::uint8_t fallback, double* q_last, bool& have_last, SampleHit& out) const {
    if (!finite3(p_abs) || faces == 0) {
      write_none(p_abs, fallback, out);
      return;
    }
    double p[3];
    relative(p_abs, p);
    const double seed = bound_d2(p, have_last ? q_last : seed_point);
    std::uint32_t f;
    double u, v;
    if (!closest_one(p, seed, f, u, v)) {
      write_none(p_abs, fallback, out);
      return;
    }
    write(p, f, u, v, fallback, out);
    surface_point(f, u, v, q_last);
    have_last = true;
  }

  // Moves Embree's hit on face f exactly onto the face's plane along the line p + t·d (double), and
  // returns its barycentrics; keeps Embree's (u, v) when the line is parallel to the plane or the
  // refined point leaves the triangle by more than rounding.
  void refine(const double* p, const double* d, std::uint32_t f, double& u, double& v) const {
    const double *a = corner(f, 0), *b = corner(f, 1), *c = corner(f, 2);
    double e1[3], e2[3], n[3], ap[3];
    sub3(b, a, e1);
    sub3(c, a, e2);
    cross3(e1, e2, n);
    const double nn = dot3(n, n), den = dot3(n, d);
    if (!(nn > 0) || !(std::fabs(den) > 0)) return;
    sub3(a, p, ap);
    const double t = dot3(n, ap) / den;
    double x[3], ax[3], w[3];
    for (int k = 0; k < 3; ++k) x[k] = p[k] + t * d[k];
    sub3(x, a, ax);
    cross3(ax, e2, w);
    double ru = dot3(w, n) / nn;
    cross3(e1, ax, w);
    double rv = dot3(w, n) / nn;
    if (!std::isfinite(ru) || !std::isfinite(rv)) return;
    const double tol = 1e-4;  // Embree's float test near an edge: clamp small excursions only
    if (ru < -tol || rv < -tol || ru + rv > 1 + tol) return;
    ru = std::max(0.0, ru), rv = std::max(0.0, rv);
    const double s = ru + rv;
    if (s > 1) ru /= s, rv /= s;
    u = ru, v = rv;
  }

  void shoot_range(const float* points, const float* directions, std::size_t begin, std::size_t end,
                   float max_distance, SampleHit* out) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[kPacket];
    bool shot[kPacket];
    double p[kPacket][3], dir[kPacket][3];
    float t_plus[kPacket], u_plus[kPacket], v_plus[kPacket];
    std::uint32_t f_plus[kPacket];
    double q_last[3];
    bool have_last = false;
    const bool shooting = max_distance > 0 && faces > 0;
    const double eps = 1e-5 * diagonal;  // see the ray origins below

    for (std::size_t base = begin; base < end; base += kPacket) {
      const int n = static_cast<int>(std::min<std::size_t>(kPacket, end - base));
      bool any = false;
      for (int i = 0; i < kPacket; ++i) {
        valid[i] = 0, shot[i] = false, f_plus[i] = kNoFace;
        if (i >= n || !shooting) continue;
        const float* pa = points + 3 * (base + i);
        const float* na = directions + 3 * (base + i);
        if (!finite3(pa) || !finite3(na)) continue;
        const double len = std::sqrt(double(na[0]) * na[0] + double(na[1]) * na[1] + double(na[2]) * na[2]);
        if (!(len > 0) || !std::isfinite(len)) continue;  // zero direction: closest point, fallback
        relative(pa, p[i]);
        for (int k = 0; k < 3; ++k) dir[i][k] = na[k] / len;
        valid[i] = -1, shot[i] = true, any = true;
        // The line, not two half-lines from p: a ray that starts exactly on the surface can miss
        // the face it starts on (and then report the far wall of a concave crease), so the +n
        // ray starts eps behind p and the -n ray eps beyond it; t is measured from p.
        rh.ray.org_x[i] = static_cast<float>(p[i][0] - eps * dir[i][0]);
        rh.ray.org_y[i] = static_cast<float>(p[i][1] - eps * dir[i][1]);
        rh.ray.org_z[i] = static_cast<float>(p[i][2] - eps * dir[i][2]);
        rh.ray.dir_x[i] = static_cast<float>(dir[i][0]);
        rh.ray.dir_y[i] = static_cast<float>(dir[i][1]);
        rh.ray.dir_z[i] = static_cast<float>(dir[i][2]);
        rh.ray.tnear[i] = 0;
        rh.ray.tfar[i] = max_distance + eps;
        rh.ray.time[i] = 0;
        rh.ray.mask[i] = 0xffffffffu;
        rh.ray.id[i] = static_cast<unsigned>(i);
        rh.ray.flags[i] = 0;
        rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      }
      if (any) {
        rtcIntersect16(valid, scene, &context, &rh);
        // The ray along -n, no farther than the hit along +n.
        for (int i = 0; i < n; ++i) {
          if (!shot[i]) continue;
          t_plus[i] = max_distance;
          if (rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID) {
            f_plus[i] = rh.hit.primID[i], t_plus[i] = std::fabs(rh.ray.tfar[i] - eps);
            u_plus[i] = rh.hit.u[i], v_plus[i] = rh.hit.v[i];
          }
          if (!(t_plus[i] > 0)) {  // on the surface: nothing can be nearer
            valid[i] = 0;
            continue;
          }
          rh.ray.org_x[i] = static_cast<float>(p[i][0] + eps * dir[i][0]);
          rh.ray.org_y[i] = static_cast<float>(p[i][1] + eps * dir[i][1]);
          rh.ray.org_z[i] = static_cast<float>(p[i][2] + eps * dir[i][2]);
          rh.ray.dir_x[i] = -rh.ray.dir_x[i];
          rh.ray.dir_y[i] = -rh.ray.dir_y[i];
          rh.ray.dir_z[i] = -rh.ray.dir_z[i];
          rh.ray.tnear[i] = 0;
          rh.ray.tfar[i] = t_plus[i] + eps;
          rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene, &context, &rh);
      }
      for (int i = 0; i < n; ++i) {
        const std::size_t q = base + i;
        std::uint32_t f = kNoFace;
        double u = 0, v = 0, sign = 1;
        if (valid[i] && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID && std::fabs(rh.ray.tfar[i] - eps) < t_plus[i]) {
          f = rh.hit.primID[i], u = rh.hit.u[i], v = rh.hit.v[i], sign = -1;
        } else if (f_plus[i] != kNoFace) {
          f = f_plus[i], u = u_plus[i], v = v_plus[i];
        }
        if (f == kNoFace) {
          closest_into(points + 3 * q, 1, q_last, have_last, out[q]);
          continue;
        }
        const double d[3] = {sign * dir[i][0], sign * dir[i][1], sign * dir[i][2]};
        refine(p[i], d, f, u, v);
        write(p[i], f, u, v, 0, out[q]);
        surface_point(f, u, v, q_last);
        have_last = true;
      }
    }
  }
};

OriginalSampler::OriginalSampler(const RawMesh& original) : scene_(new Scene) {
  Scene& s = *scene_;
  const std::size_t nv = original.vertex_count(), nf = original.face_count();

  // Bounding box of the finite vertices.
  double lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
  for (std::size_t i = 0; i < nv; ++i) {
    const double* x = &original.positions[3 * i];
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) continue;
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
  }
  if (lo[0] <= hi[0]) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      s.centre[k] = 0.5 * (lo[k] + hi[k]);
      d2 += (hi[k] - lo[k]) * (hi[k] - lo[k]);
    }
    s.diagonal = std::sqrt(d2);
  }
  s.slack = 1e-6 * s.diagonal + 1e-30;

  s.positions.resize(3 * nv);
  for (std::size_t i = 0; i < 3 * nv; ++i) s.positions[i] = original.positions[i] - s.centre[i % 3];
  s.triangles.assign(original.triangles.begin(), original.triangles.end());
  s.usable.assign(nf, 0);
  for (std::size_t f = 0; f < nf; ++f) {
    std::uint32_t* t = &s.triangles[3 * f];
    if (t[0] >= nv || t[1] >= nv || t[2] >= nv) {
      t[0] = t[1] = t[2] = 0;  // a point: never hit by a ray, skipped by the point query
      continue;
    }
    bool finite = true;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) finite = finite && std::isfinite(s.positions[3 * std::size_t(t[k]) + j]);
    if (!finite) continue;
    if (s.faces == 0)
      for (int j = 0; j < 3; ++j) s.seed_point[j] = s.positions[3 * std::size_t(t[0]) + j];
    s.usable[f] = 1;
    ++s.faces;
  }

  s.device = rtcNewDevice(nullptr);
  if (!s.device) throw std::runtime_error("Embree: cannot create a device (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  s.scene = rtcNewScene(s.device);
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_HIGH);
  if (s.faces > 0) {
    RTCGeometry geom = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_HIGH);
    auto* vb = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv));
    auto* ib = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nf));
    if (!vb || !ib) {
      rtcReleaseGeometry(geom);
      throw std::runtime_error("Embree: cannot allocate the geometry buffers (error " + std::to_string(rtcGetDeviceError(s.device)) + ")");
    }
    for (std::size_t i = 0; i < 3 * nv; ++i) vb[i] = static_cast<float>(s.positions[i]);
    for (std::size_t i = 0; i < 3 * nf; ++i) ib[i] = s.triangles[i];
    rtcCommitGeometry(geom);
    rtcAttachGeometry(s.scene, geom);
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(s.scene);
  const RTCError err = rtcGetDeviceError(s.device);
  if (err != RTC_ERROR_NONE) throw std::runtime_error("Embree: building the scene failed (error " + std::to_string(err) + ")");
}

OriginalSampler::~OriginalSampler() = default;

double OriginalSampler::bounding_diagonal() const { return scene_->diagonal; }

void OriginalSampler::shoot(const float* points, const float* directions, std::size_t count, float max_distance,
                            SampleHit* out, const CancelFlag* cancel) const {
  const Scene& s = *scene_;
  ParallelOptions parallel;
  parallel.chunk = kShootChunk;
  parallel.cancel = cancel;
  parallel_chunks(count, parallel, [&](std::size_t begin, std::size_t end, unsigned) {
    s.shoot_range(points, directions, begin, end, max_distance, out);
  });
}

void OriginalSampler::closest(const float* points, std::size_t count, SampleHit* out,
                              const CancelFlag* cancel) const {
  const Scene& s = *scene_;
  ParallelOptions parallel;
  parallel.chunk = kClosestChunk;
  parallel.cancel = cancel;
  parallel_chunks(count, parallel, [&](std::size_t begin, std::size_t end, unsigned) {
    double q_last[3];
    bool have_last = false;
    for (std::size_t i = begin; i < end; ++i) s.closest_into(points + 3 * i, 0, q_last, have_last, out[i]);
  });
}

}  // namespace silclip
