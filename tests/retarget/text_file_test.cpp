// Inputs that would hang or exhaust memory are refused before they are read: a FIFO (opening it
// waits for a writer), a device, a folder. Regular files are read whole.
#include "retarget/scene/text_file.h"

#include <filesystem>
#include <fstream>

#include <sys/stat.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "retarget/scene/input_error.h"
#include "tests/support/scratch_folder.h"

namespace crowd::retarget {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

fs::path scratch() { return crowd::test::scratch_folder(); }

TEST(TextFile, ReadsARegularFileWhole) {
  const fs::path path = scratch() / "curve.csv";
  std::ofstream(path, std::ios::binary) << "x,y\n0,0\n\n";
  EXPECT_EQ(read_text_file(path, "curve file"), "x,y\n0,0\n\n");
}

TEST(TextFile, AFifoIsRefusedWithoutWaitingForAWriter) {
  const fs::path path = scratch() / "pipe.csv";
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  EXPECT_THAT([&] { (void)read_text_file(path, "curve file"); },
              ThrowsMessage<InputError>(HasSubstr("pipe.csv: cannot read curve file: expected a regular file, got a FIFO (named pipe)")));
}

TEST(TextFile, DevicesAndFoldersAreRefused) {
  EXPECT_THAT([] { (void)read_text_file("/dev/zero", "scene"); },
              ThrowsMessage<InputError>(HasSubstr("/dev/zero: cannot read scene: expected a regular file, got a character device")));
  const fs::path folder = scratch();
  EXPECT_THAT([&] { (void)read_text_file(folder, "scene"); }, ThrowsMessage<InputError>(HasSubstr("expected a regular file, got a folder")));
  // A symbolic link to a device is the device.
  fs::create_symlink("/dev/urandom", folder / "link.json");
  EXPECT_THAT([&] { (void)read_text_file(folder / "link.json", "scene"); },
              ThrowsMessage<InputError>(HasSubstr("got a character device")));
}

TEST(TextFile, AMissingFileSaysSo) {
  EXPECT_THAT([] { (void)read_text_file("/nonexistent/curve.csv", "curve file"); },
              ThrowsMessage<InputError>(HasSubstr("/nonexistent/curve.csv: cannot open curve file: No such file or directory")));
}

}  // namespace
}  // namespace crowd::retarget
