// SPDX-License-Identifier: MIT
/// @file learning/raster.hpp
/// The network's input image (Molina's thesis, sec. 3.1): a pixel-sized square obstacle is scanned across
/// the environment; the pixel is black (0) where that square collides with an obstacle (or leaves the
/// workspace) and white (1) where it is free.
#pragma once

#include <plankton/learning/environment.hpp>
#include <plankton/learning/image.hpp>

namespace plankton::learning {

/// The pixel grid of `env` at `resolution` x `resolution` pixels (default 128; 224 as in the lab's later code).
[[nodiscard]] inline PixelGrid grid_of(const Environment& env, int resolution = 128) noexcept {
  return PixelGrid{resolution, resolution, env.width, env.height};
}

/// Occupancy image: 1 where a pixel-sized square at that pixel is free, 0 where it overlaps an obstacle.
[[nodiscard]] inline Image rasterize(const Environment& env, const PixelGrid& grid) {
  Image img(grid.columns, grid.rows, 1.0f);
  for (const Rect& r : env.obstacles) {
    // pixels whose open square overlaps the rectangle
    const int i0 = std::max(0, static_cast<int>(std::floor(r.x0 / grid.dx())));
    const int i1 = std::min(grid.columns - 1, static_cast<int>(std::ceil(r.x1 / grid.dx())) - 1);
    const int j0 = std::max(0, static_cast<int>(std::floor(r.y0 / grid.dy())));
    const int j1 = std::min(grid.rows - 1, static_cast<int>(std::ceil(r.y1 / grid.dy())) - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const Rect px{i * grid.dx(), j * grid.dy(), (i + 1) * grid.dx(), (j + 1) * grid.dy()};
        if (px.overlaps(r)) img.at(i, j) = 0.0f;
      }
  }
  return img;
}

/// Occupancy image of `env` at `resolution` x `resolution`.
[[nodiscard]] inline Image rasterize(const Environment& env, int resolution = 128) {
  return rasterize(env, grid_of(env, resolution));
}

}  // namespace plankton::learning
