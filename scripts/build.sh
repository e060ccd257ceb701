#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Configure and build plankton (Release) into build/ (or $PLANKTON_BUILD_DIR).
#   scripts/build.sh [--sanitize] [--bench] [extra cmake args...]
#   PLANKTON_TARGETS="t1 t2" scripts/build.sh   builds only those targets
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PLANKTON_BUILD_DIR:-$root/build}"
args=(-DCMAKE_BUILD_TYPE=Release)
for arg in "$@"; do
  case "$arg" in
    # -O0 -g1: full stacks and line numbers; measured on 2 cores (2026-12-22) it halves the compile time of -O1
    # (symbolic tests 43 s vs 83 s) while the sanitized suite still runs in 18 s (9 s at -O1)
    --sanitize) args+=(-DPLANKTON_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O0 -g1"); build="${PLANKTON_BUILD_DIR:-$root/build-sanitize}" ;;
    --bench) args+=(-DPLANKTON_BUILD_BENCH=ON) ;;
    *) args+=("$arg") ;;
  esac
done
launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$root" -B "$build" "${args[@]}" "${launcher[@]}" >/dev/null
if [ -n "${PLANKTON_TARGETS:-}" ]; then
  # shellcheck disable=SC2086
  cmake --build "$build" -j "$(nproc)" --target ${PLANKTON_TARGETS}
else
  cmake --build "$build" -j "$(nproc)"
fi
echo "build: $build"
