// SPDX-License-Identifier: MIT
/// @file keva/scene.hpp
/// What the structure loaders return besides the structure: options, the non-structure objects found in a
/// file (tables, plank stations, stock planks) and what settling changed.
#pragma once

#include <plankton/keva/contacts.hpp>
#include <plankton/keva/structure.hpp>

#include <optional>
#include <string>
#include <vector>

namespace plankton::keva {

/// Options shared by the JSON and Collada loaders.
struct LoadOptions {
  bool settle = true;                 ///< settle the structure onto z = 0 and snap layers onto supports
  ValidationOptions validation{};     ///< tolerances used by settling and classification
  std::optional<PlankSize> plank;     ///< plank model to use (JSON: overrides the file; Collada: recognition size)
  double size_tolerance = 0.12;       ///< Collada: relative tolerance per dimension for recognising a plank
  std::string structure_nodes;        ///< Collada: ECMAScript regex on node names/ids; matching planks form the
                                      ///< structure (empty: automatic, see keva.md)
};

/// A node of a scene file that is not part of the structure.
struct IgnoredNode {
  std::string name;      ///< node name (or id)
  std::string kind;      ///< "table", "station", "stock", "plank" (deselected), "object"
  Vec3 size = Vec3::Zero();    ///< extents of its oriented bounding box (m)
  Vec3 centre = Vec3::Zero();  ///< centre of that box in the file's frame (m, z up)
};

/// What a loader reports besides the structure.
struct LoadReport {
  std::string source;                 ///< file name or "<string>"
  std::string format;                 ///< "json", "collada" or "library"
  std::vector<IgnoredNode> ignored;   ///< non-structure objects
  SettleReport settle;                ///< the shift and the gaps closed by settling (empty when not settled)
  double unit_meter = 1.0;            ///< Collada: the file's unit in metres
  std::string up_axis = "Z_UP";       ///< Collada: the file's up axis
  std::vector<Vec3> measured;         ///< Collada: per structure plank, its measured extents (m, descending)
};

/// A loaded structure and its report.
struct Loaded {
  Structure structure;  ///< the planks
  LoadReport report;    ///< what else was found / changed
};

}  // namespace plankton::keva
