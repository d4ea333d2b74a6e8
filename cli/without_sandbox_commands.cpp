// `model check`, `sandbox run`, `sandbox sweep` and `replay` in a build without the Bullet sandbox
// (-DHIERARCH_BUILD_SANDBOX=OFF): they say so and exit 2.
#include <cstdio>

#include "commands.hpp"

namespace hierarch::cli {

const char* const kModelCheckUsage =
    "hierarch model check URDF [--floating|--fixed] [--samples N] [--seed S] [--json]\n"
    "  Not in this build: it has no sandbox (configured with -DHIERARCH_BUILD_SANDBOX=OFF).\n";

const char* const kSandboxRunUsage =
    "hierarch sandbox run SCENARIO.yaml [--solver NAME] [--out DIR] [--duration S] [--no-plots]\n"
    "  Not in this build: it has no sandbox (configured with -DHIERARCH_BUILD_SANDBOX=OFF).\n";

const char* const kSandboxSweepUsage =
    "hierarch sandbox sweep SWEEP.yaml [--jobs N] [--out DIR] [--dry-run]\n"
    "  Not in this build: it has no sandbox (configured with -DHIERARCH_BUILD_SANDBOX=OFF).\n";

const char* const kReplayUsage =
    "hierarch replay OUT_DIR [--out FILE] [--rate HZ]\n"
    "  Not in this build: it has no sandbox (configured with -DHIERARCH_BUILD_SANDBOX=OFF).\n";

namespace {

int withoutSandbox(const char* command) {
  std::fprintf(stderr,
               "hierarch %s: this build has no sandbox (Bullet): it was configured with "
               "-DHIERARCH_BUILD_SANDBOX=OFF; reconfigure with -DHIERARCH_BUILD_SANDBOX=ON to use it\n",
               command);
  return 2;
}

}  // namespace

int runModelCheck(const std::vector<std::string>&) { return withoutSandbox("model check"); }
int runSandboxRun(const std::vector<std::string>&) { return withoutSandbox("sandbox run"); }
int runSandboxSweep(const std::vector<std::string>&) { return withoutSandbox("sandbox sweep"); }
int runReplay(const std::vector<std::string>&) { return withoutSandbox("replay"); }

}  // namespace hierarch::cli
