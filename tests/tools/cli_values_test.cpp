// Command-line values with a shape, and the output folder check.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "retarget/scene/input_error.h"
#include "tools/cli_values.h"
#include "tools/output_folder.h"

namespace {

using crowd::retarget::InputError;
using crowd::tools::parse_frame_range;
using crowd::tools::parse_image_size;
using crowd::tools::parse_integer_list;

TEST(IntegerList, ParsesCommaSeparatedIntegersWithinTheirBounds) {
  EXPECT_EQ(parse_integer_list("100,1000,10000", "--counts", 1, 1000000, "counts"), (std::vector<int>{100, 1000, 10000}));
  EXPECT_EQ(parse_integer_list("2", "--joints", 2, 16, "lengths"), (std::vector<int>{2}));
  EXPECT_EQ(parse_integer_list("16,2", "--joints", 2, 16, "lengths"), (std::vector<int>{16, 2}));  // both bounds
}

TEST(IntegerList, RefusesEmptyItemsStraysAndValuesOutOfBoundsNamingTheItem) {
  for (const char* bad : {"", ",", "1,", ",1", "1,,2", "a", "1.5", " 1", "+1", "1 ", "0", "17", "99999999999"}) {
    try {
      (void)parse_integer_list(bad, "--joints", 1, 16, "chain lengths");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("--joints " + std::string(bad) + ": expected chain lengths, comma-separated integers in [1, 16]"),
                std::string::npos)
          << message;
    }
  }
}

TEST(FrameRange, ParsesSingleFramesAndRanges) {
  EXPECT_EQ(parse_frame_range("7", "--frames").first, 7);
  EXPECT_EQ(parse_frame_range("7", "--frames").last, 7);
  const auto range = parse_frame_range("0-59", "--frames");
  EXPECT_EQ(range.first, 0);
  EXPECT_EQ(range.last, 59);
}

TEST(FrameRange, RejectsBadRangesNamingTheOption) {
  for (const char* bad : {"", "a", "3-", "-3", "5-2", "1-2-3", "1.5", "0x10", "2147483647", "0-100000"}) {
    try {
      parse_frame_range(bad, "--frames");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("--frames"), std::string::npos) << error.what();
    }
  }
}

TEST(ImageSize, ParsesAndBoundsSizes) {
  const auto size = parse_image_size("1280x720", "--size");
  EXPECT_EQ(size.width, 1280);
  EXPECT_EQ(size.height, 720);
  for (const char* bad : {"1280", "x720", "1280x", "8x8", "20000x100", "12a0x720", "-5x10"})
    EXPECT_THROW(parse_image_size(bad, "--size"), InputError) << bad;
}

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const auto root = fs::temp_directory_path() / ("crowd-out-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(root);
  return root;
}

TEST(OutputFolder, CommitMovesStagedFilesIntoPlace) {
  const auto root = scratch("commit");
  {
    crowd::tools::OutputFolder out(root / "a" / "b");
    std::ofstream(out.staged("x.txt")) << "x";
    EXPECT_FALSE(fs::exists(root / "a" / "b" / "x.txt")) << "nothing appears before commit";
    out.commit();
  }
  EXPECT_TRUE(fs::exists(root / "a" / "b" / "x.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(root / "a" / "b"), fs::directory_iterator()), 1)
      << "the staging folder must be gone";
  fs::remove_all(root);
}

TEST(OutputFolder, WithoutCommitLeavesNothingItCreated) {
  const auto root = scratch("abandon");
  fs::create_directories(root);
  {
    crowd::tools::OutputFolder out(root / "a" / "b");
    std::ofstream(out.staged("x.txt")) << "x";
  }
  EXPECT_FALSE(fs::exists(root / "a")) << "folders this run created are removed";
  EXPECT_TRUE(fs::exists(root)) << "folders that existed before stay";
  {
    crowd::tools::OutputFolder out(root);
    std::ofstream(out.staged("y.txt")) << "y";
  }
  EXPECT_TRUE(fs::is_empty(root));
  fs::remove_all(root);
}

TEST(OutputFolder, RejectsAFileInTheWay) {
  const auto file = scratch("file");
  std::ofstream(file) << "x";
  EXPECT_THROW(crowd::tools::OutputFolder{file}, InputError);
  EXPECT_THROW(crowd::tools::OutputFolder{file / "sub"}, InputError);
  fs::remove(file);
}

}  // namespace
