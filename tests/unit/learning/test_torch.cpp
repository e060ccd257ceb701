// SPDX-License-Identifier: MIT
// The libtorch encoder-decoder (the one test TU that includes torch; built with PLANKTON_WITH_TORCH only).
#include <catch2/catch.hpp>

#if defined(PLANKTON_WITH_TORCH)

#include <plankton/learning.hpp>

#include <cstdio>
#include <filesystem>

using namespace plankton;
using namespace plankton::learning;

TEST_CASE("torch encoder-decoder: 14 convolutions, a tiny training run lowers the loss, the model round-trips", "[learning][torch]") {
  torchnet::NetworkConfig cfg{{4, 8, 8}};
  torchnet::EncoderDecoder net(cfg);
  CHECK(torchnet::convolution_count(net) == 14);
  CHECK(torchnet::preset("thesis").channels[2] == 256);
  CHECK_THROWS_AS(torchnet::preset("huge"), InputError);
  // 4 synthetic 32 x 32 samples: the critical pixels are a gap in a wall
  std::vector<Image> xs, ys;
  for (int k = 0; k < 4; ++k) {
    Image x(32, 32, 1.0f), y(32, 32, 0.0f);
    const int gap = 6 + 5 * k;
    for (int j = 0; j < 32; ++j) {
      if (std::abs(j - gap) <= 1) {
        for (int i = 14; i < 18; ++i) y.at(i, j) = 1.0f;
        continue;
      }
      for (int i = 15; i < 17; ++i) x.at(i, j) = 0.0f;
    }
    xs.push_back(x);
    ys.push_back(y);
  }
  torchnet::TrainSettings ts;
  ts.epochs = 30;
  ts.batch_size = 4;
  ts.learning_rate = 1e-2;
  ts.threads = 1;
  ts.flips = false;
  const auto r = torchnet::train(net, xs, ys, ts);
  REQUIRE(r.step_loss.size() == 30);
  const double first = r.step_loss.front();
  const double last = (r.step_loss[27] + r.step_loss[28] + r.step_loss[29]) / 3;
  CHECK(last < 0.7 * first);
  CHECK(r.critical_weight > 1.0);
  const Image p = torchnet::predict(net, xs[0]);
  REQUIRE(p.width == 32);
  CHECK(p.min() >= 0.0f);
  CHECK(p.max() <= 1.0f);
  const std::string path = (std::filesystem::temp_directory_path() / "plankton_learning_model.pt").string();
  torchnet::save_model(net, path);
  auto back = torchnet::load_model(path);
  CHECK(back->config.channels == cfg.channels);
  const Image q = torchnet::predict(back, xs[0]);
  for (std::size_t k = 0; k < p.size(); ++k) REQUIRE(q.data[k] == Approx(p.data[k]).margin(1e-6));
  std::remove(path.c_str());
  CHECK_THROWS_AS(torchnet::load_model("/nonexistent/model.pt"), InputError);
  CHECK_THROWS_AS(torchnet::train(net, xs, {}, ts), InputError);
}

#endif  // PLANKTON_WITH_TORCH
