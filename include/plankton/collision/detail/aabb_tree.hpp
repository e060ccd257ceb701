// SPDX-License-Identifier: MIT
/// @file collision/detail/aabb_tree.hpp
/// `StaticAabbTree`: a bounding-volume hierarchy over a fixed set of axis-aligned boxes, built once
/// (top-down, median split of the box centres along their widest axis; leaves of at most `leaf_size` items)
/// and stored flat in depth-first order with escape indices, so a query walks it without a stack (the
/// "skip pointer" layout of stackless BVH traversal, e.g. Smits 1998, "Efficiency issues for ray tracing").
/// Private to `collision/`: the robot checker keeps one per moving link body over its static partners.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include <plankton/collision/geometry.hpp>

namespace plankton::collision::detail {

/// A static AABB tree over items (ids with boxes); queries report the items whose box overlaps a query box.
class StaticAabbTree {
 public:
  /// One node: its box, its items (leaf: `count > 0`, items `[first, first + count)` of `items()`), and the
  /// index of the first node after its subtree (where a query goes when the box is missed).
  struct Node {
    Aabb box;                ///< union of the boxes below
    std::uint32_t first = 0;  ///< leaf: first item index
    std::uint32_t count = 0;  ///< leaf: number of items (0: inner node, children follow it)
    std::uint32_t skip = 0;   ///< index of the node after this subtree
  };

  StaticAabbTree() = default;

  /// Build over `ids` with boxes `boxes` (same length; ids are opaque to the tree). Deterministic: the same
  /// input gives the same tree.
  StaticAabbTree(std::span<const std::uint32_t> ids, std::span<const Aabb> boxes, std::size_t leaf_size = 4) {
    leaf_size = std::max<std::size_t>(leaf_size, 1);
    items_.assign(ids.begin(), ids.end());
    boxes_.assign(boxes.begin(), boxes.end());
    if (items_.empty()) return;
    std::vector<std::uint32_t> order(items_.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<std::uint32_t>(k);
    nodes_.reserve(2 * items_.size());
    build(order, 0, order.size(), leaf_size);
    std::vector<std::uint32_t> ids_sorted(order.size());
    std::vector<Aabb> boxes_sorted(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      ids_sorted[k] = items_[order[k]];
      boxes_sorted[k] = boxes_[order[k]];
    }
    items_ = std::move(ids_sorted);
    boxes_ = std::move(boxes_sorted);
  }

  /// True when the tree holds no items.
  [[nodiscard]] bool empty() const noexcept { return items_.empty(); }
  /// The nodes (depth-first order; node 0 is the root).
  [[nodiscard]] const std::vector<Node>& nodes() const noexcept { return nodes_; }
  /// The item ids in leaf order.
  [[nodiscard]] const std::vector<std::uint32_t>& items() const noexcept { return items_; }
  /// The box around everything (undefined for an empty tree).
  [[nodiscard]] const Aabb& bounds() const noexcept { return nodes_.front().box; }

  /// Call `visit(id)` for every item whose box overlaps `q`, in leaf order, until `visit` returns true;
  /// returns whether it did.
  template <class Visit>
  [[nodiscard]] bool any(const Aabb& q, Visit&& visit) const noexcept {
    const std::size_t n = nodes_.size();
    std::size_t i = 0;
    while (i < n) {
      const Node& node = nodes_[i];
      if (!node.box.overlaps(q)) {
        i = node.skip;
        continue;
      }
      if (node.count > 0) {
        for (std::uint32_t k = node.first; k < node.first + node.count; ++k)
          if (boxes_[k].overlaps(q) && visit(items_[k])) return true;
      }
      ++i;  // inner node: its first child; leaf: the node after it (== skip)
    }
    return false;
  }

 private:
  void build(std::vector<std::uint32_t>& order, std::size_t begin, std::size_t end, std::size_t leaf_size) {
    const std::size_t self = nodes_.size();
    nodes_.push_back({});
    Aabb box = boxes_[order[begin]];
    Aabb centres{centre(box), centre(box)};
    for (std::size_t k = begin; k < end; ++k) {
      const Aabb& b = boxes_[order[k]];
      box.lo = box.lo.cwiseMin(b.lo);
      box.hi = box.hi.cwiseMax(b.hi);
      centres.lo = centres.lo.cwiseMin(centre(b));
      centres.hi = centres.hi.cwiseMax(centre(b));
    }
    nodes_[self].box = box;
    if (end - begin <= leaf_size) {
      std::sort(order.begin() + static_cast<std::ptrdiff_t>(begin), order.begin() + static_cast<std::ptrdiff_t>(end));
      nodes_[self].first = static_cast<std::uint32_t>(begin);
      nodes_[self].count = static_cast<std::uint32_t>(end - begin);
      nodes_[self].skip = static_cast<std::uint32_t>(self + 1);
      return;
    }
    int axis = 0;
    const Vec3 extent = centres.hi - centres.lo;
    if (extent.y() > extent[axis]) axis = 1;
    if (extent.z() > extent[axis]) axis = 2;
    const std::size_t mid = begin + (end - begin) / 2;
    // ties broken by index: the split does not depend on the sort implementation
    std::nth_element(order.begin() + static_cast<std::ptrdiff_t>(begin), order.begin() + static_cast<std::ptrdiff_t>(mid),
                     order.begin() + static_cast<std::ptrdiff_t>(end), [&](std::uint32_t a, std::uint32_t b) {
                       const double ca = centre(boxes_[a])[axis], cb = centre(boxes_[b])[axis];
                       return ca < cb || (ca == cb && a < b);
                     });
    build(order, begin, mid, leaf_size);
    build(order, mid, end, leaf_size);
    nodes_[self].skip = static_cast<std::uint32_t>(nodes_.size());
  }

  [[nodiscard]] static Vec3 centre(const Aabb& b) noexcept { return 0.5 * (b.lo + b.hi); }

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> items_;
  std::vector<Aabb> boxes_;
};

}  // namespace plankton::collision::detail
