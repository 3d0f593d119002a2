#include "ui/id.h"

namespace ui {

Id hash_bytes(const void* data, std::size_t size, Id seed) {
  const unsigned char* bytes = static_cast<const unsigned char*>(data);
  Id h = seed;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= bytes[i];
    h *= 16777619u;  // FNV prime
  }
  return h == 0 ? 1 : h;
}

Id hash_label(std::string_view label, Id seed) {
  const std::size_t triple = label.find("###");
  if (triple != std::string_view::npos) label = label.substr(triple + 3);
  return hash_bytes(label.data(), label.size(), seed);
}

Id hash_int(int value, Id seed) {
  // Hash the value's bytes in a fixed (little-endian) order so ids agree across platforms.
  const unsigned u = static_cast<unsigned>(value);
  const unsigned char bytes[4] = {static_cast<unsigned char>(u), static_cast<unsigned char>(u >> 8),
                                  static_cast<unsigned char>(u >> 16),
                                  static_cast<unsigned char>(u >> 24)};
  return hash_bytes(bytes, 4, seed);
}

std::string_view label_display_text(std::string_view label) {
  const std::size_t hashes = label.find("##");
  return hashes == std::string_view::npos ? label : label.substr(0, hashes);
}

}  // namespace ui
