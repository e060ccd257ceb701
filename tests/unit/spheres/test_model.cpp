// SPDX-License-Identifier: MIT
// spheres/model.hpp + robots.hpp: generated sphere models, the flattened float FK against the double FK and against
// the kinematics models, and the containment of every collision-mesh vertex (needs ../shared/robots).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <plankton/kinematics/fetch.hpp>
#include <plankton/kinematics/urdf.hpp>
#include <plankton/spheres.hpp>
#include <plankton/spheres/detail/kernel.hpp>

#ifdef PLANKTON_WITH_URDF
#include <pugixml.hpp>
#endif

#include "support.hpp"

using namespace plankton;
using spheres::SphereRobot;

namespace {

std::vector<double> random_q(const SphereRobot& r, std::mt19937_64& g) {
  std::vector<double> q(static_cast<std::size_t>(r.dof()));
  for (std::size_t j = 0; j < q.size(); ++j) q[j] = std::uniform_real_distribution<double>(r.lower()[j], r.upper()[j])(g);
  return q;
}

template <class V>
void check_fk_against_double(const SphereRobot& r, int rounds) {
  std::mt19937_64 g(11);
  spheres::detail::Workspace<V> ws(r);
  std::vector<Pose> poses;
  double worst = 0;
  for (int k = 0; k < rounds; ++k) {
    std::vector<std::vector<double>> qs;
    for (int l = 0; l < V::width; ++l) qs.push_back(random_q(r, g));
    std::vector<V> qv(static_cast<std::size_t>(r.dof()));
    for (int j = 0; j < r.dof(); ++j) {
      alignas(32) float lanes[8] = {};
      for (int l = 0; l < V::width; ++l) lanes[l] = static_cast<float>(qs[static_cast<std::size_t>(l)][static_cast<std::size_t>(j)]);
      qv[static_cast<std::size_t>(j)] = V::load(lanes);
    }
    spheres::detail::forward_kinematics(r, qv.data(), ws);
    for (int l = 0; l < V::width; ++l) {
      r.link_poses(qs[static_cast<std::size_t>(l)].data(), poses);
      std::vector<int> framed;  // the links FK computes (rigid bodies) and the links that never move
      for (const auto& op : r.fk_ops()) framed.push_back(op.link);
      for (int li = 0; li < r.link_count(); ++li)
        if (!r.moving(li)) framed.push_back(li);
      for (const int li : framed) {
        const auto& f = ws.frames[static_cast<std::size_t>(li)];
        for (int i = 0; i < 3; ++i) {
          const float t = reinterpret_cast<const float*>(&f.t[i])[l];
          worst = std::max(worst, std::abs(t - poses[static_cast<std::size_t>(li)].translation()(i)));
          for (int c = 0; c < 3; ++c) {
            const float m = reinterpret_cast<const float*>(&f.r[3 * i + c])[l];
            worst = std::max(worst, std::abs(m - poses[static_cast<std::size_t>(li)].linear()(i, c)));
          }
        }
      }
    }
  }
  INFO(r.name() << ": worst |float FK - double FK| = " << worst);
  CHECK(worst < 2e-5);
}

}  // namespace

TEST_CASE("spheres: the float FK of every lane type equals the double FK", "[spheres][model]") {
  for (const auto* d : {&spheres::fetch_data(), &spheres::panda_data(), &spheres::yumi_data()}) {
    const SphereRobot r(*d);
    check_fk_against_double<spheres::F8>(r, 40);
    check_fk_against_double<spheres::F8Scalar>(r, 10);
    check_fk_against_double<spheres::F1>(r, 40);
  }
}

TEST_CASE("spheres: the Fetch sphere model's FK equals kinematics::Fetch on every shared link", "[spheres][model]") {
  const SphereRobot r(spheres::fetch_data());
  const kinematics::Fetch k(0.05);  // fingers 0.05 m open, like the sphere model
  auto ws = k.make_workspace();
  REQUIRE(r.dof() == 8);
  std::mt19937_64 g(3);
  std::vector<Pose> poses;
  int compared = 0;
  for (int n = 0; n < 50; ++n) {
    const auto q = random_q(r, g);
    kinematics::Fetch::Config kq = Eigen::Map<const kinematics::Fetch::Config>(q.data());
    k.fk(kq, ws);
    r.link_poses(q.data(), poses);
    for (int li = 0; li < r.link_count(); ++li) {
      const int ki = k.link_index(r.link_name(li));
      if (ki < 0) continue;
      ++compared;
      REQUIRE((ws.link_pose(ki).matrix() - poses[static_cast<std::size_t>(li)].matrix()).cwiseAbs().maxCoeff() < 1e-9);
    }
  }
  CHECK(compared > 50 * 15);
}

TEST_CASE("spheres: a link's spheres are given in its rigid body's frame, which FK computes", "[spheres][model]") {
  for (const auto* d : {&spheres::fetch_data(), &spheres::panda_data(), &spheres::yumi_data()}) {
    const SphereRobot r(*d);
    INFO(r.name());
    std::vector<int> computed;
    for (const auto& op : r.fk_ops()) computed.push_back(op.link);
    CHECK(static_cast<int>(r.fk_ops().size()) == r.dof());  // one FK step per configuration joint, none for fixed links
    std::mt19937_64 g(13);
    std::vector<Pose> poses;
    for (int n = 0; n < 20; ++n) {
      const auto q = random_q(r, g);
      r.link_poses(q.data(), poses);
      for (const auto& gr : r.groups()) {
        if (!gr.moving) {
          REQUIRE(gr.frame == gr.link);
          continue;
        }
        REQUIRE(std::find(computed.begin(), computed.end(), gr.frame) != computed.end());
        const Pose via = poses[static_cast<std::size_t>(gr.frame)] * r.in_frame(gr.link);
        REQUIRE((via.matrix() - poses[static_cast<std::size_t>(gr.link)].matrix()).cwiseAbs().maxCoeff() < 1e-12);
      }
    }
  }
}

TEST_CASE("spheres: models have coarse spheres that hold their fine spheres, and self pairs", "[spheres][model]") {
  for (const auto* d : {&spheres::fetch_data(), &spheres::panda_data(), &spheres::yumi_data()}) {
    const SphereRobot r(*d);
    INFO(r.name());
    CHECK(r.sphere_count().first > r.sphere_count().second);
    CHECK_FALSE(r.self_pairs().empty());
    for (const auto& g : r.groups()) {
      REQUIRE(g.count > 0);
      for (int s = g.first; s < g.first + g.count; ++s) {
        const auto& f = r.fine()[static_cast<std::size_t>(s)];
        const double d2 = std::hypot(f[0] - g.coarse[0], f[1] - g.coarse[1], f[2] - g.coarse[2]) + f[3];
        REQUIRE(d2 <= g.coarse[3] + 1e-6);
      }
    }
  }
  const SphereRobot y(spheres::yumi_data());
  CHECK(y.dof() == 14);
}

TEST_CASE("spheres: each body sphere holds the coarse spheres of its links, which share its frame", "[spheres][model]") {
  for (const auto* d : {&spheres::fetch_data(), &spheres::panda_data(), &spheres::yumi_data()}) {
    const SphereRobot r(*d);
    INFO(r.name());
    std::size_t grouped = 0;
    for (std::size_t b = 0; b < r.bodies().size(); ++b) {
      const auto& body = r.bodies()[b];
      REQUIRE_FALSE(body.groups.empty());
      for (int gi : body.groups) {
        const auto& g = r.groups()[static_cast<std::size_t>(gi)];
        REQUIRE(g.body == static_cast<int>(b));
        REQUIRE(g.frame == body.frame);
        REQUIRE(g.moving == body.moving);
        const auto& c = g.coarse;
        REQUIRE(std::hypot(c[0] - body.s[0], c[1] - body.s[1], c[2] - body.s[2]) + c[3] <= body.s[3] + 1e-6);
        ++grouped;
      }
    }
    CHECK(grouped == r.groups().size());
    CHECK(r.bodies().size() < r.groups().size());  // some links share a body
  }
}

namespace {

// The fine spheres below node `k`; checks that `k` holds each of them and has 1-8 children.
std::vector<int> check_node(const SphereRobot& r, const spheres::LinkSpheres& g, int k) {
  REQUIRE(k >= g.node_first);
  REQUIRE(k < g.node_first + g.node_count);
  const auto& n = r.nodes()[static_cast<std::size_t>(k)];
  REQUIRE(n.count >= 1);
  REQUIRE(n.count <= 8);
  std::vector<int> below;
  for (int c = n.first; c < n.first + n.count; ++c) {
    if (n.leaf) {
      below.push_back(c);
      continue;
    }
    const auto sub = check_node(r, g, c);
    below.insert(below.end(), sub.begin(), sub.end());
  }
  for (const int f : below) {
    const auto& s = r.fine()[static_cast<std::size_t>(f)];
    REQUIRE(std::hypot(s[0] - n.s[0], s[1] - n.s[1], s[2] - n.s[2]) + s[3] <= n.s[3] * (1 + 1e-6) + 1e-6);
  }
  return below;
}

// Every node of `g`'s tree holds the fine spheres below it; every fine sphere of the link is under exactly one leaf.
void check_tree(const SphereRobot& r, const spheres::LinkSpheres& g) {
  REQUIRE(r.nodes()[static_cast<std::size_t>(g.root)].s == g.coarse);
  std::vector<int> seen(static_cast<std::size_t>(g.count), 0);
  for (const int f : check_node(r, g, g.root)) {
    REQUIRE(f >= g.first);
    REQUIRE(f < g.first + g.count);
    ++seen[static_cast<std::size_t>(f - g.first)];
  }
  for (const int s : seen) REQUIRE(s == 1);
}

}  // namespace

TEST_CASE("spheres: each link's sphere tree holds its fine spheres, each under one leaf", "[spheres][model]") {
  for (const auto* d : {&spheres::fetch_data(), &spheres::panda_data(), &spheres::yumi_data()}) {
    const SphereRobot r(*d);
    INFO(r.name());
    int leaves = 0;
    for (const auto& g : r.groups()) {
      INFO(r.link_name(g.link));
      check_tree(r, g);
      for (int k = g.node_first; k < g.node_first + g.node_count; ++k) leaves += r.nodes()[static_cast<std::size_t>(k)].leaf ? 1 : 0;
    }
    CHECK(leaves >= static_cast<int>(r.fine().size() + 7) / 8);
  }
}

TEST_CASE("spheres: bad robot options are input errors", "[spheres][model]") {
  spheres::RobotOptions o;
  o.config = {"no_such_joint"};
  CHECK_THROWS_WITH(SphereRobot(spheres::panda_data(), o), Catch::Contains("plankton.spheres.unknown_joint"));
  o.config = {"panda_hand_joint"};
  CHECK_THROWS_WITH(SphereRobot(spheres::panda_data(), o), Catch::Contains("plankton.spheres.fixed_joint"));
  spheres::RobotOptions p;
  p.allowed_pairs = {{"panda_link1", "nope"}};
  CHECK_THROWS_WITH(SphereRobot(spheres::panda_data(), p), Catch::Contains("plankton.spheres.unknown_link"));
}

#ifdef PLANKTON_WITH_URDF
namespace {

std::vector<Vec3> mesh_vertices(const std::string& path) {
  std::vector<Vec3> out;
  std::ifstream in(path, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (path.size() > 4 && (path.substr(path.size() - 4) == ".obj" || path.substr(path.size() - 4) == ".OBJ")) {
    std::istringstream is(data);
    for (std::string ln; std::getline(is, ln);)
      if (ln.rfind("v ", 0) == 0) {
        std::istringstream ls(ln.substr(2));
        Vec3 v;
        ls >> v.x() >> v.y() >> v.z();
        out.push_back(v);
      }
    return out;
  }
  std::uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, 4);
  REQUIRE(data.size() == 84 + 50 * static_cast<std::size_t>(n));  // binary STL
  for (std::uint32_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      float v[3];
      std::memcpy(v, data.data() + 84 + 50 * t + 12 + 12 * k, 12);
      out.emplace_back(v[0], v[1], v[2]);
    }
  return out;
}

void check_vertices_inside(const SphereRobot& r, const std::string& urdf, const std::string& mesh_dir) {
  pugi::xml_document doc;
  REQUIRE(doc.load_file(urdf.c_str()));
  std::size_t checked = 0;
  for (pugi::xml_node l : doc.child("robot").children("link"))
    for (pugi::xml_node c : l.children("collision")) {
      const pugi::xml_node m = c.child("geometry").child("mesh");
      if (!m) continue;
      std::string fn = m.attribute("filename").value();
      fn = mesh_dir + "/" + fn.substr(fn.find("meshes/") + 7);
      Vec3 xyz = Vec3::Zero(), rpy = Vec3::Zero();
      if (const pugi::xml_node o = c.child("origin")) {
        std::istringstream a(o.attribute("xyz").as_string("0 0 0")), b(o.attribute("rpy").as_string("0 0 0"));
        a >> xyz.x() >> xyz.y() >> xyz.z();
        b >> rpy.x() >> rpy.y() >> rpy.z();
      }
      const Pose origin = pose_from_xyz_rpy(xyz, rpy);
      const int li = r.link_index(l.attribute("name").value());
      REQUIRE(li >= 0);
      const spheres::LinkSpheres* g = nullptr;
      for (const auto& gr : r.groups())
        if (gr.link == li) g = &gr;
      REQUIRE(g != nullptr);
      const Pose to_frame = r.in_frame(li) * origin;  // the spheres are given in the frame of the link's rigid body
      for (const Vec3& v0 : mesh_vertices(fn)) {
        const Vec3 v = to_frame * v0;
        bool in = false;
        for (int s = g->first; s < g->first + g->count && !in; ++s) {
          const auto& f = r.fine()[static_cast<std::size_t>(s)];
          in = (v - Vec3(f[0], f[1], f[2])).norm() <= f[3];
        }
        INFO(r.name() << " " << l.attribute("name").value() << " vertex " << v.transpose());
        REQUIRE(in);
        ++checked;
      }
    }
  CHECK(checked > 1000);
}

}  // namespace

TEST_CASE("spheres: every collision-mesh vertex lies inside its link's fine spheres", "[spheres][model][shared]") {
  PLANKTON_REQUIRE_SHARED("robots/panda");
  const auto root = test::shared_dir() / "robots";
  spheres::RobotOptions none;
  none.padding = 0;  // the generated radii alone
  check_vertices_inside(SphereRobot(spheres::panda_data(), none), (root / "panda/panda.urdf").string(), (root / "panda/meshes").string());
  check_vertices_inside(SphereRobot(spheres::fetch_data(), none), (root / "fetch/robots/fetch.urdf").string(), (root / "fetch/meshes").string());
  check_vertices_inside(SphereRobot(spheres::yumi_data(), none), (root / "yumi/urdf/yumi.urdf").string(), (root / "yumi/meshes").string());
}

TEST_CASE("spheres: the Panda sphere model's FK equals the URDF loader's chain", "[spheres][model][shared]") {
  PLANKTON_REQUIRE_SHARED("robots/panda");
  const auto chain = kinematics::load_urdf((test::shared_dir() / "robots/panda/panda.urdf").string(), "panda_link0", "panda_hand");
  const SphereRobot r(spheres::panda_data());
  REQUIRE(chain.num_dof() == 7);
  auto ws = chain.make_workspace();
  std::mt19937_64 g(5);
  std::vector<Pose> poses;
  for (int n = 0; n < 50; ++n) {
    const auto q = random_q(r, g);
    chain.fk(Eigen::Map<const Eigen::VectorXd>(q.data(), 7), ws);
    r.link_poses(q.data(), poses);
    for (const char* name : {"panda_link3", "panda_link5", "panda_link7", "panda_hand"})
      REQUIRE((ws.link_pose(chain.link_index(name)).matrix() - poses[static_cast<std::size_t>(r.link_index(name))].matrix())
                  .cwiseAbs().maxCoeff() < 1e-9);
  }
}
#endif
