// SPDX-License-Identifier: MIT
/// @file learning.hpp
/// Umbrella header of the learning module ("Learn and Link", Molina, Kumar & Srivastava, ICRA 2020):
/// environments, the SE(2) robot, traces, input images, mu-criticality, Itti-Koch saliency, labels,
/// clusters, rendering, the critical-region sampler and the multi-source planner. The libtorch
/// encoder-decoder (training and inference) is included only when PLANKTON_WITH_TORCH is defined.
#pragma once

#include <plankton/core.hpp>
#include <plankton/motion.hpp>
#include <plankton/learning/clusters.hpp>
#include <plankton/learning/critical_sampler.hpp>
#include <plankton/learning/criticality.hpp>
#include <plankton/learning/dataset.hpp>
#include <plankton/learning/environment.hpp>
#include <plankton/learning/image.hpp>
#include <plankton/learning/multi_source.hpp>
#include <plankton/learning/raster.hpp>
#include <plankton/learning/render.hpp>
#include <plankton/learning/saliency.hpp>
#include <plankton/learning/se2.hpp>
#include <plankton/learning/traces.hpp>

#if defined(PLANKTON_WITH_TORCH)
#include <plankton/learning/torch/network.hpp>
#endif
