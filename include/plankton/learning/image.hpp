// SPDX-License-Identifier: MIT
/// @file learning/image.hpp
/// A single-channel float image on the workspace grid, the pixel <-> workspace mapping, and binary PGM
/// (P5) read/write for datasets. Pixel (i, j) is column i (x) and row j (y, row 0 at y = 0: workspace
/// orientation; PNG rendering flips it so that y points up on screen).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <plankton/core/error.hpp>

namespace plankton::learning {

/// A width x height image of floats (row-major, row j = y index).
struct Image {
  int width = 0;            ///< columns
  int height = 0;           ///< rows
  std::vector<float> data;  ///< width * height values
  /// Image of the given size filled with `value`.
  Image(int w, int h, float value = 0.0f) : width(w), height(h), data(static_cast<std::size_t>(w) * h, value) {}
  /// Empty image.
  Image() = default;
  /// Pixel (i, j) (column, row).
  [[nodiscard]] float& at(int i, int j) noexcept { return data[static_cast<std::size_t>(j) * width + i]; }
  /// Pixel (i, j) (column, row).
  [[nodiscard]] float at(int i, int j) const noexcept { return data[static_cast<std::size_t>(j) * width + i]; }
  /// Number of pixels.
  [[nodiscard]] std::size_t size() const noexcept { return data.size(); }
  /// Largest value (0 for an empty image).
  [[nodiscard]] float max() const noexcept { return data.empty() ? 0.0f : *std::max_element(data.begin(), data.end()); }
  /// Smallest value (0 for an empty image).
  [[nodiscard]] float min() const noexcept { return data.empty() ? 0.0f : *std::min_element(data.begin(), data.end()); }
};

/// Maps workspace coordinates to pixels of a W x H grid over [0, width] x [0, height].
struct PixelGrid {
  int columns = 128;       ///< pixels along x
  int rows = 128;          ///< pixels along y
  double width = 10.0;     ///< workspace x extent
  double height = 10.0;    ///< workspace y extent
  /// Pixel side along x.
  [[nodiscard]] double dx() const noexcept { return width / columns; }
  /// Pixel side along y.
  [[nodiscard]] double dy() const noexcept { return height / rows; }
  /// Column of x (clamped to the grid).
  [[nodiscard]] int column_of(double x) const noexcept {
    return std::clamp(static_cast<int>(std::floor(x / dx())), 0, columns - 1);
  }
  /// Row of y (clamped to the grid).
  [[nodiscard]] int row_of(double y) const noexcept { return std::clamp(static_cast<int>(std::floor(y / dy())), 0, rows - 1); }
  /// Workspace x of the centre of column i.
  [[nodiscard]] double center_x(int i) const noexcept { return (i + 0.5) * dx(); }
  /// Workspace y of the centre of row j.
  [[nodiscard]] double center_y(int j) const noexcept { return (j + 0.5) * dy(); }
  /// Area of one pixel.
  [[nodiscard]] double pixel_area() const noexcept { return dx() * dy(); }
};

/// Write `img` as an 8-bit binary PGM (P5), values mapped linearly from [lo, hi] to [0, 255], row 0 first.
/// @throws InputError `plankton.learning.io` when the file cannot be written.
inline void write_pgm(const Image& img, const std::string& path, float lo = 0.0f, float hi = 1.0f) {
  std::ofstream f(path, std::ios::binary);
  if (!f) plankton::detail::throw_input_error("plankton.learning.io", {path, 0, 0, ""}, "cannot write file");
  f << "P5\n" << img.width << " " << img.height << "\n255\n";
  std::vector<unsigned char> row(static_cast<std::size_t>(img.width));
  const float scale = hi > lo ? 255.0f / (hi - lo) : 0.0f;
  for (int j = 0; j < img.height; ++j) {
    for (int i = 0; i < img.width; ++i)
      row[static_cast<std::size_t>(i)] =
          static_cast<unsigned char>(std::clamp(std::lround((img.at(i, j) - lo) * scale), 0L, 255L));
    f.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size()));
  }
}

/// Read an 8-bit binary PGM (P5) written by write_pgm(); values scaled to [0, 1].
/// @throws InputError `plankton.learning.io` (unreadable) or `plankton.learning.pgm` (not an 8-bit P5 file).
[[nodiscard]] inline Image read_pgm(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) plankton::detail::throw_input_error("plankton.learning.io", {path, 0, 0, ""}, "cannot read file");
  std::string magic;
  int w = 0, h = 0, maxv = 0;
  f >> magic >> w >> h >> maxv;
  if (magic != "P5" || w <= 0 || h <= 0 || w > 8192 || h > 8192 || maxv != 255)
    plankton::detail::throw_input_error("plankton.learning.pgm", {path, 1, 0, ""}, "expected an 8-bit binary PGM (P5)");
  f.get();
  Image img(w, h);
  std::vector<unsigned char> buf(static_cast<std::size_t>(w) * h);
  f.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size()));
  if (f.gcount() != static_cast<std::streamsize>(buf.size()))
    plankton::detail::throw_input_error("plankton.learning.pgm", {path, 0, 0, ""}, "truncated PGM data");
  for (std::size_t k = 0; k < buf.size(); ++k) img.data[k] = static_cast<float>(buf[k]) / 255.0f;
  return img;
}

}  // namespace plankton::learning
