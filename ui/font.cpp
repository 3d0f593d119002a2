#include "ui/font.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <stb/stb_truetype.h>

#include "ui/bitmap_font.h"
#include "ui/utf8.h"

namespace ui {
namespace {

// Rows at the top of every atlas kept for the white block (3×3 opaque texels at 0..2) and
// one row of padding below it.
constexpr int kWhiteRows = 4;

bool read_file(const std::string& path, std::vector<unsigned char>& out) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  out.clear();
  unsigned char buffer[1 << 16];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) out.insert(out.end(), buffer, buffer + n);
  std::fclose(f);
  return !out.empty();
}

bool readable(const char* path) {
  std::FILE* f = std::fopen(path, "rb");
  if (!f) return false;
  std::fclose(f);
  return true;
}

}  // namespace

std::string find_system_font() {
  if (const char* env = std::getenv("SILCLIP_UI_FONT")) {
    if (*env && readable(env)) return env;
  }
  static const char* const kCandidates[] = {
      "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",  // Debian, Ubuntu (fonts-dejavu-core)
      "/usr/share/fonts/TTF/DejaVuSans.ttf",              // Arch
      "/usr/share/fonts/dejavu/DejaVuSans.ttf",           // Fedora
      "/usr/share/fonts/dejavu-sans-fonts/DejaVuSans.ttf",
      "/usr/local/share/fonts/DejaVuSans.ttf",
  };
  for (const char* path : kCandidates)
    if (readable(path)) return path;
  return {};
}

Font::Font() { std::fill(std::begin(latin1_), std::end(latin1_), -1); }

bool Font::build(const FontConfig& config, float content_scale) {
  const float size_px = std::max(1.0f, std::round(config.pixel_size * std::max(content_scale, 0.1f)));
  glyphs_.clear();
  wide_.clear();
  std::fill(std::begin(latin1_), std::end(latin1_), -1);
  fallback_ = -1;
  ++version_;

  const std::string path = config.path.empty() ? find_system_font() : config.path;
  if (!path.empty() && build_truetype(path, size_px)) {
    bitmap_ = false;
    source_path_ = path;
  } else {
    glyphs_.clear();
    wide_.clear();
    std::fill(std::begin(latin1_), std::end(latin1_), -1);
    build_bitmap(size_px);
    bitmap_ = true;
    source_path_.clear();
  }
  finish_lookup();
  return !bitmap_;
}

bool Font::build_truetype(const std::string& path, float size_px) {
  std::vector<unsigned char> data;
  if (!read_file(path, data)) return false;
  const int offset = stbtt_GetFontOffsetForIndex(data.data(), 0);
  stbtt_fontinfo info;
  if (offset < 0 || !stbtt_InitFont(&info, data.data(), offset)) return false;

  const bool has_replacement = stbtt_FindGlyphIndex(&info, 0xFFFD) != 0;
  constexpr int kRanges = 3;
  const int first[kRanges] = {0x20, 0xA0, 0xFFFD};
  const int count[kRanges] = {0x7F - 0x20, 0x100 - 0xA0, has_replacement ? 1 : 0};
  std::vector<stbtt_packedchar> packed(static_cast<std::size_t>(count[0] + count[1] + count[2]));
  stbtt_pack_range ranges[kRanges];
  int used = 0, nranges = 0;
  for (int r = 0; r < kRanges; ++r) {
    if (count[r] == 0) continue;
    ranges[nranges] = {};
    ranges[nranges].font_size = size_px;
    ranges[nranges].first_unicode_codepoint_in_range = first[r];
    ranges[nranges].num_chars = count[r];
    ranges[nranges].chardata_for_range = packed.data() + used;
    used += count[r];
    ++nranges;
  }

  // Grow the atlas until every glyph fits; the white block rows sit above the packed area.
  const int width = size_px <= 24 ? 512 : 1024;
  bool packed_ok = false;
  int pack_height = 64;
  for (; pack_height <= 4096 && !packed_ok; pack_height *= 2) {
    atlas_.assign(static_cast<std::size_t>(width) * (pack_height + kWhiteRows), 0);
    stbtt_pack_context pc;
    if (!stbtt_PackBegin(&pc, atlas_.data() + width * kWhiteRows, width, pack_height, width, 1,
                         nullptr))
      return false;
    packed_ok = stbtt_PackFontRanges(&pc, data.data(), offset, ranges, nranges) != 0;
    stbtt_PackEnd(&pc);
    if (packed_ok) break;
  }
  if (!packed_ok) return false;

  atlas_width_ = width;
  atlas_height_ = pack_height + kWhiteRows;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) atlas_[static_cast<std::size_t>(y * width + x)] = 255;
  white_uv_ = {1.5f / atlas_width_, 1.5f / atlas_height_};

  int ascent, descent, line_gap;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &line_gap);
  const float scale = stbtt_ScaleForPixelHeight(&info, size_px);
  pixel_size_ = size_px;
  ascent_ = std::round(static_cast<float>(ascent) * scale);
  line_height_ = std::round(static_cast<float>(ascent - descent + line_gap) * scale);

  const float inv_w = 1.0f / static_cast<float>(atlas_width_);
  const float inv_h = 1.0f / static_cast<float>(atlas_height_);
  for (int r = 0; r < nranges; ++r) {
    for (int i = 0; i < ranges[r].num_chars; ++i) {
      const stbtt_packedchar& pc = ranges[r].chardata_for_range[i];
      Glyph g;
      g.x0 = pc.xoff;
      g.y0 = ascent_ + pc.yoff;
      g.x1 = pc.xoff2;
      g.y1 = ascent_ + pc.yoff2;
      g.u0 = pc.x0 * inv_w;
      g.v0 = (pc.y0 + kWhiteRows) * inv_h;
      g.u1 = pc.x1 * inv_w;
      g.v1 = (pc.y1 + kWhiteRows) * inv_h;
      g.advance = pc.xadvance;
      if (pc.x1 <= pc.x0) g.x1 = g.x0, g.y1 = g.y0;  // blank glyph (space): no quad
      add_glyph(static_cast<std::uint32_t>(ranges[r].first_unicode_codepoint_in_range + i), g);
    }
  }

  // Kerning of every pair of baked code points (~190², a few milliseconds); adjustments under a
  // twentieth of a pixel are dropped.
  kern_.clear();
  std::vector<int> cps;
  for (int r = 0; r < nranges; ++r)
    for (int i = 0; i < ranges[r].num_chars; ++i) cps.push_back(ranges[r].first_unicode_codepoint_in_range + i);
  if (stbtt_GetKerningTableLength(&info) > 0 || info.gpos) {
    for (int a : cps)
      for (int b : cps) {
        const int k = stbtt_GetCodepointKernAdvance(&info, a, b);
        if (k == 0) continue;
        const float px = static_cast<float>(k) * scale;
        if (std::fabs(px) >= 0.05f)
          kern_.emplace_back(static_cast<std::uint32_t>(a) << 16 | static_cast<std::uint32_t>(b), px);
      }
    std::sort(kern_.begin(), kern_.end());
  }
  // Left code points are below 256 here (Latin-1; U+FFFD's pairs are dropped): an index per left.
  kern_.erase(std::remove_if(kern_.begin(), kern_.end(), [](const std::pair<std::uint32_t, float>& e) { return (e.first >> 16) > 255; }),
              kern_.end());
  std::size_t k = 0;
  for (std::uint32_t c = 0; c <= 256; ++c) {
    while (k < kern_.size() && (kern_[k].first >> 16) < c) ++k;
    kern_start_[c] = static_cast<std::uint32_t>(k);
  }
  return true;
}

float Font::kerning(std::uint32_t left, std::uint32_t right) const {
  if (left > 255 || right > 0xFFFF || kern_start_[left] == kern_start_[left + 1]) return 0.0f;
  const std::uint32_t key = left << 16 | right;
  const auto first = kern_.begin() + kern_start_[left], last = kern_.begin() + kern_start_[left + 1];
  const auto it = std::lower_bound(first, last, key,
                                   [](const std::pair<std::uint32_t, float>& e, std::uint32_t k) { return e.first < k; });
  return it != last && it->first == key ? it->second : 0.0f;
}

void Font::build_bitmap(float size_px) {
  kern_.clear();  // a monospaced bitmap font: no kerning
  std::fill(std::begin(kern_start_), std::end(kern_start_), 0u);
  // Whole magnification only, so the pixels stay square and sharp.
  const int k = std::max(1, static_cast<int>(std::lround(size_px / kBitmapFontCellHeight)));
  const int cw = kBitmapFontCellWidth * k, ch = kBitmapFontCellHeight * k;
  constexpr int kColumns = 16;
  const int rows = (kBitmapFontCount + kColumns - 1) / kColumns;
  atlas_width_ = kColumns * cw;
  atlas_height_ = kWhiteRows + rows * ch;
  atlas_.assign(static_cast<std::size_t>(atlas_width_) * atlas_height_, 0);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) atlas_[static_cast<std::size_t>(y * atlas_width_ + x)] = 255;
  white_uv_ = {1.5f / atlas_width_, 1.5f / atlas_height_};

  pixel_size_ = static_cast<float>(ch);
  ascent_ = static_cast<float>(kBitmapFontBaseline * k);
  line_height_ = static_cast<float>(ch + k);

  for (int c = 0; c < kBitmapFontCount; ++c) {
    const int ox = (c % kColumns) * cw, oy = kWhiteRows + (c / kColumns) * ch;
    for (int row = 1; row < kBitmapFontCellHeight; ++row) {
      const unsigned bits = kBitmapFontRows[c][row - 1];
      for (int col = 0; col < 5; ++col) {
        if (!(bits & (0x10u >> col))) continue;
        for (int dy = 0; dy < k; ++dy)
          for (int dx = 0; dx < k; ++dx)
            atlas_[static_cast<std::size_t>((oy + row * k + dy) * atlas_width_ + ox + col * k + dx)] = 255;
      }
    }
    Glyph g;
    g.advance = static_cast<float>(cw);
    if (c != 0) {  // the space has no quad
      g.x1 = static_cast<float>(cw);
      g.y1 = static_cast<float>(ch);
      g.u0 = static_cast<float>(ox) / atlas_width_;
      g.v0 = static_cast<float>(oy) / atlas_height_;
      g.u1 = static_cast<float>(ox + cw) / atlas_width_;
      g.v1 = static_cast<float>(oy + ch) / atlas_height_;
    }
    add_glyph(static_cast<std::uint32_t>(kBitmapFontFirst + c), g);
  }
}

void Font::add_glyph(std::uint32_t codepoint, const Glyph& g) {
  const int index = static_cast<int>(glyphs_.size());
  glyphs_.push_back(g);
  if (codepoint < 256)
    latin1_[codepoint] = index;
  else
    wide_.emplace_back(codepoint, index);
}

void Font::finish_lookup() {
  std::sort(wide_.begin(), wide_.end());
  fallback_ = -1;
  auto it = std::lower_bound(wide_.begin(), wide_.end(), std::make_pair(kReplacementCharacter, 0));
  if (it != wide_.end() && it->first == kReplacementCharacter) fallback_ = it->second;
  if (fallback_ < 0) fallback_ = latin1_[static_cast<unsigned char>('?')];
  // Tab draws as a space, so it never shows as a replacement box.
  if (latin1_['\t'] < 0) latin1_['\t'] = latin1_[' '];
}

bool Font::has_glyph(std::uint32_t cp) const {
  if (cp < 256) return latin1_[cp] >= 0;
  auto it = std::lower_bound(wide_.begin(), wide_.end(), std::make_pair(cp, 0));
  return it != wide_.end() && it->first == cp;
}

const Glyph& Font::glyph(std::uint32_t cp) const {
  int index = -1;
  if (cp < 256) {
    index = latin1_[cp];
  } else {
    auto it = std::lower_bound(wide_.begin(), wide_.end(), std::make_pair(cp, 0));
    if (it != wide_.end() && it->first == cp) index = it->second;
  }
  if (index < 0) index = fallback_;
  return glyphs_[static_cast<std::size_t>(index)];
}

float Font::text_width(std::string_view text) const { return text_size(text).x; }

Vec2 Font::text_size(std::string_view text) const {
  if (text.empty()) return {0.0f, 0.0f};
  float width = 0.0f, line = 0.0f;
  int lines = 1;
  const char* p = text.data();
  const char* end = p + text.size();
  std::uint32_t prev = 0;
  while (p < end) {
    const std::uint32_t cp = utf8_decode(p, end);
    if (cp == '\n') {
      width = std::max(width, line);
      line = 0.0f;
      ++lines;
      prev = 0;
      continue;
    }
    line += kerning(prev, cp) + glyph(cp).advance;
    prev = cp;
  }
  return {std::max(width, line), static_cast<float>(lines) * line_height_};
}

}  // namespace ui
