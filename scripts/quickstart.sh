#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set up, build and run plankton's main job on a bundled example.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
cd "$root"
echo "+ plankton plan examples/pddl/blocksworld/domain.pddl examples/pddl/blocksworld/probBLOCKS-8-0.pddl"
"$root/build/bin/plankton" plan examples/pddl/blocksworld/domain.pddl examples/pddl/blocksworld/probBLOCKS-8-0.pddl
