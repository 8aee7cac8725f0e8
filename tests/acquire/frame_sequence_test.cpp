#include "acquire/frame_sequence.h"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "retarget/scene/input_error.h"
#include "tests/acquire/synthetic_frames.h"

namespace crowd::acquire {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

cv::Mat shade(int value, cv::Size size = {64, 48}) { return cv::Mat(size, CV_8UC3, cv::Scalar(value, value, value)); }

TEST(FrameSequence, AFolderIsReadInFrameNumberOrder) {
  const fs::path folder = test::scratch_folder("order");
  // Numbers out of lexicographic order, and a file that is not a frame.
  for (const int n : {9, 10, 2}) cv::imwrite((folder / ("frame_" + std::to_string(n) + ".png")).string(), shade(n * 10));
  std::ofstream(folder / "stats.json") << "{}";
  const FrameSequence sequence = read_frame_sequence(folder);
  EXPECT_EQ(sequence.numbers, (std::vector<int>{2, 9, 10}));
  ASSERT_EQ(sequence.frames.size(), 3u);
  EXPECT_EQ(sequence.frames[0].at<cv::Vec3b>(0, 0)[0], 20);
  EXPECT_EQ(sequence.frames[2].at<cv::Vec3b>(0, 0)[0], 100);
  EXPECT_THAT(sequence.names[1], HasSubstr("frame_9.png"));
  EXPECT_EQ(read_first_frame(folder).frames.size(), 1u);
}

TEST(FrameSequence, RejectsFramesOfAnotherSizeNamingTheFile) {
  const fs::path folder = test::scratch_folder("sizes");
  cv::imwrite((folder / "frame_00000.png").string(), shade(10));
  cv::imwrite((folder / "frame_00001.png").string(), shade(20, {32, 48}));
  EXPECT_THAT([&] { (void)read_frame_sequence(folder); },
              ThrowsMessage<retarget::InputError>(AllOf(HasSubstr("frame_00001.png: the frame is 32x48, expected 64x48"),
                                                       HasSubstr("one size"))));
}

TEST(FrameSequence, RejectsWhatHoldsNoFrames) {
  const fs::path folder = test::scratch_folder("empty");
  EXPECT_THAT([&] { (void)read_frame_sequence(folder); },
              ThrowsMessage<retarget::InputError>(HasSubstr("expected frames (.png, .jpg, .jpeg or .bmp files), found none")));
  EXPECT_THAT([&] { (void)read_frame_sequence(folder / "missing"); }, ThrowsMessage<retarget::InputError>(HasSubstr("no such folder or video")));
  std::ofstream(folder / "clip.mp4") << "this is not a video";
  EXPECT_THAT([&] { (void)read_frame_sequence(folder / "clip.mp4"); },
              ThrowsMessage<retarget::InputError>(HasSubstr("clip.mp4: cannot read it as a video")));
  std::ofstream(folder / "frame_1.png") << "not a png";
  EXPECT_THAT([&] { (void)read_frame_sequence(folder); },
              ThrowsMessage<retarget::InputError>(HasSubstr("frame_1.png: not an image that decodes")));
}

TEST(FrameSequence, RejectsAnUnnumberedFileAmongNumberedFrames) {
  const fs::path folder = test::scratch_folder("plate");
  cv::imwrite((folder / "frame_00000.png").string(), shade(10));
  cv::imwrite((folder / "frame_00001.png").string(), shade(20));
  cv::imwrite((folder / "plate.png").string(), shade(30));
  EXPECT_THAT([&] { (void)read_frame_sequence(folder); },
              ThrowsMessage<retarget::InputError>(AllOf(HasSubstr("plate.png: the other frames are numbered"), HasSubstr("--background"))));
}

TEST(FrameSequence, RejectsFramesOfAnotherFormatAndReadsGreyAndAlphaAsColour) {
  const fs::path folder = test::scratch_folder("formats");
  cv::imwrite((folder / "frame_00000.png").string(), shade(10));
  cv::imwrite((folder / "frame_00001.png").string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(20)));
  EXPECT_THAT([&] { (void)read_frame_sequence(folder); },
              ThrowsMessage<retarget::InputError>(AllOf(HasSubstr("frame_00001.png: the frame is"), HasSubstr("one format"))));
  const fs::path grey = test::scratch_folder("grey");
  cv::imwrite((grey / "frame_00000.png").string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(20)));
  cv::imwrite((grey / "frame_00001.png").string(), cv::Mat(48, 64, CV_16UC1, cv::Scalar(40 * 257)));
  EXPECT_THROW((void)read_frame_sequence(grey), retarget::InputError);  // 8 and 16 bits mixed
  const fs::path alpha = test::scratch_folder("alpha");
  cv::imwrite((alpha / "frame_00000.png").string(), cv::Mat(48, 64, CV_8UC4, cv::Scalar(10, 20, 30, 255)));
  const FrameSequence sequence = read_frame_sequence(alpha);
  ASSERT_EQ(sequence.frames.front().type(), CV_8UC3);
  EXPECT_EQ(sequence.frames.front().at<cv::Vec3b>(0, 0), cv::Vec3b(10, 20, 30));
}

TEST(FrameSequence, RejectsTwoFilesOfOneFrameNumber) {
  const fs::path folder = test::scratch_folder("twice");
  cv::imwrite((folder / "a_7.png").string(), shade(10));
  cv::imwrite((folder / "b_7.png").string(), shade(10));
  EXPECT_THAT([&] { (void)read_frame_sequence(folder); }, ThrowsMessage<retarget::InputError>(HasSubstr("frame number 7 is also")));
}

TEST(FrameSequence, AVideoIsReadFrameByFrame) {
  const fs::path folder = test::scratch_folder("video");
  const fs::path video = folder / "clip.avi";
  cv::VideoWriter writer(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30.0, cv::Size(64, 48));
  if (!writer.isOpened()) GTEST_SKIP() << "OpenCV has no MJPG writer here";
  for (int i = 0; i < 6; ++i) writer.write(shade(40 * i));
  writer.release();
  const FrameSequence sequence = read_frame_sequence(video);
  ASSERT_EQ(sequence.frames.size(), 6u);
  EXPECT_EQ(sequence.numbers.back(), 5);
  EXPECT_NEAR(sequence.frames[3].at<cv::Vec3b>(10, 10)[1], 120, 4);  // MJPG is lossy
  EXPECT_THAT(sequence.names[2], HasSubstr("clip.avi frame 2"));
}

}  // namespace
}  // namespace crowd::acquire
