#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set up, build and run plankton's main job: YuMi builds the `pi` structure (task plan, motion plans, verified
# timed trajectory) into out/pi/ (result.json and viewer.html).
#   scripts/quickstart.sh [STRUCTURE] [plankton build options...]      e.g. scripts/quickstart.sh tower:6 --robot fetch
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
cd "$root"
structure="${1:-pi}"
shift || true
out="out/${structure//[:\/]/_}"
echo "+ build/bin/plankton build $structure --out $out $*"
"$root/build/bin/plankton" build "$structure" --out "$out" "$@"
