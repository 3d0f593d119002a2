// silclip — what `bake` and `export` both read from their arguments: the model (closed), its
// texture, the bake's options and the hull's face count, checked before any heavy work.
#pragma once
#include <string>
#include <vector>

#include "bake/bake_maps.h"
#include "cli_args.h"
#include "io/image_io.h"
#include "mesh/load_mesh.h"

namespace silclip {

// The options both commands take (parse_cli_args specs), plus their own.
std::vector<OptionSpec> bake_option_specs(std::vector<OptionSpec> more);

struct BakeInputs {
  BakeInputs() = default;
  BakeInputs(const BakeInputs&) = delete;  // options.texture points into `texture`
  BakeInputs& operator=(const BakeInputs&) = delete;

  LoadedMesh model;
  ImageRGBA8 texture;     // the original's texture (from --texture or the model), maybe empty
  BakeOptions options;    // options.texture points into `texture`
  std::string sampler;    // "normal" or "closest"
  std::size_t faces = 0;  // the coarse hull's face count
};

// --faces given (after parse_model_args: one MODEL): the first errors a user meets. Throws
// InputError.
void check_bake_usage(const CliArgs& a, const std::string& command);

// --sampler, --texels, --max-distance, --gutter (N or auto) and the form of --faces, without
// reading anything.
// Throws InputError.
void parse_bake_options(const CliArgs& a, BakeInputs* in);

// The base-colour texture a model names (texture_path) or holds (a glTF's embedded image), as
// RGBA8; empty when it has none. Throws InputError when the named file cannot be read.
ImageRGBA8 texture_of_model(const RawMesh& mesh);

// Points `bo` at `texture` for the colour map (nothing when it is empty); `texture` must outlive
// the bake.
void use_texture(const ImageRGBA8& texture, BakeOptions* bo);

// Then the texture and MODEL, --faces against the model's size, the atlas's size (at most
// kMaxAtlasSide a side) and the bake's peak memory (bake_peak_bytes, at most kMaxBakeBytes), all
// before the hull is built. Throws InputError.
void load_bake_inputs(const CliArgs& a, BakeInputs* in);

}  // namespace silclip
