#pragma once
// Runs the hierarch command line (path in HIERARCH_CLI) and captures its
// combined output and exit code.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace hierarch::test {

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

/// `environment`: "NAME=value ..." assignments for the command's environment.
inline CliRun runCli(const std::string& arguments, const std::string& environment = "") {
  const std::string command = (environment.empty() ? "" : environment + " ") + HIERARCH_CLI + " " + arguments + " 2>&1";
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) run.output += buffer.data();
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

/// Writes content to a file in the temporary directory; returns its path.
inline std::string writeTempFile(const std::string& name, const std::string& content) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / ("hierarch_cli_test_" + name);
  std::ofstream(path) << content;
  return path.string();
}

}  // namespace hierarch::test
