// Item identifiers: FNV-1a hashes of labels, chained on a seed (the top of the context's ID
// stack), so the same label in two windows or under two push_id scopes gives two ids.
//
// Label conventions (Dear ImGui's):
//   "Save"         hashes "Save", shows "Save"
//   "Save##left"   hashes the whole "Save##left", shows "Save" (same text, distinct items)
//   "Title###win"  hashes only "win", shows "Title" (the shown text may change frame to frame
//                  while the id stays)
#pragma once

#include <cstddef>
#include <string_view>

#include "ui/types.h"

namespace ui {

// FNV-1a's 32-bit offset basis: the seed at the bottom of every ID stack.
constexpr Id kIdRootSeed = 2166136261u;

// 32-bit FNV-1a of `size` bytes, starting from `seed` instead of the offset basis.
// Never returns 0 (0 is "no item"): a hash of 0 is mapped to 1.
Id hash_bytes(const void* data, std::size_t size, Id seed);

// The id of `label` under `seed`, following the "##" / "###" conventions above.
Id hash_label(std::string_view label, Id seed);

// The id of an integer under `seed` (push_id(int), list rows).
Id hash_int(int value, Id seed);

// The part of `label` that is shown: everything before the first "##".
std::string_view label_display_text(std::string_view label);

}  // namespace ui
