// silclip — reading a named file: regular files only, size-capped before any byte is read.
#include "core/bounded_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/input_error.h"

namespace silclip {

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& what, const std::string& hint = {}) {
  throw InputError(path + ": " + what + (hint.empty() ? std::string() : "; " + hint));
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

void check_status(const std::string& path, const FileRole& role, const struct stat& st) {
  if (S_ISDIR(st.st_mode)) refuse(path, std::string("is a folder, not a ") + role.noun);
  if (!S_ISREG(st.st_mode))
    refuse(path, std::string(role.noun) + " is not a regular file (" + kind_of(st.st_mode) + ")",
           "name a plain file");
  const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
  if (size == 0 && !role.allow_empty) refuse(path, std::string("empty file (") + role.noun + ")");
  if (size > role.max_bytes)
    refuse(path, std::string(role.noun) + " is " + byte_size_phrase(size) + ", more than the " +
                     byte_size_phrase(role.max_bytes) + " it may have");
}

// Checks 1-3 of the header; returns the open descriptor and fills *size.
int open_checked(const std::string& path, const FileRole& role, std::uint64_t* size) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ENOENT || err == ENOTDIR)
      refuse(path, "no such file", "check the path and the current directory");
    refuse(path, std::string("cannot access the ") + role.noun + ": " + std::strerror(err));
  }
  check_status(path, role, st);
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    refuse(path, std::string("cannot open the ") + role.noun + " for reading: " + std::strerror(err),
           err == EACCES ? "check its permissions" : "");
  }
  struct stat fst;
  if (::fstat(fd, &fst) != 0) {
    const int err = errno;
    ::close(fd);
    refuse(path, std::string("cannot access the ") + role.noun + ": " + std::strerror(err));
  }
  try {
    check_status(path, role, fst);  // the file opened is the file checked
  } catch (...) {
    ::close(fd);
    throw;
  }
  *size = static_cast<std::uint64_t>(fst.st_size);
  return fd;
}

}  // namespace

std::string byte_size_phrase(std::uint64_t bytes) {
  if (bytes < 1024) return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
  const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double v = static_cast<double>(bytes);
  int u = -1;
  while (v >= 1024 && u < 5) v /= 1024, ++u;
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 10 && v != static_cast<int>(v) ? "%.1f %s" : "%.0f %s", v, units[u]);
  return buf;
}

bool path_exists(const std::string& path) {
  struct stat st;
  return ::lstat(path.c_str(), &st) == 0;
}

std::uint64_t check_regular_file(const std::string& path, const FileRole& role) {
  std::uint64_t size = 0;
  ::close(open_checked(path, role, &size));
  return size;
}

std::string read_regular_file(const std::string& path, const FileRole& role, std::uint64_t read_at_most) {
  std::uint64_t size = 0;
  const int fd = open_checked(path, role, &size);
  const bool prefix = read_at_most < size;
  const std::uint64_t want = prefix ? read_at_most : size;
  std::string bytes;
  try {
    bytes.resize(static_cast<std::size_t>(want));
  } catch (...) {
    ::close(fd);
    throw;
  }
  std::size_t got = 0;
  int err = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      err = errno;
      break;
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  // One more byte tells a file that grew while being read from one of the size found above.
  char extra;
  bool grew = false;
  if (!err && !prefix && got == bytes.size()) {
    ssize_t n;
    while ((n = ::read(fd, &extra, 1)) < 0 && errno == EINTR) {
    }
    grew = n > 0;
  }
  ::close(fd);
  if (err) refuse(path, std::string("read error: ") + std::strerror(err));
  if (got != bytes.size() || grew)
    refuse(path, "the file changed size while it was being read", "read it again");
  return bytes;
}

}  // namespace silclip
