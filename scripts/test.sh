#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set up, build and run the whole test suite:   scripts/test.sh
#   scripts/test.sh --sanitize   the modules that parse user input (core, symbolic, pddl, keva) rebuilt and tested
#                                in-process under -fsanitize=address,undefined. The plankton CLI is not rebuilt
#                                (its dozen heavy TUs would double CI time); its command-line tests skip there and
#                                run in the normal build.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sanitize=0
for arg in "$@"; do [ "$arg" = "--sanitize" ] && sanitize=1; done
"$root/scripts/setup.sh"
if [ "$sanitize" = 1 ]; then
  build="${PLANKTON_BUILD_DIR:-$root/build-sanitize}"
  mods=(core symbolic pddl keva)
  targets=()
  for m in "${mods[@]}"; do targets+=("plankton-tests-$m"); done
  PLANKTON_BUILD_DIR="$build" PLANKTON_TARGETS="${targets[*]}" "$root/scripts/build.sh" "$@"
  cd "$build"
  # catch_discover_tests names tests "<module>:<test case>" (the prefix's trailing space is trimmed)
  regex="^($(IFS='|'; echo "${mods[*]}")):"
  ctest --output-on-failure --no-tests=error -j "$(nproc)" -R "$regex"
else
  "$root/scripts/build.sh" "$@"
  cd "${PLANKTON_BUILD_DIR:-$root/build}"
  ctest --output-on-failure --no-tests=error -j "$(nproc)"
fi
