// Writing an output file in place of an old one: into a temporary file next to it, fsync,
// then rename over it, so a reader never sees half a file and a crash leaves the old one.
// An existing output that is not a regular file (a device, a FIFO, a directory) is refused:
// the rename would replace the device node itself with a regular file.
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>

namespace sim {

/// An output that could not be written; the message names the path.
class OutputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Empty when `path` may be replaced by a rename (it does not exist, or is a regular file,
/// or a link to one); else the reason, without the path ("exists and is a character device,
/// not a regular file; refusing to replace it ...").
std::string replace_refusal(const std::string& path);

/// Throws OutputFileError with replace_refusal(path) when that is not empty.
void check_replaceable(const std::string& path);

/// fsync of a written, closed file by its name; empty on success, else the reason.
std::string fsync_path(const std::string& path);

/// Writes `bytes` to PATH.tmp, fsyncs it (unless `do_fsync` is false: many small files that
/// are cheap to make again, such as frames) and renames it over `path`; the temporary file is
/// removed on any failure. Throws OutputFileError (check_replaceable first).
void write_file_replacing(const std::string& path, std::string_view bytes, bool do_fsync = true);

}  // namespace sim
