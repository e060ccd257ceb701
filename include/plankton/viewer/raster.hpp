// SPDX-License-Identifier: MIT
/// @file viewer/raster.hpp
/// A small rasteriser for `Drawing`s (convex polygons + outlines, 3 x 3 supersampling) and a dependency-free PNG
/// encoder (RFC 2083 / ISO 15948: 8-bit RGB, "Sub" row filter; zlib stream, RFC 1950, with one deflate block of
/// fixed Huffman codes and greedy hash-chain LZ77 matching, RFC 1951). Text (the caption) is not rasterised.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <plankton/core/error.hpp>
#include <plankton/viewer/isometric.hpp>

namespace plankton::viewer {

/// An 8-bit RGB image, rows top to bottom.
struct Image {
  int width = 0, height = 0;           ///< pixels
  std::vector<std::uint8_t> rgb;       ///< width * height * 3 bytes
  /// Pixel (x, y).
  [[nodiscard]] Rgb at(int x, int y) const noexcept {
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

namespace detail {

/// Fill a convex polygon into an RGB buffer (pixel centres inside the polygon).
inline void fill_convex(std::vector<std::uint8_t>& buf, int W, int H, const std::vector<Eigen::Vector2d>& p, Rgb c) noexcept {
  if (p.size() < 3) return;
  double ymin = 1e300, ymax = -1e300;
  for (const auto& q : p) {
    ymin = std::min(ymin, q.y());
    ymax = std::max(ymax, q.y());
  }
  const int y0 = std::max(0, static_cast<int>(std::ceil(ymin - 0.5))), y1 = std::min(H - 1, static_cast<int>(std::floor(ymax - 0.5)));
  for (int y = y0; y <= y1; ++y) {
    const double yc = y + 0.5;
    double xl = 1e300, xr = -1e300;
    for (std::size_t k = 0; k < p.size(); ++k) {
      const auto& a = p[k];
      const auto& b = p[(k + 1) % p.size()];
      if ((a.y() <= yc && b.y() > yc) || (b.y() <= yc && a.y() > yc)) {
        const double x = a.x() + (yc - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
        xl = std::min(xl, x);
        xr = std::max(xr, x);
      }
    }
    if (xl > xr) continue;
    const int x0 = std::max(0, static_cast<int>(std::ceil(xl - 0.5))), x1 = std::min(W - 1, static_cast<int>(std::ceil(xr - 0.5)) - 1);
    for (int x = x0; x <= x1; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(W) + static_cast<std::size_t>(x)) * 3;
      buf[i] = c.r;
      buf[i + 1] = c.g;
      buf[i + 2] = c.b;
    }
  }
}

/// A segment of width `w` as a convex quad.
inline std::vector<Eigen::Vector2d> thick_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double w) {
  Eigen::Vector2d d = b - a;
  const double n = d.norm();
  if (n < 1e-12) d = {1, 0};
  else d /= n;
  const Eigen::Vector2d o(-d.y() * w / 2, d.x() * w / 2), e = d * w / 2;
  return {a - e + o, b + e + o, b + e - o, a - e - o};
}

inline std::uint32_t crc32(const std::uint8_t* p, std::size_t n, std::uint32_t c = 0xffffffffu) noexcept {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t x = i;
      for (int k = 0; k < 8; ++k) x = (x & 1) ? 0xedb88320u ^ (x >> 1) : x >> 1;
      t[i] = x;
    }
    return t;
  }();
  for (std::size_t i = 0; i < n; ++i) c = table[(c ^ p[i]) & 0xff] ^ (c >> 8);
  return c;
}

/// LSB-first bit writer of a deflate stream.
struct BitWriter {
  std::vector<std::uint8_t> out;
  std::uint32_t acc = 0;
  int n = 0;
  void put(std::uint32_t v, int bits) {
    acc |= v << n;
    n += bits;
    while (n >= 8) {
      out.push_back(static_cast<std::uint8_t>(acc & 0xff));
      acc >>= 8;
      n -= 8;
    }
  }
  void huff(std::uint32_t code, int len) {  // Huffman codes are sent most significant bit first
    std::uint32_t r = 0;
    for (int i = 0; i < len; ++i) r |= ((code >> i) & 1u) << (len - 1 - i);
    put(r, len);
  }
  void flush() {
    if (n > 0) out.push_back(static_cast<std::uint8_t>(acc & 0xff));
    acc = 0;
    n = 0;
  }
};

inline void put_literal(BitWriter& w, int v) {  // fixed literal/length code (RFC 1951 3.2.6)
  if (v < 144) w.huff(static_cast<std::uint32_t>(0x30 + v), 8);
  else if (v < 256) w.huff(static_cast<std::uint32_t>(0x190 + v - 144), 9);
  else if (v < 280) w.huff(static_cast<std::uint32_t>(v - 256), 7);
  else w.huff(static_cast<std::uint32_t>(0xc0 + v - 280), 8);
}

}  // namespace detail

/// zlib stream (RFC 1950) of `data`: one final deflate block with fixed Huffman codes and LZ77 matches.
[[nodiscard]] inline std::vector<std::uint8_t> zlib_compress(const std::vector<std::uint8_t>& data) {
  static constexpr int len_base[] = {3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
  static constexpr int len_extra[] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  static constexpr int dist_base[] = {1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385, 513, 769, 1025,
                                      1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
  static constexpr int dist_extra[] = {0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
  detail::BitWriter w;
  w.out = {0x78, 0x01};
  w.put(1, 1);  // BFINAL
  w.put(1, 2);  // BTYPE = 01, fixed Huffman
  const std::size_t n = data.size();
  constexpr std::size_t window = 32768, hash_size = 1 << 15;
  constexpr int max_chain = 24;
  std::vector<std::int64_t> head(hash_size, -1), prev(n, -1);
  auto hash = [&](std::size_t i) {
    return ((static_cast<std::size_t>(data[i]) << 10) ^ (static_cast<std::size_t>(data[i + 1]) << 5) ^ data[i + 2]) & (hash_size - 1);
  };
  auto insert = [&](std::size_t i) {
    if (i + 2 >= n) return;
    const std::size_t h = hash(i);
    prev[i] = head[h];
    head[h] = static_cast<std::int64_t>(i);
  };
  std::size_t i = 0;
  while (i < n) {
    std::size_t best = 0, best_d = 0;
    if (i + 2 < n) {
      std::int64_t c = head[hash(i)];
      for (int chain = 0; c >= 0 && chain < max_chain; ++chain, c = prev[static_cast<std::size_t>(c)]) {
        const std::size_t cand = static_cast<std::size_t>(c);
        if (i - cand > window) break;
        std::size_t l = 0;
        while (l < 258 && i + l < n && data[cand + l] == data[i + l]) ++l;
        if (l > best) {
          best = l;
          best_d = i - cand;
          if (l == 258) break;
        }
      }
    }
    if (best >= 3) {
      int k = 28;
      while (len_base[k] > static_cast<int>(best)) --k;
      detail::put_literal(w, 257 + k);
      w.put(static_cast<std::uint32_t>(static_cast<int>(best) - len_base[k]), len_extra[k]);
      int dk = 29;
      while (dist_base[dk] > static_cast<int>(best_d)) --dk;
      w.huff(static_cast<std::uint32_t>(dk), 5);
      w.put(static_cast<std::uint32_t>(static_cast<int>(best_d) - dist_base[dk]), dist_extra[dk]);
      for (std::size_t k2 = 0; k2 < best; ++k2) insert(i + k2);
      i += best;
    } else {
      detail::put_literal(w, data[i]);
      insert(i);
      ++i;
    }
  }
  detail::put_literal(w, 256);
  w.flush();
  std::uint32_t s1 = 1, s2 = 0;
  for (std::uint8_t b : data) {
    s1 = (s1 + b) % 65521;
    s2 = (s2 + s1) % 65521;
  }
  const std::uint32_t adler = (s2 << 16) | s1;
  for (int k = 3; k >= 0; --k) w.out.push_back(static_cast<std::uint8_t>((adler >> (8 * k)) & 0xff));
  return w.out;
}

/// PNG file bytes of `img` (8-bit RGB).
[[nodiscard]] inline std::vector<std::uint8_t> encode_png(const Image& img) {
  std::vector<std::uint8_t> raw;
  const auto W = static_cast<std::size_t>(img.width), H = static_cast<std::size_t>(img.height);
  raw.reserve(H * (W * 3 + 1));
  for (std::size_t y = 0; y < H; ++y) {
    raw.push_back(1);  // filter "Sub"
    const std::uint8_t* row = img.rgb.data() + y * W * 3;
    for (std::size_t x = 0; x < W * 3; ++x) raw.push_back(static_cast<std::uint8_t>(row[x] - (x >= 3 ? row[x - 3] : 0)));
  }
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  auto be32 = [](std::vector<std::uint8_t>& v, std::uint32_t x) {
    for (int k = 3; k >= 0; --k) v.push_back(static_cast<std::uint8_t>((x >> (8 * k)) & 0xff));
  };
  auto chunk = [&](const char* type, const std::vector<std::uint8_t>& body) {
    be32(png, static_cast<std::uint32_t>(body.size()));
    std::vector<std::uint8_t> tb(type, type + 4);
    tb.insert(tb.end(), body.begin(), body.end());
    png.insert(png.end(), tb.begin(), tb.end());
    be32(png, detail::crc32(tb.data(), tb.size()) ^ 0xffffffffu);
  };
  std::vector<std::uint8_t> ihdr;
  be32(ihdr, static_cast<std::uint32_t>(img.width));
  be32(ihdr, static_cast<std::uint32_t>(img.height));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8-bit, RGB, deflate, adaptive filtering, no interlace
  chunk("IHDR", ihdr);
  chunk("IDAT", zlib_compress(raw));
  chunk("IEND", {});
  return png;
}

/// Rasterise `d` (polygons and outlines, `supersample`^2 samples per pixel).
[[nodiscard]] inline Image rasterize(const Drawing& d, int supersample = 3) {
  const int S = std::clamp(supersample, 1, 8);
  const int W = d.width * S, H = d.height * S;
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(W) * static_cast<std::size_t>(H) * 3);
  for (std::size_t i = 0; i < buf.size(); i += 3) {
    buf[i] = d.background.r;
    buf[i + 1] = d.background.g;
    buf[i + 2] = d.background.b;
  }
  for (const auto& p : d.polygons) {
    std::vector<Eigen::Vector2d> q;
    for (const auto& x : p.points) q.push_back(x * S);
    detail::fill_convex(buf, W, H, q, p.fill);
    for (const auto& [a, b] : p.outline)
      detail::fill_convex(buf, W, H, detail::thick_segment(q[static_cast<std::size_t>(a)], q[static_cast<std::size_t>(b)], d.edge_width * S), d.edge);
  }
  Image img;
  img.width = d.width;
  img.height = d.height;
  img.rgb.assign(static_cast<std::size_t>(d.width) * static_cast<std::size_t>(d.height) * 3, 0);
  for (int y = 0; y < d.height; ++y)
    for (int x = 0; x < d.width; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int sy = 0; sy < S; ++sy)
          for (int sx = 0; sx < S; ++sx)
            sum += buf[(static_cast<std::size_t>(y * S + sy) * static_cast<std::size_t>(W) + static_cast<std::size_t>(x * S + sx)) * 3 + static_cast<std::size_t>(c)];
        img.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(d.width) + static_cast<std::size_t>(x)) * 3 + static_cast<std::size_t>(c)] =
            static_cast<std::uint8_t>((sum + S * S / 2) / (S * S));
      }
  return img;
}

/// Write `bytes` to `path`. @throws InputError `plankton.viewer.io.write`.
inline void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary);
  if (!f || !f.write(bytes.data(), static_cast<std::streamsize>(bytes.size())))
    plankton::detail::throw_input_error("plankton.viewer.io.write", {path.string(), 0, 0, ""}, "cannot write the file");
}

}  // namespace plankton::viewer
