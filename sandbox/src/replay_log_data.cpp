#include "hierarch/sandbox/replay_log_data.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "hierarch/io/json_writer.hpp"

namespace hierarch::sandbox {
namespace {

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

/// q0 ... q6: the floating base's coordinates.
bool isBaseCoordinate(const std::string& name) {
  if (name.size() < 2 || name[0] != 'q') return false;
  for (std::size_t i = 1; i < name.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return false;
  return true;
}

/// A value as the page carries it: %.6g, null for NaN.
std::string numberText(double x) {
  if (!std::isfinite(x)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

/// The column's values in the kept rows; one value when they all read the same.
template <typename Log>
void appendColumn(std::string& out, const Log& log, int c, const std::vector<int>& rows) {
  std::vector<std::string> values;
  values.reserve(rows.size());
  bool constant = true;
  for (const int r : rows) {
    values.push_back(numberText(log.at(r, c)));
    constant = constant && values.back() == values.front();
  }
  if (constant) {
    out += values.front();
    return;
  }
  out += '[';
  for (std::size_t k = 0; k < values.size(); ++k) out += (k ? "," : "") + values[k];
  out += ']';
}

}  // namespace

bool isReplayColumn(const std::string& name) {
  static const char* const kPrefixes[] = {"q_", "err_", "alpha_", "contact_", "pos_", "target_", "table_height_", "force_"};
  if (name == "phase" || name == "status_ok" || isBaseCoordinate(name)) return true;
  for (const char* p : kPrefixes)
    if (startsWith(name, p)) return true;
  return false;
}

template <typename Log>
std::vector<int> decimatedRows(const Log& log, int time_col, double rate_hz) {
  std::vector<int> rows;
  const int n = log.numRows();
  const double period = rate_hz > 0.0 ? 1.0 / rate_hz : 0.0;
  double next = -INFINITY;
  for (int r = 0; r < n; ++r) {
    const double t = log.at(r, time_col);
    if (t >= next - 1e-9 * period || r == n - 1) {
      rows.push_back(r);
      next = t + period;
    }
  }
  return rows;
}

template <typename Log>
std::string replayLogJson(const Log& log, double rate_hz) {
  const int time_col = log.column("time");
  if (time_col < 0) throw std::runtime_error("the log has no 'time' column");
  const std::vector<int> rows = decimatedRows(log, time_col, rate_hz);
  std::string out = "{\"rate\":" + numberText(rate_hz);
  out += ",\"rows\":" + std::to_string(rows.size()) + ",\"time\":[";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k) out += ',';
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", log.at(rows[k], time_col));
    out += buffer;
  }
  out += "],\"columns\":{";
  bool first = true;
  for (int c = 0; c < log.numColumns() && !rows.empty(); ++c) {
    if (!isReplayColumn(log.columnName(c))) continue;
    if (!first) out += ',';
    first = false;
    out += JsonWriter().value(log.columnName(c)).str() + ':';
    appendColumn(out, log, c, rows);
  }
  out += "}}";
  return out;
}

template std::vector<int> decimatedRows(const LogTable&, int, double);
template std::vector<int> decimatedRows(const SimulationLog&, int, double);
template std::string replayLogJson(const LogTable&, double);
template std::string replayLogJson(const SimulationLog&, double);

}  // namespace hierarch::sandbox
