// Output files are whole or absent; PNGs round-trip.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "engine/atomic_file.h"
#include "engine/png_file.h"
#include "tests/engine/gpu_test_support.h"

namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("crowd-file-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

TEST(AtomicFile, WritesWholeFileAndLeavesNoTemporary) {
  const auto folder = fresh_folder("whole");
  crowd::engine::write_file_atomically(folder / "a.txt", std::string_view("hello\n"));
  std::ifstream in(folder / "a.txt");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "hello\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
  fs::remove_all(folder);
}

TEST(AtomicFile, FailureNamesThePathAndLeavesNothing) {
  const auto folder = fresh_folder("fail");
  const auto target = folder / "missing-subfolder" / "a.txt";
  try {
    crowd::engine::write_file_atomically(target, std::string_view("x"));
    FAIL() << "expected an error";
  } catch (const crowd::engine::OutputError& error) {
    EXPECT_NE(std::string(error.what()).find(target.string()), std::string::npos) << error.what();
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 0);
  fs::remove_all(folder);
}

TEST(AtomicFile, ReplacesOnlyARegularFileNeverALinkAPipeOrAFolder) {
  const auto folder = fresh_folder("kinds");
  std::ofstream(folder / "theirs.txt") << "theirs\n";
  fs::create_symlink(folder / "theirs.txt", folder / "link.txt");
  ASSERT_EQ(::mkfifo((folder / "pipe.txt").c_str(), 0600), 0);
  fs::create_directory(folder / "sub");
  for (const auto& [name, what] : {std::pair{"link.txt", "is a symbolic link"}, std::pair{"pipe.txt", "is a FIFO (named pipe)"},
                                   std::pair{"sub", "is a folder"}}) {
    try {
      crowd::engine::write_file_atomically(folder / name, std::string_view("ours\n"));
      ADD_FAILURE() << name << " was replaced";
    } catch (const crowd::engine::OutputError& error) {
      EXPECT_NE(std::string(error.what()).find(what), std::string::npos) << error.what();
    }
  }
  // Each is still what it was, the link's target untouched, and no temporary is left.
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(folder / "link.txt")));
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(folder / "pipe.txt")));
  EXPECT_TRUE(fs::is_directory(folder / "sub"));
  std::ifstream in(folder / "theirs.txt");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "theirs\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 4);
  // A regular file is replaced.
  crowd::engine::write_file_atomically(folder / "theirs.txt", std::string_view("ours\n"));
  fs::remove_all(folder);
}

TEST(PngFile, RoundTrips) {
  const auto folder = fresh_folder("png");
  crowd::engine::RgbaImage image{5, 3, {}};
  for (int i = 0; i < 15; ++i) image.pixels.insert(image.pixels.end(), {std::uint8_t(i * 10), std::uint8_t(255 - i), 7, 255});
  crowd::engine::write_png(folder / "x.png", image.width, image.height, image.pixels);
  const auto back = crowd::engine::read_png(folder / "x.png");
  EXPECT_EQ(back.width, 5u);
  EXPECT_EQ(back.height, 3u);
  EXPECT_EQ(back.pixels, image.pixels);
  EXPECT_THROW(crowd::engine::read_png(folder / "absent.png"), std::runtime_error);
  fs::remove_all(folder);
}

// A frame-sized image of noise, flat areas and gradients (what a frame holds): decodes to the
// same pixels, and the same pixels always encode to the same bytes (byte-identical captures).
TEST(PngFile, LargeImageRoundTripsAndEncodesDeterministically) {
  const std::uint32_t width = 641, height = 359;  // odd sizes: no row happens to align
  std::vector<std::uint8_t> rgba(std::size_t{width} * height * 4);
  std::uint32_t state = 12345u;
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x) {
      state = state * 1664525u + 1013904223u;
      std::uint8_t* p = &rgba[(std::size_t{y} * width + x) * 4];
      const bool noisy = x < width / 3;
      p[0] = noisy ? std::uint8_t(state >> 24) : std::uint8_t(x);
      p[1] = noisy ? std::uint8_t(state >> 16) : std::uint8_t(y);
      p[2] = x > 2 * width / 3 ? 200 : std::uint8_t(x + y);
      p[3] = 255;
    }
  const auto first = crowd::engine::encode_png(width, height, rgba);
  EXPECT_EQ(crowd::engine::encode_png(width, height, rgba), first);
  const auto folder = fresh_folder("png-large");
  crowd::engine::write_png(folder / "frame.png", width, height, rgba);
  const auto back = crowd::engine::read_png(folder / "frame.png");
  EXPECT_EQ(back.width, width);
  EXPECT_EQ(back.height, height);
  EXPECT_EQ(back.pixels, rgba);
  EXPECT_THROW(crowd::engine::encode_png(width, height, std::span(rgba).first(rgba.size() - 1)), std::invalid_argument);
  fs::remove_all(folder);
}

}  // namespace
