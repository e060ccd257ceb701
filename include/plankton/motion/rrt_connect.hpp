// SPDX-License-Identifier: MIT
/// @file motion/rrt_connect.hpp
/// RRT-Connect (Kuffner & LaValle, "RRT-Connect: An efficient approach to single-query path planning",
/// ICRA 2000): two trees, one from the start and one from all goal configurations, grown alternately by
/// EXTEND towards a random sample and CONNECT (repeated EXTEND) of the other tree towards the new state.
///
/// With `RrtConnectSettings::lazy` (the default) tree edges are evaluated lazily (Bohlin & Kavraki, "Path
/// planning using Lazy PRM", ICRA 2000; the same idea as Lazy RRT-Connect and OMPL's LazyRRT): EXTEND checks
/// the new state only, and when the trees meet, the unchecked edges of the candidate path are motion-checked
/// (newest first: they were grown greedily towards the other tree, so they fail most often). A valid edge is
/// remembered as checked; an invalid one removes the subtree below it from its tree (its nodes leave the
/// nearest-neighbour queries through a tag filter) and the search goes on. Only edges on candidate paths are
/// ever checked, so the extensions that lead nowhere cost one state check instead of a whole segment.
///
/// Templated over space, checker (a MotionValidator), sampler and nearest-neighbour structure. The
/// planner object keeps its trees between solves (capacity is reused); `solve` is deterministic per seed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <plankton/core/budget.hpp>
#include <plankton/core/random.hpp>
#include <plankton/core/status.hpp>
#include <plankton/core/stopwatch.hpp>
#include <plankton/motion/checker.hpp>
#include <plankton/motion/detail/planner_common.hpp>
#include <plankton/motion/goal.hpp>
#include <plankton/motion/nearest.hpp>
#include <plankton/motion/result.hpp>
#include <plankton/motion/rrt_connect_settings.hpp>
#include <plankton/motion/sampler.hpp>
#include <plankton/motion/space.hpp>

namespace plankton::motion {

/// RRT-Connect over `Space` with motion validator `Checker`, sampler `Samp` and neighbour structure `NN`.
template <class Space, class Checker, class Samp = UniformSampler<Space>,
          class NN = KdTreeNeighbors<Space::compile_dimension>>
class RrtConnect {
  static_assert(MotionValidator<Checker, typename Space::State>,
                "plankton::motion::RrtConnect requires Checker::is_valid(const State&) -> bool and "
                "Checker::is_motion_valid(const State&, const State&) -> bool");
  static_assert(Sampler<Samp, typename Space::State>,
                "plankton::motion::RrtConnect requires Sampler::sample(Rng&, State&)");
  static_assert(NearestNeighbors<NN>, "plankton::motion::RrtConnect requires a NearestNeighbors structure");

 public:
  /// Configuration type.
  using State = typename Space::State;
  /// Result type of solve().
  using Result = PlannerResult<State>;

  /// Plan in `space` with `checker` (kept by reference) and `sampler` (copied).
  RrtConnect(const Space& space, Checker& checker, Samp sampler, RrtConnectSettings settings = {})
      : space_(&space), checker_(&checker), sampler_(std::move(sampler)), settings_(settings) {}
  /// Plan with the default-constructed-from-space sampler.
  RrtConnect(const Space& space, Checker& checker, RrtConnectSettings settings = {})
    requires std::constructible_from<Samp, const Space&>
      : RrtConnect(space, checker, Samp(space), settings) {}

  /// The settings.
  [[nodiscard]] const RrtConnectSettings& settings() const noexcept { return settings_; }
  /// Replace the settings.
  void set_settings(const RrtConnectSettings& s) noexcept { settings_ = s; }
  /// The sampler (e.g. to re-centre a Gaussian sampler).
  [[nodiscard]] Samp& sampler() noexcept { return sampler_; }

  /// Plan from `problem.start` to any goal configuration within `budget`; same seed, same result.
  [[nodiscard]] Result solve(const Problem<State>& problem, const Budget& budget, std::uint64_t seed) {
    Result res;
    Stopwatch total;
    BudgetClock clock = budget.start();
    Rng rng(seed);
    reset_sampler(sampler_, rng);
    const bool timed = settings_.time_phases;
    const std::uint64_t checks0 = checks_of(*checker_);
    dim_ = space_->dimension();
    lazy_ = settings_.lazy;
    range_ = settings_.range > 0.0 ? settings_.range : 0.2 * space_->maximum_extent();
    metric_.assign(static_cast<std::size_t>(dim_), 0.0);
    auto finish = [&](Status s) -> Result& {
      res.status = s;
      res.stats.states = trees_[0].states.size() + trees_[1].states.size();
      const std::uint64_t c = checks_of(*checker_) - checks0;
      res.stats.checks = CountingChecker<Checker> ? c : res.stats.state_checks;
      res.stats.total_ns = total.nanoseconds();
      if (!has_solution(s)) {
        res.path.clear();
        res.cost = std::numeric_limits<double>::infinity();
      } else {
        res.cost = path_length(*space_, res.path);
      }
      return res;
    };
    for (auto& t : trees_) t.clear(dim_, settings_.reserve_states);

    // --- start and goals ---
    if (!detail::admissible(*space_, problem.start)) return finish(Status::invalid_start);
    if (!check_state(problem.start, res.stats)) return finish(Status::invalid_start);
    if (problem.goal.empty()) return finish(Status::invalid_goal);
    goals_.clear();
    for (const State& g : problem.goal.configurations()) goals_.push_back(g);
    add_node(trees_[0], problem.start, none, 0, res.stats);
    for (std::size_t gi = 0; gi < goals_.size(); ++gi) {
      const State& g = goals_[gi];
      if (!detail::admissible(*space_, g) || !check_state(g, res.stats)) continue;
      add_node(trees_[1], g, none, static_cast<std::uint32_t>(gi), res.stats);
    }
    if (trees_[1].states.empty() && !problem.goal.can_sample()) return finish(Status::invalid_goal);

    // --- direct connection ---
    if (settings_.try_direct) {
      for (std::uint32_t r = 0; r < trees_[1].states.size(); ++r) {
        if (check_motion(problem.start, trees_[1].states[r], res.stats)) {
          res.path = {problem.start, trees_[1].states[r]};
          res.goal_index = trees_[1].root[r];
          return finish(Status::solved);
        }
      }
    }

    std::size_t ta = 0;  // tree that EXTENDs this iteration
    State q_rand = space_->lower();
    double best_approx = std::numeric_limits<double>::infinity();
    std::uint32_t best_approx_node = 0;
    std::size_t goal_draws = 0;
    while (!clock.exhausted(res.stats.iterations)) {
      ++res.stats.iterations;
      // goal sampler: more goal roots
      if (problem.goal.can_sample() && goal_draws < problem.goal.max_samples() &&
          (trees_[1].states.empty() || rng.bernoulli(settings_.goal_sample_probability))) {
        ++goal_draws;
        State g = space_->lower();
        bool ok;
        {
          detail::PhaseTimer t(res.stats.sample_ns, timed);
          ok = problem.goal.sample(rng, g);
        }
        if (ok && detail::admissible(*space_, g) && check_state(g, res.stats)) {
          ++res.stats.goal_samples;
          goals_.push_back(g);
          add_node(trees_[1], g, none, static_cast<std::uint32_t>(goals_.size() - 1), res.stats);
        }
      }
      if (trees_[1].states.empty()) continue;
      {
        detail::PhaseTimer t(res.stats.sample_ns, timed);
        sampler_.sample(rng, q_rand);
      }
      Tree& a = trees_[ta];
      Tree& b = trees_[1 - ta];
      const std::uint32_t na = extend(a, q_rand, res.stats).first;
      if (na != none) {
        const State& q_new = a.states[na];
        if (settings_.approximate_solutions && ta == 0) {
          const Neighbor nb = nearest(trees_[1], q_new, res.stats);
          if (nb.sq_dist < best_approx) {
            best_approx = nb.sq_dist;
            best_approx_node = na;
          }
        }
        // CONNECT: extend b towards q_new until reached or trapped
        std::pair<std::uint32_t, bool> step{none, false};
        do {
          step = extend(b, q_new, res.stats, /*q_valid=*/true);
        } while (step.first != none && !step.second);
        if (step.second) {
          const std::uint32_t start_node = ta == 0 ? na : step.first;
          const std::uint32_t goal_node = ta == 0 ? step.first : na;
          if (!lazy_ || validate_candidate(start_node, goal_node, res.stats)) {
            build_path(start_node, goal_node, res);
            return finish(Status::solved);
          }
        }
      }
      ta = 1 - ta;
    }
    if (clock.cancelled()) return finish(Status::cancelled);
    if (settings_.approximate_solutions && std::isfinite(best_approx)) {
      std::uint32_t node = best_approx_node;
      if (lazy_) node = approximate_node(res.stats);  // the closest node whose tree path is valid
      res.path.clear();
      for (std::uint32_t n = node; n != none; n = trees_[0].parent[n]) res.path.push_back(trees_[0].states[n]);
      std::reverse(res.path.begin(), res.path.end());
      return finish(Status::approximate);
    }
    return finish(Status::budget_exhausted);
  }

 private:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

  struct Tree {
    NN nn;
    std::vector<State> states;
    std::vector<std::uint32_t> parent;
    std::vector<std::uint32_t> root;     // goal index of the root this node descends from
    std::vector<std::uint8_t> alive;     // 0: removed (below an invalid edge); the NN filter skips it
    std::vector<std::uint8_t> edge_ok;   // 1: the edge parent -> node is known valid (lazy mode)
    std::size_t dead = 0;                // number of removed nodes
    void clear(int dim, std::size_t reserve) {
      nn.reset(dim);
      nn.reserve(reserve);
      states.clear();
      parent.clear();
      root.clear();
      alive.clear();
      edge_ok.clear();
      dead = 0;
      states.reserve(reserve);
      parent.reserve(reserve);
      root.reserve(reserve);
      alive.reserve(reserve);
      edge_ok.reserve(reserve);
    }
    [[nodiscard]] NeighborFilter filter() const noexcept {
      return dead == 0 ? NeighborFilter{} : NeighborFilter{alive.data(), 1};
    }
    // Remove node `c` and every node below it (children have larger ids than their parents).
    void remove_subtree(std::uint32_t c) noexcept {
      alive[c] = 0;
      ++dead;
      for (std::size_t k = c + 1; k < states.size(); ++k)
        if (alive[k] && parent[k] != none && !alive[parent[k]]) {
          alive[k] = 0;
          ++dead;
        }
    }
  };

  bool check_state(const State& q, PlannerStats& st) {
    detail::PhaseTimer t(st.check_ns, settings_.time_phases);
    ++st.state_checks;
    return checker_->is_valid(q);
  }
  bool check_motion(const State& a, const State& b, PlannerStats& st) {
    detail::PhaseTimer t(st.check_ns, settings_.time_phases);
    ++st.motion_checks;
    return checker_->is_motion_valid(a, b);
  }
  std::uint32_t add_node(Tree& t, const State& q, std::uint32_t parent, std::uint32_t root, PlannerStats& st) {
    detail::PhaseTimer tm(st.nearest_ns, settings_.time_phases);
    space_->to_metric(q, metric_.data());
    const std::uint32_t id = t.nn.insert(metric_.data());
    t.states.push_back(q);
    t.parent.push_back(parent);
    t.root.push_back(parent == none ? root : t.root[parent]);
    t.alive.push_back(1);
    t.edge_ok.push_back(parent == none || !lazy_ ? 1 : 0);
    return id;
  }
  Neighbor nearest(const Tree& t, const State& q, PlannerStats& st) {
    detail::PhaseTimer tm(st.nearest_ns, settings_.time_phases);
    space_->to_metric(q, metric_.data());
    return t.nn.nearest(metric_.data(), t.filter());
  }
  // Lazy mode: motion-check the unchecked edges of the tree paths start_node -> start root and goal_node -> goal
  // root, newest (highest id, i.e. most recently grown) first. True when all are valid; otherwise the subtree
  // below the first invalid edge is removed.
  bool validate_candidate(std::uint32_t start_node, std::uint32_t goal_node, PlannerStats& st) {
    ++st.candidate_paths;
    edges_.clear();
    for (std::uint32_t n = start_node; trees_[0].parent[n] != none; n = trees_[0].parent[n])
      if (!trees_[0].edge_ok[n]) edges_.push_back({0, n});
    for (std::uint32_t n = goal_node; trees_[1].parent[n] != none; n = trees_[1].parent[n])
      if (!trees_[1].edge_ok[n]) edges_.push_back({1, n});
    // newest first: merge the two chains (each is already in decreasing id order) by decreasing id
    std::stable_sort(edges_.begin(), edges_.end(), [](const EdgeRef& x, const EdgeRef& y) { return x.node > y.node; });
    for (const EdgeRef& e : edges_) {
      Tree& t = trees_[e.tree];
      // tree 0 edges run parent -> node (towards the goal), tree 1 edges node -> parent: check in path direction
      const bool ok = e.tree == 0 ? check_motion(t.states[t.parent[e.node]], t.states[e.node], st)
                                  : check_motion(t.states[e.node], t.states[t.parent[e.node]], st);
      if (!ok) {
        ++st.invalid_edges;
        t.remove_subtree(e.node);
        return false;
      }
      t.edge_ok[e.node] = 1;
    }
    return true;
  }
  // Lazy mode, approximate solutions: the alive start-tree node closest to the goal tree whose whole tree path
  // is valid (validating chains of candidates in order of distance; invalid edges remove subtrees as above).
  std::uint32_t approximate_node(PlannerStats& st) {
    Tree& t = trees_[0];
    for (;;) {
      std::uint32_t best = 0;
      double best_d = std::numeric_limits<double>::infinity();
      for (std::uint32_t n = 0; n < t.states.size(); ++n) {
        if (!t.alive[n]) continue;
        const double d = nearest(trees_[1], t.states[n], st).sq_dist;
        if (d < best_d) {
          best_d = d;
          best = n;
        }
      }
      bool ok = true;
      for (std::uint32_t n = best; ok && t.parent[n] != none; n = t.parent[n]) {
        if (t.edge_ok[n]) continue;
        if (check_motion(t.states[t.parent[n]], t.states[n], st)) {
          t.edge_ok[n] = 1;
        } else {
          ++st.invalid_edges;
          t.remove_subtree(n);
          ok = false;
        }
      }
      if (ok) return best;  // terminates: every failure removes at least one node, the root never goes
    }
  }
  // EXTEND (Kuffner & LaValle 2000, Fig. 2): step of at most `range` from the nearest node towards q.
  // Returns (new node or none when trapped, reached q).
  // `q_valid`: q is already known valid (CONNECT towards the other tree's new node): lazy mode skips its check.
  std::pair<std::uint32_t, bool> extend(Tree& t, const State& q, PlannerStats& st, bool q_valid = false) {
    const Neighbor nb = nearest(t, q, st);
    const State& qn = t.states[nb.id];
    const double d = std::sqrt(nb.sq_dist);
    if (d == 0.0) return {nb.id, true};
    const bool reach = d <= range_;
    if (!reach) space_->interpolate(qn, q, range_ / d, tmp_);
    const State& target = reach ? q : tmp_;
    if (lazy_ ? !((reach && q_valid) || check_state(target, st)) : !check_motion(qn, target, st)) return {none, false};
    const std::uint32_t id = add_node(t, target, nb.id, 0, st);
    return {id, reach};
  }
  void build_path(std::uint32_t start_node, std::uint32_t goal_node, Result& res) {
    res.path.clear();
    for (std::uint32_t n = start_node; n != none; n = trees_[0].parent[n]) res.path.push_back(trees_[0].states[n]);
    std::reverse(res.path.begin(), res.path.end());
    // the connection state appears in both trees: skip its duplicate
    std::uint32_t n = goal_node;
    if (space_->distance(res.path.back(), trees_[1].states[n]) == 0.0) n = trees_[1].parent[n];
    for (; n != none; n = trees_[1].parent[n]) res.path.push_back(trees_[1].states[n]);
    res.goal_index = trees_[1].root[goal_node];
    // make the endpoints bit-exact copies of the query states
    res.path.back() = goals_[res.goal_index];
  }

  const Space* space_;
  Checker* checker_;
  Samp sampler_;
  RrtConnectSettings settings_;
  Tree trees_[2];
  struct EdgeRef {
    std::uint32_t tree, node;
  };
  std::vector<State> goals_;
  std::vector<EdgeRef> edges_;
  std::vector<double> metric_;
  bool lazy_ = true;
  State tmp_{};
  int dim_ = 0;
  double range_ = 1.0;
};

/// One-call RRT-Connect with a uniform sampler and the kd-tree: `rrt_connect(space, checker, problem, budget, seed)`.
template <class Space, class Checker>
[[nodiscard]] PlannerResult<typename Space::State> rrt_connect(const Space& space, Checker& checker,
                                                               const Problem<typename Space::State>& problem,
                                                               const Budget& budget, std::uint64_t seed,
                                                               const RrtConnectSettings& settings = {}) {
  RrtConnect<Space, Checker> planner(space, checker, settings);
  return planner.solve(problem, budget, seed);
}

}  // namespace plankton::motion
