// Shared pieces of the GPU tests: a validated lavapipe context and small scenes.
// ctest sets the environment (tests/CMakeLists.txt): lavapipe only, validation on.
#pragma once
#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "engine/context.h"
#include "retarget/scene/scene.h"

namespace crowd::test {

// A context with the Khronos validation layer and synchronization validation, counting into
// `log`. Tests keep the log and check it after the context is destroyed, so messages about
// leaked objects or destruction order fail them too.
inline std::unique_ptr<engine::Context> validated_context(std::shared_ptr<engine::ValidationLog> log,
                                                          bool force_staging = false) {
  engine::ContextOptions options;
  options.validation = true;
  options.synchronization_validation = true;
  options.validation_log = std::move(log);
  options.force_staging = force_staging;
  return std::make_unique<engine::Context>(options);
}

// Fails the current test when validation reported anything, listing the messages.
inline void expect_validation_clean(const engine::ValidationLog& log) {
  std::string messages;
  for (const auto& m : log.messages()) messages += m + "\n";
  EXPECT_EQ(log.count(), 0u) << log.errors() << " error(s), " << log.warnings() << " warning(s):\n" << messages;
}

// The built-in default scene with `count` characters.
inline retarget::Scene default_scene_with(int count) {
  retarget::Scene scene = retarget::builtin_scene("default");
  scene.characters.count = count;
  return scene;
}

// Where tests write images and diffs: <build>/test-output/<name>, created on demand.
inline std::filesystem::path test_output(const std::string& name) {
  const char* root = std::getenv("CROWD_TEST_OUTPUT_DIR");
  std::filesystem::path folder = root ? root : std::filesystem::temp_directory_path() / "crowd-test-output";
  std::filesystem::create_directories(folder);
  return folder / name;
}

}  // namespace crowd::test
