// SPDX-License-Identifier: MIT
/// @file symbolic/state.hpp
/// A propositional state as a compact bitset: bit i is true iff ground atom i holds.
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <plankton/core/assert.hpp>

namespace plankton::symbolic {

/// A set of ground atoms stored as a bitset of `size()` bits (64 atoms per word).
///
/// Value type: copyable, comparable, hashable. Bits beyond `size()` are always zero, so equality and
/// hashing can work word by word.
class State {
 public:
  using word_type = std::uint64_t;                       ///< storage word
  static constexpr std::size_t word_bits = 64;           ///< bits per word

  /// Empty state over zero atoms.
  State() = default;
  /// All-false state over `num_atoms` atoms.
  explicit State(std::size_t num_atoms) : bits_(num_atoms), words_(words_for(num_atoms), 0) {}

  /// Number of words needed for `n` bits.
  [[nodiscard]] static constexpr std::size_t words_for(std::size_t n) noexcept {
    return (n + word_bits - 1) / word_bits;
  }

  /// Number of atoms (bits).
  [[nodiscard]] std::size_t size() const noexcept { return bits_; }
  /// True iff atom `i` holds (i < size()).
  [[nodiscard]] bool test(std::size_t i) const noexcept {
    PLANKTON_ASSERT(i < bits_, "State::test: atom id out of range");
    return (words_[i / word_bits] >> (i % word_bits)) & 1U;
  }
  /// Make atom `i` true.
  void set(std::size_t i) noexcept {
    PLANKTON_ASSERT(i < bits_, "State::set: atom id out of range");
    words_[i / word_bits] |= word_type{1} << (i % word_bits);
  }
  /// Make atom `i` false.
  void reset(std::size_t i) noexcept {
    PLANKTON_ASSERT(i < bits_, "State::reset: atom id out of range");
    words_[i / word_bits] &= ~(word_type{1} << (i % word_bits));
  }
  /// Set atom `i` to `value`.
  void assign(std::size_t i, bool value) noexcept { value ? set(i) : reset(i); }
  /// Make every atom false (size unchanged).
  void clear() noexcept { std::fill(words_.begin(), words_.end(), 0); }
  /// Number of true atoms.
  [[nodiscard]] std::size_t popcount() const noexcept {
    std::size_t n = 0;
    for (word_type w : words_) n += static_cast<std::size_t>(std::popcount(w));
    return n;
  }
  /// The true atoms in increasing order.
  [[nodiscard]] std::vector<std::uint32_t> atoms() const {
    std::vector<std::uint32_t> out;
    out.reserve(popcount());
    for (std::size_t w = 0; w < words_.size(); ++w)
      for (word_type x = words_[w]; x != 0; x &= x - 1)
        out.push_back(static_cast<std::uint32_t>(w * word_bits + static_cast<std::size_t>(std::countr_zero(x))));
    return out;
  }
  /// Read-only view of the words (for packing into a state registry).
  [[nodiscard]] std::span<const word_type> words() const noexcept { return words_; }
  /// Mutable view of the words (callers must keep bits beyond size() zero).
  [[nodiscard]] std::span<word_type> words() noexcept { return words_; }
  /// Overwrite from packed words (`w.size() == words_for(size())`).
  void assign_words(std::span<const word_type> w) noexcept {
    PLANKTON_ASSERT(w.size() == words_.size(), "State::assign_words: size mismatch");
    std::copy(w.begin(), w.end(), words_.begin());
  }

  /// 64-bit hash of the bits (splitmix64 finaliser over the words).
  [[nodiscard]] std::uint64_t hash() const noexcept { return hash_words(words_); }
  /// Hash of a packed word range; equals `State::hash()` of the state holding these words.
  [[nodiscard]] static std::uint64_t hash_words(std::span<const word_type> w) noexcept {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ w.size();
    for (word_type x : w) {
      std::uint64_t z = h + x + 0x9e3779b97f4a7c15ULL;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      h = z ^ (z >> 31);
    }
    return h;
  }

  /// Same size and same atoms.
  friend bool operator==(const State& a, const State& b) noexcept {
    return a.bits_ == b.bits_ && a.words_ == b.words_;
  }

 private:
  std::size_t bits_ = 0;
  std::vector<word_type> words_;
};

/// Hash functor for unordered containers of states.
struct StateHash {
  /// `s.hash()` truncated to size_t.
  std::size_t operator()(const State& s) const noexcept { return static_cast<std::size_t>(s.hash()); }
};

}  // namespace plankton::symbolic

/// std::hash for State, so `std::unordered_set<State>` works.
template <>
struct std::hash<plankton::symbolic::State> {
  /// Delegates to `State::hash()`.
  std::size_t operator()(const plankton::symbolic::State& s) const noexcept {
    return static_cast<std::size_t>(s.hash());
  }
};
