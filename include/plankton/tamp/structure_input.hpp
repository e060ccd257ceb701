// SPDX-License-Identifier: MIT
/// @file tamp/structure_input.hpp
/// What `plankton build STRUCTURE` accepts: a library name with parameters (`pi`, `tower:12`, ...) or a
/// structure file (`.json` in keva's format, `.dae` Collada), loaded and settled by the keva module.
#pragma once

#include <filesystem>
#include <string>

#include <plankton/core/error.hpp>
#include <plankton/keva/collada.hpp>
#include <plankton/keva/json_io.hpp>
#include <plankton/keva/library.hpp>
#include <plankton/keva/structure.hpp>

namespace plankton::tamp {

/// Load a structure from a library spec or a file. @throws InputError `plankton.tamp.unknown_structure` when
/// `spec` is neither a library name nor an existing .json/.dae file, or keva's errors for malformed ones.
[[nodiscard]] inline keva::Structure load_structure(const std::string& spec) {
  if (keva::is_library_name(spec)) return keva::make_structure(spec);
  const std::filesystem::path p(spec);
  const std::string ext = p.extension().string();
  if (ext == ".json" || ext == ".dae" || ext == ".DAE") {
    if (!std::filesystem::exists(p))
      ::plankton::detail::throw_input_error("plankton.tamp.unknown_structure", {spec, 0, 0, ""}, "structure file not found");
    keva::Loaded l = ext == ".json" ? keva::load_json_file(spec) : keva::load_collada_file(spec);
    if (l.structure.name.empty() || l.structure.name == "structure") l.structure.name = p.stem().string();
    return l.structure;
  }
  std::string names;
  for (const auto& e : keva::library_entries()) names += (names.empty() ? "" : ", ") + e.name;
  ::plankton::detail::throw_input_error("plankton.tamp.unknown_structure", {"<command line>", 0, 0, "STRUCTURE"},
                                        "unknown structure '" + spec + "': not a library name (" + names +
                                            ") nor a .json / .dae file");
}

}  // namespace plankton::tamp
