#include "hierarch/sandbox/replay_assets.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

// Set by sandbox/CMakeLists.txt for this file.
#ifndef HIERARCH_REPLAY_BUILD_DIR
#define HIERARCH_REPLAY_BUILD_DIR ""
#endif
#ifndef HIERARCH_REPLAY_INSTALL_DIR
#define HIERARCH_REPLAY_INSTALL_DIR "share/hierarch/replay"
#endif

namespace hierarch::sandbox {
namespace {

/// PREFIX/share/hierarch/replay beside the installed library PREFIX/lib/libhierarch_sandbox.so
/// (found from this function's address, so that the install prefix can move).
std::string installedAssetsDirectory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&installedAssetsDirectory), &info) == 0 || info.dli_fname == nullptr) return "";
  const std::filesystem::path library(info.dli_fname);
  return (library.parent_path().parent_path() / HIERARCH_REPLAY_INSTALL_DIR).string();
}

}  // namespace

bool holdsReplayAssets(const std::string& dir) {
  if (dir.empty()) return false;
  std::error_code ec;
  const std::filesystem::path d(dir);
  return std::filesystem::is_regular_file(d / "page.html", ec) && std::filesystem::is_regular_file(d / "replay.js", ec);
}

std::string replayAssetsDirectory() {
  const char* env = std::getenv("HIERARCH_REPLAY_ASSETS");
  // An installed library first: the build tree it came from may have moved on or be gone.
  for (const std::string& dir : {std::string(env ? env : ""), installedAssetsDirectory(),
                                std::string(HIERARCH_REPLAY_BUILD_DIR)})
    if (holdsReplayAssets(dir)) return dir;
  return "";
}

}  // namespace hierarch::sandbox
