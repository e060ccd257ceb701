// SPDX-License-Identifier: MIT
// docs/viewer.md: the viewer, the chart writer and the isometric drawing from C++ (compiled by ctest's build).
#include <plankton/keva/library.hpp>
#include <plankton/viewer.hpp>

#include <filesystem>
#include <fstream>

int main(int argc, char** argv) {
  namespace pv = plankton::viewer;
  const std::filesystem::path dir = argc > 1 ? argv[1] : "out/pi";

  // 1. viewer.html of a build directory (reads dir/result.json; three.js from find_three_js())
  const std::filesystem::path page = pv::write_viewer(dir);

  // 2. a box + strip chart: planning vs refinement time per structure, log scale
  pv::CategoryChart chart({.title = "time per structure", .x_label = "structure", .y_label = "seconds", .log_y = true});
  for (double t : {0.02, 0.03, 0.025}) chart.add("pi", "task planning", t);
  for (double t : {1.4, 2.1, 1.7}) chart.add("pi", "refinement", t);
  std::ofstream(dir / "times.svg") << chart.svg();

  // 3. an isometric drawing of a structure, as SVG and as PNG (the same polygons)
  const pv::Drawing d = pv::isometric_drawing(plankton::keva::make_pi(1));
  std::ofstream(dir / "pi.svg") << pv::drawing_svg(d);
  const std::vector<std::uint8_t> png = pv::encode_png(pv::rasterize(d));
  std::ofstream(dir / "pi.png", std::ios::binary).write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  return page.empty() ? 1 : 0;
}
