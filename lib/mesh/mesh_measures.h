// silclip — measures of a triangle soup: bounding box, bounding sphere, signed volume, area.
#pragma once
#include <array>

#include "mesh/raw_mesh.h"

namespace silclip {

struct BoundingBox {
  std::array<double, 3> min{{0, 0, 0}}, max{{0, 0, 0}};
  std::array<double, 3> centre() const {
    return {{0.5 * (min[0] + max[0]), 0.5 * (min[1] + max[1]), 0.5 * (min[2] + max[2])}};
  }
  double diagonal() const;
};

BoundingBox bounding_box(const RawMesh& mesh);

// Σ det(a−o, b−o, c−o)/6 over the faces, with o the bounding-box centre so that a mesh far
// from the origin loses no precision. Positive for a closed mesh oriented outward.
double signed_volume(const RawMesh& mesh);

double surface_area(const RawMesh& mesh);

// Reverses every face (and its corner attributes): turns an inside-out mesh right side out.
void flip_orientation(RawMesh& mesh);

}  // namespace silclip
