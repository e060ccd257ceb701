// SPDX-License-Identifier: MIT
/// @file symbolic/search.hpp
/// Forward state-space searches over a finalized `Task`: FF's strategy (enforced hill-climbing with helpful
/// actions, then complete best-first search), greedy best-first search with preferred operators (dual queue,
/// deferred evaluation, as in Fast Downward / LAMA), weighted A* and A*.
///
/// Every search takes a `plankton::Budget` (time, expansions, cancellation) and returns a `SearchResult`
/// with the plan and statistics. Results are deterministic: ties are broken first-in-first-out and
/// successors are generated in the successor generator's fixed order.
#pragma once

#include <algorithm>
#include <cstdint>
#include <array>
#include <deque>
#include <exception>
#include <functional>
#include <limits>
#include <queue>
#include <string_view>
#include <system_error>
#include <thread>
#include <unordered_set>
#include <vector>

#include <plankton/core/budget.hpp>
#include <plankton/core/status.hpp>
#include <plankton/core/stopwatch.hpp>
#include <plankton/symbolic/heuristic.hpp>
#include <plankton/symbolic/lama.hpp>
#include <plankton/symbolic/lmcut.hpp>
#include <plankton/symbolic/race.hpp>
#include <plankton/symbolic/search_result.hpp>
#include <plankton/symbolic/state_registry.hpp>
#include <plankton/symbolic/task.hpp>

namespace plankton::symbolic {

/// Search algorithms.
enum class SearchKind : std::uint8_t {
  ff,      ///< FF's strategy: EHC with helpful actions, then GBFS with preferred operators if EHC fails
  ehc,     ///< enforced hill-climbing with helpful actions only (incomplete)
  gbfs,    ///< greedy best-first (dual queue + deferred evaluation when the heuristic has preferred operators)
  wastar,  ///< weighted A*: f = g + w h, with reopening
  astar,   ///< A*: f = g + h, with reopening (optimal with an admissible heuristic)
  lama,    ///< LAMA: SAS+ translation, landmarks, lazy GBFS alternating h_FF and landmark count (`lama.hpp`)
  portfolio,  ///< the default portfolio: capped enforced hill-climbing, then LAMA (`plan()`)
};

/// Stable lowercase name ("ff", "ehc", ...).
[[nodiscard]] constexpr std::string_view to_string(SearchKind k) noexcept {
  switch (k) {
    case SearchKind::ff: return "ff";
    case SearchKind::ehc: return "ehc";
    case SearchKind::gbfs: return "gbfs";
    case SearchKind::wastar: return "wastar";
    case SearchKind::astar: return "astar";
    case SearchKind::lama: return "lama";
    case SearchKind::portfolio: return "portfolio";
  }
  return "unknown";
}

/// Settings of `plan()`; defaults are the planner's default configuration.
struct SearchOptions {
  SearchKind search = SearchKind::portfolio;     ///< algorithm (the default portfolio: capped EHC, then LAMA)
  HeuristicKind heuristic = HeuristicKind::ff;   ///< heuristic
  double weight = 5.0;                           ///< w of weighted A*
  bool preferred_operators = true;               ///< use helpful actions when the heuristic provides them
  int boost = 1000;                              ///< dual queue: preferred-queue boost on progress (Richter & Helmert 2009)
  /// FF strategy: expansions allowed to EHC before switching to best-first search (FF itself has no limit).
  std::uint64_t ehc_max_expansions = 2000;
  Budget budget{};                               ///< time / expansion / cancellation budget
  /// portfolio: FF's strategy and LAMA race on two threads, the winner chosen by evaluation counts (`race.hpp`);
  /// false: the sequential portfolio (capped EHC, then LAMA interleaved with a lazy greedy search on h_FF)
  bool parallel_portfolio = true;
  /// lama, portfolio: LAMA's restarting weighted A* after the first plan, until the budget ends (`lama.hpp`)
  bool anytime = false;
  std::function<void(const SearchResult&)> on_plan;  ///< anytime: called with every better plan
};

namespace detail {

/// Eager best-first search: f = wg*g + wh*h (A*: 1,1; WA*: 1,w; GBFS: 0,1), ties on smaller h then FIFO.
template <class H>
SearchResult eager_best_first(const Task& task, H& heur, double wg, double wh, bool reopen, BudgetClock& clock) {
  SearchResult r;
  auto& st = r.stats;
  StateRegistry reg(task.num_atoms());
  SearchSpace sp;
  struct Entry {
    double f, h;
    std::uint64_t seq;
    StateId id;
    double g;
    bool operator>(const Entry& o) const noexcept {
      if (f != o.f) return f > o.f;
      if (h != o.h) return h > o.h;
      return seq > o.seq;
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  std::uint64_t seq = 0;
  const double h0 = timed_eval(heur, task.init, nullptr, st);
  st.initial_h = h0;
  if (h0 == infinite_h) {
    r.status = Status::unsolvable;
    return r;
  }
  reg.insert(task.init);
  sp.add(SearchSpace::none, 0, 0.0, h0);
  open.push({wh * h0, h0, seq++, 0, 0.0});
  State s(task.num_atoms()), t(task.num_atoms());
  std::vector<ActionId> app;
  while (!open.empty()) {
    if (out_of_budget(clock, st.expanded)) {
      r.status = budget_status(clock);
      st.registered = reg.size();
      return r;
    }
    const Entry e = open.top();
    open.pop();
    if (sp.closed[e.id] || e.g > sp.g[e.id]) continue;
    sp.closed[e.id] = 1;
    reg.get(e.id, s);
    if (task.is_goal(s)) {
      r.status = Status::solved;
      r.plan = sp.trace(e.id);
      r.cost = task.plan_cost(r.plan);
      st.registered = reg.size();
      return r;
    }
    ++st.expanded;
    task.applicable(s, app);
    for (ActionId a : app) {
      if (clock.expired_now()) break;  // per generated state: one evaluation can be slow on big tasks
      task.apply_into(a, s, t);
      ++st.generated;
      const double g2 = sp.g[e.id] + task.actions[a].cost;
      const auto [id, fresh] = reg.insert(t);
      if (fresh) {
        const double h = timed_eval(heur, t, nullptr, st);
        sp.add(e.id, a, g2, h);
        if (h == infinite_h) {
          sp.closed[id] = 1;
          continue;
        }
        open.push({wg * g2 + wh * h, h, seq++, id, g2});
      } else if (reopen && g2 < sp.g[id] && sp.h[id] != infinite_h) {
        if (sp.closed[id]) ++st.reopened;
        sp.g[id] = g2;
        sp.parent[id] = e.id;
        sp.action[id] = a;
        sp.closed[id] = 0;
        open.push({wg * g2 + wh * sp.h[id], sp.h[id], seq++, id, g2});
      }
    }
  }
  r.status = Status::unsolvable;  // complete search exhausted the reachable (non-dead-end) space
  st.registered = reg.size();
  return r;
}

/// Greedy best-first search with deferred evaluation and a dual queue for preferred operators
/// (Richter & Helmert 2009, "Preferred Operators and Deferred Evaluation in Satisficing Planning", ICAPS).
/// Entries (parent, action) are keyed by h(parent); a state is evaluated when its entry is popped.
inline SearchResult lazy_gbfs(const Task& task, Heuristic& heur, bool use_preferred, int boost, BudgetClock& clock) {
  SearchResult r;
  auto& st = r.stats;
  StateRegistry reg(task.num_atoms());
  SearchSpace sp;
  struct Entry {
    double key;
    std::uint64_t seq;
    StateId parent;
    ActionId action;
    bool operator>(const Entry& o) const noexcept { return key != o.key ? key > o.key : seq > o.seq; }
  };
  using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;
  Queue regular, preferred;
  std::uint64_t seq = 0;
  std::vector<ActionId> pref, app;
  State s(task.num_atoms()), t(task.num_atoms());
  const bool want_pref = use_preferred && heur.provides_preferred();
  double best_h = infinite_h;
  int pref_priority = 0, reg_priority = 0;  // Fast Downward's alternation: pop from the queue with lower priority

  auto expand = [&](StateId id, const State& state) {
    const double h = timed_eval(heur, state, want_pref ? &pref : nullptr, st);
    sp.h[id] = h;
    if (id == 0) st.initial_h = h;
    if (h == infinite_h) return;
    if (h < best_h) {
      best_h = h;
      if (want_pref) pref_priority -= boost;
    }
    ++st.expanded;
    task.applicable(state, app);
    if (want_pref && !pref.empty()) {
      // pref is sorted; the applicable list is in the generator's order: membership by binary search
      for (ActionId a : app)
        if (std::binary_search(pref.begin(), pref.end(), a)) preferred.push({h, seq++, id, a});
    }
    for (ActionId a : app) regular.push({h, seq++, id, a});
    st.generated += app.size();
  };

  reg.insert(task.init);
  sp.add(SearchSpace::none, 0, 0.0, 0.0);
  if (task.is_goal(task.init)) {
    r.status = Status::solved;
    st.registered = 1;
    return r;
  }
  expand(0, task.init);
  if (sp.h[0] == infinite_h) {
    r.status = Status::unsolvable;
    st.registered = 1;
    return r;
  }
  while (!regular.empty() || !preferred.empty()) {
    if (out_of_budget(clock, st.expanded)) {
      r.status = budget_status(clock);
      st.registered = reg.size();
      return r;
    }
    Queue* q;
    if (preferred.empty()) {
      q = &regular;
    } else if (regular.empty()) {
      q = &preferred;
    } else {
      q = pref_priority <= reg_priority ? &preferred : &regular;
    }
    (q == &preferred ? pref_priority : reg_priority) += 1;
    const Entry e = q->top();
    q->pop();
    reg.get(e.parent, s);
    task.apply_into(e.action, s, t);
    const auto [id, fresh] = reg.insert(t);
    if (!fresh) continue;
    sp.add(e.parent, e.action, sp.g[e.parent] + task.actions[e.action].cost, 0.0);
    if (task.is_goal(t)) {
      r.status = Status::solved;
      r.plan = sp.trace(id);
      r.cost = task.plan_cost(r.plan);
      st.registered = reg.size();
      return r;
    }
    expand(id, t);
  }
  r.status = Status::unsolvable;
  st.registered = reg.size();
  return r;
}

/// Enforced hill-climbing (Hoffmann & Nebel 2001, sec. 5): from the current state, breadth-first search over
/// helpful actions until a strictly better state is found, then commit to it. Fails (Status::failed) when
/// a breadth-first phase exhausts its space (or after `max_expansions`, Status::failed as well).
inline SearchResult enforced_hill_climbing(const Task& task, Heuristic& heur, bool helpful_only,
                                           std::uint64_t max_expansions, BudgetClock& clock) {
  SearchResult r;
  auto& st = r.stats;
  StateRegistry reg(task.num_atoms());
  SearchSpace sp;
  State s(task.num_atoms()), t(task.num_atoms());
  std::vector<ActionId> pref, app;
  const bool use_pref = helpful_only && heur.provides_preferred();
  reg.insert(task.init);
  sp.add(SearchSpace::none, 0, 0.0, 0.0);
  double h_cur = timed_eval(heur, task.init, use_pref ? &pref : nullptr, st);
  st.initial_h = h_cur;
  if (h_cur == infinite_h) {
    r.status = Status::unsolvable;
    st.registered = 1;
    return r;
  }
  StateId cur = 0;
  std::vector<ActionId> cur_pref = pref;
  Plan plan;
  struct Item {
    StateId id;
    std::vector<ActionId> pref;  // helpful actions of this state
  };
  while (true) {
    reg.get(cur, s);
    if (task.is_goal(s)) break;
    // breadth-first phase from `cur`
    std::deque<Item> queue;
    std::unordered_set<StateId> seen{cur};
    queue.push_back({cur, cur_pref});
    sp.parent[cur] = SearchSpace::none;
    bool improved = false;
    while (!queue.empty() && !improved) {
      if (out_of_budget(clock, st.expanded)) {
        r.status = budget_status(clock);
        st.registered = reg.size();
        return r;
      }
      if (st.expanded >= max_expansions) {
        r.status = Status::failed;
        st.registered = reg.size();
        return r;
      }
      Item it = std::move(queue.front());
      queue.pop_front();
      reg.get(it.id, s);
      ++st.expanded;
      task.applicable(s, app);
      for (ActionId a : app) {
        if (use_pref && !std::binary_search(it.pref.begin(), it.pref.end(), a)) continue;
        if (clock.expired_now() || lane_beaten()) break;  // per generated state: one evaluation can be slow
        task.apply_into(a, s, t);
        ++st.generated;
        const auto [id, fresh] = reg.insert(t);
        if (fresh) sp.add(it.id, a, 0.0, 0.0);
        if (!seen.insert(id).second) continue;
        sp.parent[id] = it.id;
        sp.action[id] = a;
        const double h = timed_eval(heur, t, use_pref ? &pref : nullptr, st);
        if (h == infinite_h) continue;
        if (h < h_cur || task.is_goal(t)) {
          // commit: path cur -> id (parents were all set in this phase)
          Plan seg;
          for (StateId x = id; x != cur; x = sp.parent[x]) seg.push_back(sp.action[x]);
          plan.insert(plan.end(), seg.rbegin(), seg.rend());
          cur = id;
          h_cur = h;
          cur_pref = pref;
          improved = true;
          break;
        }
        queue.push_back({id, use_pref ? pref : std::vector<ActionId>{}});
      }
    }
    if (!improved) {
      // EHC is incomplete: no proof
      r.status = clock.expired_now() || lane_beaten() ? budget_status(clock) : Status::failed;
      st.registered = reg.size();
      return r;
    }
  }
  r.status = Status::solved;
  r.plan = std::move(plan);
  r.cost = task.plan_cost(r.plan);
  st.registered = reg.size();
  return r;
}

inline void accumulate(SearchStatistics& a, const SearchStatistics& b) noexcept {
  a.expanded += b.expanded;
  a.generated += b.generated;
  a.evaluated += b.evaluated;
  a.reopened += b.reopened;
  a.dead_ends += b.dead_ends;
  a.registered += b.registered;
  a.heuristic_s += b.heuristic_s;
}

}  // namespace detail

namespace detail {

/// LAMA's settings from the search options (`ff = false`: the landmark count alone).
inline LamaOptions lama_options(const SearchOptions& opt) {
  LamaOptions lo;
  lo.anytime = opt.anytime;
  lo.boost = opt.boost;
  lo.on_plan = opt.on_plan;
  return lo;
}

/// The searches on the relaxation heuristics (`Heuristic`): A*, WA*, GBFS, EHC and FF's strategy.
inline SearchResult relaxed_search(const Task& task, const SearchOptions& opt, BudgetClock& clock, const Stopwatch& total) {
  if (opt.heuristic == HeuristicKind::lmcut) {
    LmCutHeuristic lmcut(task);
    const double wh = opt.search == SearchKind::astar ? 1.0 : opt.weight;
    return eager_best_first(task, lmcut, opt.search == SearchKind::gbfs ? 0.0 : 1.0, wh, opt.search != SearchKind::gbfs, clock);
  }
  Heuristic heur(task, opt.heuristic);
  SearchResult r;
  switch (opt.search) {
    case SearchKind::astar: return eager_best_first(task, heur, 1.0, 1.0, true, clock);
    case SearchKind::wastar: return eager_best_first(task, heur, 1.0, opt.weight, true, clock);
    case SearchKind::gbfs:
      if (opt.preferred_operators && heur.provides_preferred()) return lazy_gbfs(task, heur, true, opt.boost, clock);
      return eager_best_first(task, heur, 0.0, 1.0, false, clock);
    case SearchKind::ehc:
      r = enforced_hill_climbing(task, heur, opt.preferred_operators, std::numeric_limits<std::uint64_t>::max(), clock);
      r.stats.ehc_s = total.seconds();
      return r;
    default: break;
  }
  r = enforced_hill_climbing(task, heur, opt.preferred_operators, opt.ehc_max_expansions, clock);  // SearchKind::ff
  r.stats.ehc_s = total.seconds();
  if (r.status == Status::failed) {
    SearchResult b = opt.preferred_operators && heur.provides_preferred() ? lazy_gbfs(task, heur, true, opt.boost, clock)
                                                                          : eager_best_first(task, heur, 0.0, 1.0, false, clock);
    SearchStatistics st = r.stats;
    accumulate(st, b.stats);
    st.ehc_failed = true;
    b.stats = st;
    r = std::move(b);
  }
  return r;
}

/// One lane of the raced portfolio, to its end (or until beaten, `race.hpp`): lane 0 FF's strategy (capped EHC,
/// then lazy GBFS with preferred operators), lane 1 LAMA. A plan or a proof ends the lane.
inline SearchResult race_lane(const Task& task, const SearchOptions& opt, const Budget& budget, EvaluationRace& race,
                              int lane) {
  RaceLane me{&race, lane, 0};
  const RaceLaneScope scope(me);
  BudgetClock clock = budget.start();
  const Stopwatch total;
  SearchResult r;
  try {
    if (lane == 0) {
      SearchOptions f = opt;
      f.search = SearchKind::ff;
      f.heuristic = HeuristicKind::ff;
      f.preferred_operators = true;
      r = relaxed_search(task, f, clock, total);
    } else {
      r = lama(task, lama_options(opt), clock);
    }
  } catch (const LaneBeaten&) {  // beaten during LAMA's landmark generation
    r = SearchResult{};
    r.status = Status::budget_exhausted;
  }
  if (r.status == Status::solved || r.status == Status::unsolvable) race.finish(lane, me.evaluated);
  return r;
}

/// The default portfolio: FF's strategy and LAMA on two threads, each until it ends or the other has ended with
/// less work (heuristic evaluations, plus LAMA's landmark explorations); the lane ending with fewer wins (FF's on ties), so the plan does not depend on
/// the scheduling (`race.hpp`). If no second thread can be started, the lanes run one after the other (the
/// same winner, the time of both). The statistics are the winner's.
inline SearchResult raced_portfolio(const Task& task, const SearchOptions& opt) {
  EvaluationRace race;
  std::array<SearchResult, 2> out;
  std::exception_ptr failure;
  const Stopwatch total;
  std::thread second;
  try {
    second = std::thread([&] {
      try {
        out[1] = race_lane(task, opt, opt.budget, race, 1);
      } catch (...) {
        failure = std::current_exception();
        race.finish(1, 0);  // stops lane 0 at once; rethrown below
      }
    });
  } catch (const std::system_error&) {
  }
  if (second.joinable()) {
    try {
      out[0] = race_lane(task, opt, opt.budget, race, 0);
    } catch (...) {
      race.finish(0, 0);  // stops lane 1 at once
      second.join();
      throw;
    }
    second.join();
  } else {
    out[0] = race_lane(task, opt, opt.budget, race, 0);
    Budget rest = opt.budget;
    rest.seconds -= total.seconds();
    out[1] = race_lane(task, opt, rest, race, 1);
  }
  if (failure) std::rethrow_exception(failure);
  const int w = race.winner();
  if (w >= 0) return std::move(out[std::size_t(w)]);
  SearchResult r = std::move(out[0]);  // neither ended: out of budget or cancelled
  if (out[1].status == Status::cancelled) r.status = Status::cancelled;
  return r;
}

/// The sequential portfolio (`parallel_portfolio = false`): enforced hill-climbing with helpful actions, capped at
/// `ehc_max_expansions` expansions (FF's first phase, fast where it works), then LAMA's search interleaved with a
/// lazy greedy search on h_FF alone (`LamaOptions::interleave_ff`). With `anytime`: LAMA's anytime mode.
inline SearchResult portfolio(const Task& task, const SearchOptions& opt, BudgetClock& clock, const Stopwatch& total) {
  LamaOptions lo = lama_options(opt);
  lo.interleave_ff = true;
  if (opt.anytime) return lama(task, lo, clock);
  if (opt.parallel_portfolio) return raced_portfolio(task, opt);
  Heuristic heur(task, HeuristicKind::ff);
  SearchResult r = enforced_hill_climbing(task, heur, true, opt.ehc_max_expansions, clock);
  r.stats.ehc_s = total.seconds();
  if (r.status != Status::failed) return r;
  SearchResult b = lama(task, lo, clock);
  SearchStatistics st = b.stats;
  accumulate(st, r.stats);
  st.ehc_s = r.stats.ehc_s;
  st.ehc_failed = true;
  b.stats = st;
  return b;
}

}  // namespace detail

/// Solve `task` (finalized) with the configured search. Deterministic; never throws on a valid task.
///
/// Status: `solved` (plan and cost set), `unsolvable` (the relaxed goal is unreachable from the initial
/// state, a complete search exhausted every reachable non-dead-end state, or the landmarks prove it),
/// `budget_exhausted` / `cancelled`, or `failed` (only the incomplete `ehc` search: it got stuck).
/// Heuristic `lmcount` searches with the landmark count alone (lazy greedy, or lazy weighted A* for `astar` and
/// `wastar`: not optimal); `lmcut` with the eager searches (optimal with `astar`).
[[nodiscard]] inline SearchResult plan(const Task& task, const SearchOptions& opt = {}) {
  PLANKTON_ASSERT(task.finalized(), "symbolic::plan: task must be finalize()d");
  Stopwatch total;
  BudgetClock clock = opt.budget.start();
  SearchResult r;
  if (opt.search == SearchKind::lama) {
    r = lama(task, detail::lama_options(opt), clock);
  } else if (opt.search == SearchKind::portfolio) {
    r = detail::portfolio(task, opt, clock, total);
  } else if (opt.heuristic == HeuristicKind::lmcount) {
    LamaOptions lo = detail::lama_options(opt);
    lo.ff = false;
    lo.first_weight = opt.search == SearchKind::astar ? 1.0 : opt.search == SearchKind::wastar ? opt.weight : -1.0;
    r = lama(task, lo, clock);
  } else {
    r = detail::relaxed_search(task, opt, clock, total);
  }
  r.stats.search_s = total.seconds();
  return r;
}

}  // namespace plankton::symbolic
