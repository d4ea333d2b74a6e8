#include "hierarch/sandbox/replay_page.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hierarch/io/json_writer.hpp"
#include "hierarch/sandbox/log_table.hpp"
#include "hierarch/sandbox/replay_log_data.hpp"

namespace hierarch::sandbox {
namespace {

const char* const kDataMarker = "/*HIERARCH_REPLAY_DATA*/";
const char* const kScriptMarker = "/*HIERARCH_REPLAY_SCRIPT*/";

std::string readFile(const std::filesystem::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReplayError(path.string() + ": cannot read " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Inside a <script> element nothing may read as its end tag. JSON: "</"
/// becomes "<\/", the same text in a JSON string (the only place '<' can be).
std::string escapeJsonForScript(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

/// JavaScript: "</script" (any case) becomes "<\/script", the same text in a
/// string, template or regular-expression literal (esbuild writes it so already).
std::string escapeScriptForScript(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] != '<' || i + 8 > text.size() || text[i + 1] != '/') continue;
    std::string word = text.substr(i + 2, 6);
    for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (word == "script") out += '\\';
  }
  return out;
}

/// A JSON string literal (JsonWriter's escaping).
std::string jsonString(const std::string& text) { return JsonWriter().value(text).str(); }

/// events.csv ("time,\"text\"" rows) as a JSON array of {time, text}; [] without the file.
std::string eventsJson(const std::filesystem::path& path) {
  std::string out = "[";
  std::ifstream in(path);
  std::string line;
  for (int n = 0; std::getline(in, line); ++n) {
    const std::size_t comma = line.find(',');
    if (n == 0 || comma == std::string::npos) continue;  // the header
    std::string text = line.substr(comma + 1);
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"') text = text.substr(1, text.size() - 2);
    char time[32];
    std::snprintf(time, sizeof time, "%.9g", std::atof(line.substr(0, comma).c_str()));
    out += std::string(out.size() > 1 ? "," : "") + "{\"time\":" + time + ",\"text\":" + jsonString(text) + "}";
  }
  return out + "]";
}

/// The template with its two markers replaced (each found in the template itself).
std::string fillTemplate(const std::string& page, const std::string& template_path, const std::string& data,
                         const std::string& script) {
  const std::size_t data_at = page.find(kDataMarker), script_at = page.find(kScriptMarker);
  if (data_at == std::string::npos || script_at == std::string::npos || script_at < data_at)
    throw ReplayError(template_path + ": expected the markers " + kDataMarker + " and then " + kScriptMarker);
  const std::size_t data_end = data_at + std::string(kDataMarker).size();
  const std::size_t script_end = script_at + std::string(kScriptMarker).size();
  return page.substr(0, data_at) + escapeJsonForScript(data) + page.substr(data_end, script_at - data_end) +
         escapeScriptForScript(script) + page.substr(script_end);
}

std::string checkedSceneJson(const std::filesystem::path& path) {
  std::string scene = readFile(path, "the run's scene description (written by hierarch sandbox run)");
  const std::size_t first = scene.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || scene[first] != '{') throw ReplayError(path.string() + ": not a JSON object");
  return scene;
}

/// The run's JSON of a log (a LogTable or the SimulationLog), errors naming `where`.
template <typename Log>
std::string logJson(const Log& log, double rate_hz, const std::string& where) {
  try {
    return replayLogJson(log, rate_hz);
  } catch (const std::runtime_error& e) {
    throw ReplayError(where + ": " + e.what());
  }
}

std::filesystem::path checkedRunDirectory(const std::string& run_dir) {
  const std::filesystem::path dir(run_dir);
  if (!std::filesystem::is_directory(dir)) throw ReplayError(run_dir + ": not a directory");
  return dir;
}

/// The page of a run directory, its log already in JSON.
ReplayPage writePage(const std::filesystem::path& dir, const std::string& log_json, int rows,
                     const ReplayPageOptions& options) {
  const std::string scene = checkedSceneJson(dir / "scene.json");
  const std::filesystem::path assets(options.assets_dir);
  const std::string template_path = (assets / "page.html").string();
  const std::string data =
      "{\"scene\":" + scene + ",\"events\":" + eventsJson(dir / "events.csv") + ",\"log\":" + log_json + "}";
  const std::string page = fillTemplate(readFile(template_path, "the replay page template"), template_path, data,
                                        readFile(assets / "replay.js", "the replay page script"));
  ReplayPage result;
  result.path = options.output.empty() ? (dir / "replay.html").string() : options.output;
  std::ofstream out(result.path, std::ios::binary);
  out << page;
  if (!out.flush()) throw ReplayError(result.path + ": cannot write the page");
  result.bytes = page.size();
  result.rows = rows;
  return result;
}

}  // namespace

ReplayPage writeReplayPage(const std::string& run_dir, const ReplayPageOptions& options) {
  const std::filesystem::path dir = checkedRunDirectory(run_dir);
  const std::filesystem::path log_path = dir / "log.csv";
  if (!std::filesystem::is_regular_file(log_path))
    throw ReplayError(log_path.string() + ": no such file (not the output directory of a sandbox run?)");
  LogTable log;
  try {
    log = LogTable::read(log_path.string());
  } catch (const std::runtime_error& e) {
    throw ReplayError(e.what());
  }
  const std::string json = logJson(log, options.rate_hz, log_path.string());
  return writePage(dir, json, static_cast<int>(decimatedRows(log, log.column("time"), options.rate_hz).size()), options);
}

ReplayPage writeReplayPage(const std::string& run_dir, const SimulationLog& log, const ReplayPageOptions& options) {
  const std::filesystem::path dir = checkedRunDirectory(run_dir);
  const std::string json = logJson(log, options.rate_hz, "the run's log");
  return writePage(dir, json, static_cast<int>(decimatedRows(log, log.column("time"), options.rate_hz).size()), options);
}

}  // namespace hierarch::sandbox
