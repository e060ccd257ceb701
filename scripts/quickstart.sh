#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set up, build what the main job needs and run it: YuMi builds the `pi` structure (task plan, motion plans,
# verified timed trajectory) into out/pi/ (result.json and viewer.html).
#   scripts/quickstart.sh [STRUCTURE] [plankton build options...]      e.g. scripts/quickstart.sh tower:6 --robot fetch
# It builds only the programs `plankton build` runs (plankton, plankton-tamp): not the tests, the examples or
# plankton-learn (scripts/test.sh builds and runs everything; `cmake --build build` builds everything).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
# header-only here: the compiled TAMP library (PLANKTON_COMPILED_LIBRARY) pays off only when the tests link it too;
# for these two programs it costs 726 instead of 471 CPU-seconds (docs/developing.md)
PLANKTON_TARGETS="plankton_cli plankton_tamp" "$root/scripts/build.sh" -DPLANKTON_COMPILED_LIBRARY=OFF
cd "$root"
structure="${1:-pi}"
shift || true
out="out/${structure//[:\/]/_}"
echo "+ build/bin/plankton build $structure --out $out $*"
"$root/build/bin/plankton" build "$structure" --out "$out" "$@"
