// SPDX-License-Identifier: MIT
/// @file motion/nearest.hpp
/// Nearest-neighbour structures over points in metric coordinates (Euclidean distance): an incremental
/// bucket kd-tree (Bentley 1975; Friedman, Bentley & Finkel 1977 search with incremental distance
/// bounds, Arya & Mount 1993) and a brute-force reference. Both support incremental insertion and an
/// optional tag filter (planners keep several point classes in one structure, e.g. BIT* samples/vertices).
///
/// Points are identified by their insertion index 0, 1, 2, ...; coordinates are stored contiguously.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace plankton::motion {

/// A neighbour found by a query: point id and squared distance.
struct Neighbor {
  std::uint32_t id = 0;   ///< insertion index of the point
  double sq_dist = 0.0;   ///< squared Euclidean distance to the query
};

/// Accept only points whose tag equals `want` (no filtering when `tags` is null).
struct NeighborFilter {
  const std::uint8_t* tags = nullptr;  ///< one tag per point id (owned by the caller)
  std::uint8_t want = 0;               ///< tag value to accept
  /// True when point `i` passes.
  [[nodiscard]] bool accepts(std::uint32_t i) const noexcept { return tags == nullptr || tags[i] == want; }
};

/// What planners need from a nearest-neighbour structure.
template <class T>
concept NearestNeighbors = requires(T& t, const T& ct, const double* p, std::vector<Neighbor>& out,
                                    NeighborFilter f) {
  { t.reset(1) };
  { t.reserve(std::size_t{1}) };
  { t.insert(p) } -> std::convertible_to<std::uint32_t>;
  { ct.nearest(p, f) } -> std::same_as<Neighbor>;
  { ct.k_nearest(p, std::size_t{1}, out, f) };
  { ct.within(p, 1.0, out, f) };
  { ct.size() } -> std::convertible_to<std::size_t>;
  { ct.point(std::uint32_t{0}) } -> std::convertible_to<const double*>;
};

namespace detail {
/// Squared Euclidean distance with early exit once `bound` is exceeded (checked every 4 coordinates);
/// `D` > 0 fixes the dimension at compile time. The summation order is the same for every `D`, so all
/// structures return bit-identical distances.
template <int D>
[[nodiscard]] inline double sq_dist(const double* a, const double* b, int dim, double bound) noexcept {
  const int n = D > 0 ? D : dim;
  double s = 0.0;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    const double d0 = a[i] - b[i], d1 = a[i + 1] - b[i + 1], d2 = a[i + 2] - b[i + 2], d3 = a[i + 3] - b[i + 3];
    s += d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3;
    if (s > bound) return s;
  }
  for (; i < n; ++i) {
    const double d = a[i] - b[i];
    s += d * d;
  }
  return s;
}

/// Keep `out` as the k best neighbours sorted by distance (insertion into a short sorted array).
inline void push_k(std::vector<Neighbor>& out, std::size_t k, Neighbor n) noexcept {
  if (out.size() < k) {
    out.push_back(n);  // capacity reserved by the caller's query
  } else if (n.sq_dist < out.back().sq_dist) {
    out.back() = n;
  } else {
    return;
  }
  for (std::size_t i = out.size() - 1; i > 0 && out[i].sq_dist < out[i - 1].sq_dist; --i) std::swap(out[i], out[i - 1]);
}
}  // namespace detail

/// Brute-force nearest neighbours (reference and small sets). `D` = compile-time dimension or Eigen::Dynamic.
template <int D = Eigen::Dynamic>
class LinearNeighbors {
 public:
  /// Clear and set the dimension.
  void reset(int dim) noexcept {
    dim_ = D > 0 ? D : dim;
    pts_.clear();
  }
  /// Reserve room for `n` points.
  void reserve(std::size_t n) { pts_.reserve(n * static_cast<std::size_t>(dim_)); }
  /// Add a point (copied); returns its id.
  std::uint32_t insert(const double* p) {
    const auto id = static_cast<std::uint32_t>(size());
    pts_.insert(pts_.end(), p, p + dim_);
    return id;
  }
  /// Number of points.
  [[nodiscard]] std::size_t size() const noexcept { return dim_ > 0 ? pts_.size() / static_cast<std::size_t>(dim_) : 0; }
  /// Coordinates of point `i`.
  [[nodiscard]] const double* point(std::uint32_t i) const noexcept { return pts_.data() + std::size_t{i} * dim_; }
  /// The nearest accepted point (id = UINT32_MAX and infinite distance when none).
  [[nodiscard]] Neighbor nearest(const double* q, NeighborFilter f = {}) const noexcept {
    Neighbor best{std::numeric_limits<std::uint32_t>::max(), std::numeric_limits<double>::infinity()};
    const auto n = static_cast<std::uint32_t>(size());
    for (std::uint32_t i = 0; i < n; ++i) {
      if (!f.accepts(i)) continue;
      const double d = detail::sq_dist<D>(point(i), q, dim_, best.sq_dist);
      if (d < best.sq_dist) best = {i, d};
    }
    return best;
  }
  /// The `k` nearest accepted points, sorted by distance.
  void k_nearest(const double* q, std::size_t k, std::vector<Neighbor>& out, NeighborFilter f = {}) const {
    out.clear();
    out.reserve(k);
    if (k == 0) return;
    const auto n = static_cast<std::uint32_t>(size());
    for (std::uint32_t i = 0; i < n; ++i) {
      if (!f.accepts(i)) continue;
      const double bound = out.size() < k ? std::numeric_limits<double>::infinity() : out.back().sq_dist;
      const double d = detail::sq_dist<D>(point(i), q, dim_, bound);
      detail::push_k(out, k, {i, d});
    }
  }
  /// All accepted points with distance <= r (unsorted).
  void within(const double* q, double r, std::vector<Neighbor>& out, NeighborFilter f = {}) const {
    out.clear();
    const double r2 = r * r;
    const auto n = static_cast<std::uint32_t>(size());
    for (std::uint32_t i = 0; i < n; ++i) {
      if (!f.accepts(i)) continue;
      const double d = detail::sq_dist<D>(point(i), q, dim_, r2);
      if (d <= r2) out.push_back({i, d});
    }
  }

 private:
  int dim_ = D > 0 ? D : 0;
  std::vector<double> pts_;
};

/// Incremental bucket kd-tree: leaves hold up to `bucket` points (linked through the point arrays, so
/// insertion allocates only amortised array growth); a full leaf splits at the mean of its widest
/// coordinate. Queries descend to the nearer child first and prune the far child with the incremental
/// squared distance to its cell (Arya & Mount 1993), so results equal brute force exactly.
template <int D = Eigen::Dynamic>
class KdTreeNeighbors {
 public:
  /// Points per leaf before it splits.
  static constexpr std::uint32_t bucket = 12;
  /// nearest() scans linearly while the structure holds at most this many points.
  static constexpr std::size_t linear_below = 64;

  /// Clear and set the dimension.
  void reset(int dim) {
    dim_ = D > 0 ? D : dim;
    pts_.clear();
    next_.clear();
    nodes_.clear();
    nodes_.push_back(Node{});  // root: empty leaf
    offsets_.assign(static_cast<std::size_t>(dim_), 0.0);
  }
  /// Reserve room for `n` points.
  void reserve(std::size_t n) {
    pts_.reserve(n * static_cast<std::size_t>(dim_));
    next_.reserve(n);
    nodes_.reserve(n / 4 + 1);
  }
  /// Number of points.
  [[nodiscard]] std::size_t size() const noexcept { return next_.size(); }
  /// Coordinates of point `i`.
  [[nodiscard]] const double* point(std::uint32_t i) const noexcept { return pts_.data() + std::size_t{i} * dim_; }

  /// Add a point (copied); returns its id.
  std::uint32_t insert(const double* p) {
    if (nodes_.empty()) reset(dim_);
    const auto id = static_cast<std::uint32_t>(size());
    pts_.insert(pts_.end(), p, p + dim_);
    next_.push_back(none);
    std::uint32_t n = 0;
    while (nodes_[n].left != none) n = p[nodes_[n].dim] < nodes_[n].split ? nodes_[n].left : nodes_[n].right;
    Node& leaf = nodes_[n];
    next_[id] = leaf.head;
    leaf.head = id;
    ++leaf.count;
    if (leaf.count > bucket) split(n);
    return id;
  }

  /// The nearest accepted point (id = UINT32_MAX and infinite distance when none).
  [[nodiscard]] Neighbor nearest(const double* q, NeighborFilter f = {}) const noexcept {
    Neighbor best{std::numeric_limits<std::uint32_t>::max(), std::numeric_limits<double>::infinity()};
    if (size() == 0) return best;
    if (size() <= linear_below) {  // small sets: a linear scan beats the descent (same result, same ties)
      const auto n = static_cast<std::uint32_t>(size());
      for (std::uint32_t i = 0; i < n; ++i) {
        if (!f.accepts(i)) continue;
        const double d = detail::sq_dist<D>(point(i), q, dim_, best.sq_dist);
        if (d < best.sq_dist) best = {i, d};
      }
      return best;
    }
    std::fill(offsets_.begin(), offsets_.end(), 0.0);
    search_nearest(0, q, 0.0, f, best);
    return best;
  }
  /// The `k` nearest accepted points, sorted by distance.
  void k_nearest(const double* q, std::size_t k, std::vector<Neighbor>& out, NeighborFilter f = {}) const {
    out.clear();
    out.reserve(k);
    if (k == 0 || size() == 0) return;
    std::fill(offsets_.begin(), offsets_.end(), 0.0);
    search_k(0, q, 0.0, k, f, out);
  }
  /// All accepted points with distance <= r (unsorted).
  void within(const double* q, double r, std::vector<Neighbor>& out, NeighborFilter f = {}) const {
    out.clear();
    if (size() == 0) return;
    std::fill(offsets_.begin(), offsets_.end(), 0.0);
    search_radius(0, q, 0.0, r * r, f, out);
  }

 private:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  struct Node {
    double split = 0.0;
    std::uint32_t left = none, right = none;  // internal when left != none
    std::uint32_t head = none, count = 0;     // leaf bucket (linked through next_)
    int dim = 0;
  };

  void split(std::uint32_t n) {
    // widest coordinate of the bucket
    int best_dim = 0;
    double best_spread = -1.0, best_mean = 0.0;
    for (int d = 0; d < dim_; ++d) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0.0;
      for (std::uint32_t i = nodes_[n].head; i != none; i = next_[i]) {
        const double v = point(i)[d];
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        sum += v;
      }
      if (hi - lo > best_spread) {
        best_spread = hi - lo;
        best_dim = d;
        best_mean = sum / nodes_[n].count;
      }
    }
    if (!(best_spread > 0.0)) return;  // all points equal: keep one (larger) bucket
    const auto l = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node{});
    nodes_.push_back(Node{});
    Node& node = nodes_[n];
    std::uint32_t i = node.head;
    while (i != none) {
      const std::uint32_t nx = next_[i];
      Node& child = nodes_[point(i)[best_dim] < best_mean ? l : l + 1];
      next_[i] = child.head;
      child.head = i;
      ++child.count;
      i = nx;
    }
    node.head = none;
    node.count = 0;
    node.dim = best_dim;
    node.split = best_mean;
    node.left = l;
    node.right = l + 1;
  }

  void search_nearest(std::uint32_t n, const double* q, double rd, NeighborFilter f, Neighbor& best) const noexcept {
    const Node& node = nodes_[n];
    if (node.left == none) {
      for (std::uint32_t i = node.head; i != none; i = next_[i]) {
        if (!f.accepts(i)) continue;
        const double d = detail::sq_dist<D>(point(i), q, dim_, best.sq_dist);
        if (d < best.sq_dist || (d == best.sq_dist && i < best.id)) best = {i, d};
      }
      return;
    }
    const double diff = q[node.dim] - node.split;
    const std::uint32_t near = diff < 0 ? node.left : node.right;
    const std::uint32_t far = diff < 0 ? node.right : node.left;
    search_nearest(near, q, rd, f, best);
    const auto k = static_cast<std::size_t>(node.dim);
    const double old = offsets_[k];
    const double nrd = rd - old * old + diff * diff;
    if (nrd <= best.sq_dist) {
      offsets_[k] = diff;
      search_nearest(far, q, nrd, f, best);
      offsets_[k] = old;
    }
  }

  void search_k(std::uint32_t n, const double* q, double rd, std::size_t k, NeighborFilter f,
                std::vector<Neighbor>& out) const noexcept {
    const Node& node = nodes_[n];
    if (node.left == none) {
      for (std::uint32_t i = node.head; i != none; i = next_[i]) {
        if (!f.accepts(i)) continue;
        const double bound = out.size() < k ? std::numeric_limits<double>::infinity() : out.back().sq_dist;
        const double d = detail::sq_dist<D>(point(i), q, dim_, bound);
        detail::push_k(out, k, {i, d});
      }
      return;
    }
    const double diff = q[node.dim] - node.split;
    const std::uint32_t near = diff < 0 ? node.left : node.right;
    const std::uint32_t far = diff < 0 ? node.right : node.left;
    search_k(near, q, rd, k, f, out);
    const auto kd = static_cast<std::size_t>(node.dim);
    const double old = offsets_[kd];
    const double nrd = rd - old * old + diff * diff;
    if (out.size() < k || nrd <= out.back().sq_dist) {
      offsets_[kd] = diff;
      search_k(far, q, nrd, k, f, out);
      offsets_[kd] = old;
    }
  }

  void search_radius(std::uint32_t n, const double* q, double rd, double r2, NeighborFilter f,
                     std::vector<Neighbor>& out) const {
    const Node& node = nodes_[n];
    if (node.left == none) {
      for (std::uint32_t i = node.head; i != none; i = next_[i]) {
        if (!f.accepts(i)) continue;
        const double d = detail::sq_dist<D>(point(i), q, dim_, r2);
        if (d <= r2) out.push_back({i, d});
      }
      return;
    }
    const double diff = q[node.dim] - node.split;
    const std::uint32_t near = diff < 0 ? node.left : node.right;
    const std::uint32_t far = diff < 0 ? node.right : node.left;
    search_radius(near, q, rd, r2, f, out);
    const auto kd = static_cast<std::size_t>(node.dim);
    const double old = offsets_[kd];
    const double nrd = rd - old * old + diff * diff;
    if (nrd <= r2) {
      offsets_[kd] = diff;
      search_radius(far, q, nrd, r2, f, out);
      offsets_[kd] = old;
    }
  }

  int dim_ = D > 0 ? D : 0;
  std::vector<double> pts_;
  std::vector<std::uint32_t> next_;
  std::vector<Node> nodes_;
  mutable std::vector<double> offsets_;  // per-query scratch (queries are not thread-safe per instance)
};

}  // namespace plankton::motion
