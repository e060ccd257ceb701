// SPDX-License-Identifier: MIT
/// @file symbolic/search_result.hpp
/// What every search returns (status, plan, statistics) and the node bookkeeping the searches share.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include <plankton/core/budget.hpp>
#include <plankton/core/status.hpp>
#include <plankton/core/stopwatch.hpp>
#include <plankton/symbolic/heuristic.hpp>
#include <plankton/symbolic/race.hpp>
#include <plankton/symbolic/state_registry.hpp>
#include <plankton/symbolic/task.hpp>

namespace plankton::symbolic {

/// Counters and timings of a search.
struct SearchStatistics {
  std::uint64_t expanded = 0;       ///< states expanded
  std::uint64_t generated = 0;      ///< successor states (or deferred entries) generated
  std::uint64_t evaluated = 0;      ///< heuristic evaluations
  std::uint64_t reopened = 0;       ///< states reopened with a cheaper path (A*, WA*)
  std::uint64_t dead_ends = 0;      ///< states with infinite heuristic value
  std::uint64_t registered = 0;     ///< distinct states stored
  double initial_h = 0;             ///< heuristic value of the initial state
  double search_s = 0;              ///< wall time of the whole search
  double heuristic_s = 0;           ///< part of search_s spent evaluating the heuristic
  double ehc_s = 0;                 ///< part of search_s spent in enforced hill-climbing (ff, ehc)
  bool ehc_failed = false;          ///< FF strategy: EHC failed and best-first search took over
  std::size_t landmarks = 0;        ///< landmarks generated (lama, portfolio)
  std::size_t orderings = 0;        ///< their orderings
  double landmarks_s = 0;           ///< part of search_s spent generating landmarks
  double translate_s = 0;           ///< part of search_s spent on the SAS+ translation
  std::size_t sas_variables = 0;    ///< SAS+ variables (lama, portfolio)
  std::size_t iterations = 0;       ///< searches run (anytime: one per weight)
};

/// One plan of an anytime search, in the order found (each cheaper than the one before).
struct PlanImprovement {
  double cost = 0;          ///< its cost
  std::size_t length = 0;   ///< its number of actions
  double seconds = 0;       ///< time since the search started
  double weight = -1;       ///< weight of the iteration that found it (-1: greedy)
};

/// Outcome of `plan()`.
struct SearchResult {
  Status status = Status::failed;   ///< solved / unsolvable / budget_exhausted / cancelled / failed (EHC dead end)
  Plan plan;                        ///< the plan when solved
  double cost = 0;                  ///< its cost (sum of action costs)
  SearchStatistics stats;           ///< counters and timings
  std::vector<PlanImprovement> improvements;  ///< anytime mode: every better plan found (the last one is `plan`)
};

namespace detail {

/// Per-search node data parallel to the registry ids.
struct SearchSpace {
  std::vector<StateId> parent;
  std::vector<ActionId> action;
  std::vector<double> g, h;
  std::vector<std::uint8_t> closed;
  static constexpr StateId none = 0xffffffffU;
  void add(StateId p, ActionId a, double gv, double hv) {
    parent.push_back(p);
    action.push_back(a);
    g.push_back(gv);
    h.push_back(hv);
    closed.push_back(0);
  }
  [[nodiscard]] Plan trace(StateId s) const {
    Plan p;
    while (parent[s] != none) {
      p.push_back(action[s]);
      s = parent[s];
    }
    std::reverse(p.begin(), p.end());
    return p;
  }
};

/// Iteration limit or time limit reached, or the calling thread's race lane lost (`race.hpp`); the clock is read
/// every call: an evaluation costs far more.
inline bool out_of_budget(BudgetClock& clock, std::uint64_t expanded) noexcept {
  return clock.exhausted(expanded) || clock.expired_now() || lane_beaten();
}

inline Status budget_status(const BudgetClock& clock) noexcept {
  return clock.cancelled() ? Status::cancelled : Status::budget_exhausted;
}

/// Timed heuristic evaluation.
template <class H>
inline double timed_eval(H& h, const State& s, std::vector<ActionId>* pref, SearchStatistics& st) noexcept {
  Stopwatch w;
  const double v = h.evaluate(s, pref);
  st.heuristic_s += w.seconds();
  ++st.evaluated;
  count_lane_evaluation();
  if (v == infinite_h) ++st.dead_ends;
  return v;
}

}  // namespace detail

}  // namespace plankton::symbolic
