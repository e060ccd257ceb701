// SPDX-License-Identifier: MIT
// A program with its own stb_image_write implementation (external linkage) in a TU that includes plankton first:
// PLANKTON_NO_STB_IMAGE_WRITE_IMPLEMENTATION makes plankton include the declarations only, the program's
// implementation follows (no redefinition), and both write PNG files. test_png_stb_first_standalone.cpp links
// against this implementation. Its own TU (not in the unity build): the include order is the point.
#define PLANKTON_NO_STB_IMAGE_WRITE_IMPLEMENTATION
#include <plankton/learning/render.hpp>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {
std::vector<unsigned char> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
bool is_png(const std::vector<unsigned char>& b) {
  return b.size() > 8 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G';
}
}  // namespace

TEST_CASE("render: with PLANKTON_NO_STB_IMAGE_WRITE_IMPLEMENTATION the program's own implementation is used", "[learning][png]") {
  STATIC_REQUIRE(plankton::learning::png_available());
  const std::string a = "plankton_test_own_stb_a.png", b = "plankton_test_own_stb_b.png";
  plankton::learning::RgbImage img(4, 3, 10, 20, 30);
  plankton::learning::write_png(img, a, 2);
  const unsigned char px[3 * 4] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 9, 9, 9};
  REQUIRE(stbi_write_png(b.c_str(), 2, 2, 3, px, 6) != 0);  // the program's own call, same implementation
  CHECK(is_png(file_bytes(a)));
  CHECK(is_png(file_bytes(b)));
  std::remove(a.c_str());
  std::remove(b.c_str());
}
