// Shared by the scene tests: parse errors as text, a fresh folder per test for scene, skeleton
// and curve files, and the shipped hand-wave curve's text.
#pragma once
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <unistd.h>

#include <gtest/gtest.h>

#include "retarget/scene/input_error.h"
#include "retarget/scene/scene.h"

namespace crowd::retarget::test {

// The message parse_scene throws for `json` (source "s.json"), or "no error".
inline std::string scene_error(std::string_view json) {
  try {
    (void)parse_scene(json, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// The message load_scene throws for `path`, or "no error".
inline std::string scene_file_error(const std::filesystem::path& path) {
  try {
    (void)load_scene(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// The text of a file of this source tree, e.g. "scenes/curves/hand_wave.json".
inline std::string source_file_text(const std::filesystem::path& relative) {
  const std::filesystem::path path = std::filesystem::path(CROWD_SOURCE_DIR) / relative;
  std::ifstream in(path, std::ios::binary);
  if (!in) ADD_FAILURE() << "cannot read " << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The shipped stored curve (a closed 3D hand wave on a sphere, standard model arm2).
inline std::string hand_wave_text() { return source_file_text("scenes/curves/hand_wave.json"); }

// A fresh folder per test: ctest runs tests in parallel processes.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(::testing::TempDir()) / "crowd_retarget_";
    dir_ += std::string(info->test_suite_name());
    dir_ += "_";
    dir_ += std::string(info->name());
    dir_ += "_";
    dir_ += std::to_string(::getpid());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path write(const std::filesystem::path& relative, std::string_view text) const {
    const std::filesystem::path path = dir_ / relative;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  std::filesystem::path dir_;
};

}  // namespace crowd::retarget::test
