// SPDX-License-Identifier: MIT
/// @file core/assert.hpp
/// Contract checks: PLANKTON_ASSERT is compiled out under NDEBUG (for violated preconditions, not user input).
#pragma once

#include <cstdio>
#include <cstdlib>

namespace plankton::detail {
/// Cold path for a failed assertion: print and abort.
[[noreturn]] [[gnu::cold]] [[gnu::noinline]] inline void assert_fail(const char* expr, const char* file, int line,
                                                                      const char* msg) noexcept {
  std::fprintf(stderr, "%s:%d: plankton assertion failed: %s%s%s\n", file, line, expr, msg ? " -- " : "",
               msg ? msg : "");
  std::abort();
}
}  // namespace plankton::detail

#ifdef NDEBUG
#define PLANKTON_ASSERT(expr, msg) ((void)0)
#else
/// Check an internal invariant (debug builds only).
#define PLANKTON_ASSERT(expr, msg) \
  ((expr) ? (void)0 : ::plankton::detail::assert_fail(#expr, __FILE__, __LINE__, msg))
#endif
