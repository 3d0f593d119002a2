// silclip — atomic output: every file the project writes goes through here.
//
// The content is written to a temporary name in the destination's own folder (so the rename
// never crosses a file system), flushed, and renamed over the destination. A failure at any
// point removes the temporary file and leaves an existing destination untouched.
#pragma once
#include <functional>
#include <string>

namespace silclip {

// Calls write(tmp_path), which must create tmp_path; then renames it to path. Throws
// InputError (one line) when the folder does not exist, write throws or returns false, or the
// rename fails.
void write_file_atomically(const std::string& path,
                           const std::function<bool(const std::string& tmp_path)>& write);

// Convenience: the bytes of `content` to `path`, atomically.
void write_text_atomically(const std::string& path, const std::string& content);

}  // namespace silclip
