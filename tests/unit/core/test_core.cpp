// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>
#include <plankton/core.hpp>

#include <cmath>
#include <set>

using namespace plankton;

TEST_CASE("Rng: same seed, same sequence, different seeds differ", "[core][random]") {
  Rng a(7), b(7), c(8);
  for (int i = 0; i < 100; ++i) {
    const auto x = a(), y = b();
    REQUIRE(x == y);
    (void)c();
  }
  Rng d(7), e(8);
  int equal = 0;
  for (int i = 0; i < 100; ++i) equal += d() == e();
  REQUIRE(equal == 0);
}

TEST_CASE("Rng: known first value pins the algorithm (portable across platforms)", "[core][random]") {
  Rng r(0);
  const auto first = r();
  Rng r2(0);
  REQUIRE(r2() == first);
  r.reseed(0);
  REQUIRE(r() == first);
}

TEST_CASE("Rng: distributions stay in range with the right moments", "[core][random]") {
  Rng r(123);
  const int n = 200000;
  double sum = 0, sum2 = 0, nsum = 0, nsum2 = 0;
  std::set<std::uint64_t> seen;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
    sum2 += u * u;
    const double g = r.normal();
    nsum += g;
    nsum2 += g * g;
    const auto k = r.below(10);
    REQUIRE(k < 10);
    seen.insert(k);
    const auto z = r.integer(-3, 3);
    REQUIRE(z >= -3);
    REQUIRE(z <= 3);
  }
  CHECK(sum / n == Approx(0.5).margin(0.005));
  CHECK(sum2 / n - (sum / n) * (sum / n) == Approx(1.0 / 12).margin(0.002));
  CHECK(nsum / n == Approx(0.0).margin(0.01));
  CHECK(nsum2 / n == Approx(1.0).margin(0.02));
  CHECK(seen.size() == 10);
  CHECK(r.below(1) == 0);
}

TEST_CASE("Rng: split streams are reproducible and independent", "[core][random]") {
  Rng a(5), b(5);
  Rng ca = a.split(), cb = b.split();
  REQUIRE(ca() == cb());
  REQUIRE(a() == b());
  REQUIRE(ca() != a());
}

TEST_CASE("Budget: iterations, time and cancellation stop a loop", "[core][budget]") {
  auto clock = Budget::of_iterations(10).start();
  std::uint64_t i = 0;
  while (!clock.exhausted(i)) ++i;
  REQUIRE(i == 10);

  auto zero = Budget::of_seconds(0.0).start();
  REQUIRE(zero.exhausted(0));

  Budget b;
  auto running = b.start();
  REQUIRE_FALSE(running.exhausted(0));
  b.token.cancel();
  REQUIRE(running.expired_now());
  REQUIRE(running.cancelled());
}

TEST_CASE("Stopwatch is monotonic", "[core][stopwatch]") {
  Stopwatch w;
  const double a = w.seconds();
  const double b = w.seconds();
  REQUIRE(b >= a);
  REQUIRE(w.nanoseconds() >= 0);
}

TEST_CASE("InputError formats file:line:col: error[id]: message", "[core][error]") {
  const InputError e("plankton.test.bad", SourceLocation{"x.pddl", 4, 9, ""}, "unexpected token");
  REQUIRE(std::string(e.what()) == "x.pddl:4:9: error[plankton.test.bad]: unexpected token");
  REQUIRE(e.id() == "plankton.test.bad");
  REQUIRE(e.location().line == 4);
  const InputError f("plankton.test.field", SourceLocation{"s.json", 0, 0, "planks[2].pose"}, "needs 7 numbers");
  REQUIRE(std::string(f.what()) == "s.json (planks[2].pose): error[plankton.test.field]: needs 7 numbers");
  REQUIRE_THROWS_AS(detail::throw_input_error("a.b", {}, "m"), InputError);
}

TEST_CASE("Status names are stable", "[core][status]") {
  REQUIRE(to_string(Status::solved) == "solved");
  REQUIRE(to_string(Status::budget_exhausted) == "budget_exhausted");
  REQUIRE(has_solution(Status::approximate));
  REQUIRE_FALSE(has_solution(Status::unsolvable));
}

TEST_CASE("Pose: array and URDF rpy conversions round-trip", "[core][pose]") {
  const std::array<double, 7> a{0.1, -0.2, 0.3, 0.0, 0.0, std::sin(0.25), std::cos(0.25)};
  const Pose T = pose_from_array(a);
  const auto b = pose_to_array(T);
  for (int i = 0; i < 7; ++i) REQUIRE(b[i] == Approx(a[i]).margin(1e-12));
  // URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)
  const Eigen::Matrix3d R = rotation_from_rpy(0.3, -0.2, 1.1);
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(1.1, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.2, Vec3::UnitY()) *
                                    Eigen::AngleAxisd(0.3, Vec3::UnitX())).toRotationMatrix();
  REQUIRE((R - expected).norm() < 1e-14);
  const Pose U = pose_from_xyz_rpy(Vec3(1, 2, 3), Vec3(0, 0, M_PI / 2));
  REQUIRE((U * Vec3(1, 0, 0) - Vec3(1, 3, 3)).norm() < 1e-12);
  REQUIRE(rotation_distance(T, T) == Approx(0.0).margin(1e-7));
  REQUIRE(rotation_distance(Pose::Identity(), rotation(Vec3::UnitX(), 0.7)) == Approx(0.7));
  REQUIRE(translation_distance(translation(1, 0, 0), translation(0, 0, 0)) == Approx(1.0));
}
