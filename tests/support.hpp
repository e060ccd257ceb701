// SPDX-License-Identifier: MIT
/// @file tests/support.hpp
/// Helpers shared by the test executables: paths to bundled data and to ../shared (optional).
#pragma once

#include <filesystem>
#include <string>

namespace plankton::test {

/// The repository root (absolute).
inline std::filesystem::path source_dir() { return PLANKTON_SOURCE_DIR; }

/// `../shared` next to the checkout, or an empty path when it is absent (tests then skip, saying so).
inline std::filesystem::path shared_dir() {
  std::filesystem::path p = PLANKTON_SHARED_DIR;
  std::error_code ec;
  return std::filesystem::is_directory(p, ec) ? std::filesystem::canonical(p) : std::filesystem::path{};
}

}  // namespace plankton::test

/// Skip the rest of a test case when ../shared is absent (Catch2 v2 has no SKIP: warn and return).
#define PLANKTON_REQUIRE_SHARED(sub)                                                              \
  do {                                                                                            \
    if (::plankton::test::shared_dir().empty() ||                                                 \
        !std::filesystem::exists(::plankton::test::shared_dir() / (sub))) {                       \
      WARN("skipped: ../shared/" << (sub) << " is absent (reference data lives outside the repo)"); \
      return;                                                                                     \
    }                                                                                             \
  } while (0)
