#pragma once
// Command-line parsing shared by the hierarch subcommands: positional
// arguments, --flags and --options with values, each checked against what
// the subcommand accepts.
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace hierarch::cli {

/// A usage error: printed with the subcommand's usage, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CommandLine {
  std::vector<std::string> positional;
  std::set<std::string> flags;
  std::map<std::string, std::string> options;  ///< The last value of each option
  std::vector<std::pair<std::string, std::string>> ordered;  ///< Every option given, in order

  /// Every value of a repeatable option (e.g. --set), in order.
  std::vector<std::string> values(const std::string& name) const;

  bool has(const std::string& flag) const { return flags.count(flag) > 0; }
  std::string option(const std::string& name, const std::string& fallback) const;
  int intOption(const std::string& name, int fallback) const;
};

/// Parses args; every --name must be in `flags` (no value) or `options`
/// (takes the next argument as its value).
CommandLine parseCommandLine(const std::vector<std::string>& args, const std::set<std::string>& flags,
                             const std::set<std::string>& options);

}  // namespace hierarch::cli
