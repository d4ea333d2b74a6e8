#pragma once
// Where the replay page's built assets are (docs/replay.md): the page
// template `page.html` and the bundled script `replay.js` (three.js,
// urdf-loader and the page's modules, built from sandbox/replay with npm at
// build time). Searched in $HIERARCH_REPLAY_ASSETS, then
// PREFIX/share/hierarch/replay beside the library PREFIX/lib/libhierarch_sandbox.so
// (an installed one), then the build tree's replay/ folder.
#include <string>

namespace hierarch::sandbox {

/// The first directory holding both files, "" when none does (a build
/// configured without npm: HIERARCH_BUILD_REPLAY off or npm ci failed).
std::string replayAssetsDirectory();

/// Whether `dir` holds page.html and replay.js.
bool holdsReplayAssets(const std::string& dir);

}  // namespace hierarch::sandbox
