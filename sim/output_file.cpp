#include "sim/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace sim {
namespace {

const char* kind_of(mode_t mode) {
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISDIR(mode)) return "a directory";
  return "not a regular file";
}

std::string errno_text(int e) { return std::strerror(e); }

}  // namespace

std::string replace_refusal(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};  // absent (or unreadable: the open will say)
  if (S_ISREG(st.st_mode)) return {};
  const std::string kind = kind_of(st.st_mode);
  return "exists and is " + (kind == "not a regular file" ? kind : kind + ", not a regular file") +
         "; refusing to replace it (give another output path)";
}

void check_replaceable(const std::string& path) {
  const std::string why = replace_refusal(path);
  if (!why.empty()) throw OutputFileError(path + ": " + why);
}

std::string fsync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return "cannot open to fsync: " + errno_text(errno);
  const bool ok = ::fsync(fd) == 0;
  const int e = errno;
  ::close(fd);
  return ok ? std::string() : "fsync failed: " + errno_text(e);
}

void write_file_replacing(const std::string& path, std::string_view bytes, bool do_fsync) {
  check_replaceable(path);
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputFileError(path + ": cannot write " + tmp + ": " + errno_text(errno));
  auto fail = [&](const std::string& what, int e) {
    ::close(fd);
    std::remove(tmp.c_str());
    throw OutputFileError(path + ": " + what + ": " + errno_text(e));
  };
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed", errno);
    }
    done += static_cast<std::size_t>(n);
  }
  if (do_fsync && ::fsync(fd) != 0) fail("fsync failed", errno);
  if (::close(fd) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw OutputFileError(path + ": close failed: " + errno_text(e));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw OutputFileError(path + ": cannot rename " + tmp + " into place: " + errno_text(e));
  }
}

}  // namespace sim
