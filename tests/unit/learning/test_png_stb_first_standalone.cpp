// SPDX-License-Identifier: MIT
// stb_image_write.h included before plankton (declarations only; the program's implementation is in
// test_png_own_stb_standalone.cpp): plankton uses those declarations and compiles no second copy.
#include <stb/stb_image_write.h>
#include <plankton/learning/render.hpp>

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>

TEST_CASE("render: stb_image_write.h included before plankton is the copy plankton uses", "[learning][png]") {
  STATIC_REQUIRE(plankton::learning::png_available());
  const std::string path = "plankton_test_stb_first.png";
  plankton::learning::write_png(plankton::learning::RgbImage(3, 2, 200, 100, 0), path);
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {0, 0, 0, 0};
  in.read(magic, 4);
  CHECK(static_cast<unsigned char>(magic[0]) == 0x89);
  CHECK(magic[1] == 'P');
  CHECK(magic[2] == 'N');
  CHECK(magic[3] == 'G');
  in.close();
  std::remove(path.c_str());
}
