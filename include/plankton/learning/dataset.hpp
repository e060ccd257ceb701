// SPDX-License-Identifier: MIT
/// @file learning/dataset.hpp
/// The label pipeline of one environment (rasterise -> traces -> mu-criticality -> Itti-Koch saliency ->
/// binning) and the dataset folder written by `plankton learn generate`:
///   DATA/index.txt              one sample name per line
///   DATA/<name>.json            the environment
///   DATA/<name>_input.pgm       network input (occupancy, 1 = free)
///   DATA/<name>_label.pgm       binary label (1 = critical)
///   DATA/<name>_heldout.txt     held-out traces (for evaluation), one path per line: x y theta ...
#pragma once

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <plankton/core/error.hpp>
#include <plankton/learning/clusters.hpp>
#include <plankton/learning/criticality.hpp>
#include <plankton/learning/environment.hpp>
#include <plankton/learning/raster.hpp>
#include <plankton/learning/saliency.hpp>
#include <plankton/learning/traces.hpp>

namespace plankton::learning {

/// Settings of the label pipeline.
struct PipelineSettings {
  int resolution = 128;            ///< image side in pixels
  TraceSettings traces{};          ///< label traces (50 queries)
  int heldout_queries = 25;        ///< independent traces kept for evaluation (0: none)
  SaliencySettings saliency{};     ///< Itti-Koch settings
  double label_threshold = 0.5;    ///< binning threshold relative to the saliency maximum
};

/// Every stage of the pipeline for one environment.
struct Sample {
  Environment env;        ///< the environment
  PixelGrid grid;         ///< its pixel grid
  Image occupancy;        ///< input image (1 free, 0 obstacle)
  TraceSet traces;        ///< label traces
  TraceSet heldout;       ///< held-out traces (independent seed)
  Image mu;               ///< mu-criticality per pixel
  Image saliency;         ///< Itti-Koch saliency of mu, in [0, 1]
  Image label;            ///< binary label (1 critical)
};

/// Run the pipeline on `env` (seeded: same seed, same sample).
[[nodiscard]] inline Sample make_sample(const Environment& env, const PipelineSettings& s, std::uint64_t seed) {
  Sample out;
  out.env = env;
  out.grid = grid_of(env, s.resolution);
  out.occupancy = rasterize(env, out.grid);
  out.traces = generate_traces(env, s.traces, seed);
  if (s.heldout_queries > 0) {
    TraceSettings h = s.traces;
    h.queries = s.heldout_queries;
    out.heldout = generate_traces(env, h, seed ^ 0xA5A5A5A5DEADBEEFULL);
  }
  out.mu = mu_criticality(out.grid, out.occupancy, out.traces.traces);
  out.saliency = itti_koch_saliency(out.mu, s.saliency);
  out.label = bin_saliency(out.saliency, out.occupancy, s.label_threshold);
  return out;
}

/// Write traces as text: one path per line, "x y theta" per waypoint.
/// @throws InputError `plankton.learning.io`.
inline void save_traces(const std::vector<Trace>& traces, const std::string& path) {
  std::ofstream f(path);
  if (!f) plankton::detail::throw_input_error("plankton.learning.io", {path, 0, 0, ""}, "cannot write file");
  f.precision(17);
  for (const Trace& t : traces) {
    for (std::size_t k = 0; k < t.path.size(); ++k)
      f << (k ? " " : "") << t.path[k][0] << " " << t.path[k][1] << " " << t.path[k][2];
    f << "\n";
  }
}

/// Read traces written by save_traces() (start/goal are the path's endpoints).
/// @throws InputError `plankton.learning.io` (unreadable) or `plankton.learning.traces` (malformed line).
[[nodiscard]] inline std::vector<Trace> load_traces(const std::string& path) {
  std::ifstream f(path);
  if (!f) plankton::detail::throw_input_error("plankton.learning.io", {path, 0, 0, ""}, "cannot read file");
  std::vector<Trace> out;
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    if (line.empty()) continue;
    std::istringstream is(line);
    std::vector<double> v;
    double x;
    while (is >> x) v.push_back(x);
    if (!is.eof() || v.empty() || v.size() % 3 != 0)
      plankton::detail::throw_input_error("plankton.learning.traces", {path, n, 0, ""},
                                          "expected groups of three numbers x y theta");
    Trace t;
    for (std::size_t k = 0; k < v.size(); k += 3) t.path.emplace_back(v[k], v[k + 1], v[k + 2]);
    t.start = t.path.front();
    t.goal = t.path.back();
    out.push_back(std::move(t));
  }
  return out;
}

/// Names listed in DATA/index.txt.
/// @throws InputError `plankton.learning.io` when the index cannot be read.
[[nodiscard]] inline std::vector<std::string> dataset_index(const std::string& dir) {
  const std::string path = dir + "/index.txt";
  std::ifstream f(path);
  if (!f) plankton::detail::throw_input_error("plankton.learning.io", {path, 0, 0, ""}, "cannot read dataset index");
  std::vector<std::string> names;
  std::string line;
  while (std::getline(f, line))
    if (!line.empty()) names.push_back(line);
  return names;
}

/// One stored sample (what training and evaluation need).
struct StoredSample {
  std::string name;              ///< sample name
  Environment env;               ///< environment
  Image input;                   ///< occupancy (1 free)
  Image label;                   ///< binary label
  std::vector<Trace> heldout;    ///< held-out traces (may be empty)
};

/// Load sample `name` from dataset folder `dir`.
[[nodiscard]] inline StoredSample load_stored_sample(const std::string& dir, const std::string& name) {
  StoredSample s;
  s.name = name;
  s.env = load_environment(dir + "/" + name + ".json");
  s.input = read_pgm(dir + "/" + name + "_input.pgm");
  s.label = read_pgm(dir + "/" + name + "_label.pgm");
  if (s.input.width != s.label.width || s.input.height != s.label.height)
    plankton::detail::throw_input_error("plankton.learning.dataset.size", {dir + "/" + name + "_label.pgm", 0, 0, ""},
                                        "label and input images differ in size");
  std::ifstream probe(dir + "/" + name + "_heldout.txt");
  if (probe) s.heldout = load_traces(dir + "/" + name + "_heldout.txt");
  return s;
}

}  // namespace plankton::learning
