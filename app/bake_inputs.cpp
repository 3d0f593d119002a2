// silclip — the arguments `bake` and `export` share (see bake_inputs.h).
#include "bake_inputs.h"

#include <cstdio>
#include <limits>
#include <stdexcept>

#include "commands.h"
#include "core/input_error.h"

namespace silclip {

std::vector<OptionSpec> bake_option_specs(std::vector<OptionSpec> more) {
  std::vector<OptionSpec> s = {{"--faces", true},       {"--texels", true},         {"--sampler", true},
                               {"--close-holes", false}, {"--split-vertices", false}, {"--texture", true},
                               {"--max-distance", true}, {"--output", true},          {"--json", false},
                               {"--gutter", true},       {"--no-cache", false}};
  s.insert(s.end(), more.begin(), more.end());
  return s;
}

void check_bake_usage(const CliArgs& a, const std::string& command) {
  if (!a.has("--faces")) throw InputError(command + " needs --faces N (the coarse hull's face count)");
}

void parse_bake_options(const CliArgs& a, BakeInputs* in) {
  in->sampler = a.value("--sampler", "normal");
  BakeOptions& bo = in->options;
  if (in->sampler == "closest")
    bo.sampler = BakeSampler::ClosestPoint;
  else if (in->sampler != "normal")
    throw InputError("--sampler is normal or closest, got '" + in->sampler + "'");
  if (bo.sampler == BakeSampler::ClosestPoint && a.has("--max-distance"))
    throw InputError("--max-distance is normal shooting's reach; --sampler closest has none");
  bo.texels_per_face = static_cast<int>(a.integer("--texels", 512, 8, 1 << 20));
  bo.max_distance = a.number("--max-distance", 0.05, 1e-9, 10.0);
  // --gutter N texels around each tile, or auto (the default: from the tile's size).
  if (a.has("--gutter") && a.value("--gutter") != "auto")
    bo.gutter = static_cast<int>(a.integer("--gutter", 2, 0, kMaxAtlasSide));
  else
    bo.gutter = kAutoGutter;
  a.integer("--faces", 0, 4, std::numeric_limits<std::uint32_t>::max());  // its form; the model bounds it later
}

ImageRGBA8 texture_of_model(const RawMesh& mesh) {
  if (!mesh.texture_path.empty()) return read_image_rgba8(mesh.texture_path);
  ImageRGBA8 texture;
  if (mesh.texture.empty()) return texture;
  const auto& t = mesh.texture;
  texture.width = t.width, texture.height = t.height;
  texture.pixels.resize(4 * static_cast<std::size_t>(t.width) * t.height);
  for (std::size_t i = 0; i < static_cast<std::size_t>(t.width) * t.height; ++i)
    for (int k = 0; k < 4; ++k)
      texture.pixels[4 * i + k] = k < t.channels ? t.pixels[t.channels * i + k] : (k == 3 ? 255 : t.pixels[t.channels * i]);
  return texture;
}

void use_texture(const ImageRGBA8& texture, BakeOptions* bo) {
  if (texture.pixels.empty()) return;
  bo->texture = &texture.pixels;
  bo->texture_width = texture.width;
  bo->texture_height = texture.height;
}

void load_bake_inputs(const CliArgs& a, BakeInputs* in) {
  BakeOptions& bo = in->options;
  ImageRGBA8& texture = in->texture;
  if (a.has("--texture")) texture = read_image_rgba8(a.value("--texture"));

  in->model = load_closed_model(a);
  const RawMesh& mesh = in->model.mesh;
  if (a.has("--texture") && !mesh.has_texcoords())
    throw InputError("--texture: " + in->model.report.source +
                     " has no texture coordinates, so the texture has nowhere to be read from");
  if (!a.has("--texture")) texture = texture_of_model(mesh);
  if (mesh.has_texcoords() && texture.pixels.empty())
    defer_notice("note: " + in->model.report.source +
                 " has texture coordinates but no texture; pass --texture FILE for the colour map");
  use_texture(texture, &bo);
  in->faces = static_cast<std::size_t>(a.integer("--faces", 0, 4, static_cast<long long>(mesh.face_count())));
  // The atlas's size and the bake's peak memory are known from the face count (bake_maps.h): a
  // bake too large fails now, not after the hull, against the one limit.
  const bool color = mesh.has_colors() || (mesh.has_texcoords() && !texture.pixels.empty());
  const std::string refusal = bake_size_refusal(in->faces, bo.texels_per_face, bo.gutter, color, mesh.face_count());
  if (!refusal.empty()) throw InputError("the atlas: " + refusal + ": use fewer --texels or --faces");
}

}  // namespace silclip
