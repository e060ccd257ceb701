// SPDX-License-Identifier: MIT
/// @file learning/saliency.hpp
/// Itti-Koch saliency of a single-channel image (Itti, Koch & Niebur, "A model of saliency-based visual
/// attention for rapid scene analysis", IEEE PAMI 20(11), 1998): a dyadic Gaussian pyramid (5-tap
/// binomial filter, Burt & Adelson 1983), centre-surround feature maps |I(c) (-) I(s)| for centre levels c
/// and surround levels s = c + delta (eq. 1: the surround is interpolated to the centre's scale and
/// subtracted point by point), the map normalisation operator N(.) (sec. 2.1: scale to [0, M], multiply by
/// (M - mean of the other local maxima)^2, which promotes maps with few strong peaks), across-scale
/// addition at the coarsest centre level and a final N(.). Only the intensity channel exists here (the
/// input is a criticality map, not a colour image), so the conspicuity map is the saliency map.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <plankton/learning/image.hpp>

namespace plankton::learning {

/// Settings of itti_koch_saliency().
struct SaliencySettings {
  std::vector<int> centers{1, 2, 3};  ///< centre pyramid levels c (Itti et al.: 2, 3, 4 for 640 x 480 images)
  std::vector<int> deltas{2, 3};      ///< surround offsets delta, s = c + delta (Itti et al.: 3, 4)
};

namespace detail {
/// Blur with the separable binomial kernel [1 4 6 4 1] / 16 (clamped borders) and keep every other pixel.
inline Image pyr_down(const Image& in) {
  static constexpr float k[5] = {1.0f / 16, 4.0f / 16, 6.0f / 16, 4.0f / 16, 1.0f / 16};
  const int w = in.width, h = in.height;
  Image tmp(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      float s = 0.0f;
      for (int d = -2; d <= 2; ++d) s += k[d + 2] * in.at(std::clamp(i + d, 0, w - 1), j);
      tmp.at(i, j) = s;
    }
  const int w2 = std::max(1, w / 2), h2 = std::max(1, h / 2);
  Image out(w2, h2);
  for (int j = 0; j < h2; ++j)
    for (int i = 0; i < w2; ++i) {
      float s = 0.0f;
      for (int d = -2; d <= 2; ++d) s += k[d + 2] * tmp.at(std::min(2 * i, w - 1), std::clamp(2 * j + d, 0, h - 1));
      out.at(i, j) = s;
    }
  return out;
}

/// Bilinear resampling of `in` to w x h (pixel centres aligned).
inline Image resize(const Image& in, int w, int h) {
  Image out(w, h);
  const double sx = static_cast<double>(in.width) / w, sy = static_cast<double>(in.height) / h;
  for (int j = 0; j < h; ++j) {
    const double y = std::clamp((j + 0.5) * sy - 0.5, 0.0, static_cast<double>(in.height - 1));
    const int y0 = static_cast<int>(y), y1 = std::min(y0 + 1, in.height - 1);
    const double fy = y - y0;
    for (int i = 0; i < w; ++i) {
      const double x = std::clamp((i + 0.5) * sx - 0.5, 0.0, static_cast<double>(in.width - 1));
      const int x0 = static_cast<int>(x), x1 = std::min(x0 + 1, in.width - 1);
      const double fx = x - x0;
      const double v = (1 - fy) * ((1 - fx) * in.at(x0, y0) + fx * in.at(x1, y0)) +
                       fy * ((1 - fx) * in.at(x0, y1) + fx * in.at(x1, y1));
      out.at(i, j) = static_cast<float>(v);
    }
  }
  return out;
}
}  // namespace detail

/// Dyadic Gaussian pyramid: level 0 is `img`, each next level is blurred and halved, down to 1 pixel.
[[nodiscard]] inline std::vector<Image> gaussian_pyramid(const Image& img) {
  std::vector<Image> pyr{img};
  while (pyr.back().width > 1 && pyr.back().height > 1) pyr.push_back(detail::pyr_down(pyr.back()));
  return pyr;
}

/// Itti-Koch normalisation N(.) (sec. 2.1): scale to [0, 1], then multiply by (1 - mean of the local
/// maxima other than the global one)^2. A map with one strong peak keeps it; a map with many comparable
/// peaks is suppressed. Local maxima: pixels >= their 8 neighbours and > 0.
[[nodiscard]] inline Image normalize_map(const Image& in) {
  Image out = in;
  const float mx = in.max();
  if (!(mx > 0.0f)) {
    std::fill(out.data.begin(), out.data.end(), 0.0f);
    return out;
  }
  for (float& v : out.data) v = std::max(0.0f, v / mx);
  double sum = 0.0;
  int count = 0;
  bool skipped_global = false;
  for (int j = 0; j < out.height; ++j)
    for (int i = 0; i < out.width; ++i) {
      const float v = out.at(i, j);
      if (!(v > 0.0f)) continue;
      bool is_max = true;
      for (int dj = -1; dj <= 1 && is_max; ++dj)
        for (int di = -1; di <= 1; ++di) {
          if (!di && !dj) continue;
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= out.width || b >= out.height) continue;
          if (out.at(a, b) > v) {
            is_max = false;
            break;
          }
        }
      if (!is_max) continue;
      if (v >= 1.0f && !skipped_global) {
        skipped_global = true;  // the global maximum M itself
        continue;
      }
      sum += v;
      ++count;
    }
  const double mbar = count ? sum / count : 0.0;
  const auto f = static_cast<float>((1.0 - mbar) * (1.0 - mbar));
  for (float& v : out.data) v *= f;
  return out;
}

/// Saliency map of `img` at its own resolution, in [0, 1] (all zero for a constant image).
[[nodiscard]] inline Image itti_koch_saliency(const Image& img, const SaliencySettings& settings = {}) {
  const std::vector<Image> pyr = gaussian_pyramid(img);
  const int levels = static_cast<int>(pyr.size());
  int out_level = levels - 1;
  for (int c : settings.centers)
    if (c >= 0 && c < levels) out_level = std::min(out_level, c);
  const Image& ref = pyr[static_cast<std::size_t>(out_level)];
  Image acc(ref.width, ref.height, 0.0f);
  int maps = 0;
  for (int c : settings.centers) {
    if (c < 0 || c >= levels) continue;
    const Image& center = pyr[static_cast<std::size_t>(c)];
    for (int d : settings.deltas) {
      const int s = c + d;
      if (d <= 0 || s >= levels) continue;
      const Image surround = detail::resize(pyr[static_cast<std::size_t>(s)], center.width, center.height);
      Image fm(center.width, center.height);
      for (std::size_t k = 0; k < fm.size(); ++k) fm.data[k] = std::abs(center.data[k] - surround.data[k]);
      const Image n = detail::resize(normalize_map(fm), ref.width, ref.height);
      for (std::size_t k = 0; k < acc.size(); ++k) acc.data[k] += n.data[k];
      ++maps;
    }
  }
  Image sal = detail::resize(normalize_map(acc), img.width, img.height);
  const float mx = sal.max();
  if (maps == 0 || !(mx > 0.0f)) return Image(img.width, img.height, 0.0f);
  for (float& v : sal.data) v = std::clamp(v / mx, 0.0f, 1.0f);
  return sal;
}

}  // namespace plankton::learning
