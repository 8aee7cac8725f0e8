// Golden images of the shipped scenes default, paper_arms and tentacles at fixed frames (640x360
// so the files stay small), each rendered with validation and synchronization validation on;
// and of the skinned glTF crowd and the foxes where the data folder with their characters is
// (elsewhere they skip).
//
// Tolerance: a pixel differs when a channel is off by more than 2/255, and at most 0.5% of pixels
// may differ (LAVAPIPE.md: same Mesa/LLVM/vector width is byte-identical; across vector widths a
// math-heavy shader differed in 0.09% of pixels by 1/255). On failure the rendered image and a
// diff (differences in red) are written to <build>/test-output/.
// Update the golden only on purpose: CROWD_UPDATE_GOLDENS=1 ctest -R golden
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "engine/crowd_renderer.h"
#include "engine/png_file.h"
#include "retarget/scene/crowd.h"
#include "retarget/scene/scene.h"
#include "tests/engine/gpu_test_support.h"
#include "tests/engine/shared_data.h"
#include "tests/engine/image_compare.h"

namespace {

const std::filesystem::path kGoldenDir = CROWD_GOLDEN_DIR;

const std::filesystem::path kScenesDir = std::filesystem::path(CROWD_SOURCE_DIR) / "scenes";

struct GoldenCase {
  const char* scene;  // file under scenes/
  int frame;
};

crowd::engine::RgbaImage render_frame(crowd::engine::Context& context, const GoldenCase& golden) {
  const auto scene = crowd::retarget::load_scene(kScenesDir / (std::string(golden.scene) + ".json"));
  const auto characters = crowd::retarget::generate_crowd(scene.characters, scene.seed, scene.motion);
  const VkExtent2D extent{640, 360};
  crowd::engine::CrowdRenderer renderer(context, scene, characters, extent);
  renderer.render_frame(golden.frame);
  const auto pixels = renderer.target().pixels();
  return {extent.width, extent.height, {pixels.begin(), pixels.end()}};
}

// First line of the .device.txt beside a golden: the device that made it.
std::string golden_device(const std::filesystem::path& device_file) {
  std::ifstream in(device_file);
  std::string name;
  std::getline(in, name);
  return name;
}

class GoldenImage : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenImage, MatchesTheStoredFrame) {
  const GoldenCase golden_case = GetParam();
  const std::string stem = std::string(golden_case.scene) + "_frame" + std::to_string(golden_case.frame);
  if (crowd::test::scene_uses_assets(kScenesDir / (std::string(golden_case.scene) + ".json")) &&
      !crowd::test::shared_data_present())
    GTEST_SKIP() << golden_case.scene << " reads its characters from the data folder, which is not here";
  auto log = std::make_shared<crowd::engine::ValidationLog>();
  crowd::engine::RgbaImage image;
  std::string device, driver;
  {
    auto context = crowd::test::validated_context(log);
    image = render_frame(*context, golden_case);
    device = context->facts().name;
    driver = context->facts().driver_info;
  }
  crowd::test::expect_validation_clean(*log);
  const auto golden_path = kGoldenDir / (stem + ".png");
  const auto device_path = kGoldenDir / (stem + ".device.txt");

  if (const char* update = std::getenv("CROWD_UPDATE_GOLDENS"); update && std::string(update) == "1") {
    crowd::engine::write_png(golden_path, image.width, image.height, image.pixels);
    std::ofstream(device_path) << device << "\n" << driver << "\n";
    GTEST_SKIP() << "golden updated: " << golden_path;
  }
  // Goldens hold one rasterizer's output; another device's anti-aliasing and precision differ
  // by more than the tolerance is meant for (CROWD_TEST_ANY_DEVICE runs on real GPUs).
  if (const std::string made_on = golden_device(device_path); made_on != device)
    GTEST_SKIP() << "golden made on '" << made_on << "', this is '" << device << "'";

  ASSERT_TRUE(std::filesystem::exists(golden_path))
      << golden_path << " is missing; create it with CROWD_UPDATE_GOLDENS=1 ctest -R golden";
  const auto golden = crowd::engine::read_png(golden_path);
  const crowd::test::ImageTolerance tolerance;
  crowd::engine::RgbaImage diff;
  const auto result = crowd::test::compare_images(golden, image, tolerance, &diff);
  const bool ok = result.passes(tolerance, std::uint64_t{image.width} * image.height);
  if (!ok) {
    crowd::engine::write_png(crowd::test::test_output(stem + ".actual.png"), image.width, image.height,
                             image.pixels);
    if (result.same_size)
      crowd::engine::write_png(crowd::test::test_output(stem + ".diff.png"), diff.width, diff.height,
                               diff.pixels);
  }
  EXPECT_TRUE(ok) << "scene " << golden_case.scene << " no longer matches " << golden_path << ": " << result.differing_pixels
                  << " pixels differ by more than " << tolerance.channel << "/255 (max difference "
                  << result.max_channel_difference << "); see " << crowd::test::test_output(stem + ".diff.png");
}

INSTANTIATE_TEST_SUITE_P(ShippedScenes, GoldenImage,
                         ::testing::Values(GoldenCase{"default", 12}, GoldenCase{"paper_arms", 20},
                                           GoldenCase{"tentacles", 20}, GoldenCase{"gltf_crowd", 20},
                                           GoldenCase{"fox_tails", 10}),
                         [](const ::testing::TestParamInfo<GoldenCase>& param) {
                           return std::string(param.param.scene) + "_frame" + std::to_string(param.param.frame);
                         });

TEST(GoldenComparison, CatchesAChangedImage) {
  // The comparison itself must be able to fail: one 8x8 block off by 40 in a 64x64 image is 1.6%.
  crowd::engine::RgbaImage a{64, 64, std::vector<std::uint8_t>(64 * 64 * 4, 100)};
  crowd::engine::RgbaImage b = a;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) b.pixels[(y * 64 + x) * 4 + 1] = 140;
  const crowd::test::ImageTolerance tolerance;
  const auto result = crowd::test::compare_images(a, b, tolerance, nullptr);
  EXPECT_EQ(result.differing_pixels, 64u);
  EXPECT_EQ(result.max_channel_difference, 40);
  EXPECT_FALSE(result.passes(tolerance, 64 * 64));
  EXPECT_TRUE(crowd::test::compare_images(a, a, tolerance, nullptr).passes(tolerance, 64 * 64));
}

}  // namespace
