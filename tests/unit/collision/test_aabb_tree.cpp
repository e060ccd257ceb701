// SPDX-License-Identifier: MIT
// detail::StaticAabbTree (the robot checker's tree over static partners): every query reports exactly the
// items a brute-force scan reports, stops at the first accepted item, and is deterministic.
#include <catch2/catch.hpp>
#include <plankton/collision/detail/aabb_tree.hpp>
#include <plankton/core/random.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

using namespace plankton;
using namespace plankton::collision;
using detail::StaticAabbTree;

namespace {
Aabb random_box(Rng& rng, double extent, double size) {
  const Vec3 c(rng.uniform(-extent, extent), rng.uniform(-extent, extent), rng.uniform(-extent, extent));
  const Vec3 h(rng.uniform(0, size), rng.uniform(0, size), rng.uniform(0, size));
  return {c - h, c + h};
}
}  // namespace

TEST_CASE("StaticAabbTree: queries report exactly the overlapping items (brute force), for every leaf size",
          "[collision][aabb_tree]") {
  Rng rng(5);
  for (const std::size_t n : {1u, 2u, 5u, 17u, 74u, 300u}) {
    std::vector<std::uint32_t> ids;
    std::vector<Aabb> boxes;
    for (std::size_t k = 0; k < n; ++k) {
      ids.push_back(static_cast<std::uint32_t>(1000 + 3 * k));
      boxes.push_back(random_box(rng, 1.0, 0.2));
    }
    if (n >= 5) boxes[3] = boxes[1];  // identical boxes (ties in the split)
    for (const std::size_t leaf : {1u, 4u, 64u}) {
      const StaticAabbTree tree(ids, boxes, leaf);
      REQUIRE(!tree.empty());
      CHECK(tree.items().size() == n);
      CHECK(tree.nodes().front().skip == tree.nodes().size());
      for (const Aabb& b : boxes) {  // the root bounds every item
        CHECK(tree.bounds().overlaps(b));
        CHECK((tree.bounds().lo.array() <= b.lo.array()).all());
        CHECK((tree.bounds().hi.array() >= b.hi.array()).all());
      }
      for (int q = 0; q < 200; ++q) {
        const Aabb query = random_box(rng, 1.2, q % 3 == 0 ? 0.02 : 0.4);
        std::vector<std::uint32_t> got, want;
        const bool stopped = tree.any(query, [&](std::uint32_t id) {
          got.push_back(id);
          return false;
        });
        CHECK_FALSE(stopped);
        for (std::size_t k = 0; k < n; ++k)
          if (boxes[k].overlaps(query)) want.push_back(ids[k]);
        std::sort(got.begin(), got.end());
        REQUIRE(got == want);  // each overlapping item exactly once, nothing else
      }
    }
  }
}

TEST_CASE("StaticAabbTree: a query stops at the first accepted item, empty trees report nothing, same input gives the same tree",
          "[collision][aabb_tree]") {
  Rng rng(9);
  std::vector<std::uint32_t> ids;
  std::vector<Aabb> boxes;
  for (std::uint32_t k = 0; k < 50; ++k) {
    ids.push_back(k);
    boxes.push_back(random_box(rng, 0.5, 0.3));
  }
  const StaticAabbTree tree(ids, boxes);
  const Aabb everything{Vec3::Constant(-10), Vec3::Constant(10)};
  int visits = 0;
  CHECK(tree.any(everything, [&](std::uint32_t) { return ++visits == 7; }));
  CHECK(visits == 7);
  const Aabb far{Vec3::Constant(20), Vec3::Constant(21)};
  CHECK_FALSE(tree.any(far, [](std::uint32_t) { return true; }));

  const StaticAabbTree none(std::vector<std::uint32_t>{}, std::vector<Aabb>{});
  CHECK(none.empty());
  CHECK_FALSE(none.any(everything, [](std::uint32_t) { return true; }));

  const StaticAabbTree again(ids, boxes);
  CHECK(again.items() == tree.items());
  REQUIRE(again.nodes().size() == tree.nodes().size());
  for (std::size_t k = 0; k < tree.nodes().size(); ++k) {
    CHECK(again.nodes()[k].first == tree.nodes()[k].first);
    CHECK(again.nodes()[k].count == tree.nodes()[k].count);
    CHECK(again.nodes()[k].skip == tree.nodes()[k].skip);
  }
}
