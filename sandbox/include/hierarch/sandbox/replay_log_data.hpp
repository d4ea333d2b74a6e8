#pragma once
// The part of a run's log that the replay page carries (docs/replay.md): the
// columns it draws (time, phase, q, err_, alpha_, contact_, pos_, target_,
// table_height_, force_, status_ok), decimated to a rate, as JSON
// {"rate", "rows", "time": [...], "columns": {name: [...] | constant}}.
// Values at 6 significant digits; a column that reads the same in every kept
// row is one number (or null); NaN is null.
#include <string>
#include <vector>

#include "hierarch/sandbox/log_table.hpp"
#include "hierarch/sandbox/simulation_log.hpp"

namespace hierarch::sandbox {

/// Whether the page carries the log column `name`.
bool isReplayColumn(const std::string& name);

// Log: a LogTable (log.csv read back) or the run's own SimulationLog.

/// Rows kept for a page at `rate_hz`: the first, then each first row at or
/// after the previous kept time + 1/rate_hz, and the last. rate_hz <= 0: all.
template <typename Log>
std::vector<int> decimatedRows(const Log& log, int time_col, double rate_hz);

/// The JSON object described above. Throws std::runtime_error when the log
/// has no `time` column.
template <typename Log>
std::string replayLogJson(const Log& log, double rate_hz);

}  // namespace hierarch::sandbox
