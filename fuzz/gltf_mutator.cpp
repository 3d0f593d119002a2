// silclip fuzz targets for glTF and GLB: a structure-aware mutator. Most of the bugs a glTF
// reader can have sit behind its integer fields (counts, offsets, strides, lengths, indices of
// accessors, views, buffers, nodes), and byte-level mutation rarely turns "count":4 into
// "count":18446744073709551615. This mutator finds the integers of the JSON text (the whole
// .gltf, or a GLB's JSON chunk, whose lengths it then repairs) and replaces one with a boundary
// value or a near neighbour; one call in four is left to libFuzzer's own mutations.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace {

const char* const kBoundaries[] = {
    "0", "1", "-1", "2", "3", "4", "12", "255", "256", "65535", "65536", "2147483647", "2147483648",
    "-2147483648", "4294967295", "4294967296", "9007199254740993", "4611686018427387904",
    "6148914691236517206", "9223372036854775807", "9223372036854775808", "-9223372036854775808",
    "18446744073709551615", "18446744073709551600", "18446744073709551616", "99999999999999999999999"};

struct Field {
  std::size_t begin, end;  // the digits (with a leading '-')
};

// Integers outside strings that stand as a value: after ':' '[' or ',', not part of a
// fraction or exponent.
std::vector<Field> integer_fields(const std::uint8_t* p, std::size_t begin, std::size_t end) {
  std::vector<Field> out;
  bool in_string = false;
  char last = 0;  // the last non-space character outside strings
  for (std::size_t i = begin; i < end; ++i) {
    const char c = static_cast<char>(p[i]);
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false, last = '"';
      continue;
    }
    if (c == '"') {
      in_string = true;
      continue;
    }
    if ((c == '-' || (c >= '0' && c <= '9')) && (last == ':' || last == '[' || last == ',')) {
      std::size_t j = i + (c == '-' ? 1 : 0);
      while (j < end && p[j] >= '0' && p[j] <= '9') ++j;
      const bool fraction = j < end && (p[j] == '.' || p[j] == 'e' || p[j] == 'E');
      if (j > i + (c == '-' ? 1 : 0) && !fraction) out.push_back({i, j});
      i = j - 1;
      last = '0';
      continue;
    }
    if (c != ' ' && c != '\n' && c != '\r' && c != '\t') last = c;
  }
  return out;
}

std::uint32_t load_u32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}
void store_u32(std::uint8_t* p, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) p[k] = static_cast<std::uint8_t>(v >> (8 * k));
}

}  // namespace

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned int seed) {
  std::minstd_rand rng(seed);
  if (rng() % 4 == 0) return LLVMFuzzerMutate(data, size, max_size);
  // The JSON text: the whole input, or the GLB's first chunk when it is a JSON chunk.
  std::size_t json_begin = 0, json_end = size;
  bool glb = false;
  if (size >= 20 && std::memcmp(data, "glTF", 4) == 0) {
    const std::uint32_t len = load_u32(data + 12), type = load_u32(data + 16);
    if (type == 0x4E4F534Au && len <= size - 20) {
      glb = true;
      json_begin = 20;
      json_end = 20 + len;
    }
  }
  const std::vector<Field> fields = integer_fields(data, json_begin, json_end);
  if (fields.empty()) return LLVMFuzzerMutate(data, size, max_size);
  const Field f = fields[rng() % fields.size()];

  std::string value;
  if (rng() % 3 == 0) {
    // A near neighbour of the value there: off-by-one bugs.
    long long v = 0;
    for (std::size_t i = f.begin + (data[f.begin] == '-'); i < f.end && v < (1LL << 40); ++i) v = v * 10 + (data[i] - '0');
    if (data[f.begin] == '-') v = -v;
    const int delta[] = {-2, -1, 1, 2, 4, 8};
    value = std::to_string(v + delta[rng() % 6]);
  } else {
    value = kBoundaries[rng() % (sizeof kBoundaries / sizeof kBoundaries[0])];
  }
  std::string out(reinterpret_cast<const char*>(data), f.begin);
  out += value;
  out.append(reinterpret_cast<const char*>(data) + f.end, size - f.end);
  if (glb) {
    // Keep the chunk a multiple of 4 bytes (pad the JSON with spaces) and both lengths right.
    std::size_t new_json_end = json_end + value.size() - (f.end - f.begin);
    while ((new_json_end - json_begin) % 4) {
      out.insert(out.begin() + static_cast<std::ptrdiff_t>(new_json_end), ' ');
      ++new_json_end;
    }
    store_u32(reinterpret_cast<std::uint8_t*>(&out[12]), static_cast<std::uint32_t>(new_json_end - json_begin));
    store_u32(reinterpret_cast<std::uint8_t*>(&out[8]), static_cast<std::uint32_t>(out.size()));
  }
  if (out.size() > max_size) return LLVMFuzzerMutate(data, size, max_size);
  std::memcpy(data, out.data(), out.size());
  return out.size();
}
