// SPDX-License-Identifier: MIT
/// @file keva.hpp
/// Umbrella header of the keva module.
#pragma once

#include <plankton/core.hpp>
