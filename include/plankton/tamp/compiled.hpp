// SPDX-License-Identifier: MIT
/// @file tamp/compiled.hpp
/// The optional compiled library (CMake target `plankton::compiled`, sources in `src/`): the TAMP pipeline's
/// heavy templates instantiated once for the shipped robots, so that a program that builds or verifies does not
/// re-instantiate and re-optimise the whole pipeline (planners, collision checking, IK, TOPP-RA) in every
/// translation unit.
///
/// Header-only stays the default. Linking `plankton::compiled` defines `PLANKTON_COMPILED_LIBRARY` for the
/// consumer; this header then declares the instantiations below as `extern template` (C++20 [temp.explicit]/11),
/// and the compiler emits calls to the library's copies instead of its own. Without the macro this header only
/// defines the instantiation list. Correctness never depends on the declarations being seen: a translation unit
/// that does not include this header instantiates implicitly, as header-only code always does.
///
/// Instantiated per robot model `M` (`YumiPlanningArm`, `kinematics::Fetch`, and `FileArm` when the robot-file
/// loader is built): `build_structure`, `choose_placement`, the reachability queries, `RefineWorld`,
/// `refine_transfer`, `plan_motion`, `TrajectoryAssembler` and `collision::RobotChecker`; and `verify_result` with
/// its whole-robot replay.
#pragma once

#include <plankton/tamp/build.hpp>
#include <plankton/tamp/file_robot.hpp>
#include <plankton/tamp/refine.hpp>
#include <plankton/tamp/timing.hpp>
#include <plankton/tamp/verify.hpp>

/// The instantiations of the TAMP pipeline for planning model `M` whose whole-robot model is `W`; `EXT` is
/// `extern` (declarations) or empty (the library's definitions, `src/`).
#define PLANKTON_TAMP_INSTANTIATE(EXT, M, W)                                                                          \
  EXT template class ::plankton::collision::RobotChecker<M>;                                                          \
  EXT template class ::plankton::tamp::RefineWorld<M>;                                                                \
  EXT template class ::plankton::tamp::TrajectoryAssembler<M>;                                                        \
  EXT template class ::plankton::tamp::detail::Replayer<W>;                                                           \
  EXT template std::vector<typename M::Config> (::plankton::tamp::plan_motion<M>)(                                      \
      ::plankton::collision::RobotChecker<M>&, const typename M::Config&, const typename M::Config&,                  \
      const ::plankton::tamp::RefineSettings&, double, std::uint64_t, double&);                                       \
  EXT template std::optional<::plankton::tamp::TransferPlan<M>> (::plankton::tamp::refine_transfer<M>)(                 \
      ::plankton::tamp::RefineWorld<M>&, const ::plankton::tamp::RobotSetup<M>&, const ::plankton::keva::PlankSize&,  \
      const ::plankton::tamp::TransferRequest<M>&, const ::plankton::tamp::RefineSettings&, ::plankton::BudgetClock&, \
      ::plankton::tamp::TransferFailure&, ::plankton::tamp::FailureCounts*);                                          \
  EXT template std::vector<std::string> (::plankton::tamp::detail::unreachable_plank_names<M>)(                         \
      const ::plankton::tamp::RobotSetup<M>&, const ::plankton::tamp::WorkScene&, const ::plankton::keva::Structure&, \
      const ::plankton::tamp::Placement&, const ::plankton::tamp::RefineSettings&, std::uint64_t, bool);              \
  EXT template std::optional<::plankton::tamp::Placement> (::plankton::tamp::choose_placement<M>)(                      \
      const ::plankton::tamp::RobotSetup<M>&, const ::plankton::tamp::WorkScene&, const ::plankton::keva::Structure&, \
      const ::plankton::tamp::RefineSettings&, std::uint64_t, int, ::plankton::BudgetClock&);                         \
  EXT template ::plankton::tamp::BuildResult (::plankton::tamp::build_structure<M>)(                                    \
      const ::plankton::keva::Structure&, const ::plankton::tamp::RobotSetup<M>&, const ::plankton::tamp::WorkScene&, \
      const ::plankton::tamp::BuildOptions&);                                                                         \
  EXT template ::plankton::tamp::VerifyReport (::plankton::tamp::detail::verify_with<W>)(                             \
      W, const ::plankton::tamp::ResultFile&, const ::plankton::tamp::VerifySettings&,                                \
      const ::plankton::tamp::detail::RobotData&);                                                                    \
  EXT template ::plankton::tamp::VerifyReport (::plankton::tamp::verify_result<M>)(                                     \
      const ::plankton::tamp::ResultFile&, const ::plankton::tamp::RobotSetup<M>&,                                    \
      const ::plankton::tamp::VerifySettings&)

#if defined(PLANKTON_WITH_YAML) && defined(PLANKTON_WITH_URDF)
/// The robot-file model's instantiations (only where `tamp/file_robot.hpp` defines `FileArm`).
#define PLANKTON_TAMP_INSTANTIATE_FILE_ROBOT(EXT) \
  PLANKTON_TAMP_INSTANTIATE(EXT, ::plankton::tamp::FileArm, ::plankton::tamp::FileArm)
#else
#define PLANKTON_TAMP_INSTANTIATE_FILE_ROBOT(EXT) static_assert(true)
#endif

#if defined(PLANKTON_COMPILED_LIBRARY) && !defined(PLANKTON_COMPILED_LIBRARY_SOURCE)
PLANKTON_TAMP_INSTANTIATE(extern, ::plankton::tamp::YumiPlanningArm, ::plankton::kinematics::Yumi);
PLANKTON_TAMP_INSTANTIATE(extern, ::plankton::kinematics::Fetch, ::plankton::kinematics::Fetch);
PLANKTON_TAMP_INSTANTIATE_FILE_ROBOT(extern);
#endif
