// PNG files: exact round trips at the requested size, errors naming the path.
#include "render/image.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../support/test_files.hpp"

namespace {

render::Image pattern(int w, int h, bool opaque) {
  render::Image im;
  im.width = w;
  im.height = h;
  im.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = im.rgba.data() + (static_cast<std::size_t>(y) * w + x) * 4;
      p[0] = static_cast<std::uint8_t>(x * 7 + y);
      p[1] = static_cast<std::uint8_t>(y * 13);
      p[2] = static_cast<std::uint8_t>((x ^ y) * 3);
      p[3] = opaque ? 255 : static_cast<std::uint8_t>(x + y * 5);
    }
  return im;
}

TEST(Png, OpaqueImagesRoundTripExactly) {
  pitch::testing::TempDir dir("png");
  const render::Image im = pattern(1280, 832, true);
  const std::string path = (dir.path / "frame.png").string();
  render::write_png(path, im);
  const render::Image back = render::read_png(path);
  EXPECT_EQ(back.width, 1280);
  EXPECT_EQ(back.height, 832);
  EXPECT_EQ(back.rgba, im.rgba);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(Png, TranslucentImagesKeepTheirAlpha) {
  pitch::testing::TempDir dir("png");
  const render::Image im = pattern(37, 23, false);
  const std::string path = (dir.path / "a.png").string();
  for (int level : {0, 1, 9}) {
    render::write_png(path, im, level);
    const render::Image back = render::read_png(path);
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 23);
    EXPECT_EQ(back.rgba, im.rgba) << "level " << level;
  }
}

TEST(Png, EncodeInMemoryIsTheFileContent) {
  pitch::testing::TempDir dir("png");
  const render::Image im = pattern(64, 48, true);
  const std::string path = (dir.path / "m.png").string();
  render::write_png(path, im);
  const std::vector<std::uint8_t> bytes = render::encode_png(im);
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bytes, file);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes[1], 'P');
  EXPECT_EQ(bytes[2], 'N');
  EXPECT_EQ(bytes[3], 'G');
}

TEST(Png, UnwritablePathIsAnErrorNamingIt) {
  const std::string path = "/nonexistent-dir/sub/frame.png";
  try {
    render::write_png(path, pattern(4, 4, true));
    FAIL() << "no error";
  } catch (const render::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Png, BadImagesAndFilesAreErrors) {
  render::Image bad;
  bad.width = 4;
  bad.height = 4;
  bad.rgba.resize(10);
  EXPECT_THROW(render::encode_png(bad), render::RenderError);
  EXPECT_THROW(render::encode_png(pattern(4, 4, true), 10), render::RenderError);
  pitch::testing::TempDir dir("png");
  const std::string text = (dir.path / "not.png").string();
  std::ofstream(text) << "hello";
  try {
    render::read_png(text);
    FAIL() << "no error";
  } catch (const render::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
  // A truncated PNG: the first half of a real one.
  const std::string cut = (dir.path / "cut.png").string();
  const std::vector<std::uint8_t> bytes = render::encode_png(pattern(200, 200, true));
  std::ofstream(cut, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), bytes.size() / 2);
  EXPECT_THROW(render::read_png(cut), render::RenderError);
  EXPECT_THROW(render::read_png((dir.path / "missing.png").string()), render::RenderError);
}

TEST(Png, AFailedWriteLeavesTheOldFile) {
  pitch::testing::TempDir dir("png");
  const std::string path = (dir.path / "keep.png").string();
  render::write_png(path, pattern(8, 8, true));
  render::Image bad = pattern(8, 8, true);
  bad.rgba.pop_back();
  EXPECT_THROW(render::write_png(path, bad), render::RenderError);
  EXPECT_EQ(render::read_png(path).rgba, pattern(8, 8, true).rgba);
}

}  // namespace
