// silclip — one edge collapse of a progressive hull, as it changes the flat face list.
//
// Collapse of edge (from, to) into the vertex `to` placed at new_position (paper §3, the ecol of
// Hoppe's progressive meshes): the faces on the edge vanish, the other faces around `from` have
// their `from` corner replaced by `to`. Applying the record forward or backward on the flat
// arrays of the original mesh costs O(valence): this is what lets the application's slider step
// through the nested sequence one level at a time.
#pragma once
#include <cstdint>
#include <vector>

namespace silclip {

struct CollapseRecord {
  std::uint32_t from = 0, to = 0;         // vertex indices of the original mesh
  double old_position[3] = {0, 0, 0};     // of `to`, before
  double new_position[3] = {0, 0, 0};     // of `to`, after
  std::uint32_t removed[2] = {UINT32_MAX, UINT32_MAX};  // faces on the edge (UINT32_MAX: none)
  std::uint32_t changed_begin = 0, changed_end = 0;     // range in the owner's changed-face list
  double volume_increase = 0;             // |ΔV| of this collapse (the queue's priority)
};

}  // namespace silclip
