// SPDX-License-Identifier: MIT
/// @file motion/bit_star.hpp
/// Batch Informed Trees, BIT* (Gammell, Srinivasa & Barfoot, "Batch Informed Trees (BIT*): Sampling-based
/// optimal planning via the heuristically guided search of implicit random geometric graphs", ICRA 2015).
///
/// Batches of samples (informed ones, drawn in the prolate hyperspheroid of Gammell et al. 2014 once a
/// solution exists) define an implicit k-nearest random geometric graph that is searched in order of
/// estimated solution cost: a vertex queue ordered by g_T(v) + h^(v) and an edge queue ordered by
/// f^ = g_T(v) + c^(v, x) + h^(x) (Alg. 1), with lazy collision checking of the best edge only, rewiring,
/// and pruning of states that cannot improve the solution (Alg. 2). Anytime: the solution improves until
/// the budget ends, and every improvement is recorded in the result's cost trace.
///
/// Implementation notes: queue keys are lazy (stored at push, recomputed when an entry reaches the top;
/// costs only decrease, and the end-of-batch test re-keys the whole edge queue, so no promising edge is
/// dropped); failed edges are cached until the next prune; ties are broken by insertion order, so a seed
/// fixes the result; the start is also joined to every goal by an implicit edge (so a free straight line
/// is the first edge tried). Goals may be several configurations (h^ = distance to the nearest); informed
/// sampling uses the hyperspheroid for a single goal and rejection sampling otherwise.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <unordered_set>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SVD>

#include <plankton/core/budget.hpp>
#include <plankton/core/random.hpp>
#include <plankton/core/status.hpp>
#include <plankton/core/stopwatch.hpp>
#include <plankton/motion/bit_star_settings.hpp>
#include <plankton/motion/checker.hpp>
#include <plankton/motion/detail/planner_common.hpp>
#include <plankton/motion/goal.hpp>
#include <plankton/motion/nearest.hpp>
#include <plankton/motion/result.hpp>
#include <plankton/motion/sampler.hpp>
#include <plankton/motion/space.hpp>

namespace plankton::motion {

/// BIT* over `Space` with motion validator `Checker`, sampler `Samp` (used until a solution exists) and
/// neighbour structure `NN`.
template <class Space, class Checker, class Samp = UniformSampler<Space>,
          class NN = KdTreeNeighbors<Space::compile_dimension>>
class BitStar {
  static_assert(MotionValidator<Checker, typename Space::State>,
                "plankton::motion::BitStar requires Checker::is_valid(const State&) -> bool and "
                "Checker::is_motion_valid(const State&, const State&) -> bool");
  static_assert(Sampler<Samp, typename Space::State>, "plankton::motion::BitStar requires Sampler::sample(Rng&, State&)");
  static_assert(NearestNeighbors<NN>, "plankton::motion::BitStar requires a NearestNeighbors structure");

 public:
  /// Configuration type.
  using State = typename Space::State;
  /// Result type of solve().
  using Result = PlannerResult<State>;

  /// Plan in `space` with `checker` (kept by reference) and `sampler` (copied).
  BitStar(const Space& space, Checker& checker, Samp sampler, BitStarSettings settings = {})
      : space_(&space), checker_(&checker), sampler_(std::move(sampler)), settings_(settings) {}
  /// Plan with a sampler constructed from the space.
  BitStar(const Space& space, Checker& checker, BitStarSettings settings = {})
    requires std::constructible_from<Samp, const Space&>
      : BitStar(space, checker, Samp(space), settings) {}

  /// The settings.
  [[nodiscard]] const BitStarSettings& settings() const noexcept { return settings_; }
  /// Replace the settings.
  void set_settings(const BitStarSettings& s) noexcept { settings_ = s; }

  /// Plan from `problem.start` to any goal configuration, improving until `budget` ends; same seed, same result.
  [[nodiscard]] Result solve(const Problem<State>& problem, const Budget& budget, std::uint64_t seed) {
    Result res;
    Stopwatch total;
    BudgetClock clock = budget.start();
    rng_.reseed(seed);
    reset_sampler(sampler_, rng_);
    timed_ = settings_.time_phases;
    st_ = &res.stats;
    const std::uint64_t checks0 = checks_of(*checker_);
    dim_ = space_->dimension();
    metric_.assign(static_cast<std::size_t>(dim_), 0.0);
    clear();
    auto finish = [&](Status s) -> Result& {
      res.status = s;
      res.stats.states = live_count();
      const std::uint64_t c = checks_of(*checker_) - checks0;
      res.stats.checks = CountingChecker<Checker> ? c : res.stats.state_checks;
      res.stats.total_ns = total.nanoseconds();
      if (has_solution(s)) {
        extract_path(res);
        res.cost = path_length(*space_, res.path);
      } else {
        res.path.clear();
        res.cost = std::numeric_limits<double>::infinity();
      }
      st_ = nullptr;
      return res;
    };

    // --- start and goals ---
    if (!detail::admissible(*space_, problem.start) || !check_state(problem.start))
      return finish(Status::invalid_start);
    if (problem.goal.empty()) return finish(Status::invalid_goal);
    start_ = problem.start;
    for (std::size_t gi = 0; gi < problem.goal.configurations().size(); ++gi) {
      const State& g = problem.goal.configurations()[gi];
      if (!detail::admissible(*space_, g) || !check_state(g)) continue;
      goals_.push_back(g);
      goal_src_.push_back(static_cast<std::uint32_t>(gi));
    }
    n_configurations_ = problem.goal.configurations().size();
    goal_draws_ = 0;
    draw_goal_samples(problem.goal, res.stats);
    if (goals_.empty() && !problem.goal.can_sample()) return finish(Status::invalid_goal);
    add_state(start_, tag_vertex);
    g_[0] = 0.0;
    for (std::size_t gi = 0; gi < goals_.size(); ++gi) add_goal_state(gi);

    std::uint64_t loops = 0;
    while (!clock.exhausted(loops++)) {
      if (qe_.empty() && qv_.empty()) {
        // --- new batch (Alg. 1 lines 3-8) ---
        if (settings_.stop_on_first_solution && solved()) break;
        if (solved() && c_best_ <= lower_bound_ * (1.0 + 1e-12)) break;  // straight line: optimal
        if (solved() && settings_.stop_at_cost_factor > 1.0 &&
            c_best_ <= settings_.stop_at_cost_factor * lower_bound_)
          break;
        ++batch_;
        ++res.stats.batches;
        if (problem.goal.can_sample()) {
          const std::size_t before = goals_.size();
          draw_goal_samples(problem.goal, res.stats);
          for (std::size_t gi = before; gi < goals_.size(); ++gi) add_goal_state(gi);
        }
        if (settings_.prune && solved() && c_best_ < pruned_at_ * (1.0 - settings_.prune_threshold)) prune();
        sample_batch(clock);
        rebuild_nn();
        for (std::uint32_t v = 0; v < tags_.size(); ++v)
          if (tags_[v] == tag_vertex) push_vertex(v);
        const double q = static_cast<double>(live_count());
        const double n = static_cast<double>(dim_);
        k_ = static_cast<std::size_t>(
            std::ceil(settings_.rewire_factor * std::numbers::e * (1.0 + 1.0 / n) * std::log(std::max(q, 2.0))));
        k_ = std::max<std::size_t>(k_, 1);
        if (qv_.empty()) break;
        continue;
      }
      // --- expand vertices while the best vertex could beat the best edge (Alg. 1 lines 9-10) ---
      refresh_vertex_top();
      refresh_edge_top();
      while (!qv_.empty() && (qe_.empty() || qv_.front().key <= qe_.front().key)) {
        const std::uint32_t v = qv_.front().v;
        std::pop_heap(qv_.begin(), qv_.end(), VertexCmp{});
        qv_.pop_back();
        expand(v);
        refresh_vertex_top();
        refresh_edge_top();
      }
      if (qe_.empty()) {
        qv_.clear();
        continue;
      }
      // --- process the best edge (lines 11-23) ---
      const Edge e = qe_.front();
      std::pop_heap(qe_.begin(), qe_.end(), EdgeCmp{});
      qe_.pop_back();
      if (e.key >= c_best_) {
        // end of batch unless a stale key hides a better edge: re-key everything once
        if (rekey_edges()) {
          qe_.push_back(e);
          std::push_heap(qe_.begin(), qe_.end(), EdgeCmp{});
          continue;
        }
        qe_.clear();
        qv_.clear();
        continue;
      }
      ++res.stats.iterations;
      const std::uint32_t v = e.v, x = e.x;
      const double c_hat = e.c_hat;
      if (g_[v] + c_hat >= g_[x]) continue;  // cannot improve x (lazy queue pruning, line 19)
      if (ghat_[v] + c_hat + hhat_[x] >= c_best_) continue;
      if (parent_[x] == v) continue;
      if (failed_.count(edge_id(v, x)) != 0) continue;
      if (!check_motion(states_[v], states_[x])) {
        failed_.insert(edge_id(v, x));
        continue;
      }
      const double c = c_hat;  // geometric edge cost = metric length
      if (g_[v] + c >= g_[x]) continue;
      if (tags_[x] == tag_vertex) {
        detach(x);  // rewiring (line 16)
      } else {
        tags_[x] = tag_vertex;  // sample becomes a vertex (line 17)
        added_batch_[x] = batch_;
        push_vertex_with_g(x, g_[v] + c);
      }
      attach(x, v, g_[v] + c);
      if (goal_index_[x] != no_goal) update_best(x, clock);
      // goals in x's subtree got cheaper too (rewiring)
      for (std::uint32_t gv : subtree_goals_) update_best(gv, clock);
      subtree_goals_.clear();
    }
    if (solved()) return finish(Status::solved);
    if (clock.cancelled()) return finish(Status::cancelled);
    return finish(Status::budget_exhausted);
  }

 private:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  static constexpr std::uint32_t no_goal = std::numeric_limits<std::uint32_t>::max();
  static constexpr std::uint8_t tag_sample = 0, tag_vertex = 1, tag_dead = 2;
  static constexpr double inf = std::numeric_limits<double>::infinity();

  struct Edge {
    double key, tie;  // f^ = g(v) + c^ + h^(x); tie-break g(v) + c^
    double c_hat;
    std::uint64_t seq;
    std::uint32_t v, x;
  };
  struct EdgeCmp {  // max-heap comparator -> min key on top
    bool operator()(const Edge& a, const Edge& b) const noexcept {
      if (a.key != b.key) return a.key > b.key;
      if (a.tie != b.tie) return a.tie > b.tie;
      return a.seq > b.seq;
    }
  };
  struct VEntry {
    double key;
    std::uint64_t seq;
    std::uint32_t v;
  };
  struct VertexCmp {
    bool operator()(const VEntry& a, const VEntry& b) const noexcept {
      if (a.key != b.key) return a.key > b.key;
      return a.seq > b.seq;
    }
  };

  [[nodiscard]] bool solved() const noexcept { return best_goal_ != none; }
  [[nodiscard]] static std::uint64_t edge_id(std::uint32_t a, std::uint32_t b) noexcept {
    return (std::uint64_t{a} << 32) | b;
  }
  [[nodiscard]] std::size_t live_count() const noexcept {
    std::size_t n = 0;
    for (auto t : tags_) n += t != tag_dead;
    return n;
  }

  void clear() {
    states_.clear();
    tags_.clear();
    g_.clear();
    ghat_.clear();
    hhat_.clear();
    parent_.clear();
    first_child_.clear();
    next_sib_.clear();
    prev_sib_.clear();
    goal_index_.clear();
    added_batch_.clear();
    goals_.clear();
    goal_src_.clear();
    qe_.clear();
    qv_.clear();
    failed_.clear();
    subtree_goals_.clear();
    trace_.clear();
    best_goal_ = none;
    c_best_ = inf;
    pruned_at_ = inf;
    batch_ = 0;
    seq_ = 0;
    k_ = 1;
    lower_bound_ = inf;
  }

  bool check_state(const State& q) {
    detail::PhaseTimer t(st_->check_ns, timed_);
    ++st_->state_checks;
    return checker_->is_valid(q);
  }
  bool check_motion(const State& a, const State& b) {
    detail::PhaseTimer t(st_->check_ns, timed_);
    ++st_->motion_checks;
    return checker_->is_motion_valid(a, b);
  }

  void draw_goal_samples(const Goal<State>& goal, PlannerStats& st) {
    if (!goal.can_sample()) return;
    const std::size_t want = goals_.empty() ? std::max<std::size_t>(settings_.goal_samples_per_batch, 1)
                                            : settings_.goal_samples_per_batch;
    for (std::size_t i = 0; i < want && goal_draws_ < goal.max_samples(); ++i) {
      ++goal_draws_;
      State g = space_->lower();
      if (goal.sample(rng_, g) && detail::admissible(*space_, g) && check_state(g)) {
        goals_.push_back(g);
        goal_src_.push_back(static_cast<std::uint32_t>(n_configurations_ + st.goal_samples));
        ++st.goal_samples;
      }
    }
  }

  double heuristic_to_goal(const State& q) const noexcept {
    double h = inf;
    for (const State& g : goals_) h = std::min(h, space_->distance(q, g));
    return h;
  }

  std::uint32_t add_state(const State& q, std::uint8_t tag) {
    const auto id = static_cast<std::uint32_t>(states_.size());
    states_.push_back(q);
    tags_.push_back(tag);
    g_.push_back(inf);
    ghat_.push_back(space_->distance(start_, q));
    hhat_.push_back(heuristic_to_goal(q));
    parent_.push_back(none);
    first_child_.push_back(none);
    next_sib_.push_back(none);
    prev_sib_.push_back(none);
    goal_index_.push_back(no_goal);
    added_batch_.push_back(batch_);
    return id;
  }
  void add_goal_state(std::size_t gi) {
    // h^ of existing states may shrink with a new goal
    for (std::size_t i = 0; i < states_.size(); ++i)
      hhat_[i] = std::min(hhat_[i], space_->distance(states_[i], goals_[gi]));
    const std::uint32_t id = add_state(goals_[gi], tag_sample);
    goal_index_[id] = static_cast<std::uint32_t>(gi);
    hhat_[id] = 0.0;
    lower_bound_ = std::min(lower_bound_, ghat_[id]);
    if (space_->distance(start_, goals_[gi]) == 0.0) {  // start is a goal
      tags_[id] = tag_vertex;
      attach(id, 0, 0.0);
      best_goal_ = id;
      c_best_ = 0.0;
    }
  }

  // --- tree bookkeeping (children as doubly linked sibling lists) ---
  void attach(std::uint32_t x, std::uint32_t p, double g) {
    parent_[x] = p;
    prev_sib_[x] = none;
    next_sib_[x] = first_child_[p];
    if (first_child_[p] != none) prev_sib_[first_child_[p]] = x;
    first_child_[p] = x;
    const double delta = g - g_[x];
    g_[x] = g;
    if (std::isfinite(delta)) propagate(x, delta);
  }
  void detach(std::uint32_t x) {
    const std::uint32_t p = parent_[x];
    if (p == none) return;
    if (prev_sib_[x] != none)
      next_sib_[prev_sib_[x]] = next_sib_[x];
    else
      first_child_[p] = next_sib_[x];
    if (next_sib_[x] != none) prev_sib_[next_sib_[x]] = prev_sib_[x];
    parent_[x] = prev_sib_[x] = next_sib_[x] = none;
  }
  // cost of x changed by delta (< 0): update its descendants and remember goals among them
  void propagate(std::uint32_t x, double delta) {
    stack_.clear();
    for (std::uint32_t c = first_child_[x]; c != none; c = next_sib_[c]) stack_.push_back(c);
    while (!stack_.empty()) {
      const std::uint32_t n = stack_.back();
      stack_.pop_back();
      g_[n] += delta;
      if (goal_index_[n] != no_goal) subtree_goals_.push_back(n);
      for (std::uint32_t c = first_child_[n]; c != none; c = next_sib_[c]) stack_.push_back(c);
    }
  }
  void update_best(std::uint32_t goal_vertex, BudgetClock& clock) {
    if (g_[goal_vertex] < c_best_) {
      c_best_ = g_[goal_vertex];
      best_goal_ = goal_vertex;
      trace_.push_back({clock.elapsed(), c_best_});
    }
  }

  // --- queues ---
  void push_vertex(std::uint32_t v) { push_vertex_with_g(v, g_[v]); }
  void push_vertex_with_g(std::uint32_t v, double g) {
    qv_.push_back({g + hhat_[v], seq_++, v});
    std::push_heap(qv_.begin(), qv_.end(), VertexCmp{});
  }
  void push_edge(std::uint32_t v, std::uint32_t x, double c_hat) {
    qe_.push_back({g_[v] + c_hat + hhat_[x], g_[v] + c_hat, c_hat, seq_++, v, x});
    std::push_heap(qe_.begin(), qe_.end(), EdgeCmp{});
  }
  void refresh_vertex_top() {
    while (!qv_.empty()) {
      VEntry top = qv_.front();
      const double k = g_[top.v] + hhat_[top.v];
      if (k == top.key) return;
      std::pop_heap(qv_.begin(), qv_.end(), VertexCmp{});
      qv_.back().key = k;
      std::push_heap(qv_.begin(), qv_.end(), VertexCmp{});
      if (qv_.front().v == top.v && qv_.front().key == k) return;
    }
  }
  void refresh_edge_top() {
    while (!qe_.empty()) {
      const Edge& top = qe_.front();
      const double k = g_[top.v] + top.c_hat + hhat_[top.x];
      if (k == top.key) return;
      std::pop_heap(qe_.begin(), qe_.end(), EdgeCmp{});
      qe_.back().key = k;
      qe_.back().tie = g_[qe_.back().v] + qe_.back().c_hat;
      std::push_heap(qe_.begin(), qe_.end(), EdgeCmp{});
    }
  }
  // Re-key every edge; true when some edge can still improve the solution.
  bool rekey_edges() {
    bool any = false;
    for (Edge& e : qe_) {
      e.key = g_[e.v] + e.c_hat + hhat_[e.x];
      e.tie = g_[e.v] + e.c_hat;
      any = any || e.key < c_best_;
    }
    std::make_heap(qe_.begin(), qe_.end(), EdgeCmp{});
    return any;
  }

  // ExpandVertex (Alg. 3 of the ICRA paper): edges to the k nearest samples, and -- for vertices added in
  // this batch (v not in V_old) -- rewiring edges to the k nearest vertices. One k-nearest query over all
  // live states (the implicit k-nearest RGG over X_samples u V) serves both.
  void expand(std::uint32_t v) {
    {
      detail::PhaseTimer t(st_->nearest_ns, timed_);
      nn_.k_nearest(nn_.point(nn_id(v)), k_ + 1, near_);
    }
    const bool new_vertex = added_batch_[v] == batch_;
    if (v == 0) {
      // the start also gets edges to every unconnected goal, so a free straight line is found in the
      // first batch whatever k is (an extra edge of the implicit graph; the queue order decides when)
      for (std::uint32_t x = 1; x < tags_.size(); ++x) {
        if (goal_index_[x] == no_goal || tags_[x] != tag_sample) continue;
        const double c_hat = space_->distance(states_[0], states_[x]);
        if (c_hat < c_best_) push_edge(0, x, c_hat);
      }
    }
    for (const Neighbor& nb : near_) {
      const std::uint32_t w = state_of_nn_[nb.id];
      if (w == v) continue;
      const double c_hat = std::sqrt(nb.sq_dist);
      if (tags_[w] == tag_sample) {
        if (ghat_[v] + c_hat + hhat_[w] < c_best_ && g_[v] + c_hat < g_[w]) push_edge(v, w, c_hat);
      } else if (new_vertex && tags_[w] == tag_vertex) {
        if (parent_[w] == v || parent_[v] == w) continue;
        if (ghat_[v] + c_hat + hhat_[w] < c_best_ && g_[v] + c_hat < g_[w]) push_edge(v, w, c_hat);
      }
    }
  }

  // --- sampling ---
  void sample_batch(BudgetClock& clock) {
    detail::PhaseTimer t(st_->sample_ns, timed_);
    State q = space_->lower();
    const bool informed = settings_.informed_sampling && solved();
    if (informed) setup_informed();
    for (std::size_t i = 0; i < settings_.samples_per_batch; ++i) {
      if ((i & 15) == 15 && clock.expired_now()) return;
      bool ok = false;
      if (!informed) {
        sampler_.sample(rng_, q);
        ok = true;
      } else {
        for (std::size_t a = 0; a < settings_.max_sample_attempts && !ok; ++a) ok = sample_informed(q);
      }
      if (!ok) continue;
      if (!check_state(q)) continue;  // samples are drawn from X_free
      add_state(q, tag_sample);
    }
  }
  void setup_informed() {
    use_phs_ = false;
    if (goals_.size() != 1 || !std::isfinite(c_best_)) return;
    const int n = dim_;
    Eigen::VectorXd xs(n), xg(n);
    space_->to_metric(start_, xs.data());
    space_->to_metric(goals_[0], xg.data());
    const double c_min = (xg - xs).norm();
    if (!(c_min > 0.0) || c_best_ <= c_min) return;
    centre_ = 0.5 * (xs + xg);
    const Eigen::VectorXd a1 = (xg - xs) / c_min;
    // rotation to the world frame (Gammell et al. 2014, eq. 8): C = U diag(1,...,1, det U det V) V^T of a1 e1^T
    Eigen::MatrixXd M = a1 * Eigen::RowVectorXd::Unit(n, 0);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
    d[n - 1] = svd.matrixU().determinant() * svd.matrixV().determinant();
    const double r1 = 0.5 * c_best_, ri = 0.5 * std::sqrt(c_best_ * c_best_ - c_min * c_min);
    Eigen::VectorXd L = Eigen::VectorXd::Constant(n, ri);
    L[0] = r1;
    CL_ = svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose() * L.asDiagonal();
    // hyperspheroid vs bounding-box volume (log): sample whichever region is smaller, reject the rest
    double log_phs = std::log(std::pow(std::numbers::pi, 0.5 * n)) - std::lgamma(0.5 * n + 1.0);
    for (int i = 0; i < n; ++i) log_phs += std::log(L[i]);
    double log_box = 0.0;
    for (int i = 0; i < n; ++i)
      log_box += std::log((space_->upper()[i] - space_->lower()[i]) * space_->sqrt_weights()[i] + 1e-300);
    use_phs_ = log_phs < log_box;
    ball_.resize(n);
    y_.resize(n);
  }
  bool sample_informed(State& q) {
    if (use_phs_) {
      // uniform in the unit n-ball: Gaussian direction, radius u^(1/n)
      double norm2 = 0.0;
      for (int i = 0; i < dim_; ++i) {
        ball_[i] = rng_.normal();
        norm2 += ball_[i] * ball_[i];
      }
      const double r = std::pow(rng_.uniform(), 1.0 / dim_) / std::sqrt(norm2);
      y_.noalias() = CL_ * (ball_ * r);
      y_ += centre_;
      space_->from_metric(y_.data(), q);
      if (!space_->satisfies_bounds(q)) return false;
    } else {
      sampler_.sample(rng_, q);
    }
    return space_->distance(start_, q) + heuristic_to_goal(q) < c_best_;
  }

  // --- neighbour structure over the live states, rebuilt at every batch ---
  std::uint32_t nn_id(std::uint32_t s) const noexcept { return nn_of_state_[s]; }
  void rebuild_nn() {
    detail::PhaseTimer t(st_->nearest_ns, timed_);
    nn_.reset(dim_);
    nn_.reserve(states_.size());
    state_of_nn_.clear();
    nn_of_state_.assign(states_.size(), none);
    for (std::uint32_t s = 0; s < states_.size(); ++s) {
      if (tags_[s] == tag_dead) continue;
      space_->to_metric(states_[s], metric_.data());
      nn_of_state_[s] = nn_.insert(metric_.data());
      state_of_nn_.push_back(s);
    }
  }

  // Prune (Alg. 2): drop samples with f^ >= c_best and vertices with f^ > c_best; vertices cut off from the
  // tree become samples again; then compact all arrays.
  void prune() {
    pruned_at_ = c_best_;
    const std::size_t n = states_.size();
    std::vector<std::uint8_t> keep(n, 0);  // 0 drop, 1 vertex, 2 sample
    // the best path always survives (f^ <= c_best up to rounding)
    std::vector<std::uint8_t> on_best(n, 0);
    for (std::uint32_t v = best_goal_; v != none; v = parent_[v]) on_best[v] = 1;
    const double limit = c_best_ * (1.0 + 1e-9);
    // vertices reachable from the root through kept vertices
    stack_.clear();
    stack_.push_back(0);
    while (!stack_.empty()) {
      const std::uint32_t v = stack_.back();
      stack_.pop_back();
      keep[v] = 1;
      for (std::uint32_t c = first_child_[v]; c != none; c = next_sib_[c])
        if (on_best[c] || ghat_[c] + hhat_[c] <= limit) stack_.push_back(c);
    }
    for (std::uint32_t s = 0; s < n; ++s) {
      if (keep[s] || tags_[s] == tag_dead) continue;
      if (ghat_[s] + hhat_[s] < c_best_ || s == best_goal_) keep[s] = 2;
    }
    std::vector<std::uint32_t> remap(n, none);
    std::uint32_t m = 0;
    for (std::uint32_t s = 0; s < n; ++s)
      if (keep[s]) remap[s] = m++;
    auto compact = [&](auto& vec) {
      for (std::uint32_t s = 0; s < n; ++s)
        if (keep[s]) vec[remap[s]] = vec[s];
      vec.resize(m);
    };
    std::vector<std::uint32_t> old_parent = parent_;
    compact(states_);
    compact(g_);
    compact(ghat_);
    compact(hhat_);
    compact(goal_index_);
    compact(added_batch_);
    compact(old_parent);
    tags_.assign(m, tag_sample);
    parent_.assign(m, none);
    first_child_.assign(m, none);
    next_sib_.assign(m, none);
    prev_sib_.assign(m, none);
    std::vector<std::uint8_t> kept_kind(m);
    for (std::uint32_t s = 0; s < n; ++s)
      if (keep[s]) kept_kind[remap[s]] = keep[s];
    for (std::uint32_t s = 0; s < m; ++s) {
      if (kept_kind[s] == 1) {
        tags_[s] = tag_vertex;
        if (s != 0) {
          const std::uint32_t p = remap[old_parent[s]];
          const double g = g_[s];
          g_[s] = inf;  // attach() sets it without propagation
          attach(s, p, g);
        }
      } else {
        g_[s] = inf;
      }
    }
    best_goal_ = remap[best_goal_];
    failed_.clear();
  }

  void extract_path(Result& res) const {
    res.path.clear();
    for (std::uint32_t n = best_goal_; n != none; n = parent_[n]) res.path.push_back(states_[n]);
    std::reverse(res.path.begin(), res.path.end());
    res.goal_index = goal_src_[goal_index_[best_goal_]];
    res.trace = trace_;
  }

  const Space* space_;
  Checker* checker_;
  Samp sampler_;
  BitStarSettings settings_;
  Rng rng_{0};
  PlannerStats* st_ = nullptr;
  bool timed_ = true;
  int dim_ = 0;
  State start_{};
  std::vector<State> goals_;
  std::vector<std::uint32_t> goal_src_;  // index of goals_[i] in configurations() (+ sampled goals after them)
  std::size_t goal_draws_ = 0, n_configurations_ = 0;
  // per-state arrays (index = state id)
  std::vector<State> states_;
  std::vector<std::uint8_t> tags_;
  std::vector<double> g_, ghat_, hhat_;
  std::vector<std::uint32_t> parent_, first_child_, next_sib_, prev_sib_, goal_index_, added_batch_;
  // neighbour structure (rebuilt per batch)
  NN nn_;
  std::vector<std::uint32_t> state_of_nn_, nn_of_state_;
  std::vector<Neighbor> near_;
  std::vector<double> metric_;
  // queues
  std::vector<Edge> qe_;
  std::vector<VEntry> qv_;
  std::unordered_set<std::uint64_t> failed_;
  std::vector<std::uint32_t> stack_, subtree_goals_;
  std::vector<CostSample> trace_;
  std::uint32_t best_goal_ = none;
  double c_best_ = inf, pruned_at_ = inf, lower_bound_ = inf;
  std::uint32_t batch_ = 0;
  std::uint64_t seq_ = 0;
  std::size_t k_ = 1;
  // informed sampling
  bool use_phs_ = false;
  Eigen::MatrixXd CL_;
  Eigen::VectorXd centre_, ball_, y_;
};

/// One-call BIT* with a uniform sampler and the kd-tree.
template <class Space, class Checker>
[[nodiscard]] PlannerResult<typename Space::State> bit_star(const Space& space, Checker& checker,
                                                            const Problem<typename Space::State>& problem,
                                                            const Budget& budget, std::uint64_t seed,
                                                            const BitStarSettings& settings = {}) {
  BitStar<Space, Checker> planner(space, checker, settings);
  return planner.solve(problem, budget, seed);
}

}  // namespace plankton::motion
