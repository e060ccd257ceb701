// SPDX-License-Identifier: MIT
/// @file collision.hpp
/// Umbrella header of the collision module.
#pragma once

#include <plankton/core.hpp>
