// SPDX-License-Identifier: MIT
/// @file learning/multi_source.hpp
/// Multi-source Learn-and-Link RRT-Connect: besides the start and goal trees, trees are rooted at valid
/// samples drawn from the critical regions (Molina, Kumar & Srivastava, ICRA 2020, sec. IV-C, "linking"
/// critical samples; in the spirit of bidirectional multi-tree planners such as Strandberg's local trees,
/// ICRA 2004). Every iteration one tree (round robin) EXTENDs towards a sample of the (biased) sampler and
/// the nearest trees of other connected components CONNECT towards the new state (Kuffner & LaValle 2000);
/// a successful connection merges the two components (union-find). The query is solved when the start and
/// goal components merge; the path is the fewest-edge path through the forest and its links.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

#include <plankton/core/budget.hpp>
#include <plankton/core/random.hpp>
#include <plankton/core/status.hpp>
#include <plankton/core/stopwatch.hpp>
#include <plankton/motion/checker.hpp>
#include <plankton/motion/goal.hpp>
#include <plankton/motion/nearest.hpp>
#include <plankton/motion/result.hpp>
#include <plankton/motion/sampler.hpp>
#include <plankton/motion/space.hpp>

namespace plankton::learning {

/// A sampler that can also draw from its critical regions only: `s.sample_critical(rng, out)`.
template <class S, class State>
concept CriticalSampler = motion::Sampler<S, State> && requires(S& s, Rng& rng, State& out) {
  { s.sample_critical(rng, out) };
};

/// Settings of MultiSourceRrtConnect.
struct MultiSourceSettings {
  double range = 0.0;                 ///< extension step; <= 0 means 0.2 x the space's maximum extent
  int critical_roots = 4;             ///< trees rooted at critical samples, created at the start of a solve
  int root_attempts = 50;             ///< critical samples tried per root (invalid ones are discarded)
  double new_root_probability = 0.01; ///< per iteration: add one more critical root (up to `max_roots`)
  int max_roots = 8;                  ///< most critical-root trees
  int connect_trees = 2;              ///< nearest trees of other components that CONNECT to each new state
  bool try_direct = true;             ///< try the straight start -> goal segment first
  std::size_t reserve_states = 4096;  ///< capacity reserved per solve
};

/// Multi-source RRT-Connect over `Space` with motion validator `Checker`, a `CriticalSampler` and `NN`.
template <class Space, class Checker, class Samp, class NN = motion::KdTreeNeighbors<Space::compile_dimension>>
class MultiSourceRrtConnect {
  static_assert(motion::MotionValidator<Checker, typename Space::State>,
                "MultiSourceRrtConnect requires a motion validator (is_valid, is_motion_valid)");
  static_assert(CriticalSampler<Samp, typename Space::State>,
                "MultiSourceRrtConnect requires Sampler::sample(Rng&, State&) and sample_critical(Rng&, State&)");
  static_assert(motion::NearestNeighbors<NN>, "MultiSourceRrtConnect requires a NearestNeighbors structure");

 public:
  /// Configuration type.
  using State = typename Space::State;
  /// Result type of solve().
  using Result = motion::PlannerResult<State>;

  /// Plan in `space` with `checker` (kept by reference) and `sampler` (copied).
  MultiSourceRrtConnect(const Space& space, Checker& checker, Samp sampler, MultiSourceSettings settings = {})
      : space_(&space), checker_(&checker), sampler_(std::move(sampler)), settings_(settings) {}

  /// The sampler.
  [[nodiscard]] Samp& sampler() noexcept { return sampler_; }
  /// Number of trees of the last solve (start, goal and critical roots).
  [[nodiscard]] std::size_t tree_count() const noexcept { return trees_.size(); }

  /// Plan from `problem.start` to one of the goal configurations within `budget`; same seed, same result.
  /// (Goal samplers are not used: only `problem.goal.configurations()`.)
  [[nodiscard]] Result solve(const motion::Problem<State>& problem, const Budget& budget, std::uint64_t seed) {
    Result res;
    Stopwatch total;
    BudgetClock clock = budget.start();
    Rng rng(seed);
    motion::reset_sampler(sampler_, rng);
    const std::uint64_t checks0 = motion::checks_of(*checker_);
    dim_ = space_->dimension();
    range_ = settings_.range > 0.0 ? settings_.range : 0.2 * space_->maximum_extent();
    metric_.assign(static_cast<std::size_t>(dim_), 0.0);
    states_.clear();
    parent_.clear();
    tree_of_.clear();
    links_.clear();
    trees_.clear();
    comp_.clear();
    states_.reserve(settings_.reserve_states);
    auto finish = [&](Status s) -> Result& {
      res.status = s;
      res.stats.states = states_.size();
      const std::uint64_t c = motion::checks_of(*checker_) - checks0;
      res.stats.checks = motion::CountingChecker<Checker> ? c : res.stats.state_checks;
      res.stats.total_ns = total.nanoseconds();
      res.cost = plankton::has_solution(s) ? motion::path_length(*space_, res.path) : std::numeric_limits<double>::infinity();
      if (!plankton::has_solution(s)) res.path.clear();
      return res;
    };
    if (!admissible(problem.start) || !check_state(problem.start, res.stats)) return finish(Status::invalid_start);
    const auto& goals = problem.goal.configurations();
    new_tree();  // 0: start
    new_tree();  // 1: goals
    add_node(0, problem.start, none);
    std::vector<std::uint32_t> goal_nodes;
    for (const State& g : goals)
      if (admissible(g) && check_state(g, res.stats)) goal_nodes.push_back(add_node(1, g, none));
    if (goal_nodes.empty()) return finish(Status::invalid_goal);
    if (settings_.try_direct) {
      for (std::size_t gi = 0; gi < goals.size(); ++gi) {
        if (!admissible(goals[gi])) continue;
        ++res.stats.motion_checks;
        if (checker_->is_motion_valid(problem.start, goals[gi])) {
          res.path = {problem.start, goals[gi]};
          res.goal_index = gi;
          return finish(Status::solved);
        }
      }
    }
    State q = space_->lower();
    for (int r = 0; r < settings_.critical_roots; ++r) add_critical_root(rng, q, res.stats);

    std::size_t ta = 0;
    while (!clock.exhausted(res.stats.iterations)) {
      ++res.stats.iterations;
      if (static_cast<int>(trees_.size()) - 2 < settings_.max_roots && rng.bernoulli(settings_.new_root_probability))
        add_critical_root(rng, q, res.stats);
      sampler_.sample(rng, q);
      ta = (ta + 1) % trees_.size();
      const std::uint32_t na = extend(ta, q, res.stats).first;
      if (na == none) continue;
      const State q_new = states_[na];
      // nearest trees of other components
      candidates_.clear();
      for (std::size_t tb = 0; tb < trees_.size(); ++tb) {
        if (find(tb) == find(ta) || trees_[tb].nodes.empty()) continue;
        space_->to_metric(q_new, metric_.data());
        candidates_.push_back({static_cast<std::uint32_t>(tb), trees_[tb].nn.nearest(metric_.data()).sq_dist});
      }
      std::sort(candidates_.begin(), candidates_.end(), [](const motion::Neighbor& a, const motion::Neighbor& b) {
        return a.sq_dist != b.sq_dist ? a.sq_dist < b.sq_dist : a.id < b.id;
      });
      int tried = 0;
      for (const motion::Neighbor& c : candidates_) {
        if (tried >= settings_.connect_trees) break;
        if (find(c.id) == find(ta)) continue;  // merged through an earlier candidate this iteration
        ++tried;
        std::pair<std::uint32_t, bool> step{none, false};
        do {
          step = extend(c.id, q_new, res.stats);
        } while (step.first != none && !step.second);
        if (step.second) {
          links_.push_back({na, step.first});
          unite(ta, c.id);
        }
      }
      if (find(0) == find(1)) {
        build_path(goals, res);
        return finish(Status::solved);
      }
    }
    if (clock.cancelled()) return finish(Status::cancelled);
    return finish(Status::budget_exhausted);
  }

 private:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  struct Tree {
    NN nn;
    std::vector<std::uint32_t> nodes;  // global node ids, by local NN id
  };

  [[nodiscard]] bool admissible(const State& q) const noexcept {
    return q.size() == space_->dimension() && q.allFinite() && space_->satisfies_bounds(q);
  }
  bool check_state(const State& q, motion::PlannerStats& st) {
    ++st.state_checks;
    return checker_->is_valid(q);
  }
  void new_tree() {
    trees_.emplace_back();
    trees_.back().nn.reset(dim_);
    comp_.push_back(static_cast<std::uint32_t>(comp_.size()));
  }
  std::uint32_t add_node(std::size_t tree, const State& q, std::uint32_t parent) {
    space_->to_metric(q, metric_.data());
    trees_[tree].nn.insert(metric_.data());
    const auto id = static_cast<std::uint32_t>(states_.size());
    trees_[tree].nodes.push_back(id);
    states_.push_back(q);
    parent_.push_back(parent);
    tree_of_.push_back(static_cast<std::uint32_t>(tree));
    return id;
  }
  void add_critical_root(Rng& rng, State& q, motion::PlannerStats& st) {
    for (int a = 0; a < settings_.root_attempts; ++a) {
      sampler_.sample_critical(rng, q);
      if (!admissible(q) || !check_state(q, st)) continue;
      new_tree();
      add_node(trees_.size() - 1, q, none);
      return;
    }
  }
  std::size_t find(std::size_t t) noexcept {
    while (comp_[t] != t) {
      comp_[t] = comp_[comp_[t]];
      t = comp_[t];
    }
    return t;
  }
  void unite(std::size_t a, std::size_t b) noexcept {
    a = find(a);
    b = find(b);
    if (a != b) comp_[std::max(a, b)] = static_cast<std::uint32_t>(std::min(a, b));
  }
  // EXTEND tree `t` by at most `range` towards q: (new global node or none, reached q)
  std::pair<std::uint32_t, bool> extend(std::size_t t, const State& q, motion::PlannerStats& st) {
    space_->to_metric(q, metric_.data());
    const motion::Neighbor nb = trees_[t].nn.nearest(metric_.data());
    const std::uint32_t near = trees_[t].nodes[nb.id];
    const double d = std::sqrt(nb.sq_dist);
    if (d == 0.0) return {near, true};
    const bool reach = d <= range_;
    if (!reach) space_->interpolate(states_[near], q, range_ / d, tmp_);
    const State target = reach ? q : tmp_;
    ++st.motion_checks;
    if (!checker_->is_motion_valid(states_[near], target)) return {none, false};
    return {add_node(t, target, near), reach};
  }
  // BFS over tree edges and links from the start node (0) to any goal root.
  void build_path(const std::vector<State>& goals, Result& res) {
    const std::size_t n = states_.size();
    std::vector<std::vector<std::uint32_t>> adj(n);
    for (std::uint32_t v = 0; v < n; ++v)
      if (parent_[v] != none) {
        adj[v].push_back(parent_[v]);
        adj[parent_[v]].push_back(v);
      }
    for (const auto& [a, b] : links_) {
      adj[a].push_back(b);
      adj[b].push_back(a);
    }
    std::vector<std::uint32_t> prev(n, none);
    std::vector<std::uint8_t> seen(n, 0);
    std::vector<std::uint32_t> queue{0};
    seen[0] = 1;
    std::uint32_t goal_node = none;
    for (std::size_t h = 0; h < queue.size(); ++h) {
      const std::uint32_t v = queue[h];
      if (tree_of_[v] == 1 && parent_[v] == none) {
        goal_node = v;
        break;
      }
      for (const std::uint32_t w : adj[v])
        if (!seen[w]) {
          seen[w] = 1;
          prev[w] = v;
          queue.push_back(w);
        }
    }
    res.path.clear();
    for (std::uint32_t v = goal_node; v != none; v = prev[v]) {
      if (!res.path.empty() && space_->distance(res.path.back(), states_[v]) == 0.0) continue;  // link duplicates
      res.path.push_back(states_[v]);
    }
    std::reverse(res.path.begin(), res.path.end());
    // goal index: the goal configuration equal to the reached root
    for (std::size_t gi = 0; gi < goals.size(); ++gi)
      if (goal_node != none && space_->distance(goals[gi], states_[goal_node]) == 0.0) {
        res.goal_index = gi;
        res.path.back() = goals[gi];
        break;
      }
  }

  const Space* space_;
  Checker* checker_;
  Samp sampler_;
  MultiSourceSettings settings_;
  std::vector<Tree> trees_;
  std::vector<std::uint32_t> comp_;
  std::vector<State> states_;
  std::vector<std::uint32_t> parent_, tree_of_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> links_;
  std::vector<motion::Neighbor> candidates_;
  std::vector<double> metric_;
  State tmp_{};
  int dim_ = 0;
  double range_ = 1.0;
};

}  // namespace plankton::learning
