// SPDX-License-Identifier: MIT
/// @file tests/support.hpp
/// Helpers shared by the test executables: paths to bundled data and to ../shared (optional).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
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

/// The `plankton` program ctest points PLANKTON_BIN at, or an empty path when it was not built.
inline std::filesystem::path program() {
  const char* bin = std::getenv("PLANKTON_BIN");
  if (!bin) return {};
  const auto p = std::filesystem::path(bin) / "plankton";
  return std::filesystem::exists(p) ? p : std::filesystem::path{};
}

/// Exit code, stdout and stderr of a finished command.
struct ProgramRun {
  int code = -1;     ///< exit code (-1 if it did not exit normally)
  std::string out;   ///< stdout
  std::string err;   ///< stderr
};

/// Run a shell command; stderr goes through `scratch`/stderr.txt.
inline ProgramRun run_command(const std::string& cmd, const std::filesystem::path& scratch) {
  ProgramRun r;
  const auto err_file = scratch / "stderr.txt";
  FILE* f = popen((cmd + " 2>" + err_file.string()).c_str(), "r");
  if (!f) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(f);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

/// A fresh scratch directory under the system temp directory.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("plankton-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace plankton::test

/// Skip the rest of a test case when the `plankton` program is not available.
#define PLANKTON_REQUIRE_PROGRAM()                                                     \
  do {                                                                                 \
    if (::plankton::test::program().empty()) {                                         \
      WARN("skipped: the plankton program was not built (PLANKTON_BIN unset or empty)"); \
      return;                                                                          \
    }                                                                                  \
  } while (0)

/// Skip the rest of a test case when ../shared is absent (Catch2 v2 has no SKIP: warn and return).
#define PLANKTON_REQUIRE_SHARED(sub)                                                              \
  do {                                                                                            \
    if (::plankton::test::shared_dir().empty() ||                                                 \
        !std::filesystem::exists(::plankton::test::shared_dir() / (sub))) {                       \
      WARN("skipped: ../shared/" << (sub) << " is absent (reference data lives outside the repo)"); \
      return;                                                                                     \
    }                                                                                             \
  } while (0)
