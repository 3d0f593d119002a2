// silclip — the one way to read a file that an input names: the model itself and every file it
// names (glTF buffers and images, OBJ material libraries, texture files, --texture).
//
// A hostile input can name anything: a FIFO (opening it for reading waits for a writer forever),
// a device such as /dev/zero (endless bytes), a folder, or a huge sparse file behind a few
// declared bytes. So a file is accepted only when it is a regular file no larger than a cap
// given by the caller, and it is checked before any byte is read:
//   1. stat(): missing, a folder, a FIFO, a device or a socket is refused without opening it
//      (opening some devices has side effects);
//   2. open(O_RDONLY | O_NONBLOCK | O_NOCTTY): a FIFO swapped in after the stat does not block;
//   3. fstat() of the open descriptor: the file read is the file checked, a regular file whose
//      size is within the cap;
//   4. at most that size is read, and a file that grows meanwhile is refused.
// Every refusal is an InputError with one line: "<path>: <role> <what is wrong>; <hint>".
#pragma once
#include <cstdint>
#include <string>

namespace silclip {

// The caps of the files a model names (docs/hostile_input.md gives the reasons; the model
// itself: kMaxMeshFileBytes, mesh/file_bytes.h).
constexpr std::uint64_t kMaxBufferFileBytes = std::uint64_t(4) << 30;    // a glTF .bin buffer: 4 GiB
constexpr std::uint64_t kMaxImageFileBytes = std::uint64_t(512) << 20;   // an image file: 512 MiB
constexpr std::uint64_t kMaxMaterialFileBytes = std::uint64_t(64) << 20; // an OBJ .mtl: 64 MiB
constexpr std::uint64_t kMaxImagePixels = std::uint64_t(8192) * 8192;    // decoded: 256 MiB as RGBA8

// What a file is to the input, for messages: "mesh file", "glTF buffer", "image", ...
struct FileRole {
  const char* noun;        // "image"
  std::uint64_t max_bytes; // the cap
  bool allow_empty = false;
};

// The size of `path` when it passes checks 1-3 above (the file is opened and closed again);
// an InputError otherwise. For readers that open the file themselves (OpenImageIO).
std::uint64_t check_regular_file(const std::string& path, const FileRole& role);

// The whole file, after the checks above. `read_at_most`, when smaller than the file, reads that
// many bytes only (a buffer whose declared length is shorter than its file).
std::string read_regular_file(const std::string& path, const FileRole& role,
                              std::uint64_t read_at_most = UINT64_MAX);

// True when `path` names something (of any type): for "does it exist" questions only.
bool path_exists(const std::string& path);

// "1.5 GiB", "72 bytes"
std::string byte_size_phrase(std::uint64_t bytes);

}  // namespace silclip
