// SPDX-License-Identifier: MIT
/// @file learning/clusters.hpp
/// Binary critical-region labels and their clusters: binning of a saliency map into high/low saliency
/// (free pixels only), 8-connected component clustering (Rosenfeld & Pfaltz 1966) of critical pixels,
/// cluster scoring by mu-criticality against held-out traces (thesis sec. 5.2) and the random-region
/// baseline of the same total area.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include <plankton/core/random.hpp>
#include <plankton/learning/criticality.hpp>
#include <plankton/learning/image.hpp>

namespace plankton::learning {

/// Binary label: 1 where `saliency >= threshold * max(saliency)` and the pixel is free, else 0.
[[nodiscard]] inline Image bin_saliency(const Image& saliency, const Image& occupancy, double threshold = 0.5) {
  Image label(saliency.width, saliency.height, 0.0f);
  const float mx = saliency.max();
  if (!(mx > 0.0f)) return label;
  const auto t = static_cast<float>(threshold) * mx;
  for (std::size_t k = 0; k < label.size(); ++k)
    label.data[k] = (saliency.data[k] >= t && occupancy.data[k] > 0.5f) ? 1.0f : 0.0f;
  return label;
}

/// A connected set of critical pixels.
struct Cluster {
  std::vector<std::uint32_t> pixels;  ///< pixel indices j * columns + i (sorted)
  double cx = 0.0;                    ///< centroid column (pixel units)
  double cy = 0.0;                    ///< centroid row (pixel units)
};

/// 8-connected components of the pixels with `mask > 0.5`; components smaller than `min_pixels` are
/// dropped. Clusters are ordered by their smallest pixel index (deterministic).
[[nodiscard]] inline std::vector<Cluster> connected_clusters(const Image& mask, std::size_t min_pixels = 1) {
  const int w = mask.width, h = mask.height;
  std::vector<std::int32_t> comp(mask.size(), -1);
  std::vector<Cluster> out;
  std::vector<std::uint32_t> stack;
  for (std::uint32_t start = 0; start < mask.size(); ++start) {
    if (mask.data[start] <= 0.5f || comp[start] >= 0) continue;
    Cluster c;
    stack.assign(1, start);
    comp[start] = static_cast<std::int32_t>(out.size());
    while (!stack.empty()) {
      const std::uint32_t p = stack.back();
      stack.pop_back();
      c.pixels.push_back(p);
      const int i = static_cast<int>(p % static_cast<std::uint32_t>(w)), j = static_cast<int>(p / static_cast<std::uint32_t>(w));
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= w || b >= h) continue;
          const auto q = static_cast<std::uint32_t>(b * w + a);
          if (mask.data[q] > 0.5f && comp[q] < 0) {
            comp[q] = static_cast<std::int32_t>(out.size());
            stack.push_back(q);
          }
        }
    }
    if (c.pixels.size() < min_pixels) continue;
    std::sort(c.pixels.begin(), c.pixels.end());
    for (const std::uint32_t p : c.pixels) {
      c.cx += static_cast<double>(p % static_cast<std::uint32_t>(w));
      c.cy += static_cast<double>(p / static_cast<std::uint32_t>(w));
    }
    c.cx /= static_cast<double>(c.pixels.size());
    c.cy /= static_cast<double>(c.pixels.size());
    out.push_back(std::move(c));
  }
  return out;
}

/// Sum over clusters of mu(cluster) with v(r) = the cluster's free area (thesis sec. 5.2 score of one environment).
[[nodiscard]] inline double summed_criticality(const PixelGrid& grid, const Image& occupancy,
                                               const std::vector<Cluster>& clusters, const std::vector<Trace>& traces) {
  double s = 0.0;
  for (const Cluster& c : clusters) s += region_criticality(grid, occupancy, c.pixels, traces);
  return s;
}

/// Fraction of `traces` passing through at least one of `clusters` (how many solutions the regions "catch").
[[nodiscard]] inline double trace_coverage(const PixelGrid& grid, const std::vector<Cluster>& clusters,
                                           const std::vector<Trace>& traces) {
  if (traces.empty()) return 0.0;
  std::vector<std::uint8_t> in(static_cast<std::size_t>(grid.columns) * grid.rows, 0);
  for (const Cluster& c : clusters)
    for (const std::uint32_t p : c.pixels) in[p] = 1;
  std::size_t hit = 0;
  for (const Trace& t : traces) {
    const auto px = path_pixels(grid, t.path);
    if (std::any_of(px.begin(), px.end(), [&](std::uint32_t p) { return in[p] != 0; })) ++hit;
  }
  return static_cast<double>(hit) / static_cast<double>(traces.size());
}

/// Random-region baseline: for every cluster, a square-ish blob of the same pixel count grown from a random
/// free pixel (breadth-first over free 4-neighbours), so the total area matches. Seeded.
[[nodiscard]] inline std::vector<Cluster> random_regions_like(const Image& occupancy, const std::vector<Cluster>& like,
                                                              std::uint64_t seed) {
  Rng rng(seed);
  const int w = occupancy.width, h = occupancy.height;
  std::vector<std::uint32_t> free;
  for (std::uint32_t p = 0; p < occupancy.size(); ++p)
    if (occupancy.data[p] > 0.5f) free.push_back(p);
  std::vector<Cluster> out;
  if (free.empty()) return out;
  for (const Cluster& c : like) {
    Cluster r;
    std::vector<std::uint8_t> seen(occupancy.size(), 0);
    std::vector<std::uint32_t> queue{free[rng.below(free.size())]};
    seen[queue[0]] = 1;
    for (std::size_t head = 0; head < queue.size() && r.pixels.size() < c.pixels.size(); ++head) {
      const std::uint32_t p = queue[head];
      r.pixels.push_back(p);
      const int i = static_cast<int>(p % static_cast<std::uint32_t>(w)), j = static_cast<int>(p / static_cast<std::uint32_t>(w));
      const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& d : nb) {
        const int a = i + d[0], b = j + d[1];
        if (a < 0 || b < 0 || a >= w || b >= h) continue;
        const auto q = static_cast<std::uint32_t>(b * w + a);
        if (!seen[q] && occupancy.data[q] > 0.5f) {
          seen[q] = 1;
          queue.push_back(q);
        }
      }
    }
    std::sort(r.pixels.begin(), r.pixels.end());
    out.push_back(std::move(r));
  }
  return out;
}

/// Mask image (1 inside any cluster) of the given size.
[[nodiscard]] inline Image cluster_mask(int width, int height, const std::vector<Cluster>& clusters) {
  Image m(width, height, 0.0f);
  for (const Cluster& c : clusters)
    for (const std::uint32_t p : c.pixels) m.data[p] = 1.0f;
  return m;
}

}  // namespace plankton::learning
