// silclip — the honest baseline: every face classified once per view, then every edge from
// two bytes. Planes four faces to a 64-byte block (a[4], b[4], c[4], d[4]: one SIMD operation
// per coefficient, one stream, so no two arrays can alias in the cache however the allocator
// places them), the same expression as face_front() (silhouette_mesh.h) lane by lane, so the
// result is the forest's bit for bit.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "silhouette/silhouette_mesh.h"

namespace silclip {

class BruteForceSilhouette {
 public:
  explicit BruteForceSilhouette(const SilhouetteMesh& mesh);
  // As extract_silhouette (flat_forest.h); out has room for every edge.
  std::size_t extract(const float eye[3], std::uint64_t* out, ExtractionStats* stats = nullptr);
  // The paper's baseline, for comparison only: each edge tests its two faces' planes itself
  // (every face three times per view), no face pass. Same result. Its per-edge planes are
  // built on the first call, so a caller that never asks pays nothing.
  std::size_t extract_per_edge(const float eye[3], std::uint64_t* out);
  std::size_t edge_count() const { return forward_.size(); }

 private:
  struct alignas(64) PlaneBlock {
    float a[4], b[4], c[4], d[4];
  };
  std::vector<PlaneBlock> blocks_;  // faces 4i … 4i+3; unused lanes (0, 0, 0, 0)
  std::vector<std::uint8_t> front_;
  std::vector<std::uint32_t> edge_faces_;  // face_left, face_right per edge, interleaved
  std::vector<float> edge_planes_;         // per edge: left plane, right plane (extract_per_edge)
  std::vector<std::uint64_t> forward_, backward_;  // the packed edge each way
};

}  // namespace silclip
