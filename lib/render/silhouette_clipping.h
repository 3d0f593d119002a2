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
#include "silhouette/silhouette_levels.h"
#include "silhouette/silhouette_mesh.h"

namespace silclip {

enum class RenderMode { Original, Coarse, Clipped, ClippedAA, Stencil, Contours };
// "original", "coarse", "clipped", "clipped-aa", "stencil", "contours"; parse returns false on
// an unknown name.
const char* render_mode_name(RenderMode m);
bool parse_render_mode(const std::string& name, RenderMode* m);

struct RenderCamera {
  glm::dvec3 eye{0, 0, 3}, target{0.0};
  // The picture's up (towards the top edge, made orthogonal to the view): +Y unless a
  // free-orbit camera rolled it; +Z where the view runs along it.
  glm::dvec3 up{0, 1, 0};
  double fov_y_deg = 40.0;
  int width = 1024, height = 1024;
};

struct FrameStats {
  bool fallback = false;             // eye inside the original's convex hull: original drawn
  bool original_only = false;        // the scene has no forest and hull yet: the original drawn
  // A SilhouetteSource was given but the eye is inside the convex hull of its mesh (which is
  // larger than the original's): the original's forest was used for this frame.
  bool adaptive_fallback = false;
  std::size_t silhouette_edges = 0, contours = 0, loops = 0, fan_triangles = 0;
  // The extraction's work: edges whose two planes were evaluated, forest nodes visited.
  std::size_t tested_edges = 0, tested_nodes = 0;
  // Faces of the mesh whose silhouette was extracted (0 when none was: original, coarse,
  // fallback) and of the coarse hull drawn (0 when none was).
  std::size_t silhouette_faces = 0, hull_faces = 0;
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
  GLuint coarse_color_map = 0;   // the bake's colour map, when it has one
  GLuint original_color_map = 0; // the original's own texture, when it was given one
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

// The original's texture for create_original_scene: RGBA8, rows top first (as read_image_rgba8
// gives them), read at the original's corner texture coordinates (t = 0 the image's bottom row).
struct SceneTexture {
  const std::uint8_t* rgba = nullptr;
  int width = 0, height = 0;
  bool empty() const { return rgba == nullptr || width <= 0 || height <= 0; }
};

// The first half of a scene, made as soon as the original is loaded (the application draws it
// while the forest and the hulls are built): the original's buffers — one vertex per corner
// with its texture coordinates when `texture` is given and the original has them — the texture,
// the shading pass, and the bounding sphere the camera and the depth range use. render_frame on
// such a scene draws the original whatever the mode (FrameStats::original_only). create_scene
// later completes it, keeping what was uploaded. `original` must outlive the call only; GL
// context current.
void create_original_scene(SilhouetteClippingScene& scene, const RawMesh& original, SceneTexture texture = {});
// True once create_original_scene or create_scene has uploaded the original.
inline bool scene_has_original(const SilhouetteClippingScene& s) { return s.original_buffers.vao != 0; }
// True once create_scene has made the forest and the coarse hull: every mode can be drawn.
inline bool scene_is_complete(const SilhouetteClippingScene& s) { return s.original != nullptr && s.coarse != nullptr; }

// Builds the forest (CPU) and the GL objects. original and coarse must outlive the scene. With
// `bake` (bake_maps of the same original and coarse), the coarse hull is drawn with its normal
// map: its corners carry the atlas's uvs and the shading reads the original's normals.
void create_scene(SilhouetteClippingScene& scene, const RawMesh& original, const RawMesh& coarse,
                  const BakeResult* bake = nullptr);
// The same with the forest built beforehand (build_scene_forest of `original`). A scene made by
// create_original_scene of the same original keeps its buffers, texture and shading pass.
void create_scene(SilhouetteClippingScene& scene, const RawMesh& original, SceneForest forest, const RawMesh& coarse,
                  const BakeResult* bake = nullptr);
// Replaces the coarse hull (another level of the sequence, another bake); GL context current.
// With a bake that has a colour map, the hull is drawn with it as its albedo.
void set_scene_coarse(SilhouetteClippingScene& scene, const RawMesh& coarse, const BakeResult* bake = nullptr);
void destroy_scene(SilhouetteClippingScene& scene);

// View-adaptive silhouette clipping (beyond the paper's §8): the silhouette taken from a mesh
// other than the original — an outer level M^j of the progressive hull, which encloses the
// original and lies within its deviation δ_j of it, so that its outline is within δ_j's
// projection of the original's. Extraction, contours, loops, fans and the antialiasing lines
// then use it; the coarse hull drawn must enclose it (a coarser level M^i, i ≥ j). All three
// null (the default): the original's, as without a source.
struct SilhouetteSource {
  const SilhouetteMesh* mesh = nullptr;  // its face planes and edges (make_silhouette_mesh)
  const FlatForest* forest = nullptr;    // flatten_forest of `mesh`
  const RawMesh* positions = nullptr;    // the same mesh's vertices: fans, lines, the convex-hull test
  bool empty() const { return mesh == nullptr || forest == nullptr || positions == nullptr; }
};

// A ladder level as the source (silhouette/silhouette_levels.h): level 0, which holds no mesh of
// its own, gives the empty source (the original's silhouette). The level must outlive its use.
SilhouetteSource silhouette_source(const SilhouetteLevel& level);

// How render_frame draws, beyond its mode and camera. The default is the frame as without
// options, bit for bit.
struct FrameOptions {
  // false: only depth and stencil are cleared, so several instances drawn far to near
  // composite in painter's order (each instance's depth range is its own). The colour is
  // composited over what is there in every mode; in ClippedAA the alpha channel is left holding
  // this instance's coverage (it is the antialiasing pass's working buffer), so a composite of
  // several instances is drawn over an opaque background whose alpha the caller restores.
  bool clear_colour = true;
  SilhouetteSource source;  // empty: the original's silhouette
  // Drawn as the coarse hull instead of the scene's (upload_mesh; the original's own buffers
  // are allowed): per-instance hull levels without re-uploading. It must enclose the source.
  // Its maps, when its buffers carry their atlas uvs; 0: vertex normals and the base colour.
  const MeshBuffers* coarse_override = nullptr;
  GLuint coarse_override_normal_map = 0, coarse_override_color_map = 0;
};

// Draws one frame into the bound framebuffer of camera.width x camera.height (cleared to
// transparent: alpha is coverage). Stencil mode leaves the winding numbers in the stencil for
// the caller to read (and colours nothing); Contours draws each contour loop in its own colour.
// With options.source: the eye inside the convex hull of the source's mesh → the original's
// forest for this frame (adaptive_fallback); inside the original's → the original drawn
// (fallback), as without a source.
FrameStats render_frame(SilhouetteClippingScene& scene, RenderMode mode, const RenderCamera& camera,
                        const FrameOptions& options);
FrameStats render_frame(SilhouetteClippingScene& scene, RenderMode mode, const RenderCamera& camera);

// The camera that draws an instance of the scene translated by `offset` as the scene itself:
// eye and target moved by −offset (instances are translated copies of one model).
RenderCamera instance_camera(const RenderCamera& camera, const glm::dvec3& offset);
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
