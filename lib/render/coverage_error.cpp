// silclip — coverage against the original's, in pixels (see coverage_error.h).
#include "render/coverage_error.h"

#include <stdexcept>

namespace silclip {

std::size_t silhouette_length_px(const std::vector<std::uint8_t>& rgba, int w, int h) {
  if (w < 0 || h < 0 || rgba.size() != 4 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h))
    throw std::invalid_argument("silhouette_length_px: the image is not w x h RGBA");
  auto in = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && rgba[4 * (static_cast<std::size_t>(y) * w + x) + 3] > 0;
  };
  std::size_t n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) n += in(x, y) && (!in(x - 1, y) || !in(x + 1, y) || !in(x, y - 1) || !in(x, y + 1));
  return n;
}

std::size_t coverage_mismatch_px(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("coverage_mismatch_px: images of different sizes");
  std::size_t n = 0;
  for (std::size_t i = 3; i < a.size(); i += 4) n += (a[i] > 0) != (b[i] > 0);
  return n;
}

}  // namespace silclip
