// silclip — built-in procedural models: the paper's test shapes, made rather than shipped.
//
// Sander et al., "Silhouette Clipping" (SIGGRAPH 2000) measure their method on, among others, a
// knotted tube ("knot", 185,856 faces) and a smooth three-holed torus ("holes3", 188,416 faces).
// Third-party meshes are never committed, so these two (and a sphere for quick checks) are
// generated here. Every result is a closed, consistently oriented (counter-clockwise seen from
// outside, positive volume), edge- and vertex-manifold triangle mesh without self-intersections,
// zero-area faces or duplicated vertices; nothing else of RawMesh (colours, uvs) is filled in.
#pragma once
#include <string>

#include "mesh/raw_mesh.h"

namespace silclip {

// True when `name` asks for a built-in model ("builtin:" prefix), whether or not it is a valid one.
bool is_builtin_model(const std::string& name);

// The model a MODEL argument names:
//   builtin:knot[?along=A&around=B]   make_torus_knot(A, B): A in 16..16384, B in 3..1024,
//                                     2·A·B ≤ 2^24 faces
//   builtin:holes3[?level=L]          make_holes3(L), L in 0..6 (6: 753,664 faces)
//   builtin:sphere[?level=N]          make_icosphere(N), N in 0..8 (8: 1,310,720 faces)
// Parameters are optional, each at most once, in any order, joined by '&'; values are decimal
// integers without sign or leading zero, so a model has one spelling per parameter set. So a
// million-face model needs no file (builtin:holes3?level=6, builtin:knot?along=4096&around=128).
// Anything else (unknown name, key or value, a value out of range) throws InputError whose one
// line lists the valid names.
RawMesh make_builtin_model(const std::string& name);

// A round tube about the (2,3) torus knot (the trefoil that winds twice about the z axis and three
// times through the torus hole): `along` rings of `around` vertices, ring i centred on the knot at
// arc length i/along of its length, each ring perpendicular to the knot; each quad between rings
// is split along its shorter diagonal. Vertex i*around + j is vertex j of ring i, so ring i's
// centre is the mean of its vertices. Faces: 2*along*around (the default is the paper's 185,856),
// vertices: along*around, genus 1. The ring frames come from a rotation-minimising frame (double
// reflection, Wang et al., "Computation of rotation minimizing frames", ACM TOG 2008) whose
// holonomy (the angle by which it fails to close) is spread evenly over the rings, so the tube has
// no seam and no needless twist. The tube radius is about 2/3 of the knot's thickness (the largest
// radius at which the tube is embedded), so the surface is far from touching itself. Centred on
// the origin, inside the unit ball. Throws InputError unless along >= 16 and around >= 3.
RawMesh make_torus_knot(int along = 1452, int around = 64);

// A smooth closed genus-3 surface: `levels` Catmull-Clark steps (Catmull & Clark, CAD 1978;
// OpenMesh's uniform subdivider) of the boundary of a voxel plate, a 10 x 3 grid of cells one
// cell thick with three one-cell holes in the middle row. The plate's boundary is 92 quads, so
// the result has 92*4^levels quads, each split along its shorter diagonal: 2*92*4^levels faces
// (188,416 at the default 5, as the paper's Holes3) and 92*4^levels - 4 vertices. Column widths
// are uneven (see the .cpp) so that the three holes are evenly spaced and the surface looks
// symmetric. Centred on the origin, about 2 long in x. Throws InputError unless levels in 0..6.
RawMesh make_holes3(int levels = 5);

// The icosahedron subdivided `level` times (each triangle into four, the new vertices, shared
// between the two faces of their edge, pushed out onto the unit sphere): 20*4^level faces,
// 10*4^level + 2 vertices, all at distance 1 from the origin. Throws InputError unless level in
// 0..8.
RawMesh make_icosphere(int level = 4);

}  // namespace silclip
