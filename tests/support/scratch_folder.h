// A fresh, empty folder for one test's files. ctest runs every test case in its own process and
// several at once, so a fixed name would let two cases of one suite delete each other's files:
// the folder is named after the running test and the process.
#pragma once

#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

namespace crowd::test {

inline std::filesystem::path scratch_folder(const std::string& name = "") {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string leaf = "crowd-test-";
  if (info) leaf += std::string(info->test_suite_name()) + "." + info->name() + "-";
  if (!name.empty()) leaf += name + "-";
  leaf += std::to_string(::getpid());
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / leaf;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

}  // namespace crowd::test
