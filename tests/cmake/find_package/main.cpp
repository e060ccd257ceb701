// SPDX-License-Identifier: MIT
// Downstream consumer: includes the umbrella header from an installed plankton.
#include <plankton/plankton.hpp>

#include <cstdio>

int main() {
  plankton::Rng rng(42);
  const double x = rng.uniform();
  std::printf("plankton %s, rng %.3f\n", plankton::version_string, x);
  return (x >= 0.0 && x < 1.0) ? 0 : 1;
}
