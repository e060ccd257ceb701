// SPDX-License-Identifier: MIT
/// @file core/status.hpp
/// Outcome of a planner or solver call: the shared status vocabulary returned through result structs.
#pragma once

#include <cstdint>
#include <string_view>

namespace plankton {

/// What a planner/solver call achieved. Hot code returns this (inside a result struct) instead of throwing.
enum class Status : std::uint8_t {
  solved,            ///< an exact solution was found
  approximate,       ///< a solution was found that only approximately reaches the goal
  unsolvable,        ///< proven: no solution exists
  budget_exhausted,  ///< the time/iteration budget ran out before a solution was found
  cancelled,         ///< stopped through the cancellation token
  invalid_start,     ///< the start is invalid (out of bounds, in collision, ...)
  invalid_goal,      ///< the goal is invalid or empty
  invalid_input,     ///< other invalid arguments
  failed,            ///< no solution and no proof of unsolvability (incomplete method gave up)
};

/// Stable lowercase name of a status ("solved", "budget_exhausted", ...).
[[nodiscard]] constexpr std::string_view to_string(Status s) noexcept {
  switch (s) {
    case Status::solved: return "solved";
    case Status::approximate: return "approximate";
    case Status::unsolvable: return "unsolvable";
    case Status::budget_exhausted: return "budget_exhausted";
    case Status::cancelled: return "cancelled";
    case Status::invalid_start: return "invalid_start";
    case Status::invalid_goal: return "invalid_goal";
    case Status::invalid_input: return "invalid_input";
    case Status::failed: return "failed";
  }
  return "unknown";
}

/// True for the statuses that carry a usable solution.
[[nodiscard]] constexpr bool has_solution(Status s) noexcept {
  return s == Status::solved || s == Status::approximate;
}

}  // namespace plankton
