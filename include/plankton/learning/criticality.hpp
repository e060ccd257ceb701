// SPDX-License-Identifier: MIT
/// @file learning/criticality.hpp
/// mu-criticality (Molina, Kumar & Srivastava, "Learn and Link: Learning critical regions for efficient
/// planning", ICRA 2020, Def. 1): mu(r) = f(r) / v(r), where f(r) is the fraction of observed solution
/// paths that pass through region r and v(r) the measure of r under uniform sampling of the free space.
/// Paths are projected onto the workspace (the robot's reference point, here its centre).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <plankton/learning/image.hpp>
#include <plankton/learning/se2.hpp>
#include <plankton/learning/traces.hpp>

namespace plankton::learning {

/// Pixel indices (j * columns + i, sorted, unique) the workspace projection of `path` passes through:
/// every segment is walked in steps of at most a quarter pixel.
[[nodiscard]] inline std::vector<std::uint32_t> path_pixels(const PixelGrid& grid, const std::vector<Se2State>& path) {
  std::vector<std::uint32_t> px;
  auto mark = [&](double x, double y) {
    px.push_back(static_cast<std::uint32_t>(grid.row_of(y) * grid.columns + grid.column_of(x)));
  };
  if (path.empty()) return px;
  mark(path.front()[0], path.front()[1]);
  const double step = 0.25 * std::min(grid.dx(), grid.dy());
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double x0 = path[k - 1][0], y0 = path[k - 1][1], x1 = path[k][0], y1 = path[k][1];
    const double len = std::hypot(x1 - x0, y1 - y0);
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int s = 1; s <= n; ++s) {
      const double t = static_cast<double>(s) / n;
      mark(x0 + t * (x1 - x0), y0 + t * (y1 - y0));
    }
  }
  std::sort(px.begin(), px.end());
  px.erase(std::unique(px.begin(), px.end()), px.end());
  return px;
}

/// Per-pixel count of paths through each pixel (each path counts once per pixel).
[[nodiscard]] inline Image path_counts(const PixelGrid& grid, const std::vector<Trace>& traces) {
  Image counts(grid.columns, grid.rows, 0.0f);
  for (const Trace& t : traces)
    for (const std::uint32_t p : path_pixels(grid, t.path)) counts.data[p] += 1.0f;
  return counts;
}

/// Number of free pixels of an occupancy image (value > 0.5).
[[nodiscard]] inline std::size_t free_pixels(const Image& occupancy) noexcept {
  return static_cast<std::size_t>(std::count_if(occupancy.data.begin(), occupancy.data.end(), [](float v) { return v > 0.5f; }));
}

/// mu-criticality image: mu(p) = f(p) / v(p) per pixel p, with f(p) the fraction of `traces` through p and
/// v(p) = 1 / (free pixels) the probability that a uniform free-space sample falls in p. Obstacle pixels are 0.
[[nodiscard]] inline Image mu_criticality(const PixelGrid& grid, const Image& occupancy, const std::vector<Trace>& traces) {
  Image mu = path_counts(grid, traces);
  const double nfree = static_cast<double>(free_pixels(occupancy));
  const double ntr = static_cast<double>(traces.size());
  for (std::size_t k = 0; k < mu.size(); ++k) {
    if (occupancy.data[k] <= 0.5f || ntr == 0.0 || nfree == 0.0) {
      mu.data[k] = 0.0f;
      continue;
    }
    mu.data[k] = static_cast<float>((mu.data[k] / ntr) * nfree);
  }
  return mu;
}

/// mu(r) of a region r given as pixel indices: f(r) = fraction of `traces` that pass through at least one
/// pixel of r, v(r) = (free pixels of r) / (free pixels); 0 for an empty region or no traces.
[[nodiscard]] inline double region_criticality(const PixelGrid& grid, const Image& occupancy,
                                               const std::vector<std::uint32_t>& region,
                                               const std::vector<Trace>& traces) {
  std::vector<std::uint8_t> in(static_cast<std::size_t>(grid.columns) * grid.rows, 0);
  std::size_t area = 0;
  for (const std::uint32_t p : region)
    if (occupancy.data[p] > 0.5f && !in[p]) {
      in[p] = 1;
      ++area;
    }
  const double nfree = static_cast<double>(free_pixels(occupancy));
  if (area == 0 || traces.empty() || nfree == 0.0) return 0.0;
  std::size_t through = 0;
  for (const Trace& t : traces) {
    const auto px = path_pixels(grid, t.path);
    if (std::any_of(px.begin(), px.end(), [&](std::uint32_t p) { return in[p] != 0; })) ++through;
  }
  const double f = static_cast<double>(through) / static_cast<double>(traces.size());
  const double v = static_cast<double>(area) / nfree;
  return f / v;
}

}  // namespace plankton::learning
