// Running the pitch binary from a test suite: where it is, one run with its standard output
// and error in files, and a fixture with a directory of its own for them.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>

#include "tests/support/test_files.hpp"

namespace pitch::testing {

/// build/tests/test_SUITE → build/tools/pitch.
inline std::filesystem::path pitch_binary() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path().parent_path() / "tools" / "pitch";
}

/// Runs `PREFIX pitch ARGS` through the shell, standard output into `out` and error into
/// `err`; its exit status (-1 when it did not exit).
inline int run_pitch(const std::string& args, const std::filesystem::path& out, const std::filesystem::path& err,
                     const std::string& prefix = "") {
  const std::string cmd = prefix + pitch_binary().string() + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Overrides that make a match short (60 cycles a half, no extra time, no shoot-out).
inline constexpr const char* kShortMatch =
    " server::half_time=6 server::nr_extra_halfs=0 server::penalty_shoot_outs=false";

/// A test of the binary: it must be built; files go into a directory of the test's own.
class BinaryTest : public ::testing::Test {
 protected:
  explicit BinaryTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    ASSERT_TRUE(std::filesystem::exists(pitch_binary())) << pitch_binary() << " is missing: build the pitch_bin target";
    dir = std::make_unique<TempDir>(prefix_);
  }
  std::filesystem::path path(const std::string& leaf) const { return dir->path / leaf; }
  std::string p(const std::string& leaf) const { return path(leaf).string(); }
  std::unique_ptr<TempDir> dir;

 private:
  std::string prefix_;
};

}  // namespace pitch::testing
