#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set up, build and run the whole test suite:   scripts/test.sh [--sanitize]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$@"
build="$root/build"
for arg in "$@"; do [ "$arg" = "--sanitize" ] && build="$root/build-sanitize"; done
build="${PLANKTON_BUILD_DIR:-$build}"
cd "$build"
ctest --output-on-failure -j "$(nproc)"
