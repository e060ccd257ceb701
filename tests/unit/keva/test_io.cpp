// SPDX-License-Identifier: MIT
// Loaders (the lab's Collada files, synthetic Collada, JSON), exporters and their round trips, bad input.
#include <catch2/catch.hpp>

#include <plankton/keva.hpp>

#include <filesystem>
#include <fstream>
#include <map>

#include "support.hpp"

using namespace plankton::keva;
using plankton::InputError;

namespace {

std::string dae(const std::string& f) { return (plankton::test::shared_dir() / "keva/dae" / f).string(); }

std::map<Orientation, int> histogram(const Analysis& a) {
  std::map<Orientation, int> h;
  for (auto o : a.orientation) ++h[o];
  return h;
}

int count_kind(const LoadReport& r, const std::string& kind) {
  int n = 0;
  for (const auto& g : r.ignored) n += g.kind == kind;
  return n;
}

/// The id of the InputError `f` throws ("no error" otherwise), and its location.
std::pair<std::string, plankton::SourceLocation> error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return {e.id(), e.location()};
  }
  return {"no error", {}};
}

void require_same(const Structure& a, const Structure& b, double tol) {
  REQUIRE(a.count() == b.count());
  CHECK(a.size.approx(b.size, tol));
  for (std::size_t i = 0; i < a.count(); ++i) {
    CHECK(a.planks[i].name == b.planks[i].name);
    CHECK((a.planks[i].pose.translation() - b.planks[i].pose.translation()).cwiseAbs().maxCoeff() <= tol);
    CHECK((a.planks[i].pose.linear() - b.planks[i].pose.linear()).cwiseAbs().maxCoeff() <= tol);
  }
}

const char* kBoxMesh = R"(<geometry id="box"><mesh>
  <source id="pos"><float_array id="pos-a" count="24">-58.84 -3.875 -11.62 58.84 -3.875 -11.62 -58.84 3.875 -11.62 58.84 3.875 -11.62 -58.84 -3.875 11.62 58.84 -3.875 11.62 -58.84 3.875 11.62 58.84 3.875 11.62</float_array>
  <technique_common><accessor source="#pos-a" count="8" stride="3"/></technique_common></source>
  <vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
  <triangles count="12"><input semantic="VERTEX" source="#verts" offset="0"/>
  <p>0 2 3 0 3 1 4 5 7 4 7 6 0 1 5 0 5 4 2 6 7 2 7 3 0 4 6 0 6 2 1 3 7 1 7 5</p></triangles></mesh></geometry>)";

}  // namespace

TEST_CASE("keva: the lab's pi structure", "[keva][collada][shared]") {
  PLANKTON_REQUIRE_SHARED("keva/dae");
  const Loaded L = load_collada_file(dae("keva_pi_structure.dae"));
  const Structure& s = L.structure;
  REQUIRE(s.count() == 3);
  CHECK(s.size.approx(PlankSize::lab()));
  const Analysis a = analyse(s);
  CHECK(histogram(a)[Orientation::vertical] == 2);
  CHECK(histogram(a)[Orientation::horizontal] == 1);
  const auto top = *s.find("plank3");
  CHECK(a.supports[top] == std::vector<int>{static_cast<int>(*s.find("plank1")), static_cast<int>(*s.find("plank2"))});
  REQUIRE(L.report.ignored.size() == 1);
  CHECK(L.report.ignored[0].name == "table6");
  CHECK(L.report.ignored[0].kind == "table");
  // the file floats 81.7 mm above z = 0 on its table; settled, the legs stand on z = 0
  CHECK(L.report.settle.shift == Approx(-0.0817229).margin(1e-6));
  CHECK(s.bottom(*s.find("plank1")) == Approx(0).margin(1e-12));
  for (const auto& m : L.report.measured) CHECK(m.isApprox(plankton::Vec3(0.117, 0.023, 0.007), 1e-6));
  CHECK(check_stability(s, a).stable);
}

TEST_CASE("keva: the lab's tower, spiral tower and bridge", "[keva][collada][shared]") {
  PLANKTON_REQUIRE_SHARED("keva/dae");
  SECTION("tower of 12 mesh planks on two tables") {
    const Loaded L = load_collada_file(dae("keva_tower_12_structure.dae"));
    REQUIRE(L.structure.count() == 12);
    const Analysis a = analyse(L.structure);
    CHECK(histogram(a)[Orientation::sideways] == 12);
    REQUIRE(a.layers.size() == 6);
    for (const auto& l : a.layers) CHECK(l.size() == 2);
    CHECK(count_kind(L.report, "table") == 2);
    // mesh planks (23 mm wide) leave gaps between layers: each one bridged and reported, none above 1.5 mm
    CHECK(L.report.settle.gaps.size() >= 10);
    for (const auto& g : L.report.settle.gaps) CHECK(std::abs(g.gap) <= 0.0015);
    CHECK(check_stability(L.structure, a).stable);
    // with a 0.1 mm gap tolerance the 0.4 mm gaps are not bridged
    LoadOptions tight;
    tight.validation.gap_tolerance = 0.0001;
    CHECK_THROWS_WITH(load_collada_file(dae("keva_tower_12_structure.dae"), tight), Catch::Contains("structure.floating"));
  }
  SECTION("spiral tower of 24 box planks") {
    const Loaded L = load_collada_file(dae("keva_24_plank_spiral_tower_structure.dae"));
    REQUIRE(L.structure.count() == 24);
    const Analysis a = analyse(L.structure);
    CHECK(histogram(a)[Orientation::sideways] == 24);
    CHECK(a.layers.size() == 12);
    CHECK(L.report.ignored.empty());
    for (const auto& m : L.report.measured) CHECK(m.isApprox(plankton::Vec3(0.11768, 0.02324, 0.00775), 1e-9));
    CHECK(check_stability(L.structure, a).stable);
  }
  SECTION("corbel bridge of 11 sideways planks among tables") {
    const Loaded L = load_collada_file(dae("keva_bridge_11.dae"));
    REQUIRE(L.structure.count() == 11);
    const Analysis a = analyse(L.structure);
    CHECK(histogram(a)[Orientation::sideways] == 11);
    CHECK(count_kind(L.report, "table") == 2);
    const auto top = *L.structure.find("plank11");
    CHECK(a.supports[top].size() == 2);
    CHECK(a.layers.size() == 6);
    CHECK(check_stability(L.structure, a).stable);
  }
}

TEST_CASE("keva: the SketchUp plank in inches, origin at its bottom face", "[keva][collada][shared]") {
  PLANKTON_REQUIRE_SHARED("keva/dae");
  LoadOptions raw;
  raw.settle = false;
  const Loaded L = load_collada_file(dae("keva.dae"), raw);
  CHECK(L.report.unit_meter == Approx(0.0254));
  REQUIRE(L.structure.count() == 1);
  CHECK(L.structure.orientation(0) == Orientation::horizontal);
  // 4.6063 x 0.9055 x 0.2756 inch = 117 x 23 x 7 mm, the mesh spans z in [0, 7 mm]: centre at 3.5 mm
  CHECK(L.report.measured[0].isApprox(plankton::Vec3(0.117, 0.023, 0.007), 1e-5));
  CHECK(L.structure.planks[0].pose.translation().z() == Approx(0.0035).margin(1e-7));
  // settled with the lab plank model, it rests on z = 0
  const Loaded S = load_collada_file(dae("keva.dae"));
  CHECK(S.structure.bottom(0) == Approx(0).margin(1e-12));
}

TEST_CASE("keva: the work scene: tables, stations and stock planks are not the structure", "[keva][collada][shared]") {
  PLANKTON_REQUIRE_SHARED("keva/dae");
  try {
    (void)load_collada_file(dae("keva_double_station_two_hands.dae"));
    FAIL("the scene has no structure");
  } catch (const InputError& e) {
    CHECK(e.id() == "plankton.keva.structure.empty");
    CHECK_THAT(e.message(), Catch::Contains("22 station") && Catch::Contains("20 stock") && Catch::Contains("2 table"));
  }
  LoadOptions sel;
  sel.structure_nodes = "plank1[0-9][0-9]";  // the left station's eleven planks
  const Loaded L = load_collada_file(dae("keva_double_station_two_hands.dae"), sel);
  REQUIRE(L.structure.count() == 11);
  const Analysis a = analyse(L.structure);
  CHECK(histogram(a)[Orientation::horizontal] == 9);
  CHECK(histogram(a)[Orientation::sideways] == 2);
  CHECK(count_kind(L.report, "plank") == 31);
  CHECK(count_kind(L.report, "table") == 2);
  CHECK_THROWS_WITH(load_collada_file(dae("keva_double_station_two_hands.dae"), [] {
                      LoadOptions o;
                      o.structure_nodes = "plank[";
                      return o;
                    }()),
                    Catch::Contains("collada.bad_selection"));
}

TEST_CASE("keva: synthetic Collada: Y_UP, millimetres, nested nodes, instance_node, scale, matrix", "[keva][collada]") {
  const std::string doc = std::string(R"(<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
 <asset><unit name="millimeter" meter="0.001"/><up_axis>Y_UP</up_axis></asset>
 <library_geometries>)") + kBoxMesh + R"(</library_geometries>
 <library_nodes><node id="plank-model" name="model"><instance_geometry url="#box"/></node></library_nodes>
 <library_visual_scenes><visual_scene id="vs" name="synthetic">
  <node name="group"><translate>0 100 0</translate>
   <node name="flat"><translate>0 11.62 0</translate><rotate>1 0 0 90</rotate><instance_node url="#plank-model"/></node>
   <node name="edge"><matrix>1 0 0 200 0 1 0 0 0 0 1 0 0 0 0 1</matrix><instance_node url="#plank-model"/></node>
   <node name="scaled"><translate>400 0 0</translate><scale>2 2 2</scale><instance_node url="#plank-model"/></node>
  </node>
 </visual_scene></library_visual_scenes>
 <scene><instance_visual_scene url="#vs"/></scene>
</COLLADA>)";
  LoadOptions raw;
  raw.settle = false;
  const Loaded L = load_collada_string(doc, "synthetic.dae", raw);
  CHECK(L.report.up_axis == "Y_UP");
  REQUIRE(L.structure.count() == 2);  // the scaled box is twice a plank: another object
  REQUIRE(L.report.ignored.size() == 1);
  CHECK(L.report.ignored[0].name == "scaled");
  CHECK(L.report.ignored[0].size.isApprox(plankton::Vec3(0.23536, 0.04648, 0.0155), 1e-9));
  const Structure& s = L.structure;
  // the model's thickness axis is the file's Y (= up): unrotated ("edge") it lies flat after Y_UP -> Z_UP;
  // "flat" is first turned 90 deg about X, which puts its width axis up: it stands on its long edge
  CHECK(s.orientation(*s.find("edge")) == Orientation::horizontal);
  CHECK(s.orientation(*s.find("flat")) == Orientation::sideways);
  const plankton::Vec3 c = s.planks[*s.find("edge")].pose.translation();
  CHECK(c.isApprox(plankton::Vec3(0.2, 0.0, 0.1), 1e-9));  // file (200, 100, 0) mm, Y up -> (0.2, -0, 0.1) m
}

TEST_CASE("keva: JSON format: presets, units, orientation + yaw, quaternion, rotation", "[keva][json]") {
  const std::string text = R"({
    "format": "plankton-structure", "version": 1, "name": "two", "units": "mm", "plank": "kapla",
    "planks": [
      {"name": "a", "position": [0, 0, 3.9], "orientation": "horizontal", "yaw_deg": 90},
      {"name": "b", "position": [0, 0, 11.7], "quaternion": [0, 0, 0, 1], "orientation": "horizontal"},
      {"name": "c", "position": [0, 40, 11.7], "rotation": [[1,0,0],[0,1,0],[0,0,1]]}
    ]})";
  const Loaded L = load_json_string(text, "two.json");
  const Structure& s = L.structure;
  REQUIRE(s.count() == 3);
  CHECK(s.name == "two");
  CHECK(s.size.approx(PlankSize::kapla()));
  CHECK(s.planks[0].pose.translation().isApprox(plankton::Vec3(0, 0, 0.0039), 1e-12));
  CHECK(std::abs(s.planks[0].pose.linear()(1, 0)) == Approx(1.0));  // yawed 90 deg: length along y
  const Analysis a = analyse(s);
  CHECK(a.supports[1] == std::vector<int>{0});
  CHECK(a.supports[2] == std::vector<int>{0});
  // the informative orientation must agree with the rotation
  CHECK(error_of([] {
          (void)load_json_string(R"({"planks": [{"name": "a", "position": [0,0,0.1], "quaternion": [0,0,0,1], "orientation": "vertical"}]})");
        }).first == "plankton.keva.json.inconsistent_orientation");
}

TEST_CASE("keva: exporters round-trip JSON -> Collada -> JSON to 1e-9", "[keva][json][collada]") {
  LoadOptions raw;
  raw.settle = false;
  for (const auto& e : library_entries()) {
    INFO(e.name);
    const Structure s = make_structure(e.name);
    const Loaded j1 = load_json_string(to_json_string(s), "a.json", raw);
    require_same(s, j1.structure, 1e-12);  // positions exact, rotations via the quaternion
    const Loaded d = load_collada_string(to_collada(j1.structure), "b.dae", raw);
    const Loaded j2 = load_json_string(to_json_string(d.structure), "c.json", raw);
    require_same(j1.structure, j2.structure, 1e-9);
    // and again with settling (a settled structure is a fixed point)
    const Loaded j3 = load_collada_string(to_collada(s), "d.dae");
    require_same(s, j3.structure, 1e-9);
  }
  // the lab's files survive the round trip too
  if (!plankton::test::shared_dir().empty()) {
    const Loaded L = load_collada_file(dae("keva_24_plank_spiral_tower_structure.dae"));
    const Loaded R = load_collada_string(to_collada(L.structure), "e.dae");
    require_same(L.structure, R.structure, 1e-9);
  }
  // the Collada text is something Blender / MeshLab read: a mesh, a material, a scene
  const std::string text = to_collada(make_structure("pi"));
  CHECK_THAT(text, Catch::Contains("<triangles") && Catch::Contains("<instance_visual_scene") && Catch::Contains("<up_axis>Z_UP"));
}

TEST_CASE("keva: load_structure dispatches files and library names", "[keva][io]") {
  const auto dir = std::filesystem::temp_directory_path() / "plankton-keva-io-test";
  std::filesystem::create_directories(dir);
  const Structure s = make_structure("house");
  {
    std::ofstream((dir / "h.json").string()) << to_json_string(s);
    std::ofstream((dir / "h.dae").string()) << to_collada(s);
    std::ofstream((dir / "h.txt").string()) << to_json_string(s);
  }
  for (const char* f : {"h.json", "h.dae", "h.txt"}) {
    INFO(f);
    require_same(s, load_structure((dir / f).string()).structure, 1e-9);
  }
  CHECK(load_structure("tower:4").report.format == "library");
  CHECK(error_of([] { (void)load_structure("/nonexistent/file.dae"); }).first == "plankton.keva.io.not_found");
  std::filesystem::remove_all(dir);
}

TEST_CASE("keva: bad input gets stable ids naming the plank, node or field", "[keva][errors]") {
  auto json = [](const std::string& t) { return [t] { (void)load_json_string(t, "bad.json"); }; };
  auto collada = [](const std::string& t) { return [t] { (void)load_collada_string(t, "bad.dae"); }; };
  struct Case {
    const char* what;
    std::function<void()> run;
    const char* id;
    const char* field;  // expected location.field ("" = not checked)
  };
  const std::string head = R"(<?xml version="1.0"?><COLLADA version="1.4.1"><asset>)";
  const std::string body = std::string("</asset><library_geometries>") + kBoxMesh +
                           R"(</library_geometries><library_visual_scenes><visual_scene id="vs"><node name="p"><instance_geometry url="#box"/></node></visual_scene></library_visual_scenes></COLLADA>)";
  const std::vector<Case> cases{
      {"JSON syntax", json("{\"planks\": [}"), "plankton.keva.json.parse", ""},
      {"JSON not an object", json("[1, 2]"), "plankton.keva.json.field", ""},
      {"JSON no planks array", json(R"({"name": "x"})"), "plankton.keva.json.field", "planks"},
      {"JSON zero planks", json(R"({"planks": []})"), "plankton.keva.structure.empty", "planks"},
      {"JSON unknown unit", json(R"({"units": "furlong", "planks": [{"name": "a", "position": [0,0,0], "orientation": "horizontal"}]})"),
       "plankton.keva.json.unknown_unit", "units"},
      {"JSON bad orientation", json(R"({"planks": [{"name": "a", "position": [0,0,0], "orientation": "diagonal"}]})"),
       "plankton.keva.plank.unknown_orientation", "planks[0].orientation"},
      {"JSON short position", json(R"({"planks": [{"name": "a", "position": [0,0], "orientation": "horizontal"}]})"),
       "plankton.keva.json.field", "planks[0].position"},
      {"JSON non-unit quaternion", json(R"({"planks": [{"name": "a", "position": [0,0,0], "quaternion": [0,0,0,2]}]})"),
       "plankton.keva.json.field", "planks[0].quaternion"},
      {"JSON duplicate names", json(R"({"planks": [{"name": "a", "position": [0,0,0.004], "orientation": "horizontal"},
                                                   {"name": "a", "position": [0,0.1,0.004], "orientation": "horizontal"}]})"),
       "plankton.keva.structure.duplicate_name", "planks[1].name"},
      {"JSON tilted plank", json(R"({"planks": [{"name": "lean", "position": [0,0,0.01], "quaternion": [0.2588190451,0,0,0.9659258263]}]})"),
       "plankton.keva.plank.tilted", "lean"},
      {"JSON floating plank", json(R"({"planks": [{"name": "a", "position": [0,0,0.004], "orientation": "horizontal"},
                                                  {"name": "up", "position": [0.5,0,0.05], "orientation": "horizontal"}]})"),
       "plankton.keva.structure.floating", "up"},
      {"JSON bad plank size", json(R"({"plank": {"length": 0.01, "width": 0.02, "thickness": 0.03}, "planks": [{"name": "a", "position": [0,0,0], "orientation": "horizontal"}]})"),
       "plankton.keva.plank.bad_size", "plank"},
      {"JSON unknown preset", json(R"({"plank": "duplo", "planks": [{"name": "a", "position": [0,0,0], "orientation": "horizontal"}]})"),
       "plankton.keva.plank.unknown_preset", "plank"},
      {"XML malformed", collada("<COLLADA><asset></COLLADA>"), "plankton.keva.collada.parse", ""},
      {"XML not Collada", collada("<?xml version=\"1.0\"?><svg/>"), "plankton.keva.collada.not_collada", ""},
      {"Collada unknown unit", collada(head + R"(<unit name="cubit"/>)" + body), "plankton.keva.collada.unknown_unit", "asset/unit@name"},
      {"Collada bad unit", collada(head + R"(<unit meter="-3"/>)" + body), "plankton.keva.collada.bad_unit", "asset/unit@meter"},
      {"Collada bad up axis", collada(head + "<up_axis>W_UP</up_axis>" + body), "plankton.keva.collada.bad_up_axis", "asset/up_axis"},
      {"Collada dangling reference", collada(head + "</asset><library_visual_scenes><visual_scene><node name=\"n\"><instance_geometry url=\"#nothing\"/></node></visual_scene></library_visual_scenes></COLLADA>"),
       "plankton.keva.collada.bad_reference", "n"},
      {"Collada short matrix", collada(head + "</asset><library_geometries>" + kBoxMesh +
                                       "</library_geometries><library_visual_scenes><visual_scene><node name=\"m\"><matrix>1 0 0</matrix><instance_geometry url=\"#box\"/></node></visual_scene></library_visual_scenes></COLLADA>"),
       "plankton.keva.collada.bad_transform", "m/matrix"},
      {"Collada no visual scene", collada(head + "</asset></COLLADA>"), "plankton.keva.collada.no_visual_scene", ""},
      {"Collada no planks", collada(head + "</asset><library_visual_scenes><visual_scene><node name=\"empty\"/></visual_scene></library_visual_scenes></COLLADA>"),
       "plankton.keva.structure.empty", "visual_scene"},
      {"overlapping planks", [] {
         Structure s;
         s.add("a", Orientation::horizontal, 0, {0, 0, 0.003875}).add("b", Orientation::horizontal, 0.3, {0.01, 0, 0.003875});
         (void)analyse(s);
       }, "plankton.keva.structure.overlap", "a"},
      {"below the table", [] {
         Structure s;
         s.add("sunk", Orientation::vertical, 0, {0, 0, 0.04});
         (void)analyse(s);
       }, "plankton.keva.structure.below_table", "sunk"},
  };
  for (const auto& c : cases) {
    INFO(c.what);
    const auto [id, loc] = error_of(c.run);
    CHECK(id == c.id);
    if (*c.field) CHECK(loc.field == c.field);
  }
  // syntax errors carry line and column
  const auto [id, loc] = error_of(json("{\n  \"planks\": [\n    }\n"));
  CHECK(id == "plankton.keva.json.parse");
  CHECK(loc.line == 3);
  CHECK(loc.file == "bad.json");
  const auto [xid, xloc] = error_of(collada("<COLLADA>\n<asset>\n</COLLADA>"));
  CHECK(xid == "plankton.keva.collada.parse");
  CHECK(xloc.line >= 2);
}
