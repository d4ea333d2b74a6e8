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

void appendNumber(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  out += buffer;
}

/// Same value (NaN equal to NaN) in every kept row.
template <typename Log>
bool isConstant(const Log& log, int c, const std::vector<int>& rows) {
  const double first = log.at(rows.front(), c);
  for (const int r : rows) {
    const double x = log.at(r, c);
    if (!(x == first || (std::isnan(x) && std::isnan(first)))) return false;
  }
  return true;
}

template <typename Log>
void appendColumn(std::string& out, const Log& log, int c, const std::vector<int>& rows) {
  if (isConstant(log, c, rows)) {
    appendNumber(out, log.at(rows.front(), c));
    return;
  }
  out += '[';
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k) out += ',';
    appendNumber(out, log.at(rows[k], c));
  }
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
  std::string out = "{\"rate\":";
  appendNumber(out, rate_hz);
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
