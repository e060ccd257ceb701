// SPDX-License-Identifier: MIT
/// @file learning/torch/network.hpp
/// The critical-region network (Molina's thesis, ch. 4; libtorch C++ API): a SegNet-style encoder-decoder
/// (Badrinarayanan, Kendall & Cipolla, "SegNet", IEEE PAMI 2017) with 14 3x3 convolutions, 7 in the
/// encoder (groups of 2, 2, 3: c0-c0 / c1-c1 / c2-c2-c2) and 7 in the mirrored decoder (c2-c2-c1 / c1-c0 /
/// c0-classes), batch normalisation + ReLU after every convolution but the last (the classifier),
/// 2x2 max-pooling with stride 2 after each encoder group and max-unpooling with the stored pooling
/// indices before each decoder group, pixel-wise softmax cross entropy with class weights (the critical
/// class is rare), Adam (Kingma & Ba 2015). Presets: `thesis` (64 / 128 / 256 filters) and `small`
/// (8 / 16 / 32, trains on 2 CPU cores).
///
/// Only compiled when PLANKTON_WITH_TORCH is defined (the libtorch headers are very heavy: include this
/// from one translation unit per program).
#pragma once

#if defined(PLANKTON_WITH_TORCH)

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <torch/torch.h>

#include <plankton/core/error.hpp>
#include <plankton/learning/image.hpp>

namespace plankton::learning::torchnet {

/// Filter counts of the three encoder groups (the decoder mirrors them).
struct NetworkConfig {
  std::array<std::int64_t, 3> channels{8, 16, 32};  ///< c0, c1, c2
  /// The thesis network: 64 / 128 / 256.
  [[nodiscard]] static NetworkConfig thesis() { return {{64, 128, 256}}; }
  /// A small network for CPU training: 8 / 16 / 32.
  [[nodiscard]] static NetworkConfig small() { return {{8, 16, 32}}; }
};

/// Preset by name ("thesis" or "small").
/// @throws InputError `plankton.learning.preset` for another name.
[[nodiscard]] inline NetworkConfig preset(const std::string& name) {
  if (name == "thesis") return NetworkConfig::thesis();
  if (name == "small") return NetworkConfig::small();
  plankton::detail::throw_input_error("plankton.learning.preset", {"<preset>", 0, 0, "preset"},
                                      "unknown preset '" + name + "' (expected small or thesis)");
}

/// 3x3 convolution (padding 1) + batch normalisation + ReLU.
struct ConvBnReluImpl : torch::nn::Module {
  /// in -> out channels.
  ConvBnReluImpl(std::int64_t in, std::int64_t out)
      : conv(register_module("conv", torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, 3).padding(1)))),
        bn(register_module("bn", torch::nn::BatchNorm2d(out))) {}
  /// relu(bn(conv(x))).
  torch::Tensor forward(const torch::Tensor& x) { return torch::relu(bn->forward(conv->forward(x))); }
  torch::nn::Conv2d conv;       ///< convolution
  torch::nn::BatchNorm2d bn;    ///< batch normalisation
};
TORCH_MODULE(ConvBnRelu);

/// The encoder-decoder: input N x 1 x H x W (H, W divisible by 8), output N x 2 x H x W class scores.
struct EncoderDecoderImpl : torch::nn::Module {
  /// Build with `cfg` filter counts.
  explicit EncoderDecoderImpl(const NetworkConfig& cfg) : config(cfg) {
    const auto [c0, c1, c2] = cfg.channels;
    const std::int64_t enc[7][2] = {{1, c0}, {c0, c0}, {c0, c1}, {c1, c1}, {c1, c2}, {c2, c2}, {c2, c2}};
    const std::int64_t dec[6][2] = {{c2, c2}, {c2, c2}, {c2, c1}, {c1, c1}, {c1, c0}, {c0, c0}};
    for (int k = 0; k < 7; ++k) encoder.push_back(register_module("enc" + std::to_string(k), ConvBnRelu(enc[k][0], enc[k][1])));
    for (int k = 0; k < 6; ++k) decoder.push_back(register_module("dec" + std::to_string(k), ConvBnRelu(dec[k][0], dec[k][1])));
    classifier = register_module("classifier", torch::nn::Conv2d(torch::nn::Conv2dOptions(c0, 2, 3).padding(1)));
  }
  /// Class scores (logits) per pixel.
  torch::Tensor forward(torch::Tensor x) {
    static constexpr int groups[3] = {2, 2, 3};
    std::vector<torch::Tensor> indices;
    std::vector<std::vector<std::int64_t>> sizes;
    int k = 0;
    for (int g = 0; g < 3; ++g) {
      for (int l = 0; l < groups[g]; ++l) x = encoder[static_cast<std::size_t>(k++)]->forward(x);
      sizes.push_back({x.size(2), x.size(3)});
      auto [pooled, idx] = torch::max_pool2d_with_indices(x, {2, 2}, {2, 2});
      x = pooled;
      indices.push_back(idx);
    }
    static constexpr int dgroups[3] = {3, 2, 2};
    k = 0;
    for (int g = 0; g < 3; ++g) {
      const std::size_t lvl = static_cast<std::size_t>(2 - g);
      x = torch::max_unpool2d(x, indices[lvl], sizes[lvl]);
      for (int l = 0; l < dgroups[g]; ++l) {
        if (g == 2 && l == 1) return classifier->forward(x);
        x = decoder[static_cast<std::size_t>(k++)]->forward(x);
      }
    }
    return x;  // not reached
  }
  NetworkConfig config;                  ///< filter counts
  std::vector<ConvBnRelu> encoder;       ///< 7 encoder convolutions
  std::vector<ConvBnRelu> decoder;       ///< 6 decoder convolutions with BN + ReLU
  torch::nn::Conv2d classifier{nullptr}; ///< the 14th convolution: 2 class scores
};
TORCH_MODULE(EncoderDecoder);

/// Number of 3x3 convolutions of a network (14 by construction).
[[nodiscard]] inline int convolution_count(EncoderDecoder& net) {
  int n = 0;
  for (const auto& m : net->modules(false))
    if (m->as<torch::nn::Conv2d>()) ++n;
  return n;
}

/// Stack images (all the same size) into an N x 1 x H x W float tensor, centred: v - 0.5.
[[nodiscard]] inline torch::Tensor to_tensor(const std::vector<const Image*>& imgs) {
  const std::int64_t h = imgs.front()->height, w = imgs.front()->width;
  torch::Tensor t = torch::empty({static_cast<std::int64_t>(imgs.size()), 1, h, w});
  for (std::size_t k = 0; k < imgs.size(); ++k)
    t[static_cast<std::int64_t>(k)][0] =
        torch::from_blob(const_cast<float*>(imgs[k]->data.data()), {h, w}, torch::kFloat).clone() - 0.5;
  return t;
}

/// Settings of train().
struct TrainSettings {
  int epochs = 10;                ///< passes over the data
  int batch_size = 8;             ///< images per step
  double learning_rate = 1e-3;    ///< Adam step size
  double critical_weight = 0.0;   ///< cross-entropy weight of the critical class; <= 0: (low pixels / high pixels), capped at 50
  std::uint64_t seed = 1;         ///< shuffling, flips and initialisation
  int threads = 2;                ///< intra-op CPU threads
  bool flips = true;              ///< random horizontal / vertical flips (the labels flip with the input)
  int max_steps = 0;              ///< stop after this many optimiser steps (0: no limit; for tests)
  /// Called after every step: (epoch, step in epoch, steps per epoch, loss).
  std::function<void(int, int, int, double)> progress;
};

/// Outcome of train().
struct TrainResult {
  std::vector<double> step_loss;   ///< loss of every optimiser step
  std::vector<double> epoch_loss;  ///< mean loss per epoch
  double critical_weight = 1.0;    ///< class weight used for the critical class
};

/// Train `net` on (input, label) pairs (labels binary, 1 = critical) with weighted pixel-wise softmax cross
/// entropy and Adam. Deterministic for a seed on one thread count.
/// @throws InputError `plankton.learning.train.data` for empty or mismatched data.
inline TrainResult train(EncoderDecoder& net, const std::vector<Image>& inputs, const std::vector<Image>& labels,
                         const TrainSettings& s) {
  if (inputs.empty() || inputs.size() != labels.size())
    plankton::detail::throw_input_error("plankton.learning.train.data", {"<dataset>", 0, 0, ""},
                                        "need the same non-zero number of inputs and labels");
  for (std::size_t k = 0; k < inputs.size(); ++k)
    if (inputs[k].width != inputs[0].width || inputs[k].height != inputs[0].height || labels[k].width != inputs[0].width ||
        labels[k].height != inputs[0].height || inputs[0].width % 8 != 0 || inputs[0].height % 8 != 0)
      plankton::detail::throw_input_error("plankton.learning.train.data", {"<dataset>", 0, 0, "sample " + std::to_string(k)},
                                          "all images must have one size, divisible by 8");
  torch::set_num_threads(std::max(1, s.threads));
  torch::manual_seed(s.seed);
  TrainResult out;
  double pos = 0.0, all = 0.0;
  for (const Image& l : labels)
    for (float v : l.data) pos += v > 0.5f, all += 1.0;
  out.critical_weight = s.critical_weight > 0.0 ? s.critical_weight : std::min(50.0, (all - pos) / std::max(1.0, pos));
  const torch::Tensor weight = torch::tensor({1.0f, static_cast<float>(out.critical_weight)});
  torch::optim::Adam opt(net->parameters(), torch::optim::AdamOptions(s.learning_rate));
  net->train();
  const auto n = static_cast<std::int64_t>(inputs.size());
  const std::int64_t bs = std::max(1, s.batch_size);
  const int steps = static_cast<int>((n + bs - 1) / bs);
  int total_steps = 0;
  for (int e = 0; e < s.epochs; ++e) {
    const torch::Tensor perm = torch::randperm(n, torch::kLong);
    double sum = 0.0;
    for (int st = 0; st < steps; ++st) {
      std::vector<const Image*> xb, yb;
      for (std::int64_t k = st * bs; k < std::min(n, (st + 1) * bs); ++k) {
        const auto id = static_cast<std::size_t>(perm[k].item<std::int64_t>());
        xb.push_back(&inputs[id]);
        yb.push_back(&labels[id]);
      }
      torch::Tensor x = to_tensor(xb);
      torch::Tensor y = (to_tensor(yb) > 0.0).squeeze(1).to(torch::kLong);
      if (s.flips) {
        if (torch::rand({1}).item<float>() < 0.5f) x = x.flip({3}), y = y.flip({2});
        if (torch::rand({1}).item<float>() < 0.5f) x = x.flip({2}), y = y.flip({1});
      }
      opt.zero_grad();
      const torch::Tensor loss = torch::nn::functional::cross_entropy(
          net->forward(x), y, torch::nn::functional::CrossEntropyFuncOptions().weight(weight));
      loss.backward();
      opt.step();
      const double l = loss.item<double>();
      out.step_loss.push_back(l);
      sum += l;
      if (s.progress) s.progress(e, st, steps, l);
      if (s.max_steps > 0 && ++total_steps >= s.max_steps) {
        out.epoch_loss.push_back(sum / (st + 1));
        return out;
      }
    }
    out.epoch_loss.push_back(sum / steps);
  }
  return out;
}

/// Probability of the critical class per pixel for one input image (eval mode, no gradients).
[[nodiscard]] inline Image predict(EncoderDecoder& net, const Image& input) {
  torch::NoGradGuard ng;
  net->eval();
  const torch::Tensor p = torch::softmax(net->forward(to_tensor({&input})), 1)[0][1].contiguous();
  Image out(input.width, input.height);
  std::copy(p.data_ptr<float>(), p.data_ptr<float>() + out.size(), out.data.begin());
  return out;
}

/// Save `net` (its preset channels and all parameters / buffers) to `path`.
/// @throws InputError `plankton.learning.io` when writing fails.
inline void save_model(EncoderDecoder& net, const std::string& path) {
  try {
    torch::serialize::OutputArchive ar;
    ar.write("plankton_channels", torch::tensor({net->config.channels[0], net->config.channels[1], net->config.channels[2]}));
    net->save(ar);
    ar.save_to(path);
  } catch (const c10::Error& e) {
    plankton::detail::throw_input_error("plankton.learning.io", {path, 0, 0, ""}, std::string("cannot save model: ") + e.what_without_backtrace());
  }
}

/// Load a model written by save_model().
/// @throws InputError `plankton.learning.model` when the file is missing or not a plankton model.
[[nodiscard]] inline EncoderDecoder load_model(const std::string& path) {
  try {
    torch::serialize::InputArchive ar;
    ar.load_from(path);
    torch::Tensor ch;
    ar.read("plankton_channels", ch);
    NetworkConfig cfg;
    for (int k = 0; k < 3; ++k) cfg.channels[static_cast<std::size_t>(k)] = ch[k].item<std::int64_t>();
    EncoderDecoder net(cfg);
    net->load(ar);
    net->eval();
    return net;
  } catch (const c10::Error& e) {
    plankton::detail::throw_input_error("plankton.learning.model", {path, 0, 0, ""},
                                        std::string("not a plankton learning model: ") + e.what_without_backtrace());
  }
}

}  // namespace plankton::learning::torchnet

#endif  // PLANKTON_WITH_TORCH
