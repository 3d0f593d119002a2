// silclip — what `bake` and `export` both read from their arguments: the model (closed), its
// texture, the bake's options and the hull's face count, checked before any work.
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
  LoadedMesh model;
  ImageRGBA8 texture;     // the original's texture (from --texture or the model), maybe empty
  BakeOptions options;    // options.texture points into `texture`: keep the struct in place
  std::string sampler;    // "normal" or "closest"
  std::size_t faces = 0;  // the coarse hull's face count
};

// MODEL and --faces given: the first errors a user meets, before any other check. Throws InputError.
void check_bake_usage(const CliArgs& a, const std::string& command);

// Reads MODEL, --faces, --texels, --sampler, --max-distance, --texture; `command` names the
// command in errors. Throws InputError.
void read_bake_inputs(const CliArgs& a, const std::string& command, BakeInputs* in);

}  // namespace silclip
