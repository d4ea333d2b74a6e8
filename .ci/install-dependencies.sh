#!/usr/bin/env bash
# Installs the Debian packages Hierarch builds with, only those missing.
# Idempotent: does nothing (and needs no network) when all are present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev liburdfdom-dev libyaml-cpp-dev
  libbullet-dev libbullet-extras-dev
  coinor-libipopt-dev libnlopt-cxx-dev
  libgtest-dev libbenchmark-dev
  gnuplot-nox
  nodejs npm chromium
  pybind11-dev python3-dev python3-numpy python3-pytest
)

# Packages that only provide a command: a command already on the PATH will do
# (e.g. a Node.js whose own package bundles npm, which Debian's npm conflicts with).
declare -A provides=([nodejs]=node [npm]=npm [chromium]=chromium)

missing=()
for p in "${packages[@]}"; do
  if [[ -n "${provides[$p]:-}" ]] && command -v "${provides[$p]}" > /dev/null 2>&1; then continue; fi
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "hierarch: installing missing packages: ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
