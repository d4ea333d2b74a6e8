#!/usr/bin/env bash
# Configures (Release) and builds Hierarch into build/. Uses ccache when it is
# installed (a developer convenience; CI does not need it).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc 2>/dev/null || echo 2)"
launcher=()
if command -v ccache > /dev/null 2>&1; then
  export CCACHE_BASEDIR="$(cd "$root/.." && pwd)"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" > "$root/build.configure.log" 2>&1 \
  || { cat "$root/build.configure.log"; exit 1; }
cmake --build "$root/build" -j "$jobs"
