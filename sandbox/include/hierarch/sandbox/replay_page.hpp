#pragma once
// DIR/replay.html: the browser replay of a run (docs/replay.md), one
// self-contained file that opens offline — the page template with the bundled
// script and the run's data inlined: scene.json, events.csv and the log
// decimated to `rate_hz` (replay_log_data.hpp).
#include <cstddef>
#include <stdexcept>
#include <string>

#include "hierarch/sandbox/simulation_log.hpp"

namespace hierarch::sandbox {

/// A run directory or the assets that cannot make a page; the message names the file.
class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReplayPageOptions {
  std::string assets_dir;  ///< page.html and replay.js (replay_assets.hpp)
  std::string output;      ///< "" = RUN_DIR/replay.html
  double rate_hz = 100.0;  ///< the page's sampling of the log; <= 0: every row
};

struct ReplayPage {
  std::string path;
  std::size_t bytes = 0;
  int rows = 0;  ///< log rows in the page
};

/// Reads RUN_DIR/log.csv, scene.json and events.csv (optional) and writes
/// the page. Throws ReplayError when a file is missing or malformed.
ReplayPage writeReplayPage(const std::string& run_dir, const ReplayPageOptions& options);
/// The same with the run's own log in place of RUN_DIR/log.csv (the end of a run).
ReplayPage writeReplayPage(const std::string& run_dir, const SimulationLog& log, const ReplayPageOptions& options);

}  // namespace hierarch::sandbox
