#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Configure and build plankton (Release) into build/ (or $PLANKTON_BUILD_DIR).
#   scripts/build.sh [--sanitize] [--bench] [extra cmake args...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PLANKTON_BUILD_DIR:-$root/build}"
args=(-DCMAKE_BUILD_TYPE=Release)
for arg in "$@"; do
  case "$arg" in
    --sanitize) args+=(-DPLANKTON_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo); build="${PLANKTON_BUILD_DIR:-$root/build-sanitize}" ;;
    --bench) args+=(-DPLANKTON_BUILD_BENCH=ON) ;;
    *) args+=("$arg") ;;
  esac
done
launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$root" -B "$build" "${args[@]}" "${launcher[@]}" >/dev/null
cmake --build "$build" -j "$(nproc)"
echo "build: $build"
