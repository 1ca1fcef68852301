#include <catch2/catch.hpp>

#include "model/internal/lstm_sequence.h"

using namespace modescope::internal;

// The fused sequence against torch::nn::LSTMCell run step by step by autograd:
// the same outputs and the same gradients of the inputs and all four weights.
TEST_CASE("LstmSequence: outputs and gradients equal LSTMCell step by step", "[model]") {
  torch::manual_seed(5);
  const int64_t n = 3, steps = 5, in = 4, hidden = 6;
  torch::nn::LSTMCell cell(torch::nn::LSTMCellOptions(in, hidden));
  cell->to(torch::kDouble);
  auto x0 = torch::randn({n, steps, in}, torch::kDouble);
  // Unequal weights per output step, and none on step 1, so every path back through time is checked.
  auto weight = torch::randn({steps, n, hidden}, torch::kDouble);
  weight[1].zero_();

  auto run = [&](bool fused) {
    cell->zero_grad();
    auto x = x0.clone().requires_grad_(true);
    torch::Tensor hs;
    if (fused) {
      hs = LstmSequence(x, {cell->weight_ih, cell->weight_hh, cell->bias_ih, cell->bias_hh});
    } else {
      auto h = torch::zeros({n, hidden}, torch::kDouble), c = torch::zeros({n, hidden}, torch::kDouble);
      std::vector<torch::Tensor> out;
      for (int64_t t = 0; t < steps; ++t) {
        auto hc = cell(x.select(1, t), std::make_tuple(h, c));
        h = std::get<0>(hc);
        c = std::get<1>(hc);
        out.push_back(h);
      }
      hs = torch::stack(out, 0);
    }
    (hs * weight).sum().backward();
    return std::vector<torch::Tensor>{hs.detach(), x.grad(), cell->weight_ih.grad().clone(),
                                      cell->weight_hh.grad().clone(), cell->bias_ih.grad().clone(),
                                      cell->bias_hh.grad().clone()};
  };
  const auto fused = run(true), plain = run(false);
  REQUIRE(fused[0].sizes() == torch::IntArrayRef({steps, n, hidden}));
  for (size_t i = 0; i < fused.size(); ++i) {
    INFO("output " << i << " (0: h, 1: dx, 2-5: dW_ih, dW_hh, db_ih, db_hh)");
    CHECK(torch::allclose(fused[i], plain[i], 1e-10, 1e-12));
    CHECK(plain[i].abs().sum().item<double>() > 0);
  }
}

TEST_CASE("LstmSequence: a float sequence agrees with LSTMCell to float precision", "[model]") {
  torch::manual_seed(6);
  torch::nn::LSTMCell cell(torch::nn::LSTMCellOptions(128, 128));
  auto x = torch::randn({40, 19, 128});
  auto hs = LstmSequence(x, {cell->weight_ih, cell->weight_hh, cell->bias_ih, cell->bias_hh});
  auto h = torch::zeros({40, 128}), c = torch::zeros({40, 128});
  for (int64_t t = 0; t < 19; ++t) {
    auto hc = cell(x.select(1, t), std::make_tuple(h, c));
    h = std::get<0>(hc);
    c = std::get<1>(hc);
  }
  CHECK((hs[18] - h).abs().max().item<double>() < 1e-5);
}
