// SPDX-License-Identifier: MIT
/// @file symbolic.hpp
/// Umbrella header of the symbolic module.
#pragma once

#include <plankton/core.hpp>
