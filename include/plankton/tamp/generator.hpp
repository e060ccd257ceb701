// SPDX-License-Identifier: MIT
/// @file tamp/generator.hpp
/// Lazy, seeded generators of continuous action parameters (thesis 2.2): the `Generator` concept and the
/// combinators refinement uses to bind an abstract action's arguments (grasp -> IK solution -> motion).
///
/// A generator is pulled with `next()` and yields `std::nullopt` once exhausted. Generators are cheap to
/// create and deterministic for a given seed, so backtracking can re-create the same candidate stream.
#pragma once

#include <concepts>
#include <cstddef>
#include <numeric>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include <plankton/core/random.hpp>

namespace plankton::tamp {

/// A lazy source of candidates: `next()` returns the next one or `std::nullopt` when exhausted.
template <class G>
concept Generator = requires(G& g) {
  typename G::value_type;
  { g.next() } -> std::same_as<std::optional<typename G::value_type>>;
};

/// Visits a finite candidate list in a seeded random order (lazy Fisher-Yates: O(1) per draw).
template <class T>
class ShuffledGenerator {
 public:
  using value_type = T;  ///< candidate type
  /// Candidates `items`, order drawn from `seed`; `shuffle = false` keeps the given order.
  ShuffledGenerator(std::vector<T> items, std::uint64_t seed, bool shuffle = true)
      : items_(std::move(items)), rng_(seed), shuffle_(shuffle) {}
  /// Next candidate, or nullopt.
  std::optional<T> next() {
    if (pos_ >= items_.size()) return std::nullopt;
    if (shuffle_) {
      const std::size_t j = pos_ + static_cast<std::size_t>(rng_.below(items_.size() - pos_));
      std::swap(items_[pos_], items_[j]);
    }
    return items_[pos_++];
  }
  /// Number of candidates not drawn yet.
  [[nodiscard]] std::size_t remaining() const noexcept { return items_.size() - pos_; }

 private:
  std::vector<T> items_;
  Rng rng_;
  bool shuffle_;
  std::size_t pos_ = 0;
};

/// Yields the values of an inner generator that satisfy a predicate; counts the rejected ones.
template <Generator G, class Pred>
class FilterGenerator {
 public:
  using value_type = typename G::value_type;  ///< candidate type
  /// Wrap `inner`, keep values with `pred(value) == true`.
  FilterGenerator(G inner, Pred pred) : inner_(std::move(inner)), pred_(std::move(pred)) {}
  /// Next accepted candidate, or nullopt when the inner generator is exhausted.
  std::optional<value_type> next() {
    while (auto v = inner_.next()) {
      if (pred_(*v)) return v;
      ++rejected_;
    }
    return std::nullopt;
  }
  /// Candidates the predicate rejected so far.
  [[nodiscard]] std::size_t rejected() const noexcept { return rejected_; }

 private:
  G inner_;
  Pred pred_;
  std::size_t rejected_ = 0;
};

/// For each value of an outer generator, the values of the inner generator `make(outer_value)`, as pairs.
/// This is how a grasp generator composes with an IK generator: (grasp, configuration) candidates.
template <Generator Outer, class MakeInner>
class ChainGenerator {
 public:
  using inner_type = std::invoke_result_t<MakeInner&, const typename Outer::value_type&>;  ///< inner generator
  using value_type = std::pair<typename Outer::value_type, typename inner_type::value_type>;  ///< pair yielded
  /// Chain `outer` with `make`, which builds the inner generator for one outer value.
  ChainGenerator(Outer outer, MakeInner make) : outer_(std::move(outer)), make_(std::move(make)) {}
  /// Next (outer, inner) pair, or nullopt.
  std::optional<value_type> next() {
    for (;;) {
      if (!current_) {
        auto o = outer_.next();
        if (!o) return std::nullopt;
        current_outer_ = std::move(*o);
        current_.emplace(make_(*current_outer_));
      }
      if (auto i = current_->next()) return value_type{*current_outer_, std::move(*i)};
      current_.reset();
    }
  }

 private:
  Outer outer_;
  MakeInner make_;
  std::optional<typename Outer::value_type> current_outer_;
  std::optional<inner_type> current_;
};

/// Drain up to `limit` values of a generator into a vector.
template <Generator G>
[[nodiscard]] std::vector<typename G::value_type> take(G& g, std::size_t limit) {
  std::vector<typename G::value_type> out;
  while (out.size() < limit) {
    auto v = g.next();
    if (!v) break;
    out.push_back(std::move(*v));
  }
  return out;
}

}  // namespace plankton::tamp
