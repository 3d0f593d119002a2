// silclip — one edge collapse of the progressive hull (paper §3), as the panels show it: the
// collapsed edge, its neighbourhood before (the faces the collapse removes, orange) and after
// (the faces it makes, cyan), the merged vertex and the volume the collapse added. Found by
// comparing the meshes of two neighbouring levels face by face (by their corners' positions),
// so it needs nothing of the builder's records. The Nesting panel ("one collapse, step by
// step") and the Hull panel's step-through draw it with the same calls.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/raw_mesh.h"
#include "panel.h"
#include "ui/context.h"

namespace silclip {

struct CollapseView {
  bool valid = false;
  int level = 0;
  glm::dvec3 merged{0.0};
  std::vector<glm::dvec3> edge;                 // the collapsed edge's two ends (or one)
  std::vector<glm::dvec3> before, after;        // 3 corners a face
  double volume_added = 0, original_volume = 0;
};

// The collapse that made `after` (level `level`) from `before` (the level one step towards the
// original).
CollapseView compare_levels(const RawMesh& before, const RawMesh& after, int level);

// Its figures as text lines in the current window: the edge, the merged vertex, the faces and
// planes, the volume added (or that it could not be told).
void collapse_view_text(ui::Context& ctx, const CollapseView& c);

// Its drawing over the viewport: the faces before (orange) and after (cyan), the edge (red) and
// the merged vertex (a white cross of half-size `cross`).
void collapse_view_overlay(const CollapseView& c, double cross, Overlay& o);

}  // namespace silclip
