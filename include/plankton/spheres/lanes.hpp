// SPDX-License-Identifier: MIT
/// @file spheres/lanes.hpp
/// Lane types for the batched kernels: `F8` (8 floats in one GCC vector-extension register: AVX2 when compiled with
/// -mavx2, two SSE registers otherwise), `F8Scalar` (the scalar fallback: 8 floats in an array, lane loops) and `F1`
/// (one float, for single states). The kernels are written once over these types, so all three give the same answers
/// (same operations, same order). `sincos` is Cephes' single-precision sine/cosine (Moshier 1989: Cody-Waite
/// reduction by pi/2, minimax polynomials on [-pi/4, pi/4]), |error| < 2e-7 for |x| < 100. @sa docs/spheres.md
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace plankton::spheres {

/// Number of configurations in one batch.
inline constexpr int batch_width = 8;

/// One float (single-state kernels).
struct F1 {
  float v;  ///< the value
  static constexpr int width = 1;  ///< lanes
  using Mask = bool;               ///< lane mask
  /// All lanes = x.
  static F1 all(float x) noexcept { return {x}; }
  /// Lane l of `p` (width 1: p[0]).
  static F1 load(const float* p) noexcept { return {p[0]}; }
  friend F1 operator+(F1 a, F1 b) noexcept { return {a.v + b.v}; }
  friend F1 operator-(F1 a, F1 b) noexcept { return {a.v - b.v}; }
  friend F1 operator*(F1 a, F1 b) noexcept { return {a.v * b.v}; }
  friend F1 operator-(F1 a) noexcept { return {-a.v}; }
  friend bool operator<=(F1 a, F1 b) noexcept { return a.v <= b.v; }
  friend bool operator<(F1 a, F1 b) noexcept { return a.v < b.v; }
  friend F1 max(F1 a, F1 b) noexcept { return {a.v > b.v ? a.v : b.v}; }
  friend F1 abs(F1 a) noexcept { return {a.v < 0 ? -a.v : a.v}; }
  friend F1 sqrt(F1 a) noexcept { return {std::sqrt(a.v)}; }
  friend F1 select(bool m, F1 a, F1 b) noexcept { return m ? a : b; }
  /// Round towards zero to an integer-valued float, and that integer & 3 as lane masks q&1, q&2, (q+1)&2.
  friend void quadrant(F1 y, F1& k, bool& odd, bool& sneg, bool& cneg) noexcept {
    const auto t = static_cast<std::int32_t>(y.v);
    k = {static_cast<float>(t)};
    odd = (t & 1) != 0;
    sneg = (t & 2) != 0;
    cneg = ((t + 1) & 2) != 0;
  }
};
/// Any lane set.
[[nodiscard]] inline bool any(bool m) noexcept { return m; }
/// Lane bits of a mask.
[[nodiscard]] inline std::uint32_t bits(bool m) noexcept { return m ? 1u : 0u; }
/// Lanes of `a` not in `b`.
[[nodiscard]] inline bool andnot(bool a, bool b) noexcept { return a && !b; }

/// 8 floats in a GCC vector-extension register.
struct F8 {
  typedef float native __attribute__((vector_size(32)));           ///< 8 floats
  typedef std::int32_t native_int __attribute__((vector_size(32)));  ///< 8 ints (masks: 0 or -1)
  native v;  ///< the lanes
  static constexpr int width = 8;  ///< lanes
  /// Lane mask (0 or -1 per lane).
  struct Mask {
    native_int m;  ///< the lanes
    friend Mask operator|(Mask a, Mask b) noexcept { return {a.m | b.m}; }
    friend Mask operator&(Mask a, Mask b) noexcept { return {a.m & b.m}; }
    /// Lanes of `a` not in `b`.
    friend Mask andnot(Mask a, Mask b) noexcept { return {a.m & ~b.m}; }
  };
  /// All lanes = x.
  static F8 all(float x) noexcept { return {native{} + x}; }
  /// Load 8 floats.
  static F8 load(const float* p) noexcept {
    F8 r;
    std::memcpy(&r.v, p, sizeof(r.v));
    return r;
  }
  friend F8 operator+(F8 a, F8 b) noexcept { return {a.v + b.v}; }
  friend F8 operator-(F8 a, F8 b) noexcept { return {a.v - b.v}; }
  friend F8 operator*(F8 a, F8 b) noexcept { return {a.v * b.v}; }
  friend F8 operator-(F8 a) noexcept { return {-a.v}; }
  friend Mask operator<=(F8 a, F8 b) noexcept { return {a.v <= b.v}; }
  friend Mask operator<(F8 a, F8 b) noexcept { return {a.v < b.v}; }
  friend F8 max(F8 a, F8 b) noexcept { return {a.v > b.v ? a.v : b.v}; }
  friend F8 abs(F8 a) noexcept { return {a.v < 0 ? -a.v : a.v}; }
  friend F8 sqrt(F8 a) noexcept {
#if defined(__AVX__)
    return {__builtin_ia32_sqrtps256(a.v)};
#else
    F8 r;
    for (int i = 0; i < 8; ++i) r.v[i] = std::sqrt(a.v[i]);
    return r;
#endif
  }
  friend F8 select(Mask m, F8 a, F8 b) noexcept { return {m.m ? a.v : b.v}; }
  friend void quadrant(F8 y, F8& k, Mask& odd, Mask& sneg, Mask& cneg) noexcept {
    const native_int t = __builtin_convertvector(y.v, native_int);
    k = {__builtin_convertvector(t, native)};
    odd = {(t & 1) != 0};
    sneg = {(t & 2) != 0};
    cneg = {((t + 1) & 2) != 0};
  }
};
/// Any lane set.
[[nodiscard]] inline bool any(F8::Mask m) noexcept {
#if defined(__AVX__)
  typedef long long v4di __attribute__((vector_size(32)));
  return !__builtin_ia32_ptestz256(reinterpret_cast<v4di>(m.m), reinterpret_cast<v4di>(m.m));
#else
  std::uint64_t w[4];
  std::memcpy(w, &m.m, sizeof(w));
  return (w[0] | w[1] | w[2] | w[3]) != 0;
#endif
}
/// Lane bits of a mask (bit l = lane l).
[[nodiscard]] inline std::uint32_t bits(F8::Mask m) noexcept {
#if defined(__AVX__)
  return static_cast<std::uint32_t>(__builtin_ia32_movmskps256(reinterpret_cast<F8::native>(m.m)));
#else
  std::uint32_t b = 0;
  for (int i = 0; i < 8; ++i) b |= (m.m[i] != 0 ? 1u : 0u) << i;
  return b;
#endif
}

/// The scalar fallback: 8 floats in an array, every operation a lane loop (same answers as `F8`).
struct F8Scalar {
  float v[8];  ///< the lanes
  static constexpr int width = 8;  ///< lanes
  /// Lane mask.
  struct Mask {
    bool m[8];  ///< the lanes
    friend Mask operator|(Mask a, Mask b) noexcept { Mask r; for (int i = 0; i < 8; ++i) r.m[i] = a.m[i] || b.m[i]; return r; }
    friend Mask operator&(Mask a, Mask b) noexcept { Mask r; for (int i = 0; i < 8; ++i) r.m[i] = a.m[i] && b.m[i]; return r; }
    /// Lanes of `a` not in `b`.
    friend Mask andnot(Mask a, Mask b) noexcept { Mask r; for (int i = 0; i < 8; ++i) r.m[i] = a.m[i] && !b.m[i]; return r; }
  };
#define PLANKTON_SPHERES_LANEWISE(expr) F8Scalar r; for (int i = 0; i < 8; ++i) r.v[i] = (expr); return r
  /// All lanes = x.
  static F8Scalar all(float x) noexcept { PLANKTON_SPHERES_LANEWISE(x); }
  /// Load 8 floats.
  static F8Scalar load(const float* p) noexcept { PLANKTON_SPHERES_LANEWISE(p[i]); }
  friend F8Scalar operator+(F8Scalar a, F8Scalar b) noexcept { PLANKTON_SPHERES_LANEWISE(a.v[i] + b.v[i]); }
  friend F8Scalar operator-(F8Scalar a, F8Scalar b) noexcept { PLANKTON_SPHERES_LANEWISE(a.v[i] - b.v[i]); }
  friend F8Scalar operator*(F8Scalar a, F8Scalar b) noexcept { PLANKTON_SPHERES_LANEWISE(a.v[i] * b.v[i]); }
  friend F8Scalar operator-(F8Scalar a) noexcept { PLANKTON_SPHERES_LANEWISE(-a.v[i]); }
  friend F8Scalar max(F8Scalar a, F8Scalar b) noexcept { PLANKTON_SPHERES_LANEWISE(a.v[i] > b.v[i] ? a.v[i] : b.v[i]); }
  friend F8Scalar abs(F8Scalar a) noexcept { PLANKTON_SPHERES_LANEWISE(a.v[i] < 0 ? -a.v[i] : a.v[i]); }
  friend F8Scalar sqrt(F8Scalar a) noexcept { PLANKTON_SPHERES_LANEWISE(std::sqrt(a.v[i])); }
  friend F8Scalar select(Mask m, F8Scalar a, F8Scalar b) noexcept { PLANKTON_SPHERES_LANEWISE(m.m[i] ? a.v[i] : b.v[i]); }
#undef PLANKTON_SPHERES_LANEWISE
  friend Mask operator<=(F8Scalar a, F8Scalar b) noexcept { Mask r; for (int i = 0; i < 8; ++i) r.m[i] = a.v[i] <= b.v[i]; return r; }
  friend Mask operator<(F8Scalar a, F8Scalar b) noexcept { Mask r; for (int i = 0; i < 8; ++i) r.m[i] = a.v[i] < b.v[i]; return r; }
  friend void quadrant(F8Scalar y, F8Scalar& k, Mask& odd, Mask& sneg, Mask& cneg) noexcept {
    for (int i = 0; i < 8; ++i) {
      const auto t = static_cast<std::int32_t>(y.v[i]);
      k.v[i] = static_cast<float>(t);
      odd.m[i] = (t & 1) != 0;
      sneg.m[i] = (t & 2) != 0;
      cneg.m[i] = ((t + 1) & 2) != 0;
    }
  }
};
/// Any lane set.
[[nodiscard]] inline bool any(const F8Scalar::Mask& m) noexcept {
  bool r = false;
  for (bool b : m.m) r = r || b;
  return r;
}
/// Lane bits of a mask.
[[nodiscard]] inline std::uint32_t bits(const F8Scalar::Mask& m) noexcept {
  std::uint32_t b = 0;
  for (int i = 0; i < 8; ++i) b |= (m.m[i] ? 1u : 0u) << i;
  return b;
}

/// The batch lane type the checker uses: `F8`, or `F8Scalar` when `PLANKTON_SPHERES_SCALAR` is defined.
#if defined(PLANKTON_SPHERES_SCALAR)
using Batch = F8Scalar;
#else
using Batch = F8;
#endif

/// sin and cos of every lane (Cephes sinf/cosf: reduction by pi/2 in three parts, degree-7/8 polynomials).
template <class V>
inline void sincos(V x, V& s, V& c) noexcept {
  const V y = x * V::all(0.63661977236758134f);  // 2/pi
  V k;
  typename V::Mask odd, sneg, cneg;
  quadrant(y + select(y < V::all(0.0f), V::all(-0.5f), V::all(0.5f)), k, odd, sneg, cneg);
  const V r = ((x - k * V::all(1.5703125f)) - k * V::all(4.837512969970703125e-4f)) - k * V::all(7.54978995489188216e-8f);
  const V z = r * r;
  const V sp = r + r * z * (V::all(-1.6666654611e-1f) + z * (V::all(8.3321608736e-3f) + z * V::all(-1.9515295891e-4f)));
  const V cp = V::all(1.0f) - V::all(0.5f) * z +
               z * z * (V::all(4.166664568298827e-2f) + z * (V::all(-1.388731625493765e-3f) + z * V::all(2.443315711809948e-5f)));
  const V s0 = select(odd, cp, sp);
  const V c0 = select(odd, sp, cp);
  s = select(sneg, -s0, s0);
  c = select(cneg, -c0, c0);
}

}  // namespace plankton::spheres
