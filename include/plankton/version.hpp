// SPDX-License-Identifier: MIT
/// @file version.hpp
/// plankton version (checked against project(VERSION) by tests/cmake).
#pragma once

#define PLANKTON_VERSION_MAJOR 0
#define PLANKTON_VERSION_MINOR 1
#define PLANKTON_VERSION_PATCH 0
/// Version string "major.minor.patch".
#define PLANKTON_VERSION_STRING "0.1.0"

namespace plankton {
/// The library version as a string, e.g. "0.1.0".
inline constexpr const char* version_string = PLANKTON_VERSION_STRING;
}  // namespace plankton
