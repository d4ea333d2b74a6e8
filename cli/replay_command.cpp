// `hierarch replay OUT_DIR`: the browser replay page of an existing run.
#include <cstdio>
#include <cstdlib>

#include "command_line.hpp"
#include "commands.hpp"
#include "hierarch/sandbox/replay_assets.hpp"
#include "hierarch/sandbox/replay_page.hpp"

namespace hierarch::cli {

const char* const kReplayUsage =
    "hierarch replay OUT_DIR [--out FILE] [--rate HZ]\n"
    "  Writes OUT_DIR/replay.html (or FILE), the browser replay of the run in OUT_DIR (the output\n"
    "  directory of `hierarch sandbox run`: log.csv, scene.json, events.csv; docs/replay.md): one\n"
    "  self-contained page that opens offline. --rate: the page's samples per second of the log\n"
    "  (default 100; 0 keeps every row). Exit code 0, or 2 on bad input or a build without the\n"
    "  replay page's assets.\n";

namespace {

double rateOption(const CommandLine& cl) {
  const std::string text = cl.option("--rate", "100");
  char* end = nullptr;
  const double rate = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(rate >= 0.0) || rate > 1e6)
    throw UsageError("--rate expects a number of samples per second >= 0, got '" + text + "'");
  return rate;
}

}  // namespace

int runReplay(const std::vector<std::string>& args) {
  const CommandLine cl = parseCommandLine(args, {}, {"--out", "--rate"});
  if (cl.positional.size() != 1) throw UsageError("expects exactly one run directory");
  sandbox::ReplayPageOptions options;
  options.rate_hz = rateOption(cl);
  options.output = cl.option("--out", "");
  options.assets_dir = sandbox::replayAssetsDirectory();
  if (options.assets_dir.empty()) {
    std::fprintf(stderr,
                 "hierarch replay: this build has no replay page assets (node and npm were not available when it "
                 "was configured, or -DHIERARCH_BUILD_REPLAY=OFF; docs/replay.md); set HIERARCH_REPLAY_ASSETS to a "
                 "directory with page.html and replay.js, or reconfigure with npm\n");
    return 2;
  }
  try {
    const sandbox::ReplayPage page = sandbox::writeReplayPage(cl.positional[0], options);
    std::printf("replay page %s: %d log rows, %.1f MB\n", page.path.c_str(), page.rows, page.bytes / 1e6);
  } catch (const sandbox::ReplayError& e) {
    std::fprintf(stderr, "hierarch replay: %s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace hierarch::cli
