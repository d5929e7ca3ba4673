#include "tools/render_jobs/render_video.hpp"

#include <csignal>
#include <cstdlib>

#include <sys/wait.h>
#include <unistd.h>

#include "tools/render_jobs/render_args.hpp"

namespace pitch {
namespace {

// Single quotes for /bin/sh (a quote inside becomes '\'').
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string describe_status(int status) {
  if (status == -1) return "could not be waited for";
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
  return "ended abnormally";
}

}  // namespace

std::optional<std::string> find_on_path(const std::string& program, const std::string& path_list) {
  std::size_t start = 0;
  for (;;) {
    const std::size_t colon = path_list.find(':', start);
    std::string dir = path_list.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    // push_back, not dir = ".": GCC 12 reports a false -Wrestrict on that assignment.
    if (dir.empty()) dir.push_back('.');
    const std::string candidate = dir + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    if (colon == std::string::npos) return std::nullopt;
    start = colon + 1;
  }
}

std::string ffmpeg_command(const std::string& ffmpeg, int width, int height, int fps, const std::string& file) {
  return shell_quote(ffmpeg) + " -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s " +
         std::to_string(width) + "x" + std::to_string(height) + " -r " + std::to_string(fps) +
         " -i - -pix_fmt yuv420p " + shell_quote(file);
}

VideoPipe::VideoPipe(const std::string& file, int width, int height, int fps)
    : file_(file), width_(width), height_(height) {
  const char* path = std::getenv("PATH");
  const std::optional<std::string> ffmpeg = find_on_path("ffmpeg", path ? path : "");
  if (!ffmpeg) throw RenderInputError(kFfmpegMissing);
  if (width % 2 != 0 || height % 2 != 0)
    throw RenderInputError("--mp4 " + file + ": the video's width and height must be even (yuv420p), not " +
                           std::to_string(width) + "x" + std::to_string(height));
  // A dying ffmpeg must turn into an error from write(), not a SIGPIPE that kills us.
  std::signal(SIGPIPE, SIG_IGN);
  pipe_ = ::popen(ffmpeg_command(*ffmpeg, width, height, fps, file).c_str(), "w");
  if (!pipe_) throw render::RenderError("--mp4 " + file + ": cannot start " + *ffmpeg);
}

VideoPipe::~VideoPipe() {
  if (pipe_) ::pclose(pipe_);
}

void VideoPipe::write(const render::Image& frame) {
  if (!pipe_) throw render::RenderError("--mp4 " + file_ + ": the video is already closed");
  if (frame.width != width_ || frame.height != height_)
    throw render::RenderError("--mp4 " + file_ + ": frame of " + std::to_string(frame.width) + "x" +
                              std::to_string(frame.height) + " in a video of " + std::to_string(width_) + "x" +
                              std::to_string(height_));
  if (std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), pipe_) != frame.rgba.size()) {
    const int status = ::pclose(pipe_);
    pipe_ = nullptr;
    throw render::RenderError("--mp4 " + file_ + ": ffmpeg stopped reading frames (it " + describe_status(status) +
                              ")");
  }
  ++frames_;
}

void VideoPipe::finish() {
  if (!pipe_) return;
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0) throw render::RenderError("--mp4 " + file_ + ": ffmpeg " + describe_status(status));
}

}  // namespace pitch
