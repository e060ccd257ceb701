// SPDX-License-Identifier: MIT
/// @file symbolic/state_registry.hpp
/// Per-search store of packed states with duplicate detection (open addressing on `State::hash`).
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <plankton/symbolic/state.hpp>

namespace plankton::symbolic {

/// Dense id of a state inside one `StateRegistry`.
using StateId = std::uint32_t;

/// Interns states: each distinct state gets the next dense id; states are stored as packed words.
class StateRegistry {
 public:
  /// Registry for states over `num_atoms` atoms.
  explicit StateRegistry(std::size_t num_atoms)
      : atoms_(num_atoms), words_(State::words_for(num_atoms)), table_(1024, empty) {}

  /// Id of `s`, inserting it if new; `.second` is true iff it was new.
  std::pair<StateId, bool> insert(const State& s) {
    if ((size_ + 1) * 2 > table_.size()) grow();
    const auto w = s.words();
    const std::uint64_t h = State::hash_words(w);
    std::size_t i = static_cast<std::size_t>(h) & (table_.size() - 1);
    while (table_[i] != empty) {
      if (equal(table_[i], w)) return {table_[i], false};
      i = (i + 1) & (table_.size() - 1);
    }
    const auto id = static_cast<StateId>(size_++);
    pool_.insert(pool_.end(), w.begin(), w.end());
    table_[i] = id;
    return {id, true};
  }
  /// Copy state `id` into `out` (resized as needed).
  void get(StateId id, State& out) const {
    if (out.size() != atoms_) out = State(atoms_);
    out.assign_words(words(id));
  }
  /// State `id` as a new object.
  [[nodiscard]] State get(StateId id) const {
    State s(atoms_);
    s.assign_words(words(id));
    return s;
  }
  /// Number of registered states.
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  /// Approximate memory use in bytes.
  [[nodiscard]] std::size_t bytes() const noexcept { return pool_.capacity() * 8 + table_.capacity() * 4; }

 private:
  static constexpr StateId empty = 0xffffffffU;
  [[nodiscard]] std::span<const State::word_type> words(StateId id) const noexcept {
    return {pool_.data() + static_cast<std::size_t>(id) * words_, words_};
  }
  [[nodiscard]] bool equal(StateId id, std::span<const State::word_type> w) const noexcept {
    const auto* p = pool_.data() + static_cast<std::size_t>(id) * words_;
    for (std::size_t k = 0; k < words_; ++k)
      if (p[k] != w[k]) return false;
    return true;
  }
  void grow() {
    std::vector<StateId> t(table_.size() * 2, empty);
    for (StateId id = 0; id < size_; ++id) {
      std::size_t i = static_cast<std::size_t>(State::hash_words(words(id))) & (t.size() - 1);
      while (t[i] != empty) i = (i + 1) & (t.size() - 1);
      t[i] = id;
    }
    table_ = std::move(t);
  }

  std::size_t atoms_, words_;
  std::size_t size_ = 0;
  std::vector<State::word_type> pool_;
  std::vector<StateId> table_;
};

}  // namespace plankton::symbolic
