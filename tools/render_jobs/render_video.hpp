// A video made by ffmpeg from frames piped to it as raw RGBA (ffmpeg is optional: when it
// is missing, the caller says so and everything else still works).
#pragma once
#include <cstdio>
#include <optional>
#include <string>

#include "render/image.hpp"

namespace pitch {

/// The message for a missing ffmpeg.
inline constexpr const char* kFfmpegMissing = "ffmpeg not found on PATH; install the Debian package ffmpeg";

/// The first executable `program` in the directories of `path_list` (a PATH value, ':'
/// separated; an empty entry is the current directory, as the shell reads it); nullopt
/// when there is none.
std::optional<std::string> find_on_path(const std::string& program, const std::string& path_list);

/// The ffmpeg command line that reads raw RGBA frames of `width`x`height` at `fps` from its
/// standard input and writes `file` (H.264 in yuv420p, which needs even sides).
std::string ffmpeg_command(const std::string& ffmpeg, int width, int height, int fps, const std::string& file);

/// An ffmpeg process fed frame by frame. Throws RenderInputError when ffmpeg is not on PATH
/// or the size is odd, render::RenderError when ffmpeg cannot start or fails.
class VideoPipe {
 public:
  VideoPipe(const std::string& file, int width, int height, int fps);
  ~VideoPipe();  ///< closes the pipe if finish() was not called (a failed run)
  VideoPipe(const VideoPipe&) = delete;
  VideoPipe& operator=(const VideoPipe&) = delete;

  /// Sends one frame (must be width x height).
  void write(const render::Image& frame);
  /// Closes ffmpeg's input and waits for it; throws render::RenderError when it failed.
  void finish();
  int frames() const { return frames_; }

 private:
  std::string file_;
  int width_, height_;
  FILE* pipe_ = nullptr;
  int frames_ = 0;
};

}  // namespace pitch
