#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace footfall {

/// The running footfall program's own executable (for starting copies of itself).
std::filesystem::path SelfExecutable();

/// Starts `argv` (argv[0] is the program, looked up on PATH when it has no
/// slash) with stdout and stderr going to `log` (truncated), and returns its pid.
/// The child dies with its parent (Linux PR_SET_PDEATHSIG), so a killed sweep
/// leaves no orphaned runs behind, and starts with no signal blocked.
/// @throws InputError when the log cannot be opened or fork fails.
pid_t StartLogged(const std::vector<std::string>& argv, const std::filesystem::path& log);

/// Runs `argv` to its end, with its stdout in `*out` and stderr passed through.
/// @return its exit status (128 + signal number when killed; 127 when it
/// could not be started).
int RunCaptured(const std::vector<std::string>& argv, std::string* out);

/// "exited with status 3", "was killed by signal 9 (Killed)" for a waitpid status.
std::string DescribeExit(int status);

}  // namespace footfall
