#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set up, build and run the whole test suite:   scripts/test.sh
#   scripts/test.sh --sanitize   the input-facing modules (core, symbolic, pddl, keva and the plankton CLI that
#                                reads user files) rebuilt and tested under -fsanitize=address,undefined
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sanitize=0
for arg in "$@"; do [ "$arg" = "--sanitize" ] && sanitize=1; done
"$root/scripts/setup.sh"
if [ "$sanitize" = 1 ]; then
  build="${PLANKTON_BUILD_DIR:-$root/build-sanitize}"
  mods=(core symbolic pddl keva)
  targets=(plankton_cli)
  for m in "${mods[@]}"; do targets+=("plankton-tests-$m"); done
  PLANKTON_BUILD_DIR="$build" PLANKTON_TARGETS="${targets[*]}" "$root/scripts/build.sh" "$@"
  cd "$build"
  regex="^($(IFS='|'; echo "${mods[*]}")): "
  ctest --output-on-failure -j "$(nproc)" -R "$regex"
else
  "$root/scripts/build.sh" "$@"
  cd "${PLANKTON_BUILD_DIR:-$root/build}"
  ctest --output-on-failure -j "$(nproc)"
fi
