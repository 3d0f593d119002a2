// silclip — atomic output: every file the project writes goes through here.
//
// The content is written to a temporary name in the destination's own folder (so the rename
// never crosses a file system), flushed and fsync'ed, and renamed over the destination; the
// folder is fsync'ed after the rename, so after a crash the destination is either the old file
// or the whole new one. A failure at any point removes the temporary file and leaves an
// existing destination untouched.
//
// A process killed mid-write (kill -9, a crash, power loss) cannot remove its temporary. So
// temporaries are named ".tmp-<pid>-<counter>-<destination file name>", and every write of a
// destination first removes the temporaries of the same file name in that folder whose <pid>
// is not a live process: a stale one lasts until the next write of its destination, never
// longer. A temporary of a live process is never touched (its write may be running); a pid
// reused by an unrelated process only delays the removal. The folder probes of the command
// line (".tmp-probe-<pid>-<k>") of dead processes go the same way. The scheme assumes the processes
// writing a folder share one pid namespace (not containers writing one shared folder).
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace silclip {

// Calls write(tmp_path), which must create tmp_path; then renames it to path. Throws
// InputError (one line) when the folder does not exist, write throws or returns false, or the
// rename fails.
void write_file_atomically(const std::string& path,
                           const std::function<bool(const std::string& tmp_path)>& write);

// Convenience: the bytes of `content` to `path`, atomically.
void write_text_atomically(const std::string& path, const std::string& content);

// Several files that belong together (a bake's maps, layout and hull): each is written to its
// temporary name by stage(), and only commit() renames them all into place, so a failure while
// writing any of them leaves none of the new files and every old one untouched. A set
// destroyed before commit() removes what it staged. The renames themselves are one after the
// other, not one atomic step: a rename failing midway (the files share one folder, checked just
// before) would leave the earlier ones replaced; commit() then removes the rest and throws.
class AtomicFileSet {
 public:
  AtomicFileSet() = default;
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;
  ~AtomicFileSet();
  // As write_file_atomically, up to the rename; on failure everything staged so far is removed.
  void stage(const std::string& path, const std::function<bool(const std::string& tmp_path)>& write);
  void stage_text(const std::string& path, const std::string& content);
  // A file of an older set that this one has no version of: removed by commit(), after the renames.
  void remove_on_commit(const std::string& path);
  // Renames every staged file over its destination, in the order staged.
  void commit();

 private:
  void discard();
  std::vector<std::pair<std::string, std::string>> staged_;  // (temporary, destination)
  std::vector<std::string> stale_;
};

}  // namespace silclip
