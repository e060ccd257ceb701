// SPDX-License-Identifier: MIT
/// @file symbolic/successor_generator.hpp
/// Precondition decision tree: finds the applicable actions of a state without scanning every action.
///
/// The tree follows the successor generator of Fast Downward (Helmert 2006, "The Fast Downward Planning
/// System", JAIR 26, sec. 5.3) specialised to binary variables: every node tests one atom and has a
/// "true" child (actions that need the atom), a "false" child (actions that need its negation) and a
/// "don't care" successor (actions whose next literal is on a later atom). Actions whose literals are all
/// consumed on the path are stored at the node. A query visits only the branches consistent with the
/// state, so its cost is proportional to the tree nodes on consistent paths plus the number of results.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <plankton/symbolic/state.hpp>

namespace plankton::symbolic {

/// Immutable precondition decision tree over literals (atom, polarity).
class SuccessorGenerator {
 public:
  /// A literal: `atom << 1 | negated`.
  using Literal = std::uint32_t;

  /// Empty generator (no actions).
  SuccessorGenerator() = default;

  /// Build from each action's precondition literals (any order; duplicates allowed).
  /// Actions whose precondition is contradictory (p and not p) are left out: they are never applicable.
  explicit SuccessorGenerator(std::vector<std::vector<Literal>> preconditions) {
    const auto n = static_cast<std::uint32_t>(preconditions.size());
    lits_ = std::move(preconditions);
    cursor_.assign(n, 0);
    std::vector<std::uint32_t> all;
    all.reserve(n);
    for (std::uint32_t a = 0; a < n; ++a) {
      auto& l = lits_[a];
      std::sort(l.begin(), l.end());
      l.erase(std::unique(l.begin(), l.end()), l.end());
      bool contradictory = false;
      for (std::size_t i = 1; i < l.size(); ++i)
        if ((l[i] >> 1) == (l[i - 1] >> 1)) contradictory = true;
      if (!contradictory) all.push_back(a);
    }
    root_ = build(std::move(all));
    lits_.clear();
    lits_.shrink_to_fit();
    cursor_.clear();
    cursor_.shrink_to_fit();
  }

  /// Append the ids of the actions applicable in `s` to `out` (order is deterministic).
  void applicable(const State& s, std::vector<std::uint32_t>& out) const noexcept { visit(root_, s, out); }

  /// Number of tree nodes (for statistics).
  [[nodiscard]] std::size_t num_nodes() const noexcept { return nodes_.size(); }

 private:
  static constexpr std::uint32_t no_atom = std::numeric_limits<std::uint32_t>::max();
  struct Node {
    std::uint32_t atom = no_atom;        // tested atom (no_atom: leaf)
    std::uint32_t imm_begin = 0;         // actions stored at this node: imm_[imm_begin, imm_end)
    std::uint32_t imm_end = 0;
    std::int32_t on_true = -1;           // child if atom holds
    std::int32_t on_false = -1;          // child if atom does not hold
    std::int32_t next = -1;              // don't-care successor (tests a later atom)
  };

  void visit(std::int32_t node, const State& s, std::vector<std::uint32_t>& out) const noexcept {
    while (node >= 0) {
      const Node& n = nodes_[static_cast<std::size_t>(node)];
      for (std::uint32_t i = n.imm_begin; i < n.imm_end; ++i) out.push_back(imm_[i]);
      if (n.atom != no_atom) {
        const std::int32_t child = s.test(n.atom) ? n.on_true : n.on_false;
        if (child >= 0) visit(child, s, out);  // recursion depth <= longest precondition
      }
      node = n.next;
    }
  }

  // Build the chain of nodes for `acts` at their current cursors; returns its first node (-1 if empty).
  std::int32_t build(std::vector<std::uint32_t> acts) {
    if (acts.empty()) return -1;
    std::vector<std::uint32_t> immediate, rest;
    for (std::uint32_t a : acts) (cursor_[a] == lits_[a].size() ? immediate : rest).push_back(a);
    std::stable_sort(rest.begin(), rest.end(),
                     [&](std::uint32_t x, std::uint32_t y) { return current(x) >> 1 < current(y) >> 1; });
    // one chain node per distinct tested atom; the first also holds the immediate actions
    std::vector<std::pair<std::size_t, std::size_t>> groups;
    for (std::size_t i = 0; i < rest.size();) {
      std::size_t j = i;
      while (j < rest.size() && current(rest[j]) >> 1 == current(rest[i]) >> 1) ++j;
      groups.emplace_back(i, j);
      i = j;
    }
    const std::size_t count = std::max<std::size_t>(groups.size(), 1);
    const auto first = static_cast<std::int32_t>(nodes_.size());
    nodes_.resize(nodes_.size() + count);
    auto& head = nodes_[static_cast<std::size_t>(first)];
    head.imm_begin = static_cast<std::uint32_t>(imm_.size());
    imm_.insert(imm_.end(), immediate.begin(), immediate.end());
    head.imm_end = static_cast<std::uint32_t>(imm_.size());
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const auto idx = static_cast<std::size_t>(first) + g;
      std::vector<std::uint32_t> pos, neg;
      for (std::size_t i = groups[g].first; i < groups[g].second; ++i) {
        const std::uint32_t a = rest[i];
        ((current(a) & 1U) ? neg : pos).push_back(a);
        ++cursor_[a];
      }
      nodes_[idx].atom = current_atom_of_group(rest[groups[g].first]);
      if (g + 1 < groups.size()) nodes_[idx].next = static_cast<std::int32_t>(idx + 1);
      const std::int32_t t = build(std::move(pos));
      const std::int32_t f = build(std::move(neg));
      nodes_[idx].on_true = t;
      nodes_[idx].on_false = f;
    }
    return first;
  }
  [[nodiscard]] Literal current(std::uint32_t a) const { return lits_[a][cursor_[a]]; }
  // atom tested by a group (its members' cursors were just advanced past it)
  [[nodiscard]] std::uint32_t current_atom_of_group(std::uint32_t a) const { return lits_[a][cursor_[a] - 1] >> 1; }

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> imm_;
  std::int32_t root_ = -1;
  std::vector<std::vector<Literal>> lits_;  // construction only
  std::vector<std::uint32_t> cursor_;       // construction only
};

}  // namespace plankton::symbolic
