#include "ui/utf8.h"

namespace ui {

std::uint32_t utf8_decode(const char*& p, const char* end) {
  const unsigned char b0 = static_cast<unsigned char>(*p++);
  if (b0 < 0x80) return b0;

  // Length and the allowed range of the second byte by lead byte (Unicode Table 3-7);
  // the tighter second-byte ranges exclude overlongs, surrogates and > U+10FFFF.
  int length = 0;
  unsigned char lo = 0x80, hi = 0xBF;
  std::uint32_t cp = 0;
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    length = 2, cp = b0 & 0x1Fu;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    length = 3, cp = b0 & 0x0Fu;
    if (b0 == 0xE0) lo = 0xA0;
    if (b0 == 0xED) hi = 0x9F;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    length = 4, cp = b0 & 0x07u;
    if (b0 == 0xF0) lo = 0x90;
    if (b0 == 0xF4) hi = 0x8F;
  } else {
    return kReplacementCharacter;  // continuation byte, C0, C1 or F5..FF as a lead
  }
  for (int i = 1; i < length; ++i) {
    if (p == end) return kReplacementCharacter;  // truncated: the prefix so far is consumed
    const unsigned char b = static_cast<unsigned char>(*p);
    if (b < lo || b > hi) return kReplacementCharacter;  // `b` starts the next decode
    cp = cp << 6 | (b & 0x3Fu);
    ++p;
    lo = 0x80, hi = 0xBF;
  }
  return cp;
}

void utf8_append(std::string& out, std::uint32_t cp) {
  if (cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) cp = kReplacementCharacter;
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | cp >> 6);
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | cp >> 12);
    out += static_cast<char>(0x80 | (cp >> 6 & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | cp >> 18);
    out += static_cast<char>(0x80 | (cp >> 12 & 0x3F));
    out += static_cast<char>(0x80 | (cp >> 6 & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

std::size_t utf8_previous(std::string_view text, std::size_t offset) {
  if (offset > text.size()) offset = text.size();
  if (offset == 0) return 0;
  std::size_t i = offset - 1;
  // Step back over at most three continuation bytes.
  for (int n = 0; n < 3 && i > 0 && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80; ++n) --i;
  return i;
}

}  // namespace ui
