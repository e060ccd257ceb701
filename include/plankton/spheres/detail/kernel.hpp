// SPDX-License-Identifier: MIT
/// @file spheres/detail/kernel.hpp
/// The batched kernels, written once over a lane type (`F1`, `F8`, `F8Scalar`): FK of the moving links, sphere
/// placement, sphere-vs-obstacle tests and the collision scan (sphere-tree descents from the coarse spheres down).
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include <plankton/spheres/environment.hpp>
#include <plankton/spheres/lanes.hpp>
#include <plankton/spheres/model.hpp>

namespace plankton::spheres::detail {

/// Pose of one link in every lane: rotation row-major, translation.
template <class V>
struct Frame {
  V r[9];  ///< rotation
  V t[3];  ///< translation
};

/// First collision found by a scan (group indices into `SphereRobot::groups()`).
struct Hit {
  int group = -1;     ///< robot sphere group
  int other = -1;     ///< other group (self-collision), or -1
  int obstacle = -1;  ///< obstacle index, or -1
};

/// Per-lane-type scratch: body frames and sphere centres (tree nodes and fine spheres), placed lazily per
/// evaluation (a stamp per node says whether its centre and, for a leaf, its fine spheres are placed).
template <class V>
struct Workspace {
  std::vector<Frame<V>> frames;          ///< per link
  std::vector<V> x, y, z;                ///< fine sphere centres
  std::vector<V> nx, ny, nz;             ///< tree-node centres
  std::vector<std::uint32_t> placed;     ///< per node: stamp of the last placement of its centre
  std::vector<std::uint32_t> leaf_placed;///< per node: stamp of the last placement of its fine spheres (leaves)
  std::vector<std::uint32_t> body_stamp; ///< per (body, obstacle): stamp of the last body-sphere test
  std::vector<typename V::Mask> body_hit;///< per (body, obstacle): its lanes (valid when the stamp is current)
  std::size_t obstacles = 0;             ///< obstacle count `body_stamp` is laid out for
  std::uint32_t stamp = 0;               ///< current evaluation

  /// Sized for `m`; frames of the links that do not move are set once.
  explicit Workspace(const SphereRobot& m)
      : frames(static_cast<std::size_t>(m.link_count())), x(m.fine().size()), y(m.fine().size()), z(m.fine().size()),
        nx(m.nodes().size()), ny(m.nodes().size()), nz(m.nodes().size()), placed(m.nodes().size(), 0),
        leaf_placed(m.nodes().size(), 0) {
    for (int l = 0; l < m.link_count(); ++l) {
      const auto& p = m.static_pose(l);
      for (int i = 0; i < 9; ++i) frames[static_cast<std::size_t>(l)].r[i] = V::all(p[static_cast<std::size_t>(i)]);
      for (int i = 0; i < 3; ++i) frames[static_cast<std::size_t>(l)].t[i] = V::all(p[static_cast<std::size_t>(9 + i)]);
    }
  }
};

/// FK of the first link of every rigid body (`SphereRobot::fk_ops`) for the configurations in `q` (one lane vector
/// per joint); other links have no frame here (their spheres are given in their body's frame).
template <class V>
inline void forward_kinematics(const SphereRobot& m, const V* q, Workspace<V>& ws) noexcept {
  for (const FkOp& op : m.fk_ops()) {
    Frame<V>& f = ws.frames[static_cast<std::size_t>(op.link)];
    const float* C = op.c.data();
    if (op.parent < 0) {
      for (int i = 0; i < 9; ++i) f.r[i] = V::all(C[i]);
      for (int i = 0; i < 3; ++i) f.t[i] = V::all(C[9 + i]);
    } else {
      const Frame<V>& P = ws.frames[static_cast<std::size_t>(op.parent)];
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
          f.r[3 * r + c] = P.r[3 * r] * V::all(C[c]) + P.r[3 * r + 1] * V::all(C[3 + c]) + P.r[3 * r + 2] * V::all(C[6 + c]);
        f.t[r] = P.r[3 * r] * V::all(C[9]) + P.r[3 * r + 1] * V::all(C[10]) + P.r[3 * r + 2] * V::all(C[11]) + P.t[r];
      }
    }
    if (op.q < 0) continue;
    V v = q[op.q];
    if (op.multiplier != 1.0f || op.offset != 0.0f) v = v * V::all(op.multiplier) + V::all(op.offset);
    if (op.motion == Motion::translate) {
      for (int r = 0; r < 3; ++r)
        f.t[r] = f.t[r] + (f.r[3 * r] * V::all(op.dir[0]) + f.r[3 * r + 1] * V::all(op.dir[1]) + f.r[3 * r + 2] * V::all(op.dir[2])) * v;
      continue;
    }
    V s, c;
    sincos(v, s, c);
    if (op.motion == Motion::rotate_axis) {  // R * Rot_k(theta): two columns change
      if (op.sign < 0) s = -s;
      const int i = (op.axis + 1) % 3, j = (op.axis + 2) % 3;
      for (int r = 0; r < 3; ++r) {
        const V a = f.r[3 * r + i], b = f.r[3 * r + j];
        f.r[3 * r + i] = c * a + s * b;
        f.r[3 * r + j] = c * b - s * a;
      }
      continue;
    }
    // Rodrigues: Rot = I + s K + (1 - c) K^2, K = [dir]x
    const float x = op.dir[0], y = op.dir[1], z = op.dir[2];
    const float K[9] = {0, -z, y, z, 0, -x, -y, x, 0};
    float K2[9];
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) K2[3 * r + k] = K[3 * r] * K[k] + K[3 * r + 1] * K[3 + k] + K[3 * r + 2] * K[6 + k];
    const V omc = V::all(1.0f) - c;
    V Rm[9];
    for (int i = 0; i < 9; ++i) Rm[i] = V::all(i % 4 == 0 ? 1.0f : 0.0f) + s * V::all(K[i]) + omc * V::all(K2[i]);
    for (int r = 0; r < 3; ++r) {
      const V a0 = f.r[3 * r], a1 = f.r[3 * r + 1], a2 = f.r[3 * r + 2];
      for (int k = 0; k < 3; ++k) f.r[3 * r + k] = a0 * Rm[k] + a1 * Rm[3 + k] + a2 * Rm[6 + k];
    }
  }
}

/// Centre of a sphere given in a link frame, in the world.
template <class V>
inline void place(const Frame<V>& f, const float* c, V& x, V& y, V& z) noexcept {
  const V cx = V::all(c[0]), cy = V::all(c[1]), cz = V::all(c[2]);
  x = f.r[0] * cx + f.r[1] * cy + f.r[2] * cz + f.t[0];
  y = f.r[3] * cx + f.r[4] * cy + f.r[5] * cz + f.t[1];
  z = f.r[6] * cx + f.r[7] * cy + f.r[8] * cz + f.t[2];
}

/// Lanes whose sphere (x, y, z, r) touches obstacle `o`.
template <class V>
inline typename V::Mask touches(const Obstacle& o, V x, V y, V z, V r) noexcept {
  const V dx = x - V::all(o.c[0]), dy = y - V::all(o.c[1]), dz = z - V::all(o.c[2]);
  const V zero = V::all(0.0f);
  switch (o.kind) {
    case ObstacleKind::sphere: {
      const V rr = r + V::all(o.radius);
      return dx * dx + dy * dy + dz * dz <= rr * rr;
    }
    case ObstacleKind::box: {
      V d2 = zero;
      for (int k = 0; k < 3; ++k) {
        const V l = dx * V::all(o.r[k]) + dy * V::all(o.r[3 + k]) + dz * V::all(o.r[6 + k]);
        const V e = max(abs(l) - V::all(o.half[static_cast<std::size_t>(k)]), zero);
        d2 = d2 + e * e;
      }
      return d2 <= r * r;
    }
    case ObstacleKind::cylinder: {
      const V a = dx * V::all(o.r[2]) + dy * V::all(o.r[5]) + dz * V::all(o.r[8]);
      const V rho = sqrt(max(dx * dx + dy * dy + dz * dz - a * a, zero));
      const V ea = max(abs(a) - V::all(o.half[2]), zero), er = max(rho - V::all(o.radius), zero);
      return ea * ea + er * er <= r * r;
    }
    case ObstacleKind::capsule: {
      const V a = dx * V::all(o.r[2]) + dy * V::all(o.r[5]) + dz * V::all(o.r[8]);
      const V ea = max(abs(a) - V::all(o.half[2]), zero);
      const V rr = r + V::all(o.radius);
      return max(dx * dx + dy * dy + dz * dz - a * a, zero) + ea * ea <= rr * rr;
    }
  }
  return zero < zero;
}

/// Lanes where two spheres touch.
template <class V>
inline typename V::Mask touches(V x0, V y0, V z0, V r0, V x1, V y1, V z1, V r1) noexcept {
  const V dx = x0 - x1, dy = y0 - y1, dz = z0 - z1, rr = r0 + r1;
  return dx * dx + dy * dy + dz * dz <= rr * rr;
}

/// Place the centre of tree node `k` of a link with frame `f` (once per evaluation).
template <class V>
inline void place_node(const SphereRobot& m, Workspace<V>& ws, const Frame<V>& f, std::size_t k) noexcept {
  if (ws.placed[k] >= ws.stamp) return;  // placed in this evaluation, or for good (`placed_for_good`)
  ws.placed[k] = ws.stamp;
  place(f, m.nodes()[k].s.data(), ws.nx[k], ws.ny[k], ws.nz[k]);
}

/// Place the fine spheres of leaf node `k` of a link with frame `f` (once per evaluation).
template <class V>
inline void place_leaf(const SphereRobot& m, Workspace<V>& ws, const Frame<V>& f, std::size_t k) noexcept {
  if (ws.leaf_placed[k] >= ws.stamp) return;
  ws.leaf_placed[k] = ws.stamp;
  const SphereNode& n = m.nodes()[k];
  for (int s = n.first; s < n.first + n.count; ++s) {
    const auto i = static_cast<std::size_t>(s);
    place(f, m.fine()[i].data(), ws.x[i], ws.y[i], ws.z[i]);
  }
}

/// Stamp of the spheres of links that never move: placed once, valid in every evaluation.
inline constexpr std::uint32_t placed_for_good = 0xffffffffu;

/// Start an evaluation: a new stamp. On the first evaluation and when the stamps wrap around, every stamp is reset
/// and the spheres of the links that never move are placed for good.
template <class V>
inline void next_evaluation(const SphereRobot& m, Workspace<V>& ws) noexcept {
  if (ws.stamp != 0 && ws.stamp + 1 != placed_for_good) {
    ++ws.stamp;
    return;
  }
  std::fill(ws.placed.begin(), ws.placed.end(), 0u);
  std::fill(ws.leaf_placed.begin(), ws.leaf_placed.end(), 0u);
  std::fill(ws.body_stamp.begin(), ws.body_stamp.end(), 0u);
  ws.stamp = 1;
  for (const LinkSpheres& g : m.groups()) {
    if (g.moving) continue;
    const Frame<V>& f = ws.frames[static_cast<std::size_t>(g.frame)];
    for (int n = g.node_first; n < g.node_first + g.node_count; ++n) {
      const auto k = static_cast<std::size_t>(n);
      place_node(m, ws, f, k);
      if (m.nodes()[k].leaf) place_leaf(m, ws, f, k);
      ws.placed[k] = placed_for_good;
      if (m.nodes()[k].leaf) ws.leaf_placed[k] = placed_for_good;
    }
  }
}

/// Depth of the explicit stacks of the tree descents (a node has at most 8 children; trees are a few levels deep).
inline constexpr int descent_stack = 512;

/// Lanes whose sphere (x, y, z, r) touches the bounding sphere of obstacle `o` (a cheap test before the exact one).
template <class V>
inline typename V::Mask near_bound(const Obstacle& o, V x, V y, V z, V r) noexcept {
  return touches(x, y, z, r, V::all(o.c[0]), V::all(o.c[1]), V::all(o.c[2]), V::all(o.bound));
}

/// Lanes where the sphere of body `b` touches obstacle `oi` (bounding sphere first, then the exact test), once per
/// evaluation and (body, obstacle).
template <class V>
inline typename V::Mask body_touches(const SphereRobot& m, Workspace<V>& ws, std::size_t b, const Obstacle& o,
                                     std::size_t oi) {
  const std::size_t k = b * ws.obstacles + oi;
  if (ws.body_stamp[k] == ws.stamp) return ws.body_hit[k];
  ws.body_stamp[k] = ws.stamp;
  const BodySpheres& body = m.bodies()[b];
  V x, y, z;
  place(ws.frames[static_cast<std::size_t>(body.frame)], body.s.data(), x, y, z);
  const V r = V::all(body.s[3]);
  auto hit = near_bound(o, x, y, z, r);
  if (any(hit)) hit = hit & touches(o, x, y, z, r);
  ws.body_hit[k] = hit;
  return hit;
}

/// Whether a descent that found `col` among the lanes `want` can stop: `stop_any` and some lane collides, or every
/// wanted lane collides.
template <class M>
inline bool settled(M col, M want, bool stop_any) noexcept {
  return stop_any ? any(col) : !any(andnot(want, col));
}

/// Lanes of `want` where group `g` touches obstacle `o`: descent of the link's sphere tree from the root (the coarse
/// sphere) through the nodes that touch `o` in a wanted lane not yet known to collide, to the fine spheres of the
/// leaves; it stops once `settled` (a lane already found colliding is never tested again).
template <class V>
inline typename V::Mask group_vs_obstacle(const SphereRobot& m, Workspace<V>& ws, std::size_t g, const Obstacle& o,
                                          typename V::Mask want, bool stop_any) noexcept {
  const LinkSpheres& gr = m.groups()[g];
  const Frame<V>& f = ws.frames[static_cast<std::size_t>(gr.frame)];
  typename V::Mask col = V::all(0.0f) < V::all(0.0f);
  int stack[descent_stack];
  int top = 0;
  stack[top++] = gr.root;
  while (top > 0) {
    const auto k = static_cast<std::size_t>(stack[--top]);
    const SphereNode& n = m.nodes()[k];
    place_node(m, ws, f, k);
    const auto live = andnot(want, col);
    const V r = V::all(n.s[3]);
    if (k == static_cast<std::size_t>(gr.root) && !any(near_bound(o, ws.nx[k], ws.ny[k], ws.nz[k], r) & live)) continue;
    if (!any(touches(o, ws.nx[k], ws.ny[k], ws.nz[k], r) & live)) continue;
    if (!n.leaf) {
      for (int c = n.first + n.count; c-- > n.first;) stack[top++] = c;
      continue;
    }
    place_leaf(m, ws, f, k);
    for (int s = n.first; s < n.first + n.count; ++s) {
      const auto i = static_cast<std::size_t>(s);
      col = col | (touches(o, ws.x[i], ws.y[i], ws.z[i], V::all(m.fine()[i][3])) & live);
    }
    if (settled(col, want, stop_any)) return col;
  }
  return col;
}

/// Lanes of `live` where the fine spheres of leaves `ka` (frame `fa`) and `kb` (frame `fb`) touch (each fine sphere
/// of `ka` is tested against `kb`'s sphere first).
template <class V>
inline typename V::Mask leaf_vs_leaf(const SphereRobot& m, Workspace<V>& ws, const Frame<V>& fa, std::size_t ka,
                                     const Frame<V>& fb, std::size_t kb, typename V::Mask live) noexcept {
  place_leaf(m, ws, fa, ka);
  place_leaf(m, ws, fb, kb);
  const SphereNode &na = m.nodes()[ka], &nb = m.nodes()[kb];
  const V rk = V::all(nb.s[3]);
  typename V::Mask col = V::all(0.0f) < V::all(0.0f);
  for (int s = na.first; s < na.first + na.count; ++s) {
    const auto p = static_cast<std::size_t>(s);
    const V rp = V::all(m.fine()[p][3]);
    if (!any(touches(ws.x[p], ws.y[p], ws.z[p], rp, ws.nx[kb], ws.ny[kb], ws.nz[kb], rk) & live)) continue;
    for (int t = nb.first; t < nb.first + nb.count; ++t) {
      const auto q = static_cast<std::size_t>(t);
      col = col | touches(ws.x[p], ws.y[p], ws.z[p], rp, ws.x[q], ws.y[q], ws.z[q], V::all(m.fine()[q][3]));
    }
    col = col & live;
  }
  return col;
}

/// Lanes of `want` where groups `a` and `b` touch: simultaneous descent of both sphere trees (the larger node of a
/// pair touching in a wanted lane not yet known to collide is split; pairs of leaves compare fine spheres); it stops
/// once `settled`.
template <class V>
inline typename V::Mask group_vs_group(const SphereRobot& m, Workspace<V>& ws, std::size_t a, std::size_t b,
                                       typename V::Mask want, bool stop_any) noexcept {
  const LinkSpheres &ga = m.groups()[a], &gb = m.groups()[b];
  const Frame<V>& fa = ws.frames[static_cast<std::size_t>(ga.frame)];
  const Frame<V>& fb = ws.frames[static_cast<std::size_t>(gb.frame)];
  typename V::Mask col = V::all(0.0f) < V::all(0.0f);
  std::pair<int, int> stack[descent_stack];
  int top = 0;
  place_node(m, ws, fa, static_cast<std::size_t>(ga.root));
  place_node(m, ws, fb, static_cast<std::size_t>(gb.root));
  auto touching = [&](std::size_t ka, std::size_t kb, typename V::Mask live) {
    return any(touches(ws.nx[ka], ws.ny[ka], ws.nz[ka], V::all(m.nodes()[ka].s[3]), ws.nx[kb], ws.ny[kb], ws.nz[kb],
                       V::all(m.nodes()[kb].s[3])) & live);
  };
  if (!touching(static_cast<std::size_t>(ga.root), static_cast<std::size_t>(gb.root), want)) return col;
  stack[top++] = {ga.root, gb.root};
  while (top > 0) {  // every pair on the stack touched when it was pushed
    const auto [ia, ib] = stack[--top];
    const auto ka = static_cast<std::size_t>(ia), kb = static_cast<std::size_t>(ib);
    const SphereNode &na = m.nodes()[ka], &nb = m.nodes()[kb];
    const auto live = andnot(want, col);
    if (na.leaf && nb.leaf) {
      col = col | leaf_vs_leaf(m, ws, fa, ka, fb, kb, live);
      if (settled(col, want, stop_any)) return col;
      continue;
    }
    if (nb.leaf || (!na.leaf && na.s[3] >= nb.s[3])) {
      for (int c = na.first + na.count; c-- > na.first;) {
        place_node(m, ws, fa, static_cast<std::size_t>(c));
        if (touching(static_cast<std::size_t>(c), kb, live)) stack[top++] = {c, ib};
      }
    } else {
      for (int c = nb.first + nb.count; c-- > nb.first;) {
        place_node(m, ws, fb, static_cast<std::size_t>(c));
        if (touching(ka, static_cast<std::size_t>(c), live)) stack[top++] = {ia, c};
      }
    }
  }
  return col;
}

/// Collision mask of the configurations in `q`: robot vs the obstacles `near[g]` of each moving group (after the
/// test of the group's body sphere when the body has several groups), then the self pairs; sphere-tree descents
/// down to the fine spheres. `stop_any`: return at the first colliding lane (motion checks); otherwise stop when
/// every lane collides. `hit` (optional) gets the first colliding pair.
template <class V>
inline typename V::Mask collide(const SphereRobot& m, const std::vector<Obstacle>& obs,
                                const std::vector<std::vector<int>>& near, const V* q, Workspace<V>& ws,
                                bool stop_any, Hit* hit) {
  forward_kinematics(m, q, ws);
  const std::size_t cache = m.bodies().size() * obs.size();
  if (ws.obstacles != obs.size() || ws.body_stamp.size() != cache) {
    ws.obstacles = obs.size();
    ws.body_stamp.assign(cache, 0);
    ws.body_hit.resize(cache);
  }
  next_evaluation(m, ws);
  const auto& groups = m.groups();
  typename V::Mask col = V::all(0.0f) < V::all(0.0f);
  const typename V::Mask all_lanes = V::all(0.0f) <= V::all(0.0f);
  const std::uint32_t full = (1u << V::width) - 1u;
  auto done = [&](int g, int other, int o) {
    if (hit && hit->group < 0 && any(col)) *hit = Hit{g, other, o};
    return any(col) && (stop_any || bits(col) == full);
  };
  for (std::size_t gi = groups.size(); gi-- > 0;) {  // distal links first: they meet obstacles most often
    if (!groups[gi].moving) continue;
    const auto b = static_cast<std::size_t>(groups[gi].body);
    const bool several = m.bodies()[b].groups.size() > 1;
    for (int oi : near[gi]) {
      const auto o = static_cast<std::size_t>(oi);
      const auto live = andnot(all_lanes, col);
      if (several && !any(body_touches(m, ws, b, obs[o], o) & live)) continue;
      col = col | group_vs_obstacle(m, ws, gi, obs[o], live, stop_any);
      if (done(static_cast<int>(gi), -1, oi)) return col;
    }
  }
  for (const auto& [a, b] : m.self_pairs()) {
    const auto ga = static_cast<std::size_t>(a), gb = static_cast<std::size_t>(b);
    col = col | group_vs_group(m, ws, ga, gb, andnot(all_lanes, col), stop_any);
    if (done(a, b, -1)) return col;
  }
  return col;
}

}  // namespace plankton::spheres::detail
