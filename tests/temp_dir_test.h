#pragma once

// A fresh folder for each test that writes files.
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <system_error>
#include <utility>

namespace footfall {

/// TEMP/footfall_PREFIX_PID/NAME, created if need be: a folder that helpers
/// shared by many tests write into (a world's SUMO files, say). The process's
/// folder TEMP/footfall_PREFIX_PID is removed when the test program exits,
/// so that repeated runs leave nothing behind.
inline std::filesystem::path ProcessTempDir(const std::string& prefix, const std::string& name) {
  struct Root {
    explicit Root(std::filesystem::path p) : path(std::move(p)) {}
    Root(const Root&) = delete;
    Root& operator=(const Root&) = delete;
    std::filesystem::path path;
    ~Root() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  // Destroyed at exit, after every test and the objects they keep.
  static std::map<std::string, Root> roots;
  auto it = roots.find(prefix);
  if (it == roots.end()) {
    it = roots.try_emplace(prefix, std::filesystem::temp_directory_path() /
                                       ("footfall_" + prefix + "_" + std::to_string(::getpid())))
             .first;
  }
  const std::filesystem::path dir = it->second.path / name;
  std::filesystem::create_directories(dir);
  return dir;
}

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
