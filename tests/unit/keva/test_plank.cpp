// SPDX-License-Identifier: MIT
// Plank sizes, orientation classification, snapping, the parametric library.
#include <catch2/catch.hpp>

#include <plankton/keva.hpp>

#include "support.hpp"

using namespace plankton::keva;
using plankton::InputError;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string error_id(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.id();
  }
  return "no error";
}
}  // namespace

TEST_CASE("keva: plank presets and user sizes", "[keva][plank]") {
  const PlankSize lab = PlankSize::lab();
  CHECK(lab.half_extents().isApprox(plankton::Vec3(0.05884, 0.01162, 0.003875)));
  CHECK(PlankSize{}.approx(lab));
  CHECK(PlankSize::preset("kapla").approx({0.117, 0.0234, 0.0078}));
  CHECK(PlankSize::preset("keva").approx({0.1143, 0.01905, 0.00635}));
  CHECK(PlankSize::custom(0.2, 0.05, 0.01).length == 0.2);
  CHECK(error_id([] { (void)PlankSize::custom(0.01, 0.05, 0.01); }) == "plankton.keva.plank.bad_size");
  CHECK(error_id([] { (void)PlankSize::custom(0.1, 0.02, 0.0); }) == "plankton.keva.plank.bad_size");
  CHECK(error_id([] { (void)PlankSize::preset("lego"); }) == "plankton.keva.plank.unknown_preset");
}

TEST_CASE("keva: orientation classification of canonical and perturbed poses", "[keva][plank]") {
  for (Orientation o : {Orientation::horizontal, Orientation::vertical, Orientation::sideways})
    for (double yaw : {0.0, 0.3, 1.2, -2.0, 3.1}) {
      plankton::Pose T = plankton::Pose::Identity();
      T.linear() = canonical_rotation(o, yaw);
      const Classification c = classify(T);
      CHECK(c.ok);
      CHECK(c.orientation == o);
      CHECK(c.tilt == Approx(0).margin(1e-9));
      CHECK(c.axis == vertical_axis(o));
      // upside down is the same orientation
      plankton::Pose F = plankton::rotation(plankton::Vec3::UnitX(), 3.14159265358979323846) * T;
      CHECK(classify(F).orientation == o);
    }
  // the names round-trip
  CHECK(orientation_from_string("sideways") == Orientation::sideways);
  CHECK(error_id([] { (void)orientation_from_string("diagonal", "planks[2].orientation"); }) ==
        "plankton.keva.plank.unknown_orientation");
}

TEST_CASE("keva: tilted planks within and beyond the tolerance", "[keva][plank]") {
  plankton::Pose T = plankton::Pose::Identity();
  T.linear() = Eigen::AngleAxisd(3 * kDeg, plankton::Vec3::UnitX()).toRotationMatrix() * canonical_rotation(Orientation::vertical, 0.4);
  const Classification c = classify(T);
  REQUIRE(c.ok);
  CHECK(c.orientation == Orientation::vertical);
  CHECK(c.tilt == Approx(3 * kDeg).margin(1e-9));
  // snapping makes the vertical axis exact and keeps a proper rotation
  const Eigen::Matrix3d S = snap_rotation(T.linear(), c.axis);
  CHECK((S.transpose() * S - Eigen::Matrix3d::Identity()).norm() < 1e-12);
  CHECK(S.determinant() == Approx(1.0));
  CHECK(std::abs(S(2, 0)) == Approx(1.0));
  CHECK(S(2, 1) == Approx(0).margin(1e-12));
  // 20 degrees: an error that names the plank and the angle
  plankton::Pose U = plankton::Pose::Identity();
  U.linear() = Eigen::AngleAxisd(20 * kDeg, plankton::Vec3::UnitY()).toRotationMatrix();
  try {
    (void)orientation_of(U, "leaning");
    FAIL("no error for a tilted plank");
  } catch (const InputError& e) {
    CHECK(e.id() == "plankton.keva.plank.tilted");
    CHECK(e.location().field == "leaning");
    CHECK_THAT(e.message(), Catch::Contains("20.00 deg"));
    CHECK_THAT(e.message(), Catch::Contains("thickness"));
  }
  // a tighter tolerance rejects the 3 degree plank; a looser accepts the 20 degree one
  CHECK_FALSE(classify(T, 2 * kDeg).ok);
  CHECK(classify(U, 25 * kDeg).ok);
}

TEST_CASE("keva: every library structure is valid, settled and stable", "[keva][library]") {
  for (const auto& e : library_entries()) {
    INFO(e.name);
    Structure s = make_structure(e.name);
    REQUIRE(s.count() > 0);
    CHECK_NOTHROW(s.validate_names());
    const Analysis a = analyse(s);
    double lowest = 1e9;
    for (std::size_t i = 0; i < s.count(); ++i) lowest = std::min(lowest, s.bottom(i));
    CHECK(lowest == Approx(0).margin(1e-12));
    CHECK(a.gaps.empty());  // built exactly
    const StabilityResult r = check_stability(s, a);
    CHECK(r.stable);
    CHECK(r.lp_cols > 0);
    // settling an exact structure changes nothing
    Structure t = s;
    const SettleReport rep = settle(t);
    CHECK(rep.shift == Approx(0).margin(1e-12));
    CHECK(rep.gaps.empty());
    for (std::size_t i = 0; i < s.count(); ++i)
      CHECK((t.planks[i].pose.translation() - s.planks[i].pose.translation()).norm() < 1e-12);
  }
}

TEST_CASE("keva: library shapes and parameters", "[keva][library]") {
  const Structure tower = make_structure("tower:12");
  const Analysis at = analyse(tower);
  CHECK(tower.count() == 12);
  CHECK(at.layers.size() == 6);
  for (auto o : at.orientation) CHECK(o == Orientation::sideways);
  for (std::size_t i = 2; i < 12; ++i) CHECK(at.supports[i].size() == 2);  // each rests on the pair below
  CHECK(make_structure("tower").count() == 12);
  CHECK(make_structure("tower:7").count() == 7);

  const Analysis ap = analyse(make_structure("pi"));
  CHECK(ap.orientation == std::vector<Orientation>{Orientation::vertical, Orientation::vertical, Orientation::horizontal});
  CHECK(ap.supports[2] == std::vector<int>{0, 1});
  CHECK(make_structure("double-pi").count() == 6);
  CHECK(analyse(make_structure("triple-pi")).layers.size() == 6);

  const Structure sp = make_structure("spiral-tower:24:7.5deg");
  CHECK(sp.count() == 24);
  CHECK(sp.name == "spiral-tower:24:7.5deg");
  // each layer turns 97.5 degrees
  const double yaw0 = std::atan2(sp.planks[0].pose.linear()(1, 0), sp.planks[0].pose.linear()(0, 0));
  const double yaw1 = std::atan2(sp.planks[2].pose.linear()(1, 0), sp.planks[2].pose.linear()(0, 0));
  CHECK(std::remainder(yaw1 - yaw0, 2 * 3.14159265358979323846) == Approx(97.5 * kDeg));
  CHECK(make_structure("spiral-tower:10:-5deg").count() == 10);

  const Structure br = make_structure("bridge:11");
  const Analysis ab = analyse(br);
  CHECK(br.count() == 11);
  CHECK(ab.supports[10].size() == 2);  // the top plank spans both piers
  CHECK(ab.layers.size() == 6);

  const Analysis aw = analyse(make_structure("wall:3:4"));
  CHECK(aw.layers.size() == 4);
  const Structure house = make_structure("house");
  const Analysis ah = analyse(house);
  CHECK(ah.carried_by(4).size() == 3);  // a beam carries the three roof planks
  CHECK(make_structure("stairs:4").count() == 10);
  CHECK(make_structure("pyramid:3").count() == 6);
  CHECK(make_structure("pyramid:4").count() == 10);
  // a plank size preset flows through
  CHECK(make_structure("tower:4", PlankSize::keva()).size.approx(PlankSize::keva()));
}

TEST_CASE("keva: library errors list the valid names", "[keva][library][errors]") {
  try {
    (void)make_structure("skyscraper:3");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.id() == "plankton.keva.library.unknown");
    CHECK_THAT(e.message(), Catch::Contains("tower[:N]") && Catch::Contains("pyramid") && Catch::Contains("skyscraper"));
  }
  CHECK(error_id([] { (void)make_structure("tower:x"); }) == "plankton.keva.library.bad_parameter");
  CHECK(error_id([] { (void)make_structure("tower:0"); }) == "plankton.keva.library.bad_parameter");
  CHECK(error_id([] { (void)make_structure("bridge:10"); }) == "plankton.keva.library.bad_parameter");
  CHECK(error_id([] { (void)make_structure("pi:3"); }) == "plankton.keva.library.bad_parameter");
  CHECK(error_id([] { (void)make_structure("spiral-tower:24:90deg"); }) == "plankton.keva.library.bad_parameter");
  CHECK(error_id([] { (void)make_structure("pyramid:5"); }) == "plankton.keva.library.bad_parameter");
  CHECK(is_library_name("wall:2:2"));
  CHECK_FALSE(is_library_name("castle"));
}
