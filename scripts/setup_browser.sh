#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Browser side of plankton (idempotent): Debian's chromium (headless browser test) and libstb-dev (PNG decode
# check of the unit tests), then `npm ci` in tests/browser: three 0.180.0 (inlined into viewer.html and embedded
# into the plankton program at build time) and playwright-core (drives /usr/bin/chromium; downloads no browser).
# Versions are pinned in tests/browser/package-lock.json. Run before configuring CMake so the program embeds three.js.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
packages=(chromium libstb-dev nodejs)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ! command -v npm > /dev/null; then missing+=(npm); fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup_browser: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  if ! { $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"; }; then
    echo "setup_browser: WARNING: could not install ${missing[*]}; the browser test will be skipped" >&2
  fi
fi
if ! command -v npm > /dev/null; then
  echo "setup_browser: WARNING: npm not available; no three.js (plankton view needs PLANKTON_THREE_JS) and no browser test" >&2
  exit 0
fi
cd "$here/tests/browser"
version() { node -p "JSON.parse(require('fs').readFileSync('node_modules/$1/package.json', 'utf8')).version"; }
lock_sum="$(sha256sum package-lock.json | cut -d' ' -f1)"
if [ -f node_modules/.plankton-lock ] && [ "$(cat node_modules/.plankton-lock)" = "$lock_sum" ] && [ -f node_modules/three/build/three.cjs ]; then
  echo "setup_browser: tests/browser/node_modules up to date (three $(version three), playwright-core $(version playwright-core))"
  exit 0
fi
PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error
echo "$lock_sum" > node_modules/.plankton-lock
echo "setup_browser: three $(version three), playwright-core $(version playwright-core) in tests/browser/node_modules"
