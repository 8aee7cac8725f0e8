// main() of every GPU test binary. It pins the environment LAVAPIPE.md recommends before any
// Vulkan call, so a test behaves the same under ctest and when run by hand:
//   lavapipe only (VK_DRIVER_FILES), 256-bit vectors (byte-stable golden images), a private
//   XDG_RUNTIME_DIR, and a Mesa shader cache in the build tree.
// Variables already set are kept. CROWD_TEST_ANY_DEVICE=1 leaves the driver choice to the loader,
// to run the suite on a real GPU. Scenes with "gltf:" and "bvh:" kinds are read as the `crowd`
// command reads them (assets/kind_assets.h).
#include <cstdlib>
#include <filesystem>
#include <string>

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "assets/kind_assets.h"

int main(int argc, char** argv) {
  const std::string build = CROWD_BUILD_DIR;
  if (!std::getenv("CROWD_TEST_ANY_DEVICE")) {
    setenv("VK_DRIVER_FILES", CROWD_LAVAPIPE_ICD, 0);
    setenv("LP_NATIVE_VECTOR_WIDTH", "256", 0);
  }
  const std::string runtime = build + "/test-runtime";
  std::filesystem::create_directories(runtime);
  ::chmod(runtime.c_str(), 0700);
  setenv("XDG_RUNTIME_DIR", runtime.c_str(), 0);
  setenv("MESA_SHADER_CACHE_DIR", (build + "/mesa-shader-cache").c_str(), 0);
  setenv("CROWD_TEST_OUTPUT_DIR", (build + "/test-output").c_str(), 0);
  crowd::assets::register_kind_assets();
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
