#pragma once

// A fresh folder for each test that writes files.
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace footfall {

/// Fixture base: root_ is TEMP/footfall_SUITE_PID_TEST, empty when each test
/// starts and removed after it. A fixture that sets up more calls
/// TempDirTest::SetUp() first.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = std::filesystem::temp_directory_path() /
            ("footfall_" + std::string(info->test_suite_name()) + "_" +
             std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  std::filesystem::path root_;
};

}  // namespace footfall
