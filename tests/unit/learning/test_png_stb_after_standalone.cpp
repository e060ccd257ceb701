// SPDX-License-Identifier: MIT
// plankton's renderer first, then a plain #include of stb_image_write.h in the same TU: plankton's static copy
// serves both (the implementation macro does not leak into the later include, which would redefine it).
#include <plankton/learning/render.hpp>
#include <stb/stb_image_write.h>

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>

TEST_CASE("render: stb_image_write.h included after plankton only adds declarations", "[learning][png]") {
#ifdef STB_IMAGE_WRITE_IMPLEMENTATION
  FAIL("STB_IMAGE_WRITE_IMPLEMENTATION leaked out of plankton/learning/render.hpp");
#endif
  const std::string path = "plankton_test_stb_after.bmp";
  const unsigned char px[3] = {1, 2, 3};
  REQUIRE(stbi_write_bmp(path.c_str(), 1, 1, 3, px) != 0);
  std::ifstream in(path, std::ios::binary);
  char magic[2] = {0, 0};
  in.read(magic, 2);
  CHECK(magic[0] == 'B');
  CHECK(magic[1] == 'M');
  in.close();
  std::remove(path.c_str());
}
