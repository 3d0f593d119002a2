// silclip — the payloads of the preprocessing cache (io/preprocess_cache.h) as bytes, and back.
//
// Each encoder writes a struct's fields in a fixed order, in the machine's own byte order (an
// entry is read back on the machine that wrote it; another layout is another format version):
// numbers as they are in memory, every array as a 64-bit element count followed by its
// elements. The decoders take the bytes as hostile, whatever checked them before: every count is
// compared with the bytes that are left before anything is allocated from it, every array's size
// with the sizes it must agree with, every index with the range it indexes (faces, vertices,
// forest lanes, stream records), every enum with its values, and nothing is left over at the
// end. A failure is an InputError with one line, "cache entry: <what> (<where>)"; no decoder
// reads outside its bytes or returns a structure that a later traversal could read outside of.
//
// The payloads: a loaded mesh (RawMesh with its MeshReport), a progressive hull (the
// ProgressiveHull::save format and both directions' build statistics), the original's forest as
// the renderer needs it (SilhouetteMesh without the centroids, FlatForest, FrustumBounds), a
// silhouette ladder, and a bake (BakeResult with its AtlasLayout).
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "core/huge_pages.h"

#include "bake/bake_maps.h"
#include "hull/progressive_hull.h"
#include "mesh/load_mesh.h"
#include "silhouette/flat_forest.h"
#include "silhouette/frustum_culling.h"
#include "silhouette/silhouette_levels.h"
#include "silhouette/silhouette_mesh.h"

namespace silclip {

// Appends fields to a byte string.
class ByteWriter {
 public:
  template <class T>
  void pod(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void u64(std::uint64_t v) { pod(v); }
  void f64(double v) { pod(v); }
  void str(std::string_view s) {
    u64(s.size());
    out_.append(s.data(), s.size());
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    u64(v.size());
    out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void raw(std::string_view s) { out_.append(s.data(), s.size()); }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

// Reads fields back, checking each against the bytes left; throws InputError("cache entry: …").
class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : s_(bytes) {}
  template <class T>
  T pod(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, s_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::uint64_t u64(const char* what) { return pod<std::uint64_t>(what); }
  double f64(const char* what) { return pod<double>(what); }
  std::size_t size(const char* what) { return static_cast<std::size_t>(u64(what)); }
  std::string str(const char* what);
  template <class T>
  std::vector<T> vec(const char* what) {
    const std::uint64_t n = u64(what);
    if (n > (s_.size() - at_) / sizeof(T)) fail(what, "count beyond the entry's end");
    std::vector<T> v;
    resize_on_huge_pages(v, static_cast<std::size_t>(n));  // a large array: one fault per 2 MiB
    if (n) std::memcpy(v.data(), s_.data() + at_, static_cast<std::size_t>(n) * sizeof(T));
    at_ += static_cast<std::size_t>(n) * sizeof(T);
    return v;
  }
  std::string_view rest() const { return s_.substr(at_); }
  void skip(std::size_t n, const char* what) {
    need(n, what);
    at_ += n;
  }
  void expect_end(const char* what) const;
  [[noreturn]] static void fail(const char* what, const char* why);

 private:
  void need(std::size_t n, const char* what) const {
    if (n > s_.size() - at_) fail(what, "truncated");
  }
  std::string_view s_;
  std::size_t at_ = 0;
};

std::string encode_loaded_mesh(const LoadedMesh& mesh);
LoadedMesh decode_loaded_mesh(std::string_view bytes);

std::string encode_progressive_hull(const ProgressiveHull& hull);
ProgressiveHull decode_progressive_hull(std::string_view bytes);

struct ForestParts;  // io/cached_preprocessing.h
std::string encode_forest_parts(const ForestParts& parts);
ForestParts decode_forest_parts(std::string_view bytes);

std::string encode_silhouette_ladder(const SilhouetteLadder& ladder);
SilhouetteLadder decode_silhouette_ladder(std::string_view bytes);

std::string encode_bake_result(const BakeResult& bake);
BakeResult decode_bake_result(std::string_view bytes);

// The pieces, for the payloads above and the tests. Each decoder checks its own structure
// (a SilhouetteMesh's edges against its faces and vertex_count, a FlatForest's records and lanes
// and its edge vertices against vertex_count, a FrustumBounds against the forest it bounds).
void encode_raw_mesh(ByteWriter& w, const RawMesh& mesh);
RawMesh decode_raw_mesh(ByteReader& r);
void encode_silhouette_mesh(ByteWriter& w, const SilhouetteMesh& mesh);
SilhouetteMesh decode_silhouette_mesh(ByteReader& r);
void encode_flat_forest(ByteWriter& w, const FlatForest& forest);
FlatForest decode_flat_forest(ByteReader& r, std::size_t vertex_count);
void encode_frustum_bounds(ByteWriter& w, const FrustumBounds& bounds);
FrustumBounds decode_frustum_bounds(ByteReader& r, const FlatForest& forest);

}  // namespace silclip
