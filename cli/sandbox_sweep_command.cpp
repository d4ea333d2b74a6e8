// `hierarch sandbox sweep SWEEP.yaml`: one scenario over a grid (and/or a list)
// of overrides, each case a `hierarch sandbox run --set ...` child process, up
// to `jobs` at once, then one table of chosen metrics (sweep.csv, sweep.md).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "command_line.hpp"
#include "commands.hpp"
#include "plugin_warnings.hpp"
#include "hierarch/config/config_node.hpp"
#include "hierarch/problem/controller.hpp"
#include "hierarch/sandbox/scenario.hpp"
#include "hierarch/sandbox/yaml_overrides.hpp"

extern char** environ;

namespace hierarch::cli {

const char* const kSandboxSweepUsage =
    "hierarch sandbox sweep SWEEP.yaml [--jobs N] [--out DIR] [--dry-run]\n"
    "  Runs the scenario of SWEEP.yaml (or each of a list) once per case: the cartesian product of\n"
    "  `grid:` (override path -> list of values) and `cases:` (a list of override maps), each case a\n"
    "  `hierarch sandbox run SCENARIO --set PATH=VALUE ... --no-replay` process in DIR/<case>/, up to\n"
    "  N at once (--jobs, else `jobs:`, default 2). Then writes DIR/sweep.csv and DIR/sweep.md: one row\n"
    "  per case, its status, its override values and the `metrics:` of its metrics.json (dotted paths,\n"
    "  e.g. phases.0.steady_state_error.elbow; a list element also by its `name`). DIR: --out, else\n"
    "  `output:` (relative to the current directory), else sandbox-out/sweeps/<sweep file stem>.\n"
    "  --dry-run: check the sweep and print each case's command without running it.\n"
    "  A failed case is a row with its status; exit code 0 when every case ran with every step\n"
    "  solved, 1 otherwise, 2 on bad input (docs/sandbox.md, \"Sweeps\").\n";

namespace {

namespace fs = std::filesystem;
using sandbox::YamlOverride;

struct Setting {
  std::string path;
  YAML::Node value;
  std::string origin;  ///< sweep.yaml:line
};

struct SweepCase {
  std::string name;  ///< its directory in the output
  std::size_t scenario = 0;  ///< index into Sweep::scenarios
  std::vector<Setting> settings;
  std::vector<std::string> argv;
  // Outcome
  std::string status = "not run", message;
  std::vector<std::string> metrics;  ///< as in metrics.json ("" when absent)
  double wall = 0.0;
};

struct Sweep {
  std::string file, output;
  std::vector<std::string> scenarios;  ///< resolved paths (`scenario:` a path or a list of paths)
  std::vector<std::string> scenario_labels;  ///< as written in the sweep file
  int jobs = 2;
  bool plots = false;
  std::vector<std::string> metrics;
  std::vector<std::string> columns;  ///< override paths, in the order they first appear
  std::vector<SweepCase> cases;
};

/// Shell quoting for command.txt and the command column.
std::string shellQuoted(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=./:,@%") ==
                        std::string::npos)
    return s;
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string commandText(const std::vector<std::string>& argv) {
  std::string out;
  for (const std::string& a : argv) out += (out.empty() ? "" : " ") + shellQuoted(a);
  return out;
}

/// A directory-name-safe rendering of the case's values: "regularization=1e-4,type=hqp".
std::string slug(const std::vector<Setting>& settings) {
  std::string out;
  for (const Setting& s : settings) {
    const std::size_t dot = s.path.rfind('.');
    std::string part = s.path.substr(dot + 1) + "=" + sandbox::overrideValueText(s.value);
    for (char& c : part)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' || c == '=')) c = '_';
    out += (out.empty() ? "" : "_") + part;
  }
  return out.size() > 80 ? out.substr(0, 80) : out;
}

/// The override maps of `cases:` (each a list of settings in file order).
std::vector<std::vector<Setting>> parseCases(const ConfigNode& root) {
  std::vector<std::vector<Setting>> out;
  for (const ConfigNode& c : root.sequence("cases", "case")) {
    if (!c.isMap()) c.fail("a case must be a map from override path to value (e.g. {controller.solver.type: hqp})");
    std::vector<Setting> settings;
    for (const auto& [path, value] : c.entries())
      settings.push_back({path, value.yaml(), sandbox::yamlNodeLocation(root.file(), value.yaml())});
    out.push_back(settings);
  }
  return out;
}

/// The cartesian product of `grid:`, the first key outermost.
std::vector<std::vector<Setting>> parseGrid(const ConfigNode& root) {
  std::vector<std::vector<Setting>> axes;
  const ConfigNode grid = root.child("grid", "grid");
  if (grid.valid()) {
    if (!grid.isMap()) grid.fail("expected a map from override path to a list of values");
    for (const auto& [path, values] : grid.entries()) {
      if (!values.isSequence() || values.yaml().size() == 0)
        values.fail("grid '" + path + "': expected a non-empty list of values, e.g. [0.01, 1e-4]");
      std::vector<Setting> axis;
      for (const YAML::Node& v : values.yaml()) axis.push_back({path, v, sandbox::yamlNodeLocation(root.file(), v)});
      axes.push_back(axis);
    }
  }
  std::vector<std::vector<Setting>> points{{}};
  for (const std::vector<Setting>& axis : axes) {
    std::vector<std::vector<Setting>> next;
    for (const std::vector<Setting>& p : points)
      for (const Setting& s : axis) {
        next.push_back(p);
        next.back().push_back(s);
      }
    points = next;
  }
  return points;
}

Sweep loadSweep(const std::string& path) {
  const ConfigNode root = ConfigNode::loadFile(path);
  if (!root.isMap()) root.fail("a sweep must be a map (scenario, grid, cases, metrics, jobs, output)");
  Sweep sweep;
  sweep.file = path;
  const ConfigNode scenario_node = root.child("scenario", "scenario");
  if (!scenario_node.valid()) root.fail("missing required key 'scenario' (a scenario YAML path, or a list of them)");
  if (scenario_node.isScalar()) {
    sweep.scenario_labels.push_back(scenario_node.yaml().Scalar());
  } else if (scenario_node.isSequence() && scenario_node.yaml().size() > 0) {
    for (const YAML::Node& n : scenario_node.yaml()) {
      if (!n.IsScalar()) scenario_node.fail("expected a list of scenario YAML paths");
      sweep.scenario_labels.push_back(n.Scalar());
    }
  } else {
    root.failAt("scenario", "expected a scenario YAML path (relative to the sweep file) or a non-empty list of them");
  }
  for (const std::string& label : sweep.scenario_labels) {
    fs::path scenario = label;
    if (scenario.is_relative()) scenario = fs::path(root.directory()) / scenario;
    sweep.scenarios.push_back(scenario.lexically_normal().string());
  }
  sweep.jobs = root.boundedInt("jobs", 2, 1, 64);
  sweep.output = root.get<std::string>("output", "");
  sweep.plots = root.get<bool>("plots", false);
  const ConfigNode metrics = root.child("metrics", "metrics");
  if (!metrics.isSequence() || metrics.yaml().size() == 0)
    root.failAt("metrics", "expected a non-empty list of metrics.json keys (e.g. [integrated_jerk_total])");
  for (const YAML::Node& m : metrics.yaml()) {
    if (!m.IsScalar()) metrics.fail("expected a list of metric names");
    sweep.metrics.push_back(m.Scalar());
  }
  std::vector<std::vector<Setting>> cases = parseCases(root);
  const std::vector<std::vector<Setting>> grid = parseGrid(root);
  root.checkNoUnknownKeys();
  if (cases.empty()) cases.push_back({});
  for (std::size_t k = 0; k < sweep.scenarios.size(); ++k)
  for (const std::vector<Setting>& c : cases)
    for (const std::vector<Setting>& g : grid) {
      SweepCase sc;
      sc.scenario = k;
      sc.settings = c;
      for (const Setting& s : g) {
        for (const Setting& other : c)
          if (other.path == s.path)
            throw ConfigError(other.origin + ": override '" + s.path + "' is set by both a case and the grid (" +
                              s.origin + ")");
        sc.settings.push_back(s);
      }
      sweep.cases.push_back(sc);
    }
  if (sweep.cases.size() > 10000) root.fail("more than 10000 cases (" + std::to_string(sweep.cases.size()) + ")");
  // A scenario's part of its cases' names: the file stem, with its directory
  // when two scenarios share a stem (h1.yaml, icub/h1.yaml: h1, icub_h1).
  std::vector<std::string> stems, scenario_names;
  for (const std::string& p : sweep.scenarios) stems.push_back(fs::path(p).stem().string());
  for (std::size_t i = 0; i < stems.size(); ++i)
    scenario_names.push_back(std::count(stems.begin(), stems.end(), stems[i]) > 1
                                 ? fs::path(sweep.scenarios[i]).parent_path().filename().string() + "_" + stems[i]
                                 : stems[i]);
  const int width = std::max<int>(3, static_cast<int>(std::to_string(sweep.cases.size() - 1).size()));
  for (std::size_t i = 0; i < sweep.cases.size(); ++i) {
    SweepCase& c = sweep.cases[i];
    std::string index = std::to_string(i);
    index.insert(0, static_cast<std::size_t>(width) - std::min<std::size_t>(width, index.size()), '0');
    std::string values = slug(c.settings);
    if (sweep.scenarios.size() > 1) values = scenario_names[c.scenario] + (values.empty() ? "" : "_" + values);
    c.name = values.empty() ? index : index + "_" + values;
    for (const Setting& s : c.settings)
      if (std::find(sweep.columns.begin(), sweep.columns.end(), s.path) == sweep.columns.end())
        sweep.columns.push_back(s.path);
  }
  return sweep;
}

/// The scenario and its controller as a case would build them (the
/// controller too: its unknown keys are found only when it is built).
void buildCase(const std::string& scenario_path, const sandbox::ScenarioOverrides& overrides) {
  const sandbox::Scenario scenario = sandbox::loadScenario(scenario_path, overrides);
  Controller::fromConfig(scenario.controller, {}, pluginRegistry());
}

/// Each case's overrides applied to the scenario and its controller, both
/// built: a path that does not fit (OverrideError), or a new key that the
/// scenario or the controller does not know, is bad input naming the sweep
/// file's line; any other problem of an edited case is that case's failure.
void checkOverrides(const Sweep& sweep) {
  for (const std::string& scenario : sweep.scenarios) buildCase(scenario, {});  // each scenario itself must run
  for (const SweepCase& c : sweep.cases) {
    sandbox::ScenarioOverrides overrides;
    for (const Setting& s : c.settings) sandbox::addOverride(overrides, s.path, s.value, s.origin);
    try {
      buildCase(sweep.scenarios[c.scenario], overrides);
    } catch (const sandbox::OverrideError&) {
      throw;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      for (const Setting& s : c.settings) {
        const std::string key = s.path.substr(s.path.rfind('.') + 1);
        if (what.find("unknown key '" + key + "'") != std::string::npos)
          throw ConfigError(s.origin + ": override '" + s.path + "': a new key '" + key + "' that is not known there: " +
                            what);
      }
      // otherwise reported by the case's run
    } catch (const std::exception&) {
      // reported by the case's run (a model or registry error of the edited case)
    }
  }
}

/// The value at a dotted path of metrics.json: keys of objects, indices of
/// lists (-1: the last), or the `name` of a list element
/// ("phases.2▷1▷3.steady_state_error.elbow", "phases.-1.steady_state_error.posture").
bool metricValue(const YAML::Node& root, const std::string& path, std::string& out) {
  std::vector<YAML::Node> chain{root};
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string segment = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const YAML::Node& node = chain.back();
    if (node.IsMap()) {
      const YAML::Node child = node[segment];
      if (!child.IsDefined()) return false;
      chain.push_back(child);
    } else if (node.IsSequence()) {
      bool found = false;
      const bool negative = segment.size() > 1 && segment[0] == '-';
      const std::string digits_part = negative ? segment.substr(1) : segment;
      const bool digits = !digits_part.empty() && digits_part.size() < 10 &&
                          digits_part.find_first_not_of("0123456789") == std::string::npos;
      const std::size_t n = digits ? std::stoul(digits_part) : 0;
      if (digits && (negative ? n >= 1 && n <= node.size() : n < node.size())) {
        chain.push_back(node[negative ? node.size() - n : n]);  // -1: the last element
        found = true;
      } else {
        for (const YAML::Node& e : node)
          if (e.IsMap() && e["name"].IsDefined() && e["name"].IsScalar() && e["name"].Scalar() == segment) {
            chain.push_back(e);
            found = true;
            break;
          }
      }
      if (!found) return false;
    } else {
      return false;
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  const YAML::Node& value = chain.back();
  if (value.IsNull()) out = "null";
  else out = sandbox::overrideValueText(value);
  return true;
}

/// The line of the child's output that says what went wrong.
std::string failureMessage(const fs::path& output) {
  std::ifstream in(output);
  std::string line, last, found;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (found.empty() && (line.rfind("error: ", 0) == 0 || line.rfind("hierarch sandbox run: ", 0) == 0 ||
                          line.find("control steps were not solved") != std::string::npos))
      found = line.rfind("error: ", 0) == 0 ? line.substr(7) : line;
    if (line.rfind("progress:", 0) != 0) last = line;
  }
  return found.empty() ? last : found;
}

pid_t spawnCase(const SweepCase& c, const fs::path& dir) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = (dir / "run.txt").string();
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, STDIN_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : c.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + c.argv[0] + ": " + std::strerror(rc));
  return pid;
}

void finishCase(SweepCase& c, int wait_status, const fs::path& dir, const std::vector<std::string>& metrics) {
  if (WIFEXITED(wait_status)) {
    const int code = WEXITSTATUS(wait_status);
    c.status = code == 0 ? "ok" : code == 1 ? "unsolved steps" : code == 2 ? "error" : "exit " + std::to_string(code);
  } else if (WIFSIGNALED(wait_status)) {
    c.status = "crashed (signal " + std::to_string(WTERMSIG(wait_status)) + ", " + strsignal(WTERMSIG(wait_status)) + ")";
  }
  if (c.status != "ok") c.message = failureMessage(dir / "run.txt");
  c.metrics.assign(metrics.size(), "");
  const fs::path json = dir / "metrics.json";
  if (c.status != "ok" && c.status != "unsolved steps") return;
  try {
    const YAML::Node m = YAML::LoadFile(json.string());
    for (std::size_t i = 0; i < metrics.size(); ++i)
      if (!metricValue(m, metrics[i], c.metrics[i]))
        c.message += std::string(c.message.empty() ? "" : "; ") + "no metric '" + metrics[i] + "' in metrics.json";
  } catch (const YAML::Exception& e) {
    c.status = "error";
    c.message = json.string() + ": " + (fs::exists(json) ? "cannot be read: " + e.msg : "no such file");
  }
}

/// Runs every case, up to `jobs` at once, in the order of the table.
void runCases(Sweep& sweep, const fs::path& out, int jobs) {
  std::map<pid_t, std::pair<std::size_t, std::chrono::steady_clock::time_point>> running;
  std::size_t next = 0, done = 0;
  while (done < sweep.cases.size()) {
    while (next < sweep.cases.size() && static_cast<int>(running.size()) < jobs) {
      SweepCase& c = sweep.cases[next];
      const fs::path dir = out / c.name;
      fs::remove_all(dir);  // no stale metrics.json of an earlier sweep
      fs::create_directories(dir);
      std::ofstream(dir / "command.txt") << commandText(c.argv) << "\n";
      try {
        running[spawnCase(c, dir)] = {next, std::chrono::steady_clock::now()};
      } catch (const std::runtime_error& e) {  // a row of the table, as any failed case
        c.status = "error";
        c.message = e.what();
        c.metrics.assign(sweep.metrics.size(), "");
        ++done;
        std::printf("[%zu/%zu] %s: %s: %s\n", done, sweep.cases.size(), c.name.c_str(), c.status.c_str(), e.what());
      }
      ++next;
    }
    if (running.empty()) continue;
    int wait_status = 0;
    const pid_t pid = waitpid(-1, &wait_status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    SweepCase& c = sweep.cases[it->second.first];
    c.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
    finishCase(c, wait_status, out / c.name, sweep.metrics);
    running.erase(it);
    ++done;
    std::printf("[%zu/%zu] %s: %s (%.1f s)%s%s\n", done, sweep.cases.size(), c.name.c_str(), c.status.c_str(), c.wall,
                c.message.empty() ? "" : ": ", c.message.c_str());
    std::fflush(stdout);
  }
}

/// "scenario `a.yaml`" or "scenarios `a.yaml`, `b.yaml`".
std::string scenarioList(const Sweep& sweep) {
  std::string out = sweep.scenarios.size() > 1 ? "scenarios " : "scenario ";
  for (std::size_t i = 0; i < sweep.scenarios.size(); ++i) out += (i ? ", `" : "`") + sweep.scenarios[i] + "`";
  return out;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// A number to 4 significant digits (integers and non-numbers as they are).
std::string shortNumber(const std::string& s) {
  if (s.empty() || s.find_first_of(".eE") == std::string::npos) return s;
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !std::isfinite(x)) return s;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

std::string mdCell(std::string s) {
  std::string out;
  for (const char c : s) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

std::string valueOf(const SweepCase& c, const std::string& path) {
  for (const Setting& s : c.settings)
    if (s.path == path) return sandbox::overrideValueText(s.value);
  return "";
}

std::string metricOf(const SweepCase& c, std::size_t i) { return i < c.metrics.size() ? c.metrics[i] : ""; }

void writeTables(const Sweep& sweep, const fs::path& out) {
  std::ofstream csv(out / "sweep.csv");
  const bool many = sweep.scenarios.size() > 1;
  csv << "case,status" << (many ? ",scenario" : "");
  for (const std::string& p : sweep.columns) csv << "," << csvField(p);
  for (const std::string& m : sweep.metrics) csv << "," << csvField(m);
  csv << ",message,command\n";
  for (const SweepCase& c : sweep.cases) {
    csv << csvField(c.name) << "," << csvField(c.status);
    if (many) csv << "," << csvField(sweep.scenario_labels[c.scenario]);
    for (const std::string& p : sweep.columns) csv << "," << csvField(valueOf(c, p));
    for (std::size_t i = 0; i < sweep.metrics.size(); ++i) csv << "," << csvField(metricOf(c, i));
    csv << "," << csvField(c.message) << "," << csvField(commandText(c.argv)) << "\n";
  }

  bool any_message = false;
  for (const SweepCase& c : sweep.cases) any_message = any_message || !c.message.empty();
  std::ofstream md(out / "sweep.md");
  md << "`hierarch sandbox sweep " << sweep.file << "` (" << scenarioList(sweep) << ", " << sweep.cases.size()
     << " cases; each case's command in " << (out / "<case>" / "command.txt").string() << "):\n\n";
  md << "| case | status |" << (many ? " scenario |" : "");
  for (const std::string& p : sweep.columns) md << " `" << mdCell(p) << "` |";
  for (const std::string& m : sweep.metrics) md << " `" << mdCell(m) << "` |";
  if (any_message) md << " message |";
  md << "\n|---|---|" << (many ? "---|" : "");
  for (std::size_t i = 0; i < sweep.columns.size(); ++i) md << "---|";
  for (std::size_t i = 0; i < sweep.metrics.size(); ++i) md << "---:|";
  if (any_message) md << "---|";
  md << "\n";
  for (const SweepCase& c : sweep.cases) {
    md << "| " << mdCell(c.name) << " | " << mdCell(c.status) << " |";
    if (many) md << " " << mdCell(sweep.scenario_labels[c.scenario]) << " |";
    for (const std::string& p : sweep.columns) md << " " << mdCell(valueOf(c, p)) << " |";
    for (std::size_t i = 0; i < sweep.metrics.size(); ++i) md << " " << mdCell(shortNumber(metricOf(c, i))) << " |";
    if (any_message) md << " " << mdCell(c.message) << " |";
    md << "\n";
  }
}

}  // namespace

int runSandboxSweep(const std::vector<std::string>& args) {
  const CommandLine cl = parseCommandLine(args, {"--dry-run"}, {"--jobs", "--out"});
  if (cl.positional.size() != 1) throw UsageError("expects exactly one sweep file");
  Sweep sweep = loadSweep(cl.positional[0]);
  const int jobs = cl.intOption("--jobs", sweep.jobs);
  if (jobs < 1 || jobs > 64) throw UsageError("--jobs expects 1 to 64 processes, got " + std::to_string(jobs));
  const fs::path out = cl.options.count("--out")  ? fs::path(cl.option("--out", ""))
                       : !sweep.output.empty()    ? fs::path(sweep.output)
                                                  : fs::path("sandbox-out") / "sweeps" / fs::path(sweep.file).stem();
  checkOverrides(sweep);

  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the hierarch executable (/proc/self/exe): " + ec.message());
  for (SweepCase& c : sweep.cases) {
    c.argv = {self.string(), "sandbox", "run", sweep.scenarios[c.scenario], "--out", (out / c.name).string(), "--no-replay"};
    if (!sweep.plots) c.argv.push_back("--no-plots");
    for (const Setting& s : c.settings) {
      c.argv.push_back("--set");
      c.argv.push_back(s.path + "=" + sandbox::overrideValueText(s.value));
    }
  }
  if (cl.has("--dry-run")) {
    std::printf("%zu cases of %s:\n", sweep.cases.size(), scenarioList(sweep).c_str());
    for (const SweepCase& c : sweep.cases) std::printf("  %s: %s\n", c.name.c_str(), commandText(c.argv).c_str());
    return 0;
  }
  fs::create_directories(out);
  std::printf("sweep %s: %zu cases of %s, %d at once, into %s\n", sweep.file.c_str(), sweep.cases.size(),
              scenarioList(sweep).c_str(), jobs, out.string().c_str());
  std::fflush(stdout);
  runCases(sweep, out, jobs);
  writeTables(sweep, out);
  int failed = 0;
  for (const SweepCase& c : sweep.cases) failed += c.status == "ok" ? 0 : 1;
  std::printf("%d of %zu cases ok; table in %s and %s\n", static_cast<int>(sweep.cases.size()) - failed,
              sweep.cases.size(), (out / "sweep.md").string().c_str(), (out / "sweep.csv").string().c_str());
  return failed == 0 ? 0 : 1;
}

}  // namespace hierarch::cli
