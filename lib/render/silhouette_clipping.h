// silclip — one frame of silhouette clipping (paper §5–6), end to end: extract the silhouette
// with the forest, join it into contours, split long loops, build the fans, accumulate the
// winding numbers in the stencil, draw the coarse hull where they are non-zero, and
// optionally antialias the silhouette through the alpha buffer. Also the reference modes
// (original, coarse) and the teaching views (stencil, contours) on the same camera.
//
// Where the technique does not hold — the eye inside the convex hull of the original, where a
// contour can wrap the eye and the fans lose their meaning — the frame draws the original and
// says so (fallback). An eye outside the bounding sphere is outside; otherwise the test is
// Gilbert's algorithm on the original's vertices relative to the eye (the eye is outside iff the
// nearest point of their hull to it is not the eye itself).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "bake/bake_maps.h"
#include "mesh/raw_mesh.h"
#include "render/mesh_buffers.h"
#include "render/original_pass.h"
#include "render/silhouette_lines_pass.h"
#include "render/stencil_pass.h"
#include "silhouette/flat_forest.h"
#include "silhouette/forest_builder.h"
#include "silhouette/silhouette_mesh.h"

namespace silclip {

enum class RenderMode { Original, Coarse, Clipped, ClippedAA, Stencil, Contours };
// "original", "coarse", "clipped", "clipped-aa", "stencil", "contours"; parse returns false on
// an unknown name.
const char* render_mode_name(RenderMode m);
bool parse_render_mode(const std::string& name, RenderMode* m);

struct RenderCamera {
  glm::dvec3 eye{0, 0, 3}, target{0.0};
  double fov_y_deg = 40.0;
  int width = 1024, height = 1024;
};

struct FrameStats {
  bool fallback = false;             // eye inside the original's convex hull: original drawn
  std::size_t silhouette_edges = 0, contours = 0, loops = 0, fan_triangles = 0;
  double cpu_extract_ms = 0, cpu_contours_ms = 0, cpu_fans_ms = 0, cpu_hull_test_ms = 0;
  // GPU time per pass (GL_TIME_ELAPSED), ms; 0 for passes the mode does not draw.
  double gpu_original_ms = 0, gpu_stencil_ms = 0, gpu_coarse_ms = 0, gpu_antialias_ms = 0;
};

// Everything built once per model; the GL objects need the context current.
struct SilhouetteClippingScene {
  const RawMesh* original = nullptr;
  const RawMesh* coarse = nullptr;
  SilhouetteMesh silhouette_mesh;
  FlatForest forest;
  MeshBuffers original_buffers, coarse_buffers;
  GLuint coarse_normal_map = 0;  // the bake's normal map, when one was given (paper §4)
  OriginalPass shading;
  StencilPass stencil;
  SilhouetteLinesPass lines;
  std::size_t max_loop_length = 64;  // loop decomposition (0: none)
  double view_radius = 1.0;          // about the original's centre, holding original and coarse: the depth range
  // The antialiasing pass's copy of "stencil non-zero" (R8 texture, an FBO sharing the target's
  // depth-stencil renderbuffer), made on first use for the target's size.
  GLuint mask_fbo = 0, mask_texture = 0;
  GLint mask_depth_stencil = 0;
  int mask_width = 0, mask_height = 0;
  std::vector<std::uint64_t> edge_buffer;
};

// The CPU half of a scene, built on any thread (the application builds it while the window
// stays responsive): the original's face planes and its flattened anchored-cone forest.
struct SceneForest {
  SilhouetteMesh silhouette_mesh;
  FlatForest forest;
};
// options: the build's (its cost ratio; cancel throws Cancelled, from the cone computation too).
SceneForest build_scene_forest(const RawMesh& original, const ForestBuildOptions& options = {});

// Builds the forest (CPU) and the GL objects. original and coarse must outlive the scene. With
// `bake` (bake_maps of the same original and coarse), the coarse hull is drawn with its normal
// map: its corners carry the atlas's uvs and the shading reads the original's normals.
void create_scene(SilhouetteClippingScene& scene, const RawMesh& original, const RawMesh& coarse,
                  const BakeResult* bake = nullptr);
// The same with the forest built beforehand (build_scene_forest of `original`).
void create_scene(SilhouetteClippingScene& scene, const RawMesh& original, SceneForest forest, const RawMesh& coarse,
                  const BakeResult* bake = nullptr);
// Replaces the coarse hull (another level of the sequence, another bake); GL context current.
void set_scene_coarse(SilhouetteClippingScene& scene, const RawMesh& coarse, const BakeResult* bake = nullptr);
void destroy_scene(SilhouetteClippingScene& scene);

// Draws one frame into the bound framebuffer of camera.width x camera.height (cleared to
// transparent: alpha is coverage). Stencil mode leaves the winding numbers in the stencil for
// the caller to read (and colours nothing); Contours draws each contour loop in its own colour.
FrameStats render_frame(SilhouetteClippingScene& scene, RenderMode mode, const RenderCamera& camera);
// Copies "stencil non-zero" of the bound framebuffer (width x height) into scene.mask_texture,
// the antialiasing pass's mask; false when that stencil cannot be shared (the default framebuffer).
bool make_stencil_mask(SilhouetteClippingScene& scene, int width, int height);

// Several runs of one frame as one: the last run's counts and flags, the median of each time
// (render --frames K and bench: the first runs pay for uploads and shader compiles).
FrameStats median_frame_stats(const std::vector<FrameStats>& runs);

// The three eyes the benchmarks (silclip bench, scripts/render_table.py) and the GL tests draw
// from: 3 bounding radii (the random views' distance) from the bounding-box centre, in the fixed
// directions (0.3, 0.5, 1), (−1, 0.2, −0.4), (0.1, −1, 0.3), looking at the centre.
std::vector<RenderCamera> three_fixed_eyes(const RawMesh& mesh, int width, int height);

// The camera's matrices for positions relative to `origin`.
glm::mat4 camera_model_view(const RenderCamera& c, const glm::dvec3& origin);
glm::mat4 camera_projection(const RenderCamera& c, const glm::dvec3& scene_centre, double scene_radius);

}  // namespace silclip
