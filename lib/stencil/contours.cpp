// silclip — build_contours (paper §6): hash on the source vertex, walk, cut off cycles.
#include "stencil/contours.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace silclip {

namespace {

// Open addressing table from a source vertex to its run of outgoing edges in the sorted array.
struct SourceSlot {
  std::uint32_t vertex;
  std::uint32_t next_edge;  // first unused outgoing edge (index into the sorted edges)
  std::uint32_t end_edge;   // one past its last outgoing edge
  std::int32_t path_pos;    // position on the current walk's path, -1 when not on it
};

inline std::uint32_t hash_vertex(std::uint32_t v) {
  std::uint32_t h = v * 0x9e3779b1u;  // Fibonacci hashing; the table size is a power of two
  return h ^ (h >> 16);
}

}  // namespace

Contours build_contours(const std::uint64_t* directed_edges, std::size_t count) {
  Contours out;
  if (count == 0) return out;
  if (count > 0x7fffffffu) throw std::invalid_argument("build_contours: more than 2^31 edges");

  // Sort by (source, target): the outgoing edges of a vertex form one run, smallest target first.
  std::vector<std::uint64_t> edges(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint64_t e = directed_edges[i];
    edges[i] = (e << 32) | (e >> 32);  // source in the high half
  }
  std::sort(edges.begin(), edges.end());
  auto source = [&](std::size_t i) { return static_cast<std::uint32_t>(edges[i] >> 32); };
  auto target = [&](std::size_t i) { return static_cast<std::uint32_t>(edges[i]); };

  std::size_t sources = 0;
  for (std::size_t i = 0; i < count; ++i) sources += (i == 0 || source(i) != source(i - 1));
  std::size_t cap = 16;
  while (cap < 2 * sources) cap *= 2;
  const std::uint32_t mask = static_cast<std::uint32_t>(cap - 1);
  std::vector<SourceSlot> table(cap, SourceSlot{0, 0, 0, -1});
  std::vector<std::uint8_t> used_slot(cap, 0);  // every uint32 is a valid vertex id: no sentinel
  auto find = [&](std::uint32_t v) -> SourceSlot* {
    for (std::uint32_t s = hash_vertex(v) & mask;; s = (s + 1) & mask) {
      if (!used_slot[s]) return nullptr;
      if (table[s].vertex == v) return &table[s];
    }
  };
  for (std::size_t i = 0; i < count;) {
    std::size_t j = i + 1;
    while (j < count && source(j) == source(i)) ++j;
    const std::uint32_t v = source(i);
    std::uint32_t s = hash_vertex(v) & mask;
    while (used_slot[s]) s = (s + 1) & mask;
    used_slot[s] = 1;
    table[s] = SourceSlot{v, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), -1};
    i = j;
  }

  out.vertices.reserve(count);
  std::vector<std::uint32_t> path;        // vertices of the current walk, not yet in a loop
  std::vector<SourceSlot*> path_slots;    // their table slots
  path.reserve(64);
  path_slots.reserve(64);
  std::size_t used = 0;
  std::size_t scan = 0;  // sorted edges before `scan` whose source run is exhausted

  auto unbalanced = [](std::uint32_t v) {
    return std::invalid_argument("build_contours: vertex " + std::to_string(v) +
                                 " has more incoming than outgoing edges; the directed edges do not "
                                 "close into loops (pass every silhouette edge of a closed mesh)");
  };

  while (used < count) {
    // Start the next walk at the smallest unused edge.
    SourceSlot* cur = nullptr;
    while (true) {
      cur = find(source(scan));
      if (cur->next_edge < cur->end_edge) break;
      scan = cur->end_edge;
    }
    path.clear();
    path_slots.clear();
    cur->path_pos = 0;
    path.push_back(cur->vertex);
    path_slots.push_back(cur);
    while (!path.empty()) {
      // cur == path_slots.back(): leave it by its smallest unused outgoing edge.
      if (cur->next_edge == cur->end_edge) throw unbalanced(cur->vertex);
      const std::uint32_t w = target(cur->next_edge++);
      ++used;
      SourceSlot* next = find(w);
      if (!next) throw unbalanced(w);  // w has no outgoing edge at all
      if (next->path_pos >= 0) {
        // Back on the path: the cycle path[pos ..] is a loop of its own.
        const std::size_t pos = static_cast<std::size_t>(next->path_pos);
        out.vertices.insert(out.vertices.end(), path.begin() + pos, path.end());
        out.loop_start.push_back(static_cast<std::uint32_t>(out.vertices.size()));
        for (std::size_t k = pos + 1; k < path_slots.size(); ++k) path_slots[k]->path_pos = -1;
        path.resize(pos + 1);
        path_slots.resize(pos + 1);
        // The walk goes on from `next`, unless the cycle closed the whole path with nothing left
        // to leave it by (the normal end of a walk).
        if (pos == 0 && next->next_edge == next->end_edge) {
          next->path_pos = -1;
          path.clear();
          path_slots.clear();
        }
        cur = next;
      } else {
        next->path_pos = static_cast<std::int32_t>(path.size());
        path.push_back(w);
        path_slots.push_back(next);
        cur = next;
      }
    }
  }
  return out;
}

}  // namespace silclip
