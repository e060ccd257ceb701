// SPDX-License-Identifier: MIT
/// @file keva/load.hpp
/// One entry point for "FILE or NAME": a JSON or Collada file (by extension, else by content), or a library
/// structure such as `tower:12`.
#pragma once

#include <plankton/core/error.hpp>
#include <plankton/keva/collada.hpp>
#include <plankton/keva/json_io.hpp>
#include <plankton/keva/library.hpp>
#include <plankton/keva/scene.hpp>

#include <filesystem>
#include <string>

namespace plankton::keva {

/// Load `spec`: an existing file (`.json`, `.dae`; other extensions by their first character), or a library
/// name. Throws `plankton.keva.io.not_found` when it is neither (the message lists the library names).
[[nodiscard]] inline Loaded load_structure(const std::string& spec, const LoadOptions& opt = {}) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(spec, ec)) {
    const std::string ext = std::filesystem::path(spec).extension().string();
    if (ext == ".json") return load_json_file(spec, opt);
    if (ext == ".dae") return load_collada_file(spec, opt);
    const std::string text = read_text_file(spec);
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && text[first] == '<') return load_collada_string(text, spec, opt);
    return load_json_string(text, spec, opt);
  }
  if (is_library_name(spec)) {
    Loaded out;
    out.structure = make_structure(spec, opt.plank ? *opt.plank : PlankSize{});
    out.report.source = spec;
    out.report.format = "library";
    return out;
  }
  std::string names;
  for (const auto& e : library_entries()) names += (names.empty() ? "" : ", ") + e.syntax;
  ::plankton::detail::throw_input_error("plankton.keva.io.not_found", SourceLocation{spec, 0, 0, ""},
                                        "no such file, and not a library structure (library: " + names + ")");
}

}  // namespace plankton::keva
