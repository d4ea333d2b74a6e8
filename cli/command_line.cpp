#include "command_line.hpp"

namespace hierarch::cli {

std::string CommandLine::option(const std::string& name, const std::string& fallback) const {
  const auto it = options.find(name);
  return it == options.end() ? fallback : it->second;
}

std::vector<std::string> CommandLine::values(const std::string& name) const {
  std::vector<std::string> out;
  for (const auto& [key, value] : ordered)
    if (key == name) out.push_back(value);
  return out;
}

int CommandLine::intOption(const std::string& name, int fallback) const {
  const auto it = options.find(name);
  if (it == options.end()) return fallback;
  try {
    std::size_t used = 0;
    const int x = std::stoi(it->second, &used);
    if (used != it->second.size()) throw std::invalid_argument(it->second);
    return x;
  } catch (const std::exception&) {
    throw UsageError("option " + name + " expects an integer, got '" + it->second + "'");
  }
}

CommandLine parseCommandLine(const std::vector<std::string>& args, const std::set<std::string>& flags,
                             const std::set<std::string>& options) {
  CommandLine out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) {
      out.positional.push_back(a);
    } else if (flags.count(a)) {
      out.flags.insert(a);
    } else if (options.count(a)) {
      if (i + 1 >= args.size()) throw UsageError("option " + a + " expects a value");
      out.options[a] = args[++i];
      out.ordered.emplace_back(a, args[i]);
    } else {
      throw UsageError("unknown option '" + a + "'");
    }
  }
  return out;
}

}  // namespace hierarch::cli
