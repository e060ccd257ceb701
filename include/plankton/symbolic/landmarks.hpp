// SPDX-License-Identifier: MIT
/// @file symbolic/landmarks.hpp
/// Fact landmarks with orderings, generated in the style of LAMA (Richter & Westphal 2010, "The LAMA Planner:
/// Guiding Cost-Based Anytime Planning with Landmarks", JAIR 39, sec. 3; the RHW method of Richter, Helmert &
/// Westphal 2008, "Landmarks Revisited", AAAI).
///
/// A landmark is a fact (or a disjunction of facts) that is true at some point of every plan. Generation works
/// backwards from the goal facts on the delete relaxation of a task (usually the SAS+ fact task, `sas.hpp`):
/// 1. for a landmark L not true initially, the *possible first achievers* are the relaxed operators adding L whose
///    preconditions are reachable in the relaxation *without* any operator adding L (a relaxed exploration per
///    landmark); if there are none, the task is unsolvable;
/// 2. the preconditions shared by all possible first achievers are landmarks, ordered greedy-necessarily
///    before L (`p ->gn L`: p is true right before L first becomes true);
/// 3. for a predicate used by a precondition of every possible first achiever, the disjunction of those
///    preconditions (at most 4 facts, none true initially) is a disjunctive landmark ordered before L;
/// 4. *reasonable orderings* (Hoffmann, Porteous & Sebastia 2004, JAIR 22; as approximated in LAMA): a goal
///    landmark B comes after every landmark A that *interferes* with it, and B comes after A when B must stay
///    true until a landmark C (`B ->gn C`) that A is naturally ordered before. A interferes with B when they are
///    mutex, when every achiever of A deletes B or adds a fact mutex with B, or when a landmark greedy-necessarily
///    ordered before A is mutex with B;
/// 5. cycles are broken by removing their weakest ordering (reasonable before natural before greedy-necessary).
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <vector>

#include <plankton/symbolic/heuristic.hpp>
#include <plankton/symbolic/mutex.hpp>
#include <plankton/symbolic/race.hpp>
#include <plankton/symbolic/task.hpp>

namespace plankton::symbolic {

/// How one landmark is ordered before another (stronger kinds have larger values).
enum class OrderingKind : std::uint8_t {
  reasonable,        ///< better achieved before (Hoffmann et al. 2004)
  natural,           ///< true before, in every plan
  greedy_necessary,  ///< true right before the other first becomes true
};

/// A fact landmark: one fact, or a disjunction (reached when any of its facts holds).
struct Landmark {
  std::vector<AtomId> facts;               ///< sorted; one fact = simple landmark
  bool goal = false;                       ///< a goal fact (must hold at the end)
  bool initially_true = false;             ///< holds in the initial state
  std::vector<ActionId> achievers;         ///< actions that can add one of its facts
  double min_cost = 0;                     ///< cheapest achiever cost (0 without achievers)
  /// True for a disjunctive landmark.
  [[nodiscard]] bool disjunctive() const noexcept { return facts.size() > 1; }
  /// True iff one of its facts holds in `s`.
  [[nodiscard]] bool holds(const State& s) const noexcept {
    return std::any_of(facts.begin(), facts.end(), [&](AtomId f) { return s.test(f); });
  }
};

/// An ordering edge `from -> to`.
struct LandmarkEdge {
  std::uint32_t node = 0;                      ///< the other landmark
  OrderingKind kind = OrderingKind::natural;   ///< its kind
};

/// Options of the landmark generator.
struct LandmarkOptions {
  bool disjunctive = true;          ///< generate disjunctive landmarks (step 3)
  bool reasonable_orders = true;    ///< approximate reasonable orderings (step 4)
  std::size_t max_disjunction = 4;  ///< facts per disjunctive landmark
  std::size_t max_landmarks = 100000;  ///< stop backchaining beyond this many
};

/// The landmark graph of a task (immutable after generation; shareable).
struct LandmarkGraph {
  std::vector<Landmark> landmarks;                       ///< the landmarks (simple ones first per discovery)
  std::vector<std::vector<LandmarkEdge>> parents;        ///< per landmark: orderings into it
  std::vector<std::vector<LandmarkEdge>> children;       ///< per landmark: orderings out of it
  bool unsolvable = false;                               ///< a landmark has no possible first achiever
  std::size_t orderings() const noexcept {               ///< number of ordering edges
    std::size_t n = 0;
    for (const auto& c : children) n += c.size();
    return n;
  }
  /// Ordering of kind `k` from `a` to `b` (keeps the strongest when one exists already; ignores loops).
  void add_edge(std::uint32_t a, std::uint32_t b, OrderingKind k) {
    if (a == b) return;
    for (auto& e : children[a])
      if (e.node == b) {
        if (k > e.kind) {
          e.kind = k;
          for (auto& p : parents[b])
            if (p.node == a) p.kind = k;
        }
        return;
      }
    children[a].push_back({b, k});
    parents[b].push_back({a, k});
  }
  /// Remove the edge `a -> b`.
  void remove_edge(std::uint32_t a, std::uint32_t b) {
    std::erase_if(children[a], [&](const LandmarkEdge& e) { return e.node == b; });
    std::erase_if(parents[b], [&](const LandmarkEdge& e) { return e.node == a; });
  }
};

namespace detail {

/// Landmark generation state: the relaxed task, the fact -> landmark index and the queue.
class RhwGenerator {
 public:
  RhwGenerator(const Task& t, const LandmarkOptions& o) : t_(t), o_(o), rt_(t), mutex_(t) {
    lm_of_fact_.assign(t.num_atoms(), none);
    reached_.assign(t.num_atoms(), 0);
    op_unsat_.assign(rt_.num_ops(), 0);
  }

  LandmarkGraph run() {
    for (AtomId g : t_.goal.pos) {
      const std::uint32_t l = simple(g);
      g_.landmarks[l].goal = true;
    }
    while (!queue_.empty() && g_.landmarks.size() < o_.max_landmarks) {
      const std::uint32_t l = queue_.front();
      queue_.pop_front();
      backchain(l);
    }
    finish();
    return std::move(g_);
  }

 private:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  const Task& t_;
  LandmarkOptions o_;
  RelaxedTask rt_;
  MutexTable mutex_;
  LandmarkGraph g_;
  std::vector<std::uint32_t> lm_of_fact_;  // fact -> simple landmark, or none
  std::vector<std::vector<std::uint32_t>> disj_of_fact_;
  std::deque<std::uint32_t> queue_;
  std::vector<char> reached_;
  std::vector<std::uint32_t> op_unsat_, stack_;

  std::uint32_t add_landmark(std::vector<AtomId> facts) {
    const auto id = std::uint32_t(g_.landmarks.size());
    Landmark l;
    l.facts = std::move(facts);
    l.initially_true = l.holds(t_.init);
    g_.landmarks.push_back(std::move(l));
    g_.parents.emplace_back();
    g_.children.emplace_back();
    if (!g_.landmarks.back().initially_true) queue_.push_back(id);
    return id;
  }
  /// The simple landmark of fact `f` (created if new).
  std::uint32_t simple(AtomId f) {
    if (lm_of_fact_[f] == none) lm_of_fact_[f] = add_landmark({f});
    return lm_of_fact_[f];
  }

  /// Facts reachable in the relaxation without the operators adding any fact of `facts` (into `reached_`).
  void restricted_reachability(const std::vector<AtomId>& facts) {
    detail::charge_lane_work();  // one unit of a racing lane's work; stops a lane that has lost (`race.hpp`)
    std::fill(reached_.begin(), reached_.end(), 0);
    std::vector<char> banned(rt_.num_ops(), 0);
    for (AtomId f : facts)
      for (auto o : rt_.achievers(f)) banned[o] = 1;
    stack_.clear();
    for (std::size_t o = 0; o < rt_.num_ops(); ++o) op_unsat_[o] = std::uint32_t(rt_.pre(o).size());
    auto fire = [&](std::uint32_t o) {
      if (banned[o]) return;
      for (AtomId q : rt_.add(o))
        if (!reached_[q]) reached_[q] = 1, stack_.push_back(q);
    };
    for (AtomId p : t_.init.atoms())
      if (!reached_[p]) reached_[p] = 1, stack_.push_back(p);
    for (auto o : rt_.no_pre()) fire(o);
    while (!stack_.empty()) {
      const AtomId p = stack_.back();
      stack_.pop_back();
      for (auto o : rt_.pre_of(p))
        if (--op_unsat_[o] == 0) fire(o);
    }
  }

  /// Steps 1-3 for landmark `l`.
  void backchain(std::uint32_t l) {
    const std::vector<AtomId> facts = g_.landmarks[l].facts;
    restricted_reachability(facts);
    std::vector<std::uint32_t> first;  // possible first achievers (relaxed operators)
    for (AtomId f : facts)
      for (auto o : rt_.achievers(f)) {
        const auto pre = rt_.pre(o);
        if (std::all_of(pre.begin(), pre.end(), [&](AtomId p) { return reached_[p] != 0; })) first.push_back(o);
      }
    std::sort(first.begin(), first.end());
    first.erase(std::unique(first.begin(), first.end()), first.end());
    if (first.empty()) {
      g_.unsolvable = true;
      return;
    }
    std::vector<AtomId> shared(rt_.pre(first[0]).begin(), rt_.pre(first[0]).end());
    for (std::size_t i = 1; i < first.size() && !shared.empty(); ++i) {
      std::vector<AtomId> both;
      const auto pre = rt_.pre(first[i]);
      std::set_intersection(shared.begin(), shared.end(), pre.begin(), pre.end(), std::back_inserter(both));
      shared = std::move(both);
    }
    for (AtomId p : shared) {
      if (std::find(facts.begin(), facts.end(), p) != facts.end()) continue;
      g_.add_edge(simple(p), l, OrderingKind::greedy_necessary);
    }
    if (o_.disjunctive) disjunctive(l, first, shared);
  }

  /// Step 3: per predicate, the disjunction of the first achievers' preconditions of that predicate.
  void disjunctive(std::uint32_t l, const std::vector<std::uint32_t>& first, const std::vector<AtomId>& shared) {
    std::map<std::string, std::vector<AtomId>> by_pred;  // predicate -> union of preconditions
    std::map<std::string, std::size_t> count;            // predicate -> achievers using it
    for (auto o : first) {
      std::map<std::string, bool> seen;
      for (AtomId p : rt_.pre(o)) {
        if (std::binary_search(shared.begin(), shared.end(), p)) continue;
        const std::string& pr = t_.atoms[p].predicate;
        by_pred[pr].push_back(p);
        if (!seen[pr]) seen[pr] = true, ++count[pr];
      }
    }
    for (auto& [pr, fs] : by_pred) {
      if (count[pr] != first.size()) continue;
      std::sort(fs.begin(), fs.end());
      fs.erase(std::unique(fs.begin(), fs.end()), fs.end());
      if (fs.size() < 2 || fs.size() > o_.max_disjunction) continue;
      const bool clash = std::any_of(fs.begin(), fs.end(), [&](AtomId f) {
        return t_.init.test(f) || lm_of_fact_[f] != none;
      });
      if (clash) continue;
      std::uint32_t d = none;
      if (disj_of_fact_.empty()) disj_of_fact_.resize(t_.num_atoms());
      for (auto cand : disj_of_fact_[fs[0]])
        if (g_.landmarks[cand].facts == fs) d = cand;
      if (d == none) {
        bool overlap = false;  // facts of another disjunctive landmark: skip (keep landmarks disjoint)
        for (AtomId f : fs) overlap = overlap || !disj_of_fact_[f].empty();
        if (overlap) continue;
        d = add_landmark(fs);
        for (AtomId f : fs) disj_of_fact_[f].push_back(d);
      }
      g_.add_edge(d, l, OrderingKind::greedy_necessary);
    }
  }

  void finish();
  bool interferes(std::uint32_t a, std::uint32_t b) const;
  void reasonable_orders();
  void break_cycles();
};

/// Does achieving landmark `a` interfere with landmark `b` (both simple)?
inline bool RhwGenerator::interferes(std::uint32_t a, std::uint32_t b) const {
  const AtomId fa = g_.landmarks[a].facts[0], fb = g_.landmarks[b].facts[0];
  if (mutex_.mutex(fa, fb)) return true;
  // every achiever of a deletes b, or adds a fact mutex with b
  const auto achievers = rt_.achievers(fa);
  if (!achievers.empty()) {
    bool all = true;
    for (auto o : achievers) {
      const Action& act = t_.actions[rt_.action(o)];
      bool hits = std::binary_search(act.del.begin(), act.del.end(), fb);
      for (AtomId e : rt_.add(o)) hits = hits || mutex_.mutex(e, fb);
      if (!hits) {
        all = false;
        break;
      }
    }
    if (all) return true;
  }
  for (const auto& p : g_.parents[a])  // a landmark greedy-necessarily before a is mutex with b
    if (p.kind == OrderingKind::greedy_necessary && !g_.landmarks[p.node].disjunctive() &&
        mutex_.mutex(g_.landmarks[p.node].facts[0], fb))
      return true;
  return false;
}

/// Step 4 (Richter & Westphal 2010, sec. 3.2; Fast Downward's approximation of reasonable orders).
inline void RhwGenerator::reasonable_orders() {
  const auto n = std::uint32_t(g_.landmarks.size());
  for (std::uint32_t b = 0; b < n; ++b) {
    const Landmark& lb = g_.landmarks[b];
    if (lb.disjunctive()) continue;
    if (lb.goal) {
      for (std::uint32_t a = 0; a < n; ++a)
        if (a != b && !g_.landmarks[a].disjunctive() && interferes(a, b)) g_.add_edge(a, b, OrderingKind::reasonable);
      continue;
    }
    std::vector<std::uint32_t> candidates;  // landmarks naturally before a landmark that b is greedy-necessary for
    for (const auto& c : g_.children[b]) {
      if (c.kind != OrderingKind::greedy_necessary) continue;
      for (const auto& p : g_.parents[c.node])
        if (p.node != b && p.kind >= OrderingKind::natural && !g_.landmarks[p.node].disjunctive())
          candidates.push_back(p.node);
    }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    for (auto a : candidates)
      if (interferes(a, b)) g_.add_edge(a, b, OrderingKind::reasonable);
  }
}

/// Step 5: remove the weakest edge of each cycle until the graph is acyclic (iterative DFS).
inline void RhwGenerator::break_cycles() {
  const auto n = std::uint32_t(g_.landmarks.size());
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<std::uint8_t> colour(n, 0);  // 0 new, 1 on stack, 2 done
    std::vector<std::uint32_t> path;
    std::vector<std::size_t> next;
    for (std::uint32_t root = 0; root < n && !changed; ++root) {
      if (colour[root]) continue;
      path = {root};
      next = {0};
      colour[root] = 1;
      while (!path.empty() && !changed) {
        const std::uint32_t u = path.back();
        if (next.back() == g_.children[u].size()) {
          colour[u] = 2;
          path.pop_back();
          next.pop_back();
          continue;
        }
        const std::uint32_t v = g_.children[u][next.back()++].node;
        if (colour[v] == 0) {
          colour[v] = 1;
          path.push_back(v);
          next.push_back(0);
        } else if (colour[v] == 1) {  // cycle v -> ... -> u -> v: drop its weakest edge (the last one found on ties)
          std::size_t start = std::size_t(std::find(path.begin(), path.end(), v) - path.begin());
          std::uint32_t wa = u, wb = v;
          OrderingKind wk = OrderingKind::greedy_necessary;
          for (std::size_t i = start; i < path.size(); ++i) {
            const std::uint32_t a = path[i], b = i + 1 < path.size() ? path[i + 1] : v;
            for (const auto& e : g_.children[a])
              if (e.node == b && e.kind <= wk) wa = a, wb = b, wk = e.kind;
          }
          g_.remove_edge(wa, wb);
          changed = true;
        }
      }
    }
  }
}

inline void RhwGenerator::finish() {
  if (o_.reasonable_orders && !g_.unsolvable) reasonable_orders();
  break_cycles();
  for (auto& l : g_.landmarks) {
    std::vector<ActionId> ach;
    for (AtomId f : l.facts)
      for (auto o : rt_.achievers(f)) ach.push_back(rt_.action(o));
    std::sort(ach.begin(), ach.end());
    ach.erase(std::unique(ach.begin(), ach.end()), ach.end());
    l.min_cost = ach.empty() ? 0.0 : infinite_h;
    for (ActionId a : ach) l.min_cost = std::min(l.min_cost, t_.actions[a].cost);
    l.achievers = std::move(ach);
  }
}

}  // namespace detail

/// Generate the RHW landmark graph of a finalized task (see the file comment).
[[nodiscard]] inline LandmarkGraph rhw_landmarks(const Task& task, const LandmarkOptions& options = {}) {
  detail::RhwGenerator gen(task, options);
  return gen.run();
}

}  // namespace plankton::symbolic
