#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer job: builds the SDK, the
# plugins and the tests of the ctest label `sdk` into build-asan/ (assertions
# on: Eigen's bounds and size checks run too) and runs them. Those tests
# (tests/CMakeLists.txt, hierarch_sdk_test) need neither the Bullet sandbox nor
# the command line: the readers, the setters, the solvers on a fixed base, the
# plugin registry, the URDF builder, the task and constraint rows and the
# seeded mutation test of configurations, states and URDFs. Neither the sandbox nor the benchmarks are
# built. Leaks allocated inside urdfdom (its parser on some malformed URDFs)
# are suppressed (.ci/lsan-suppressions.txt); every other leak fails the job.
# Exit code: non-zero on any failure or sanitizer report.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-asan"
jobs="$(nproc 2>/dev/null || echo 2)"
launcher=()
if command -v ccache > /dev/null 2>&1; then
  export CCACHE_BASEDIR="$(cd "$root/.." && pwd)"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
sanitize="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Sanitize \
  -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -g $sanitize" \
  -DCMAKE_EXE_LINKER_FLAGS_SANITIZE="$sanitize" \
  -DCMAKE_SHARED_LINKER_FLAGS_SANITIZE="$sanitize" \
  -DCMAKE_MODULE_LINKER_FLAGS_SANITIZE="$sanitize" \
  -DHIERARCH_BUILD_BENCHMARKS=OFF -DHIERARCH_BUILD_REPLAY=OFF "${launcher[@]}" > "$root/build-asan.configure.log" 2>&1 \
  || { cat "$root/build-asan.configure.log"; exit 1; }
cmake --build "$build" -j "$jobs" --target hierarch_sdk_tests

cd "$build"
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$root/.ci/lsan-suppressions.txt:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --output-on-failure -j "$jobs" --timeout 300 -L sdk
