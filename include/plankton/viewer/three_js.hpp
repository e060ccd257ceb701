// SPDX-License-Identifier: MIT
/// @file viewer/three_js.hpp
/// Where the viewer gets three.js (https://threejs.org, MIT) from, and how it is inlined into a page that works
/// from file:// (Chromium refuses module scripts and imports from file:// pages, origin "null").
///
/// plankton uses three's self-contained CommonJS build `build/three.cjs` of three **0.180.0** (the npm
/// package recorded in tests/browser/package-lock.json; from 0.181 on, three.cjs only re-exports the ES
/// module). `inline_three_js` wraps it into a classic script that defines `window.THREE`.
///
/// `find_three_js()` looks, in order, at: the source registered with `register_three_js` (the `plankton`
/// program embeds the file at build time and registers it), the file named by the environment variable
/// `PLANKTON_THREE_JS`, the file named by the macro `PLANKTON_THREE_JS_PATH` at compile time, and
/// `<PLANKTON_SOURCE_DIR>/tests/browser/node_modules/three/build/three.cjs` (after `scripts/setup.sh`).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include <plankton/core/error.hpp>

namespace plankton::viewer {

/// The three.js version plankton's viewer is written against.
inline constexpr const char* three_js_version = "0.180.0";

/// A three.js source: the text of `three.cjs` and where it came from.
struct ThreeJsSource {
  std::string text;    ///< the CommonJS build's text
  std::string origin;  ///< "embedded", or the file path it was read from
};

namespace detail {
inline std::optional<ThreeJsSource>& three_js_registry() {
  static std::optional<ThreeJsSource> s;
  return s;
}
inline std::optional<std::string> read_text_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace detail

/// Register the three.js source a program carries (e.g. embedded at build time); returns true.
inline bool register_three_js(std::string text, std::string origin = "embedded") {
  detail::three_js_registry() = ThreeJsSource{std::move(text), std::move(origin)};
  return true;
}

/// Find three.js (see the file comment for the search order).
/// @throws InputError `plankton.viewer.three_js.missing` naming the places searched.
[[nodiscard]] inline ThreeJsSource find_three_js() {
  if (const auto& r = detail::three_js_registry()) return *r;
  std::string tried;
  auto try_file = [&](const std::filesystem::path& p) -> std::optional<ThreeJsSource> {
    tried += "\n  " + p.string();
    if (auto t = detail::read_text_file(p)) return ThreeJsSource{std::move(*t), p.string()};
    return std::nullopt;
  };
  if (const char* env = std::getenv("PLANKTON_THREE_JS"); env && *env)
    if (auto s = try_file(env)) return *s;
#if defined(PLANKTON_THREE_JS_PATH)
  if (auto s = try_file(PLANKTON_THREE_JS_PATH)) return *s;
#endif
#if defined(PLANKTON_SOURCE_DIR)
  if (auto s = try_file(std::filesystem::path(PLANKTON_SOURCE_DIR) / "tests/browser/node_modules/three/build/three.cjs"))
    return *s;
#endif
  plankton::detail::throw_input_error(
      "plankton.viewer.three_js.missing", {"three.cjs", 0, 0, ""},
      "three.js " + std::string(three_js_version) + " not found (run scripts/setup_browser.sh, or set PLANKTON_THREE_JS "
      "to a three.cjs file); looked at:" + (tried.empty() ? std::string(" nothing") : tried));
}

/// Wrap a CommonJS three.js build into a classic script body that defines `window.THREE`.
/// @throws InputError `plankton.viewer.three_js.invalid` when the text cannot be inlined (it contains
/// `</script`, or does not look like three's CommonJS build).
[[nodiscard]] inline std::string inline_three_js(std::string_view cjs) {
  if (cjs.find("</script") != std::string_view::npos || cjs.find("</SCRIPT") != std::string_view::npos)
    plankton::detail::throw_input_error("plankton.viewer.three_js.invalid", {"three.cjs", 0, 0, ""},
                                        "the script contains '</script' and cannot be inlined");
  if (cjs.find("exports.WebGLRenderer") == std::string_view::npos)
    plankton::detail::throw_input_error("plankton.viewer.three_js.invalid", {"three.cjs", 0, 0, ""},
                                        "not three's self-contained CommonJS build (no exports.WebGLRenderer; use three " +
                                            std::string(three_js_version) + " build/three.cjs)");
  std::string out;
  out.reserve(cjs.size() + 200);
  out += "window.THREE = (function () {\nvar exports = {}; var module = { exports: exports };\n";
  out += cjs;
  out += "\n;return module.exports;\n})();\n";
  return out;
}

}  // namespace plankton::viewer
