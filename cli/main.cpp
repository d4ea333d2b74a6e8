// hierarch: the command line of the Hierarch SDK.
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "hierarch/config/config_error.hpp"
#include "hierarch/model/model_error.hpp"
#include "hierarch/registry/plugin_registry.hpp"

namespace {

using hierarch::cli::Subcommand;

const Subcommand kCommands[] = {
    {"model", "info", hierarch::cli::kModelInfoUsage,
     "DoF, joints and limits, frames, mass and CoM of a URDF", hierarch::cli::runModelInfo},
    {"model", "check", hierarch::cli::kModelCheckUsage,
     "verify the rigid-body algorithms on a URDF against Bullet and finite differences",
     hierarch::cli::runModelCheck},
    {"solve", "", hierarch::cli::kSolveUsage,
     "solve one control instant of a YAML configuration", hierarch::cli::runSolve},
    {"sandbox", "run", hierarch::cli::kSandboxRunUsage,
     "run a scenario in closed loop in the Bullet sandbox (log, metrics, plots, replay page)", hierarch::cli::runSandboxRun},
    {"sandbox", "sweep", hierarch::cli::kSandboxSweepUsage,
     "run a scenario over a grid of overrides, several processes at once, into one table of metrics",
     hierarch::cli::runSandboxSweep},
    {"replay", "", hierarch::cli::kReplayUsage,
     "write the browser replay page of an existing sandbox run", hierarch::cli::runReplay},
};

void printHelp(std::ostream& out) {
  out << "usage: hierarch <group> <command> [arguments]\n\ncommands:\n";
  for (const Subcommand& c : kCommands) {
    const std::string command = std::string(c.group) + (*c.name ? std::string(" ") + c.name : "");
    out << "  " << command << std::string(command.size() < 14 ? 14 - command.size() : 1, ' ') << c.summary << "\n";
  }
  out << "\n'hierarch <command> --help' shows a command's arguments.\n";
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printHelp(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  for (const Subcommand& c : kCommands) {
    const bool one_word = *c.name == '\0';
    if (args[0] != c.group || (!one_word && (args.size() < 2 || args[1] != c.name))) continue;
    const std::vector<std::string> rest(args.begin() + (one_word ? 1 : 2), args.end());
    if (!rest.empty() && (rest[0] == "--help" || rest[0] == "-h")) {
      std::cout << "usage: " << c.usage;
      return 0;
    }
    try {
      return c.run(rest);
    } catch (const hierarch::cli::UsageError& e) {
      std::cerr << "hierarch " << c.group << (*c.name ? " " : "") << c.name << ": " << e.what() << "\nusage: " << c.usage;
      return 2;
    } catch (const hierarch::ConfigError& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    } catch (const hierarch::RegistryError& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    } catch (const hierarch::ModelError& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
  }
  std::cerr << "hierarch: unknown command '" << args[0] << (args.size() > 1 ? " " + args[1] : "") << "'\n";
  printHelp(std::cerr);
  return 2;
}
