// silclip — per view, the projected error of each silhouette level and the levels to draw
// (view-adaptive silhouette clipping, Sander et al. 2000, §8; the ladder:
// silhouette/silhouette_levels.h).
//
// The error of level k in pixels is projected_length_px of its deviation, with reach
// radius + deviation (the level lies within that distance of the centre): a bound on how far
// the level's silhouette can be drawn from the original's, anywhere on screen. The silhouette
// level is the coarsest within τ (tau_px), the hull level the coarsest within τ_interior, never
// finer than the silhouette level: the hull's own outline is clipped away, only its interior
// shading (the maps baked onto it) shows its error. Hysteresis keeps a choice while it stays
// within its τ, so a dolly across a threshold does not make the levels flicker.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace silclip {

struct ViewForLevels {
  double eye[3] = {0, 0, 3};
  double fov_y_deg = 40;
  int width = 1024, height = 1024;   // pixels
};

// The largest length in pixels that a segment of `length`, lying anywhere within distance
// `reach` of `centre` and on screen, can have in this perspective view: with f the focal length
// in pixels ((height/2)/tan(fov_y/2)), D = |eye − centre| − reach the nearest distance and φ the
// half-diagonal angle of the view (tan²φ = tan²(fov_y/2)(1 + (width/height)²)), the bound is
// f · length / (D · cos²φ)  (the Jacobian of the projection at distance D, off axis up to φ).
// +infinity when D ≤ 0. Any view direction: only the eye, the field of view and the size count.
double projected_length_px(const ViewForLevels& view, const double centre[3], double reach, double length);

struct LevelChoice {
  std::size_t silhouette = 0;   // ladder level drawn as the silhouette mesh
  std::size_t hull = 0;         // ladder level drawn as the coarse hull; never finer (smaller index) than silhouette
  double silhouette_error_px = 0, hull_error_px = 0;  // projected_length_px of their deviations
  bool near = false;            // the eye within reach of the model: the original, whatever τ
};

class LevelChooser {
 public:
  // Throws InputError (core/input_error.h) with one line naming the value unless
  // 0 < tau_px ≤ 100, tau_px ≤ tau_interior_px ≤ 1000 (all finite) and 0 ≤ hysteresis < 1.
  explicit LevelChooser(double tau_px = 0.5, double tau_interior_px = 4.0, double hysteresis = 0.2);
  // deviations[k] of ladder level k (k = 0 the original, 0). reach of level k = radius + deviations[k].
  // silhouette: the coarsest k whose projected deviation ≤ τ; hull: the coarsest k ≥ silhouette
  // whose projected deviation ≤ τ_interior (capped at max_hull, the coarsest level the caller can
  // draw as a hull; SIZE_MAX: any). Hysteresis: the previous choice is kept while its error ≤ τ
  // (resp. τ_interior); a coarser level replaces it only when its error ≤ (1 − hysteresis)·τ; a
  // finer one is taken as soon as the previous one exceeds τ. τ → 0 (tau tiny) gives level 0.
  // Both levels are at most max_hull (the silhouette is never coarser than the hull). near:
  // the eye within the original's reach (|eye − centre| ≤ radius): both levels 0, errors 0.
  // An empty `deviations` gives level 0 (the original alone); a non-finite or negative
  // deviation makes that level never chosen (its error +infinity).
  LevelChoice choose(const ViewForLevels& view, const double centre[3], double radius,
                     const std::vector<double>& deviations, std::size_t max_hull = SIZE_MAX);
  void reset();   // forget the previous choice (a new model, a jump)
  double tau_px() const { return tau_; }
  double tau_interior_px() const { return tau_interior_; }
  double hysteresis() const { return hysteresis_; }

 private:
  double tau_, tau_interior_, hysteresis_;
  bool has_previous_ = false;
  std::size_t previous_silhouette_ = 0, previous_hull_ = 0;
};

}  // namespace silclip
