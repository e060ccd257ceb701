// SPDX-License-Identifier: MIT
/// @file apps/plankton/cmd_learn.cpp
/// `plankton learn generate|train|predict|evaluate|bench`: the Learn-and-Link pipeline (docs/learning.md).
/// This is the CLI's only translation unit that includes libtorch (when PLANKTON_WITH_TORCH is defined).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <plankton/learning.hpp>

#include "cli.hpp"

namespace cmd_learn {  // named, not anonymous: the CLI compiles as unity TUs (PLANKTON_UNITY_BUILD)

using namespace plankton;
using namespace plankton::learning;

constexpr const char* kExit =
    "exit codes: 0 ok; 1 goal not achieved (bench: a Learn-and-Link planner solved fewer queries than uniform);\n"
    "2 usage error; 3 input error (unreadable/malformed files, bad values, libtorch not built in)";

[[noreturn]] void input_error(const std::string& what, const std::string& field, const std::string& msg) {
  throw InputError("plankton.learning.cli." + what, SourceLocation{"<command line>", 0, 0, field}, msg);
}

long long int_option(const std::string& s, const std::string& name, long long dflt, long long lo, long long hi) {
  if (s.empty()) return dflt;
  const auto v = cli::parse_int(s);
  if (!v || *v < lo || *v > hi)
    input_error("value", name, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + s + "'");
  return *v;
}
double real_option(const std::string& s, const std::string& name, double dflt, double lo, double hi) {
  if (s.empty()) return dflt;
  const auto v = cli::parse_double(s);
  if (!v || !std::isfinite(*v) || *v < lo || *v > hi)
    input_error("value", name, "expected a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + s + "'");
  return *v;
}

/// A progress bar on stderr (only when stderr is a terminal, so logs stay clean).
class Progress {
 public:
  Progress(std::string label, std::size_t total) : label_(std::move(label)), total_(total), tty_(isatty(2) != 0) {}
  void update(std::size_t done, const std::string& note = "") {
    if (!tty_) return;
    const int width = 30;
    const int fill = total_ ? static_cast<int>(width * done / total_) : width;
    std::cerr << "\r" << label_ << " [" << std::string(static_cast<std::size_t>(fill), '#')
              << std::string(static_cast<std::size_t>(width - fill), ' ') << "] " << done << "/" << total_ << " " << note
              << "        " << std::flush;
  }
  ~Progress() {
    if (tty_) std::cerr << "\n";
  }

 private:
  std::string label_;
  std::size_t total_;
  bool tty_;
};

std::vector<EnvironmentKind> parse_kinds(const std::string& s) {
  std::vector<EnvironmentKind> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    EnvironmentKind k;
    if (!parse_kind(item, k)) input_error("kind", "--kinds", "unknown environment kind '" + item + "' (wall_gap, rooms, corridor, clutter)");
    out.push_back(k);
  }
  if (out.empty()) input_error("kind", "--kinds", "expected at least one kind");
  return out;
}

/// Environment `k` of a generated set: kinds cycle, seeds are base + k.
Environment nth_environment(const std::vector<EnvironmentKind>& kinds, std::uint64_t base, std::size_t k, double size) {
  GeneratorSettings gs;
  gs.size = size;
  return generate_environment(kinds[k % kinds.size()], base + k, gs);
}

void write_pictures(const Sample& s, const std::string& stem) {
  const int scale = std::max(1, 256 / s.grid.columns);
  write_png(render_occupancy(s.occupancy), stem + "_env.png", scale);
  write_png(render_traces(s.grid, s.occupancy, s.traces.traces), stem + "_traces.png", scale);
  write_png(render_heat(s.mu, s.occupancy), stem + "_mu.png", scale);
  write_png(render_heat(s.saliency, s.occupancy), stem + "_saliency.png", scale);
  write_png(render_mask(s.label, s.occupancy), stem + "_label.png", scale);
}

// ------------------------------------------------------------------------------------------------ generate
int run_generate(const std::vector<std::string>& args) {
  std::string envs_s, size_s, seed_s, out, kinds_s = "wall_gap,rooms,corridor", queries_s, heldout_s, threshold_s;
  bool no_pictures = false;
  cli::Parser p("plankton learn generate",
                "Generate a dataset: environments, traces (RRT-Connect + shortcutting), input images, mu-criticality,\n"
                "Itti-Koch saliency and binary labels, with PNG pictures of every stage.");
  p.option("--envs", "N", "number of environments (required)", &envs_s)
      .option("--size", "PX", "image resolution PX x PX (default 128; must be divisible by 8 for training)", &size_s)
      .option("--seed", "S", "first environment seed (default 1; environment k has seed S + k)", &seed_s)
      .option("--out", "DATA", "output folder (required; created)", &out)
      .option("--kinds", "K,...", "environment families, cycled (default wall_gap,rooms,corridor; also clutter)", &kinds_s)
      .option("--queries", "Q", "label traces per environment (default 50)", &queries_s)
      .option("--heldout", "Q", "held-out evaluation traces per environment (default 25)", &heldout_s)
      .option("--threshold", "T", "saliency binning threshold relative to the maximum (default 0.5)", &threshold_s)
      .flag("--no-pictures", "do not write the PNG pictures", &no_pictures)
      .epilog(std::string("writes DATA/index.txt and per environment <name>.json, _input.pgm, _label.pgm, _heldout.txt and\n"
                          "_env/_traces/_mu/_saliency/_label.png\n\n") + kExit);
  if (!p.parse(args)) return cli::exit_ok;
  if (envs_s.empty() || out.empty()) throw cli::UsageError("plankton learn generate: --envs and --out are required");
  const auto n = static_cast<std::size_t>(int_option(envs_s, "--envs", 0, 1, 100000));
  PipelineSettings ps;
  ps.resolution = static_cast<int>(int_option(size_s, "--size", 128, 8, 1024));
  ps.traces.queries = static_cast<int>(int_option(queries_s, "--queries", 50, 1, 10000));
  ps.heldout_queries = static_cast<int>(int_option(heldout_s, "--heldout", 25, 0, 10000));
  ps.label_threshold = real_option(threshold_s, "--threshold", 0.5, 0.0, 1.0);
  const auto seed = static_cast<std::uint64_t>(int_option(seed_s, "--seed", 1, 0, 1LL << 50));
  const auto kinds = parse_kinds(kinds_s);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) input_error("out", "--out", "cannot create folder '" + out + "': " + ec.message());
  std::ofstream index(out + "/index.txt");
  if (!index) input_error("out", "--out", "cannot write " + out + "/index.txt");
  Progress bar("generate", n);
  std::size_t traces = 0, unsolved = 0, critical = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Environment env = nth_environment(kinds, seed, k, 10.0);
    bar.update(k, env.name);
    const Sample s = make_sample(env, ps, env.seed);
    const std::string stem = out + "/" + env.name;
    save_environment(env, stem + ".json");
    write_pgm(s.occupancy, stem + "_input.pgm");
    write_pgm(s.label, stem + "_label.pgm");
    save_traces(s.heldout.traces, stem + "_heldout.txt");
    if (!no_pictures && png_available()) write_pictures(s, stem);
    index << env.name << "\n";
    traces += s.traces.traces.size();
    unsolved += static_cast<std::size_t>(s.traces.unsolved);
    for (float v : s.label.data) critical += v > 0.5f;
  }
  bar.update(n);
  std::cout << "generated " << n << " environments in " << out << " (" << ps.resolution << "x" << ps.resolution << "): "
            << traces << " label traces (" << unsolved << " queries unsolved), " << std::fixed << std::setprecision(2)
            << 100.0 * static_cast<double>(critical) / static_cast<double>(n * static_cast<std::size_t>(ps.resolution * ps.resolution))
            << "% critical pixels\n";
  return cli::exit_ok;
}

// ------------------------------------------------------------------------------------------------ regions
struct RegionOptions {
  double threshold = 0.5;      // predicted probability threshold
  std::size_t min_pixels = 4;  // drop smaller clusters
};

#if defined(PLANKTON_WITH_TORCH)
using Model = torchnet::EncoderDecoder;
Model empty_model() { return Model(nullptr); }
Model open_model(const std::string& path) {
  torch::set_num_threads(2);
  return torchnet::load_model(path);
}
Image predict_probability(Model& m, const Image& input) { return torchnet::predict(m, input); }
#else
struct Model {};
Model empty_model() { return {}; }
[[noreturn]] void no_torch() {
  throw InputError("plankton.learning.torch.unavailable", SourceLocation{"<build>", 0, 0, ""},
                   "this plankton was built without libtorch (PLANKTON_WITH_TORCH): training and prediction are "
                   "unavailable; install libtorch-dev and reconfigure (bench and evaluate accept MODEL = labels)");
}
Model open_model(const std::string&) { no_torch(); }
Image predict_probability(Model&, const Image&) { no_torch(); }
#endif

std::vector<Cluster> predicted_clusters(Model& m, const Image& input, const Image& occupancy, const RegionOptions& ro) {
  const Image prob = predict_probability(m, input);
  Image mask(prob.width, prob.height, 0.0f);
  for (std::size_t k = 0; k < mask.size(); ++k) mask.data[k] = (prob.data[k] >= ro.threshold && occupancy.data[k] > 0.5f) ? 1.0f : 0.0f;
  return connected_clusters(mask, ro.min_pixels);
}

// ------------------------------------------------------------------------------------------------ train
int run_train(const std::vector<std::string>& args) {
  std::string data, out, preset = "small", epochs_s, batch_s, lr_s, seed_s, threads_s, weight_s;
  cli::Parser p("plankton learn train", "Train the encoder-decoder on a dataset written by 'plankton learn generate'.");
  p.positional("DATA", "dataset folder", &data)
      .option("--preset", "small|thesis", "network size (default small: 8/16/32 filters; thesis: 64/128/256)", &preset)
      .option("--epochs", "E", "passes over the data (default 20)", &epochs_s)
      .option("--batch", "B", "images per step (default 8)", &batch_s)
      .option("--lr", "RATE", "Adam learning rate (default 0.001)", &lr_s)
      .option("--weight", "W", "cross-entropy weight of the critical class (default: pixel ratio, max 50)", &weight_s)
      .option("--seed", "S", "seed (default 1)", &seed_s)
      .option("--threads", "T", "CPU threads (default 2)", &threads_s)
      .option("--out", "MODEL", "model file to write (required)", &out)
      .epilog(kExit);
  if (!p.parse(args)) return cli::exit_ok;
  if (out.empty()) throw cli::UsageError("plankton learn train: --out MODEL is required");
  if (preset != "small" && preset != "thesis") throw cli::UsageError("plankton learn train: --preset must be small or thesis");
#if defined(PLANKTON_WITH_TORCH)
  torchnet::TrainSettings ts;
  ts.epochs = static_cast<int>(int_option(epochs_s, "--epochs", 20, 1, 100000));
  ts.batch_size = static_cast<int>(int_option(batch_s, "--batch", 8, 1, 4096));
  ts.learning_rate = real_option(lr_s, "--lr", 1e-3, 1e-8, 1.0);
  ts.critical_weight = real_option(weight_s, "--weight", 0.0, 0.0, 1e6);
  ts.seed = static_cast<std::uint64_t>(int_option(seed_s, "--seed", 1, 0, 1LL << 50));
  ts.threads = static_cast<int>(int_option(threads_s, "--threads", 2, 1, 256));
  std::vector<Image> xs, ys;
  for (const std::string& name : dataset_index(data)) {
    StoredSample s = load_stored_sample(data, name);
    xs.push_back(std::move(s.input));
    ys.push_back(std::move(s.label));
  }
  if (xs.empty()) input_error("data", "DATA", "the dataset index lists no samples");
  torchnet::EncoderDecoder net(torchnet::preset(preset));
  Progress bar("train", static_cast<std::size_t>(ts.epochs));
  Stopwatch watch;
  ts.progress = [&](int e, int st, int steps, double loss) {
    std::ostringstream note;
    note << "epoch " << e + 1 << " step " << st + 1 << "/" << steps << " loss " << std::setprecision(4) << loss;
    bar.update(static_cast<std::size_t>(e), note.str());
  };
  const auto r = torchnet::train(net, xs, ys, ts);
  bar.update(static_cast<std::size_t>(ts.epochs));
  torchnet::save_model(net, out);
  std::cout << "trained " << preset << " on " << xs.size() << " images (" << xs[0].width << "x" << xs[0].height << ") for "
            << ts.epochs << " epochs in " << std::fixed << std::setprecision(1) << watch.seconds() << " s; critical weight "
            << std::setprecision(2) << r.critical_weight << "; loss per epoch:";
  for (double l : r.epoch_loss) std::cout << " " << std::setprecision(4) << l;
  std::cout << "\nmodel written to " << out << "\n";
  return cli::exit_ok;
#else
  (void)data;
  open_model(out);
  return cli::exit_input;
#endif
}

// ------------------------------------------------------------------------------------------------ predict
int run_predict(const std::vector<std::string>& args) {
  std::string model, env_path, out, size_s, threshold_s, mask_out, min_s;
  cli::Parser p("plankton learn predict", "Predict the critical regions of an environment with a trained model.");
  p.positional("MODEL", "model file written by 'plankton learn train'", &model)
      .positional("ENV.json", "environment file", &env_path)
      .option("--out", "map.png", "PNG of the predicted critical probability (required)", &out)
      .option("--mask", "regions.png", "also write the clustered critical regions over the environment", &mask_out)
      .option("--size", "PX", "image resolution (default 128; use the training resolution)", &size_s)
      .option("--threshold", "P", "probability threshold of a critical pixel (default 0.5)", &threshold_s)
      .option("--min-pixels", "N", "drop clusters smaller than N pixels (default 4)", &min_s)
      .epilog(kExit);
  if (!p.parse(args)) return cli::exit_ok;
  if (out.empty()) throw cli::UsageError("plankton learn predict: --out map.png is required");
  const int size = static_cast<int>(int_option(size_s, "--size", 128, 8, 1024));
  RegionOptions ro;
  ro.threshold = real_option(threshold_s, "--threshold", 0.5, 0.0, 1.0);
  ro.min_pixels = static_cast<std::size_t>(int_option(min_s, "--min-pixels", 4, 1, 1 << 20));
  const Environment env = load_environment(env_path);
  Model m = open_model(model);
  const Image occ = rasterize(env, size);
  const Image prob = predict_probability(m, occ);
  const int scale = std::max(1, 256 / size);
  write_png(render_heat(prob, occ), out, scale);
  const auto clusters = predicted_clusters(m, occ, occ, ro);
  if (!mask_out.empty()) write_png(render_mask(cluster_mask(size, size, clusters), occ), mask_out, scale);
  std::size_t area = 0;
  for (const auto& c : clusters) area += c.pixels.size();
  std::cout << "predicted " << clusters.size() << " critical regions (" << area << " pixels) in " << env.name << "; map: " << out << "\n";
  for (const auto& c : clusters) {
    const PixelGrid g = grid_of(env, size);
    std::cout << "  region at (" << std::fixed << std::setprecision(2) << (c.cx + 0.5) * g.dx() << ", "
              << (c.cy + 0.5) * g.dy() << ") m, " << c.pixels.size() << " pixels\n";
  }
  return cli::exit_ok;
}

// ------------------------------------------------------------------------------------------------ evaluate
int run_evaluate(const std::vector<std::string>& args) {
  std::string model, data, threshold_s, min_s, seed_s;
  cli::Parser p("plankton learn evaluate",
                "Score predicted critical regions (thesis sec. 5.2): cluster the predicted pixels, score every cluster by\n"
                "its mu-criticality f(r)/v(r) on the held-out traces (v(r) = cluster area / free area), sum per environment;\n"
                "next to random regions of the same total area and the ground-truth label (the ceiling).");
  p.positional("MODEL", "model file, or 'labels' to score only the baselines", &model)
      .positional("DATA", "dataset folder (held-out environments with _heldout.txt traces)", &data)
      .option("--threshold", "P", "probability threshold (default 0.5)", &threshold_s)
      .option("--min-pixels", "N", "drop clusters smaller than N pixels (default 4)", &min_s)
      .option("--seed", "S", "seed of the random baseline (default 1)", &seed_s)
      .epilog("prints CSV: regions,envs,mean_summed_mu,mean_coverage,mean_clusters,mean_area_px\n"
              "(coverage: fraction of held-out traces through at least one region)\n\n" + std::string(kExit));
  if (!p.parse(args)) return cli::exit_ok;
  RegionOptions ro;
  ro.threshold = real_option(threshold_s, "--threshold", 0.5, 0.0, 1.0);
  ro.min_pixels = static_cast<std::size_t>(int_option(min_s, "--min-pixels", 4, 1, 1 << 20));
  const auto seed = static_cast<std::uint64_t>(int_option(seed_s, "--seed", 1, 0, 1LL << 50));
  const bool use_model = model != "labels";
  Model m = empty_model();
  if (use_model) m = open_model(model);
  struct Acc {
    double mu = 0, cov = 0, clusters = 0, area = 0;
    int n = 0;
    void add(const PixelGrid& g, const Image& occ, const std::vector<Cluster>& cs, const std::vector<Trace>& tr) {
      mu += summed_criticality(g, occ, cs, tr);
      cov += trace_coverage(g, cs, tr);
      clusters += static_cast<double>(cs.size());
      for (const auto& c : cs) area += static_cast<double>(c.pixels.size());
      ++n;
    }
  } pred, rnd, lab;
  const auto names = dataset_index(data);
  Progress bar("evaluate", names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    bar.update(k, names[k]);
    const StoredSample s = load_stored_sample(data, names[k]);
    if (s.heldout.empty()) continue;
    const PixelGrid g = grid_of(s.env, s.input.width);
    const auto label_clusters = connected_clusters(s.label, ro.min_pixels);
    lab.add(g, s.input, label_clusters, s.heldout);
    std::vector<Cluster> ref = label_clusters;
    if (use_model) {
      const auto pc = predicted_clusters(m, s.input, s.input, ro);
      pred.add(g, s.input, pc, s.heldout);
      ref = pc;
    }
    rnd.add(g, s.input, random_regions_like(s.input, ref, seed + k), s.heldout);
  }
  bar.update(names.size());
  if (lab.n == 0) input_error("data", "DATA", "no sample with held-out traces in " + data);
  std::cout << "regions,envs,mean_summed_mu,mean_coverage,mean_clusters,mean_area_px\n" << std::fixed << std::setprecision(3);
  auto row = [](const char* name, const Acc& a) {
    std::cout << name << "," << a.n << "," << a.mu / a.n << "," << a.cov / a.n << "," << a.clusters / a.n << "," << a.area / a.n << "\n";
  };
  if (use_model) row("predicted", pred);
  row(use_model ? "random-same-area-as-predicted" : "random-same-area-as-label", rnd);
  row("label", lab);
  return cli::exit_ok;
}

// ------------------------------------------------------------------------------------------------ bench
struct Run {
  double ms = 0;
  std::uint64_t states = 0, checks = 0;
  bool solved = false;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// non-trivial query: the straight workspace segment between the centres crosses an obstacle
bool crosses_obstacle(const Environment& env, const Se2State& a, const Se2State& b) {
  const int n = 200;
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    const double x = a[0] + t * (b[0] - a[0]), y = a[1] + t * (b[1] - a[1]);
    for (const Rect& r : env.obstacles)
      if (r.contains(x, y)) return true;
  }
  return false;
}

int run_bench(const std::vector<std::string>& args) {
  std::string model, envs_s, queries_s, seed_s, size_s, p_s, timeout_s, kinds_s = "wall_gap,rooms,corridor", threshold_s,
                                                                                    min_s, trace_q_s;
  bool all_queries = false;
  cli::Parser p("plankton learn bench",
                "Benchmark on held-out environments: uniform RRT-Connect vs Learn-and-Link RRT-Connect and the\n"
                "multi-source variant (same queries, same checker, same seeds).");
  p.positional("MODEL", "model file, or 'labels' to use ground-truth labels computed from traces of each env", &model)
      .option("--envs", "N", "held-out environments (required)", &envs_s)
      .option("--queries", "Q", "queries per environment (default 100)", &queries_s)
      .option("--seed", "S", "first environment seed (default 1000000: never used by generate's defaults)", &seed_s)
      .option("--kinds", "K,...", "environment families (default wall_gap,rooms,corridor)", &kinds_s)
      .option("--size", "PX", "image resolution (default 128; use the training resolution)", &size_s)
      .option("--p", "P", "probability of a critical-region sample (default 0.5)", &p_s)
      .option("--timeout", "S", "budget per query in seconds (default 5)", &timeout_s)
      .option("--threshold", "P", "probability threshold of a predicted critical pixel (default 0.5)", &threshold_s)
      .option("--min-pixels", "N", "drop clusters smaller than N pixels (default 4)", &min_s)
      .option("--label-queries", "Q", "MODEL = labels: traces used to compute each label (default 50)", &trace_q_s)
      .flag("--all-queries", "keep trivial queries too (default: only queries whose straight workspace line crosses an obstacle)",
            &all_queries)
      .epilog("prints CSV to stdout: planner,envs,queries,solved,median_ms,p95_ms,median_states,median_checks\n"
              "(unsolved queries count with their full budget and final counts)\n\n" + std::string(kExit));
  if (!p.parse(args)) return cli::exit_ok;
  if (envs_s.empty()) throw cli::UsageError("plankton learn bench: --envs N is required");
  const auto n_envs = static_cast<std::size_t>(int_option(envs_s, "--envs", 0, 1, 100000));
  const int queries = static_cast<int>(int_option(queries_s, "--queries", 100, 1, 1000000));
  const auto seed = static_cast<std::uint64_t>(int_option(seed_s, "--seed", 1000000, 0, 1LL << 50));
  const int size = static_cast<int>(int_option(size_s, "--size", 128, 8, 1024));
  const double prob = real_option(p_s, "--p", 0.5, 0.0, 1.0);
  const double timeout = real_option(timeout_s, "--timeout", 5.0, 1e-3, 1e6);
  RegionOptions ro;
  ro.threshold = real_option(threshold_s, "--threshold", 0.5, 0.0, 1.0);
  ro.min_pixels = static_cast<std::size_t>(int_option(min_s, "--min-pixels", 4, 1, 1 << 20));
  const int label_queries = static_cast<int>(int_option(trace_q_s, "--label-queries", 50, 1, 100000));
  const auto kinds = parse_kinds(kinds_s);
  const bool use_model = model != "labels";
  Model m = empty_model();
  if (use_model) m = open_model(model);
  const char* names[3] = {"uniform-rrtconnect", "learn-and-link-rrtconnect", "learn-and-link-multisource"};
  std::vector<Run> runs[3];
  std::size_t empty_regions = 0;
  Progress bar("bench", n_envs);
  for (std::size_t k = 0; k < n_envs; ++k) {
    const Environment env = nth_environment(kinds, seed, k, 10.0);
    bar.update(k, env.name);
    const PixelGrid g = grid_of(env, size);
    const Image occ = rasterize(env, g);
    std::vector<Cluster> clusters;
    if (use_model) {
      clusters = predicted_clusters(m, occ, occ, ro);
    } else {
      PipelineSettings ps;
      ps.resolution = size;
      ps.traces.queries = label_queries;
      ps.heldout_queries = 0;
      clusters = connected_clusters(make_sample(env, ps, env.seed).label, ro.min_pixels);
    }
    const CriticalRegions regions = regions_from_clusters(g, clusters);
    empty_regions += regions.empty();
    const Se2Space space = make_se2_space(env);
    Se2Checker checker(env);
    Se2MotionValidator v(space, checker, default_se2_resolution);
    motion::RrtConnect<Se2Space, Se2MotionValidator> uni(space, v);
    motion::RrtConnect<Se2Space, Se2MotionValidator, Se2CriticalSampler> lal(space, v, make_se2_critical_sampler(space, regions, prob));
    MultiSourceRrtConnect<Se2Space, Se2MotionValidator, Se2CriticalSampler> ms(space, v, make_se2_critical_sampler(space, regions, prob));
    Rng rng(env.seed ^ 0xBE7C4ULL);
    for (int q = 0; q < queries;) {
      Se2State a, b;
      if (!random_valid_state(space, checker, rng, a) || !random_valid_state(space, checker, rng, b)) break;
      if (!all_queries && !crosses_obstacle(env, a, b)) continue;
      ++q;
      const auto problem = motion::make_problem(a, b);
      const std::uint64_t qs = rng();
      const Budget budget = Budget::of_seconds(timeout);
      auto record = [&](int which, const motion::PlannerResult<Se2State>& r) {
        runs[which].push_back({static_cast<double>(r.stats.total_ns) * 1e-6, r.stats.states, r.stats.checks, r.status == Status::solved});
      };
      record(0, uni.solve(problem, budget, qs));
      record(1, lal.solve(problem, budget, qs));
      record(2, ms.solve(problem, budget, qs));
    }
  }
  bar.update(n_envs);
  std::cerr << "regions: " << (use_model ? "predicted by " + model : std::string("ground-truth labels (traces of each env)"))
            << "; " << empty_regions << " of " << n_envs << " environments without regions (sampling stays uniform there)\n";
  std::cout << "planner,envs,queries,solved,median_ms,p95_ms,median_states,median_checks\n";
  std::size_t solved[3] = {0, 0, 0};
  for (int w = 0; w < 3; ++w) {
    std::vector<double> ms, st, ch;
    for (const Run& r : runs[w]) {
      ms.push_back(r.ms);
      st.push_back(static_cast<double>(r.states));
      ch.push_back(static_cast<double>(r.checks));
      solved[w] += r.solved;
    }
    std::cout << names[w] << "," << n_envs << "," << runs[w].size() << "," << solved[w] << "," << std::fixed
              << std::setprecision(3) << quantile(ms, 0.5) << "," << quantile(ms, 0.95) << "," << std::setprecision(0)
              << quantile(st, 0.5) << "," << quantile(ch, 0.5) << "\n";
  }
  return (solved[1] < solved[0] || solved[2] < solved[0]) ? cli::exit_failure : cli::exit_ok;
}

// ------------------------------------------------------------------------------------------------ dispatch
int run_learn(const std::vector<std::string>& args) {
  const char* help =
      "usage: plankton learn <generate|train|predict|evaluate|bench> [options]\n\n"
      "Learn and Link (Molina, Kumar & Srivastava, ICRA 2020): learn critical regions from solved motion problems\n"
      "and bias RRT-Connect sampling with them.\n\n"
      "  generate --envs N [--size PX] [--seed S] --out DATA     environments, traces, labels, pictures\n"
      "  train DATA [--preset small|thesis] [--epochs E] --out MODEL   train the encoder-decoder (libtorch)\n"
      "  predict MODEL ENV.json --out map.png                    predicted critical regions\n"
      "  evaluate MODEL DATA                                      summed mu-criticality vs baselines\n"
      "  bench MODEL --envs N [--queries Q]                       planner benchmark (CSV)\n\n"
      "Run 'plankton learn <sub> --help' for the options of each subcommand.\n";
  if (args.empty()) {
    std::cerr << help;
    return cli::exit_usage;
  }
  if (args[0] == "--help" || args[0] == "-h") {
    std::cout << help;
    return cli::exit_ok;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "generate") return run_generate(rest);
  if (args[0] == "train") return run_train(rest);
  if (args[0] == "predict") return run_predict(rest);
  if (args[0] == "evaluate") return run_evaluate(rest);
  if (args[0] == "bench") return run_bench(rest);
  throw cli::UsageError("plankton learn: unknown subcommand '" + args[0] + "'\n" + help);
}

}  // namespace cmd_learn

PLANKTON_REGISTER_COMMAND("learn", "learn critical regions and plan with them (Learn and Link)", 60, cmd_learn::run_learn);
