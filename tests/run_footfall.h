#pragma once

// Runs the footfall program as a user does (tests of its command line).
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace footfall {

struct FootfallResult {
  int exit_code{-1};
  std::string output;  // stdout and stderr together
};

/// The program ctest built (FOOTFALL_BIN); run the tests through ctest.
inline std::string FootfallBinary() {
  const char* bin = std::getenv("FOOTFALL_BIN");
  if (bin == nullptr) ADD_FAILURE() << "FOOTFALL_BIN is not set (ctest sets it)";
  return bin ? bin : "footfall";
}

/// `footfall ARGUMENTS` through the shell, to its end.
inline FootfallResult RunFootfall(const std::string& arguments) {
  const std::string command = FootfallBinary() + " " + arguments + " 2>&1";
  FootfallResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) {
    result.output.append(buffer.data(), n);
  }
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace footfall
