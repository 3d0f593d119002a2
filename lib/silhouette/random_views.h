// silclip — the random views every statistic uses (docs/benchmarks.md, "Random views"): the eye
// uniform on the sphere of radius 3R about the bounding-sphere centre c, looking at c.
//
// The redraw rule for an eye inside the model's convex hull never fires at 3R: the bounding
// sphere (centre c, radius R, holding every vertex) contains the convex hull. The generator is
// std::mt19937_64 with the mapping to the sphere written here (z = 1 − 2u, φ = 2πv from the top
// 53 bits), so a seed gives the same views on every platform.
#pragma once
#include <cstdint>
#include <vector>

namespace silclip {

// 3 doubles per view: absolute eye positions.
std::vector<double> random_view_eyes(const double centre[3], double radius, std::size_t count, std::uint64_t seed,
                                     double distance_in_radii = 3.0);

// The coherent alternative, for measuring what interactive use sees: `count` eyes one
// after the other on one great circle of the same sphere, a whole turn in equal steps (360° /
// count apart), about an axis drawn from `seed` as random_view_eyes draws an eye. Not the
// statistics' distribution: `silclip silhouette --orbit` reports it beside the random one.
std::vector<double> orbit_view_eyes(const double centre[3], double radius, std::size_t count, std::uint64_t seed,
                                    double distance_in_radii = 3.0);

}  // namespace silclip
