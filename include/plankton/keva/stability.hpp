// SPDX-License-Identifier: MIT
/// @file keva/stability.hpp
/// Static stability of a plank assembly (the finished structure or any intermediate stage of a build order).
///
/// Model: rigid planks of uniform density under gravity, unilateral contact forces with Coulomb friction at
/// the vertices of each contact polygon, the friction cone linearised by an inscribed pyramid of `cone_sides`
/// generators (conservative). The assembly is stable iff the contact forces can balance every plank's weight
/// (force and moment equilibrium): a linear feasibility problem in the generator weights lambda >= 0,
///   sum_c sum_l +-lambda_cl (n + mu t_l) = w_b e_z,  sum_c sum_l +-(p_c - g_b) x lambda_cl (n + mu t_l) = 0
/// for every plank b, solved with GLPK's simplex (the formulation of Whiting, Ochsendorf and Durand,
/// "Procedural modeling of structurally-sound masonry buildings", SIGGRAPH Asia 2009, eq. 1-3; the pyramid
/// linearisation as in Trinkle et al. 1997). A centre-of-mass-over-support-polygon test runs first as a fast
/// necessary check: for every plank whose "carried set" (itself and everything resting on it, transitively)
/// touches the rest only through that plank's own bottom contacts, the set's centre of mass must project into
/// the convex hull of those contacts.
#pragma once

#include <plankton/keva/contacts.hpp>
#include <plankton/keva/structure.hpp>

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace plankton::keva {

/// Parameters of the stability test.
struct StabilityOptions {
  double friction = 0.5;   ///< Coulomb coefficient (wood on wood: 0.3 - 0.6)
  int cone_sides = 4;      ///< generators of the inscribed friction pyramid (>= 3)
  bool com_check = true;   ///< run the centre-of-mass test first (a fast necessary condition)
  bool lp = true;          ///< solve the contact-force LP (false: only the necessary centre-of-mass test)
};

/// Why an assembly is unstable.
enum class Instability : unsigned char {
  none,            ///< stable
  unsupported,     ///< a plank's supports are missing (intermediate stage out of support order)
  com_outside,     ///< a carried set's centre of mass lies outside its support polygon
  no_equilibrium,  ///< the contact-force LP is infeasible
};

/// Verdict of one stability check.
struct StabilityResult {
  bool stable = true;                      ///< true when static equilibrium is possible
  Instability reason = Instability::none;  ///< why not
  std::optional<std::size_t> plank;        ///< the plank blamed (unsupported / COM test), if known
  double com_excess = 0;                   ///< COM test: distance (m) outside the support polygon
  std::string message;                     ///< human-readable explanation (empty when stable)
  int lp_rows = 0, lp_cols = 0;            ///< size of the LP that was solved (0 if not reached)
};

namespace detail {

inline std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 1e-18) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(h[k - 1] - h[k - 2], p[i - 1] - h[k - 2]) <= 1e-18) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

/// Signed distance-like measure of `q` outside a counter-clockwise convex polygon (<= 0 inside).
inline double outside(const std::vector<Vec2>& hull, const Vec2& q) noexcept {
  double d = -1e300;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
    const double len = (b - a).norm();
    if (len <= 0) continue;
    d = std::max(d, -cross2(b - a, q - a) / len);
  }
  return d;
}

struct GlpkProblem {
  glp_prob* p = glp_create_prob();
  GlpkProblem() = default;
  GlpkProblem(const GlpkProblem&) = delete;
  GlpkProblem& operator=(const GlpkProblem&) = delete;
  ~GlpkProblem() { glp_delete_prob(p); }
};

}  // namespace detail

/// Stability of the sub-assembly `present` (one flag per plank) of an analysed structure.
[[nodiscard]] inline StabilityResult check_stability(const Structure& s, const Analysis& a,
                                                     const std::vector<char>& present,
                                                     const StabilityOptions& opt = {}) {
  const std::size_t n = s.planks.size();
  StabilityResult r;
  auto is = [&](int j) { return j < 0 || (static_cast<std::size_t>(j) < n && present[static_cast<std::size_t>(j)]); };
  // 1. every present plank has a present support
  for (std::size_t i = 0; i < n; ++i) {
    if (!present[i]) continue;
    bool any = false;
    for (int j : a.supports[i]) any = any || is(j);
    if (!any) {
      r.stable = false;
      r.reason = Instability::unsupported;
      r.plank = i;
      r.message = "plank '" + s.planks[i].name + "' is placed before any of its supports";
      return r;
    }
  }
  std::vector<Vec3> com(n);
  for (std::size_t i = 0; i < n; ++i) com[i] = s.planks[i].pose.translation();
  const double w = 1.0;  // one size, uniform density: every plank weighs one unit
  // 2. centre of mass over the support polygon (necessary)
  if (opt.com_check) {
    std::vector<std::vector<std::size_t>> carried(n);
    for (std::size_t i = 0; i < n; ++i)
      if (present[i])
        for (int j : a.supports[i])
          if (j >= 0 && is(j)) carried[static_cast<std::size_t>(j)].push_back(i);
    auto check_set = [&](const std::vector<char>& in, const std::vector<Vec2>& support_pts,
                         std::optional<std::size_t> root) -> bool {
      Vec2 g(0, 0);
      double m = 0;
      for (std::size_t k = 0; k < n; ++k)
        if (in[k]) g += w * Vec2(com[k].x(), com[k].y()), m += w;
      if (m == 0) return true;
      g /= m;
      const auto hull = detail::convex_hull(support_pts);
      if (hull.size() < 3) return true;  // degenerate: leave it to the LP
      const double d = detail::outside(hull, g);
      if (d > 1e-9) {
        r.stable = false;
        r.reason = Instability::com_outside;
        r.plank = root;
        r.com_excess = d;
        const std::size_t cnt = static_cast<std::size_t>(m / w + 0.5);
        r.message = root ? "the centre of mass of plank '" + s.planks[*root].name + "' and the " +
                               std::to_string(cnt - 1) + " plank(s) it carries lies " + detail::mm(d) +
                               " outside its support polygon"
                         : "the centre of mass of the assembly lies " + detail::mm(d) +
                               " outside its footprint on the table";
        return false;
      }
      return true;
    };
    {  // whole assembly on the table
      std::vector<Vec2> pts;
      for (const auto& c : a.contacts)
        if (c.below < 0 && present[c.above]) pts.insert(pts.end(), c.polygon.begin(), c.polygon.end());
      if (!check_set(present, pts, std::nullopt)) return r;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!present[i] || a.on_table(i)) continue;
      std::vector<char> in(n, 0);
      std::vector<std::size_t> stack{i};
      in[i] = 1;
      while (!stack.empty()) {
        const std::size_t k = stack.back();
        stack.pop_back();
        for (std::size_t c : carried[k])
          if (!in[c]) in[c] = 1, stack.push_back(c);
      }
      bool closed = true;  // members other than i rest only on members
      for (std::size_t k = 0; k < n && closed; ++k)
        if (in[k] && k != i)
          for (int j : a.supports[k])
            if (is(j) && (j < 0 || !in[static_cast<std::size_t>(j)])) closed = false;
      if (!closed) continue;
      std::vector<Vec2> pts;
      for (const auto& c : a.contacts)
        if (c.above == i && is(c.below)) pts.insert(pts.end(), c.polygon.begin(), c.polygon.end());
      if (!check_set(in, pts, i)) return r;
    }
  }
  if (!opt.lp) return r;
  // 3. contact-force LP
  std::vector<int> row_of(n, -1);
  int rows = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (present[i]) row_of[i] = rows, rows += 6;
  const int L = std::max(3, opt.cone_sides);
  std::vector<Vec3> dirs(static_cast<std::size_t>(L));
  for (int l = 0; l < L; ++l) {
    const double t = 2.0 * 3.14159265358979323846 * l / L;
    dirs[static_cast<std::size_t>(l)] = Vec3(opt.friction * std::cos(t), opt.friction * std::sin(t), 1.0);
  }
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  int cols = 0;
  auto put = [&](int row, int col, double v) {
    if (std::abs(v) < 1e-15) return;
    ia.push_back(row + 1);
    ja.push_back(col);
    ar.push_back(v);
  };
  constexpr double mm_per_m = 1000.0;  // moments in unit-weight x mm keeps the LP well scaled
  for (const auto& c : a.contacts) {
    if (!present[c.above] || !is(c.below)) continue;
    for (const Vec2& v : c.polygon) {
      const Vec3 p(v.x(), v.y(), c.z);
      for (const Vec3& d : dirs) {
        ++cols;
        const int ra = row_of[c.above];
        const Vec3 ma = ((p - com[c.above]) * mm_per_m).cross(d);
        for (int k = 0; k < 3; ++k) put(ra + k, cols, d[k]), put(ra + 3 + k, cols, ma[k]);
        if (c.below >= 0) {
          const int rb = row_of[static_cast<std::size_t>(c.below)];
          const Vec3 mb = ((p - com[static_cast<std::size_t>(c.below)]) * mm_per_m).cross(-d);
          for (int k = 0; k < 3; ++k) put(rb + k, cols, -d[k]), put(rb + 3 + k, cols, mb[k]);
        }
      }
    }
  }
  r.lp_rows = rows;
  r.lp_cols = cols;
  if (rows == 0) return r;
  glp_term_out(GLP_OFF);
  detail::GlpkProblem lp;
  glp_set_obj_dir(lp.p, GLP_MIN);
  glp_add_rows(lp.p, rows);
  for (std::size_t i = 0; i < n; ++i)
    if (present[i])
      for (int k = 0; k < 6; ++k) {
        const double rhs = (k == 2) ? w : 0.0;
        glp_set_row_bnds(lp.p, row_of[i] + k + 1, GLP_FX, rhs, rhs);
      }
  if (cols > 0) {
    glp_add_cols(lp.p, cols);
    for (int j = 1; j <= cols; ++j) {
      glp_set_col_bnds(lp.p, j, GLP_LO, 0.0, 0.0);
      glp_set_obj_coef(lp.p, j, 0.0);  // pure feasibility: every basis is dual feasible
    }
    glp_load_matrix(lp.p, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  }
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_OFF;
  parm.meth = GLP_DUALP;  // with a zero objective the dual simplex only repairs primal infeasibility
  const int ret = cols > 0 ? glp_simplex(lp.p, &parm) : GLP_ENOPFS;
  const int st = cols > 0 ? glp_get_status(lp.p) : GLP_NOFEAS;
  const bool feasible = ret == 0 && (st == GLP_OPT || st == GLP_FEAS);
  if (!feasible) {
    r.stable = false;
    r.reason = Instability::no_equilibrium;
    r.message = "no contact forces within the friction cones (mu = " + std::to_string(opt.friction) +
                ") hold every plank in equilibrium";
  }
  return r;
}

/// Stability of the whole analysed structure.
[[nodiscard]] inline StabilityResult check_stability(const Structure& s, const Analysis& a,
                                                     const StabilityOptions& opt = {}) {
  return check_stability(s, a, std::vector<char>(s.planks.size(), 1), opt);
}

/// Result of checking every intermediate assembly of a build order.
struct OrderCheck {
  bool stable = true;                        ///< every stage is stable
  std::optional<std::size_t> first_unstable; ///< 0-based stage k: the assembly order[0..k] is the first unstable one
  StabilityResult result;                    ///< the verdict at that stage
};

/// Incremental stage checker: planks are added one at a time and the contact-force LP is extended by the new
/// plank's six equilibrium rows and its contacts' columns, then re-solved from the previous basis (dual simplex,
/// warm start), so checking all n stages of an order costs far less than n independent LPs.
class StageChecker {
 public:
  /// Prepare for `s` and its analysis `a` (both must outlive the checker).
  StageChecker(const Structure& s, const Analysis& a, const StabilityOptions& opt = {})
      : s_(s), a_(a), opt_(opt), present_(s.planks.size(), 0), row_of_(s.planks.size(), -1) {
    glp_term_out(GLP_OFF);
    glp_set_obj_dir(lp_.p, GLP_MIN);
    const int L = std::max(3, opt.cone_sides);
    for (int l = 0; l < L; ++l) {
      const double t = 2.0 * 3.14159265358979323846 * l / L;
      dirs_.emplace_back(opt.friction * std::cos(t), opt.friction * std::sin(t), 1.0);
    }
  }
  /// Add plank `p` and return the verdict for the assembly placed so far.
  StabilityResult add(std::size_t p) {
    const std::size_t n = s_.planks.size();
    present_[p] = 1;
    StabilityOptions screen = opt_;
    screen.lp = false;
    StabilityResult r = check_stability(s_, a_, present_, screen);  // support + centre-of-mass tests
    // extend the LP even when the screen failed, so later stages stay consistent
    const int row0 = glp_get_num_rows(lp_.p);
    glp_add_rows(lp_.p, 6);
    row_of_[p] = row0;
    for (int k = 0; k < 6; ++k) glp_set_row_bnds(lp_.p, row0 + k + 1, GLP_FX, k == 2 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0);
    auto is = [&](int j) { return j < 0 || present_[static_cast<std::size_t>(j)]; };
    for (const auto& c : a_.contacts) {
      const bool mine = (c.above == p && is(c.below)) || (c.below == static_cast<int>(p) && present_[c.above]);
      if (!mine) continue;
      for (const Vec2& v : c.polygon) {
        const Vec3 q(v.x(), v.y(), c.z);
        for (const Vec3& d : dirs_) {
          std::vector<int> idx{0};
          std::vector<double> val{0.0};
          auto put = [&](int row, double x) {
            if (std::abs(x) > 1e-15) idx.push_back(row + 1), val.push_back(x);
          };
          const int ra = row_of_[c.above];
          const Vec3 ma = ((q - s_.planks[c.above].pose.translation()) * 1000.0).cross(d);
          for (int k = 0; k < 3; ++k) put(ra + k, d[k]), put(ra + 3 + k, ma[k]);
          if (c.below >= 0) {
            const std::size_t b = static_cast<std::size_t>(c.below);
            const Vec3 mb = ((q - s_.planks[b].pose.translation()) * 1000.0).cross(-d);
            for (int k = 0; k < 3; ++k) put(row_of_[b] + k, -d[k]), put(row_of_[b] + 3 + k, mb[k]);
          }
          const int col = glp_add_cols(lp_.p, 1);
          glp_set_col_bnds(lp_.p, col, GLP_LO, 0.0, 0.0);
          glp_set_mat_col(lp_.p, col, static_cast<int>(idx.size()) - 1, idx.data(), val.data());
        }
      }
    }
    if (!r.stable) return r;
    (void)n;
    r.lp_rows = glp_get_num_rows(lp_.p);
    r.lp_cols = glp_get_num_cols(lp_.p);
    bool feasible = false;
    if (r.lp_cols > 0) {
      glp_smcp parm;
      glp_init_smcp(&parm);
      parm.msg_lev = GLP_MSG_OFF;
      parm.presolve = GLP_OFF;
      parm.meth = GLP_DUALP;
      int ret = glp_simplex(lp_.p, &parm);
      if (ret == GLP_EBADB || ret == GLP_ESING || ret == GLP_ECOND) {
        glp_std_basis(lp_.p);
        ret = glp_simplex(lp_.p, &parm);
      }
      const int st = glp_get_status(lp_.p);
      feasible = ret == 0 && (st == GLP_OPT || st == GLP_FEAS);
    }
    if (!feasible) {
      r.stable = false;
      r.reason = Instability::no_equilibrium;
      r.message = "no contact forces within the friction cones (mu = " + std::to_string(opt_.friction) +
                  ") hold every plank in equilibrium";
    }
    return r;
  }

 private:
  const Structure& s_;
  const Analysis& a_;
  StabilityOptions opt_;
  std::vector<char> present_;
  std::vector<int> row_of_;
  std::vector<Vec3> dirs_;
  detail::GlpkProblem lp_;
};

/// Check the assemblies order[0..k] for k = 0, 1, ... (stops at the first unstable stage).
[[nodiscard]] inline OrderCheck check_order(const Structure& s, const Analysis& a,
                                            const std::vector<std::size_t>& order,
                                            const StabilityOptions& opt = {}) {
  OrderCheck out;
  StageChecker checker(s, a, opt);
  for (std::size_t k = 0; k < order.size(); ++k) {
    StabilityResult r = checker.add(order[k]);
    if (!r.stable) {
      out.stable = false;
      out.first_unstable = k;
      out.result = std::move(r);
      return out;
    }
  }
  return out;
}

/// The naive build order: by layer, then by index (what a support-only planner may produce).
[[nodiscard]] inline std::vector<std::size_t> layer_order(const Analysis& a) {
  std::vector<std::size_t> order;
  for (const auto& l : a.layers) order.insert(order.end(), l.begin(), l.end());
  return order;
}

/// Repair a build order so that every intermediate assembly is stable: walk the order and, whenever the
/// next plank would make the assembly unstable (or is not yet supported), postpone it and try the following
/// planks first (greedy, stable as possible to the given order). Returns nullopt when no plank can be added
/// to some stable stage (the structure needs temporary support: scaffolding or two planks placed at once).
[[nodiscard]] inline std::optional<std::vector<std::size_t>> repair_order(const Structure& s, const Analysis& a,
                                                                          std::vector<std::size_t> order,
                                                                          const StabilityOptions& opt = {}) {
  const std::size_t n = s.planks.size();
  std::vector<char> present(n, 0);
  std::vector<std::size_t> out;
  while (!order.empty()) {
    bool progressed = false;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const std::size_t p = order[k];
      bool supported = true;  // the abstract model puts a plank down only once all its supports are placed
      for (int j : a.supports[p]) supported = supported && (j < 0 || present[static_cast<std::size_t>(j)]);
      if (!supported) continue;
      present[p] = 1;
      if (check_stability(s, a, present, opt).stable) {
        out.push_back(p);
        order.erase(order.begin() + static_cast<std::ptrdiff_t>(k));
        progressed = true;
        break;
      }
      present[p] = 0;
    }
    if (!progressed) return std::nullopt;
  }
  return out;
}

}  // namespace plankton::keva
