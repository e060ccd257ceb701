// SPDX-License-Identifier: MIT
/// @file symbolic.hpp
/// Umbrella header of the symbolic module: grounded task model, successor generation, heuristics,
/// searches, plan validation and the PDDL writer.
#pragma once

#include <plankton/core.hpp>
#include <plankton/symbolic/state.hpp>
#include <plankton/symbolic/successor_generator.hpp>
#include <plankton/symbolic/task.hpp>
#include <plankton/symbolic/state_registry.hpp>
#include <plankton/symbolic/heuristic.hpp>
#include <plankton/symbolic/mutex.hpp>
#include <plankton/symbolic/sas.hpp>
#include <plankton/symbolic/landmarks.hpp>
#include <plankton/symbolic/landmark_count.hpp>
#include <plankton/symbolic/lmcut.hpp>
#include <plankton/symbolic/open_list.hpp>
#include <plankton/symbolic/race.hpp>
#include <plankton/symbolic/search_result.hpp>
#include <plankton/symbolic/lazy_search.hpp>
#include <plankton/symbolic/lama.hpp>
#include <plankton/symbolic/search.hpp>
#include <plankton/symbolic/validate.hpp>
#include <plankton/symbolic/pddl_writer.hpp>
