#pragma once
// The hierarch subcommands. Each returns the process exit code: 0 success,
// 1 a check that ran and failed, 2 bad input (usage, file, model).
#include <string>
#include <vector>

namespace hierarch::cli {

struct Subcommand {
  const char* group;  ///< e.g. "model"
  const char* name;   ///< e.g. "check"; "" for a one-word command such as "solve"
  const char* usage;
  const char* summary;
  int (*run)(const std::vector<std::string>& args);
};

int runModelInfo(const std::vector<std::string>& args);
int runModelCheck(const std::vector<std::string>& args);
int runSolve(const std::vector<std::string>& args);
int runSandboxRun(const std::vector<std::string>& args);
int runSandboxSweep(const std::vector<std::string>& args);
int runReplay(const std::vector<std::string>& args);

extern const char* const kModelInfoUsage;
extern const char* const kModelCheckUsage;
extern const char* const kSolveUsage;
extern const char* const kSandboxRunUsage;
extern const char* const kSandboxSweepUsage;
extern const char* const kReplayUsage;

}  // namespace hierarch::cli
