// SPDX-License-Identifier: MIT
/// @file collision.hpp
/// Umbrella header of the collision module (the only module that includes FCL).
#pragma once

#include <plankton/core.hpp>

#include <plankton/collision/body.hpp>
#include <plankton/collision/checker.hpp>
#include <plankton/collision/geometry.hpp>
#include <plankton/collision/presets.hpp>
#include <plankton/collision/scene.hpp>
#include <plankton/collision/world.hpp>
