// SPDX-License-Identifier: MIT
// spheres/checker.hpp + environment.hpp: exact sphere-vs-primitive tests, SIMD / scalar / single-state kernels
// agreeing, raked motion checks equal to checking every state, the exact fallback, RRT-Connect on top, bad input.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <plankton/motion/checker.hpp>
#include <plankton/motion/rrt_connect.hpp>
#include <plankton/motion/space.hpp>
#include <plankton/spheres.hpp>
#include <plankton/spheres/detail/kernel.hpp>

using namespace plankton;
using namespace plankton::spheres;

namespace {

Pose random_pose(std::mt19937_64& g, double spread) {
  std::uniform_real_distribution<double> u(-1, 1);
  Pose p = Pose::Identity();
  p.translation() = Vec3(u(g), u(g), u(g)) * spread;
  p.linear() = Eigen::Quaterniond(u(g), u(g), u(g), u(g)).normalized().toRotationMatrix();
  return p;
}

/// Exact squared distance from point p to each primitive, in double.
double distance(const Obstacle& o, const Vec3& p) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = o.r[static_cast<std::size_t>(i)];
  const Vec3 l = R.transpose() * (p - Vec3(o.c[0], o.c[1], o.c[2]));
  switch (o.kind) {
    case ObstacleKind::sphere: return std::max(0.0, l.norm() - o.radius);
    case ObstacleKind::box: {
      const Vec3 h(o.half[0], o.half[1], o.half[2]);
      return (l.cwiseAbs() - h).cwiseMax(0.0).norm();
    }
    case ObstacleKind::cylinder: {
      const double rho = std::hypot(l.x(), l.y());
      return std::hypot(std::max(0.0, std::abs(l.z()) - o.half[2]), std::max(0.0, rho - o.radius));
    }
    case ObstacleKind::capsule: {
      const Vec3 c(0, 0, std::clamp(l.z(), -static_cast<double>(o.half[2]), static_cast<double>(o.half[2])));
      return std::max(0.0, (l - c).norm() - o.radius);
    }
  }
  return 0;
}

Environment random_environment(std::mt19937_64& g, int n) {
  Environment env;
  std::uniform_real_distribution<double> s(0.05, 0.4);
  for (int i = 0; i < n; ++i) {
    Pose p = random_pose(g, 0.9);
    p.translation() += Vec3(0.4, 0, 0.6);
    switch (i % 4) {
      case 0: env.add_box("box" + std::to_string(i), p, Vec3(s(g), s(g), s(g))); break;
      case 1: env.add_cylinder("cyl" + std::to_string(i), p, 0.5 * s(g), s(g)); break;
      case 2: env.add_sphere("sph" + std::to_string(i), p.translation(), 0.5 * s(g)); break;
      default: env.add_capsule("cap" + std::to_string(i), p, 0.3 * s(g), s(g)); break;
    }
  }
  return env;
}

template <int N>
Eigen::Matrix<double, N, 1> random_state(const SphereRobot& r, std::mt19937_64& g) {
  Eigen::Matrix<double, N, 1> q(r.dof());
  for (int j = 0; j < r.dof(); ++j)
    q(j) = std::uniform_real_distribution<double>(r.lower()[static_cast<std::size_t>(j)], r.upper()[static_cast<std::size_t>(j)])(g);
  return q;
}

}  // namespace

TEST_CASE("spheres: sphere-vs-primitive tests agree with exact distances", "[spheres][environment]") {
  std::mt19937_64 g(1);
  const Environment env = random_environment(g, 40);
  std::uniform_real_distribution<double> u(-1.5, 1.5), ur(0.005, 0.2);
  int hits = 0, total = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 p = Vec3(0.4, 0, 0.6) + Vec3(u(g), u(g), u(g));
    const double r = ur(g);
    for (const auto& o : env.obstacles()) {
      const double d = distance(o, p) - r;
      if (std::abs(d) < 1e-4) continue;  // float rounding band
      const bool t = spheres::detail::touches(o, F1::all(static_cast<float>(p.x())), F1::all(static_cast<float>(p.y())),
                                     F1::all(static_cast<float>(p.z())), F1::all(static_cast<float>(r)));
      REQUIRE(t == (d <= 0));
      hits += t ? 1 : 0;
      ++total;
    }
  }
  CHECK(hits > 1000);
  CHECK(hits < total);
}

namespace {
/// Collision masks of the three lane types on random states of `r`; returns how many states collide.
int compare_kernels(const SphereRobot& r, const Environment& env, std::mt19937_64& g, int rounds) {
  std::vector<std::vector<int>> near(r.groups().size());
  for (auto& n : near)
    for (std::size_t o = 0; o < env.size(); ++o) n.push_back(static_cast<int>(o));
  spheres::detail::Workspace<F8> w8(r);
  spheres::detail::Workspace<F8Scalar> ws(r);
  spheres::detail::Workspace<F1> w1(r);
  const int d = r.dof();
  int colliding = 0;
  for (int k = 0; k < rounds; ++k) {
    alignas(32) float lanes[16][8];
    for (int l = 0; l < 8; ++l) {
      const auto q = random_state<Eigen::Dynamic>(r, g);
      for (int j = 0; j < d; ++j) lanes[j][l] = static_cast<float>(q(j));
    }
    F8 q8[16];
    F8Scalar qs[16];
    for (int j = 0; j < d; ++j) {
      q8[j] = F8::load(lanes[j]);
      qs[j] = F8Scalar::load(lanes[j]);
    }
    const auto m8 = bits(spheres::detail::collide(r, env.obstacles(), near, q8, w8, false, nullptr));
    const auto ms = bits(spheres::detail::collide(r, env.obstacles(), near, qs, ws, false, nullptr));
    REQUIRE(m8 == ms);
    for (int l = 0; l < 8; ++l) {
      F1 q1[16];
      for (int j = 0; j < d; ++j) q1[j] = F1::all(lanes[j][l]);
      const bool c1 = spheres::detail::collide(r, env.obstacles(), near, q1, w1, true, nullptr);
      REQUIRE(c1 == (((m8 >> l) & 1u) != 0));
      colliding += c1 ? 1 : 0;
    }
  }
  return colliding;
}
}  // namespace

TEST_CASE("spheres: SIMD, scalar-fallback and single-state kernels give the same answers", "[spheres][checker]") {
  std::mt19937_64 g(2);
  const Environment env = random_environment(g, 6);
  const int panda = compare_kernels(SphereRobot(spheres::panda_data()), env, g, 300);
  CHECK(panda > 100);  // both outcomes occur
  CHECK(panda < 2300);
  (void)compare_kernels(SphereRobot(spheres::fetch_data()), env, g, 100);
  (void)compare_kernels(SphereRobot(spheres::yumi_data()), env, g, 100);
}

namespace {
/// Brute force in double over every fine sphere: 1 when some moving link's sphere (radius scaled by `k`) touches an
/// obstacle or two spheres of a self pair touch, else 0.
bool brute_force_collides(const SphereRobot& r, const Environment& env, const Eigen::VectorXd& q, double k) {
  std::vector<Pose> poses;
  r.link_poses(q.data(), poses);
  auto world = [&](const LinkSpheres& g, int s) {
    const auto& f = r.fine()[static_cast<std::size_t>(s)];
    return Vec3(poses[static_cast<std::size_t>(g.frame)] * Vec3(f[0], f[1], f[2]));
  };
  for (const auto& g : r.groups()) {
    if (!g.moving) continue;
    for (int s = g.first; s < g.first + g.count; ++s)
      for (const auto& o : env.obstacles())
        if (distance(o, world(g, s)) <= k * r.fine()[static_cast<std::size_t>(s)][3]) return true;
  }
  for (const auto& [a, b] : r.self_pairs()) {
    const auto &ga = r.groups()[static_cast<std::size_t>(a)], &gb = r.groups()[static_cast<std::size_t>(b)];
    for (int s = ga.first; s < ga.first + ga.count; ++s) {
      const Vec3 x = world(ga, s);
      for (int t = gb.first; t < gb.first + gb.count; ++t) {
        const double rr = r.fine()[static_cast<std::size_t>(s)][3] + r.fine()[static_cast<std::size_t>(t)][3];
        if ((x - world(gb, t)).norm() <= k * rr) return true;
      }
    }
  }
  return false;
}
}  // namespace

TEST_CASE("spheres: the tree descents (body spheres, lane masks, static links) equal brute force over every fine sphere",
          "[spheres][checker]") {
  std::mt19937_64 g(9);
  Environment env;
  env.add_box("table", Pose(Eigen::Translation3d(0.5, 0, 0.2)), Vec3(0.4, 0.8, 0.05));
  env.add_cylinder("post", Pose(Eigen::Translation3d(0.3, 0.4, 0.5)), 0.05, 0.6);
  env.add_capsule("bar", Pose(Eigen::Translation3d(-0.3, -0.4, 0.9)), 0.04, 0.5);
  for (const auto* d : {&spheres::panda_data(), &spheres::fetch_data()}) {
    const SphereRobot r(*d);
    INFO(r.name());
    std::vector<std::vector<int>> near(r.groups().size());
    for (auto& n : near)
      for (std::size_t o = 0; o < env.size(); ++o) n.push_back(static_cast<int>(o));
    spheres::detail::Workspace<F1> w1(r);
    int colliding = 0;
    const int states = r.name() == "fetch" ? 12 : 60;
    for (int k = 0; k < states; ++k) {
      const Eigen::VectorXd q = random_state<Eigen::Dynamic>(r, g);
      F1 q1[16];
      for (int j = 0; j < r.dof(); ++j) q1[j] = F1::all(static_cast<float>(q(j)));
      const bool c = spheres::detail::collide(r, env.obstacles(), near, q1, w1, false, nullptr);
      if (brute_force_collides(r, env, q, 1 - 1e-4)) REQUIRE(c);   // a clear hit is found
      if (!brute_force_collides(r, env, q, 1 + 1e-4)) REQUIRE_FALSE(c);  // a clear miss is free
      colliding += c ? 1 : 0;
    }
    INFO(colliding << " of " << states << " colliding");
    CHECK(colliding > 0);
    CHECK(colliding < states);
  }
}

TEST_CASE("spheres: the workspace stamps wrap around without stale sphere positions", "[spheres][checker]") {
  std::mt19937_64 g(4);
  const SphereRobot r(spheres::fetch_data());
  const Environment env = random_environment(g, 6);
  std::vector<std::vector<int>> near(r.groups().size());
  for (auto& n : near)
    for (std::size_t o = 0; o < env.size(); ++o) n.push_back(static_cast<int>(o));
  spheres::detail::Workspace<F1> wrapping(r);
  F1 q0[16];
  for (int j = 0; j < r.dof(); ++j) q0[j] = F1::all(0.0f);
  (void)spheres::detail::collide(r, env.obstacles(), near, q0, wrapping, false, nullptr);
  wrapping.stamp = spheres::detail::placed_for_good - 4;  // the next evaluations cross the wrap-around
  int differ = 0;
  for (int k = 0; k < 12; ++k) {
    const auto q = random_state<Eigen::Dynamic>(r, g);
    F1 q1[16];
    for (int j = 0; j < r.dof(); ++j) q1[j] = F1::all(static_cast<float>(q(j)));
    spheres::detail::Workspace<F1> fresh(r);
    const bool a = spheres::detail::collide(r, env.obstacles(), near, q1, wrapping, false, nullptr);
    const bool b = spheres::detail::collide(r, env.obstacles(), near, q1, fresh, false, nullptr);
    differ += a != b ? 1 : 0;
  }
  CHECK(differ == 0);
  CHECK(wrapping.stamp < 100);  // it did wrap
}

TEST_CASE("spheres: a raked motion check equals checking every state of the segment", "[spheres][checker]") {
  std::mt19937_64 g(3);
  const SphereRobot r(spheres::panda_data());
  Environment env;
  env.add_box("table", Pose(Eigen::Translation3d(0.5, 0, 0.2)), Vec3(0.4, 0.8, 0.05));
  env.add_cylinder("post", Pose(Eigen::Translation3d(0.3, 0.4, 0.5)), 0.05, 0.6);
  for (StepNorm norm : {StepNorm::linf, StepNorm::l2}) {
    CheckerSettings cs;
    cs.norm = norm;
    cs.resolution = 0.05;
    SphereChecker<7> ck(r, env, cs);
    int valid_motions = 0;
    for (int k = 0; k < 300; ++k) {
      const auto a = random_state<7>(r, g);
      const auto b = (a + 0.3 * (random_state<7>(r, g) - a)).eval();
      const int n = ck.steps(a, b);
      bool all = true;
      for (int i = 1; i <= n; ++i) {
        const Eigen::Matrix<double, 7, 1> q = i == n ? b : (a + (static_cast<double>(i) / n) * (b - a)).eval();
        all = all && ck.is_valid(q);
      }
      REQUIRE(ck.is_motion_valid(a, b) == all);
      valid_motions += all ? 1 : 0;
    }
    CHECK(valid_motions > 20);
    CHECK(valid_motions < 280);
  }
}

namespace {
struct CountingExact {
  static constexpr bool enabled = true;
  int* calls;
  bool answer;
  bool is_valid(const Eigen::Matrix<double, 7, 1>&) {
    ++*calls;
    return answer;
  }
};
}  // namespace

TEST_CASE("spheres: a sphere hit falls back to the exact checker, a sphere miss does not", "[spheres][checker]") {
  std::mt19937_64 g(4);
  const SphereRobot r(spheres::panda_data());
  Environment env;
  env.add_box("wall", Pose(Eigen::Translation3d(0.45, 0, 0.5)), Vec3(0.05, 1.0, 1.0));
  int calls = 0;
  SphereChecker<7> plain(r, env);
  SphereChecker<7, CountingExact> yes(r, env, {}, CountingExact{&calls, true});
  int hits = 0;
  for (int k = 0; k < 200; ++k) {
    const auto q = random_state<7>(r, g);
    const bool v = plain.is_valid(q);
    const int before = calls;
    REQUIRE(yes.is_valid(q));          // the exact checker says free: valid
    REQUIRE((calls > before) == !v);   // consulted exactly when the spheres hit
    hits += v ? 0 : 1;
  }
  CHECK(hits > 10);
  CHECK(yes.counters().exact_calls == static_cast<std::uint64_t>(calls));
  int calls2 = 0;
  SphereChecker<7, CountingExact> no(r, env, {}, CountingExact{&calls2, false});
  for (int k = 0; k < 50; ++k) {
    const auto q = random_state<7>(r, g);
    REQUIRE(no.is_valid(q) == plain.is_valid(q));
  }
}

TEST_CASE("spheres: RRT-Connect with the sphere checker returns paths valid under it", "[spheres][checker]") {
  const SphereRobot r(spheres::panda_data());
  Environment env;
  env.add_box("table", Pose(Eigen::Translation3d(0.5, 0, 0.1)), Vec3(0.5, 1.0, 0.05));
  env.add_box("divider", Pose(Eigen::Translation3d(0.5, 0, 0.4)), Vec3(0.3, 0.02, 0.5));
  SphereChecker<7> ck(r, env);
  using Space = motion::JointSpace<7>;
  Space space(Eigen::Map<const Space::State>(r.lower().data()), Eigen::Map<const Space::State>(r.upper().data()));
  Space::State a, b;
  a << 0.6, 0.3, 0, -1.8, 0, 2.1, 0.8;
  b << -0.6, 0.3, 0, -1.8, 0, 2.1, 0.8;
  REQUIRE(ck.is_valid(a));
  REQUIRE(ck.is_valid(b));
  REQUIRE_FALSE(ck.is_motion_valid(a, b));  // the divider is in the way
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto res = motion::rrt_connect(space, ck, motion::make_problem<Space::State>(a, b), Budget::of_seconds(5), seed);
    REQUIRE(res.ok());
    REQUIRE(motion::is_path_valid(ck, res.path));
    REQUIRE(res.path.front() == a);
    REQUIRE(res.path.back() == b);
  }
}

TEST_CASE("spheres: the checker's bad input is an input error, explain() names the pair", "[spheres][checker]") {
  const SphereRobot r(spheres::panda_data());
  Environment env;
  CHECK_THROWS_WITH(env.add_box("b", Pose::Identity(), Vec3(-1, 1, 1)), Catch::Contains("plankton.spheres.invalid_obstacle"));
  env.add_box("slab", Pose(Eigen::Translation3d(0, 0, 0.3)), Vec3(0.5, 0.5, 0.02));
  CheckerSettings bad;
  bad.resolution = 0;
  CHECK_THROWS_WITH(SphereChecker<7>(r, env, bad), Catch::Contains("plankton.spheres.resolution"));
  CheckerSettings unknown;
  unknown.allowed = {{"panda_link1", "nothing"}};
  CHECK_THROWS_WITH(SphereChecker<7>(r, env, unknown), Catch::Contains("plankton.spheres.unknown_obstacle"));
  unknown.allowed = {{"no_link", "slab"}};
  CHECK_THROWS_WITH(SphereChecker<7>(r, env, unknown), Catch::Contains("plankton.spheres.unknown_link"));
  SphereChecker<7> ck(r, env);
  Eigen::Matrix<double, 7, 1> q = Eigen::Matrix<double, 7, 1>::Zero();  // upright: the slab cuts through link 1-2
  CHECK_FALSE(ck.is_valid(q));
  CHECK(ck.explain(q).find(" vs slab") != std::string::npos);
  CheckerSettings allow;  // the ACM: every link may touch the slab
  for (int l = 0; l < r.link_count(); ++l) allow.allowed.emplace_back(std::string(r.link_name(l)), "slab");
  SphereChecker<7> ok(r, env, allow);
  q(3) = -1.5;  // within limits
  CHECK(ok.explain(q).find("slab") == std::string::npos);
  q(0) = 100;  // out of the limits
  CHECK_FALSE(ok.is_valid(q));
}
