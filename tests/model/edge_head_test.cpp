#include <catch2/catch.hpp>

#include "model/internal/edge_head.h"
#include "model/internal/mode_choice.h"
#include "model/internal/mode_network.h"

using namespace modescope::internal;

namespace {

// The edge head written as plain ATen operations (what edge_head.cpp fuses):
// E_hat = ReLU(FC(4 -> G*R)) as [E, G, R], scores E_hat . w, slice sum_g chosen_g E_hat_g,
// eta = the sum over each row's edges of FC(G -> R)(chosen) * slice.
struct Reference {
  torch::Tensor scores, slice, eta;
};

// Edges spread over 5 output rows, unevenly and out of order, one row with none.
torch::Tensor RowsOf(int64_t edges) { return torch::tensor(std::vector<int64_t>{3, 0, 3, 1, 4}).repeat(edges).narrow(0, 0, edges); }
constexpr int64_t kRows = 6;

Reference Plain(const torch::Tensor& x, const torch::Tensor& w, const torch::Tensor& b, const torch::Tensor& ws,
                const torch::Tensor& chosen, const torch::Tensor& pw, const torch::Tensor& pb) {
  const int64_t e = x.size(0), g = chosen.size(1), r = ws.size(0);
  auto emb = torch::relu(torch::addmm(b, x, w.t())).view({e, g, r});
  auto slice = (chosen.unsqueeze(-1) * emb).sum(1);
  auto eta = torch::zeros({kRows, r}, x.options()).index_add(0, RowsOf(e), torch::addmm(pb, chosen, pw.t()) * slice);
  return {torch::matmul(emb, ws), slice, eta};
}

Reference Fused(const torch::Tensor& x, const torch::Tensor& w, const torch::Tensor& b, const torch::Tensor& ws,
                const torch::Tensor& chosen, const torch::Tensor& pw, const torch::Tensor& pb) {
  auto st = ChosenSliceAndPatternEta(x, {w, b}, chosen, {pw, pb}, RowsOf(x.size(0)), kRows);
  return {ModeScores(x, {w, b}, ws, chosen.size(1)), st.slice, st.eta};
}

struct Case {
  torch::Tensor x, w, b, ws, logits, pw, pb;
};

Case Draw(int64_t edges, int64_t g, int64_t r, torch::Dtype dtype, uint64_t seed) {
  auto gen = MakeGenerator(seed);
  auto opt = torch::TensorOptions().dtype(dtype);
  return {torch::randn({edges, 4}, gen, opt) * 2.0, torch::randn({g * r, 4}, gen, opt) * 0.5,
          torch::randn({g * r}, gen, opt) * 0.5, torch::randn({r}, gen, opt), torch::randn({edges, g}, gen, opt),
          torch::randn({r, g}, gen, opt), torch::randn({r}, gen, opt)};
}

}  // namespace

TEST_CASE("Edge head: fused scores, chosen slice and eta equal the ATen layer, values and gradients", "[model]") {
  const int64_t edges = 37, g = 3, r = 19;  // r not a multiple of the vector width
  for (int kind = 0; kind < 3; ++kind) {   // one-hot, straight-through one-hot, soft
    INFO("chosen kind " << kind);
    Case c = Draw(edges, g, r, torch::kDouble, 11 + kind);
    auto gen = MakeGenerator(5);
    auto run = [&](bool fused) {
      auto w = c.w.clone().requires_grad_(true), b = c.b.clone().requires_grad_(true);
      auto ws = c.ws.clone().requires_grad_(true), logits = c.logits.clone().requires_grad_(true);
      auto pw = c.pw.clone().requires_grad_(true), pb = c.pb.clone().requires_grad_(true);
      torch::Tensor chosen;
      if (kind == 0) chosen = torch::one_hot(logits.argmax(-1), g).to(torch::kDouble);
      else if (kind == 1) chosen = GumbelStraightThrough(torch::log_softmax(logits, -1), 0.5, gen);
      else chosen = torch::softmax(logits, -1);
      const Reference out = (fused ? Fused : Plain)(c.x, w, b, ws, chosen, pw, pb);
      // A loss that weighs every output differently, so each gradient entry is tested.
      auto weights_s = torch::linspace(-1, 2, edges * g, torch::kDouble).view({edges, g});
      auto weights_z = torch::linspace(1, -3, edges * r, torch::kDouble).view({edges, r});
      auto weights_t = torch::linspace(-2, 1, kRows * r, torch::kDouble).view({kRows, r});
      ((out.scores * weights_s).sum() + (out.slice * weights_z).sum() + out.slice.pow(2).sum() +
       (out.eta * weights_t).sum() + out.eta.pow(2).sum())
          .backward();
      return std::vector<torch::Tensor>{out.scores.detach(), out.slice.detach(), out.eta.detach(), w.grad(),
                                        b.grad(), ws.grad(), pw.grad(), pb.grad(),
                                        kind == 0 ? torch::zeros({1}) : logits.grad()};
    };
    gen = MakeGenerator(5);
    const auto fused = run(true);
    gen = MakeGenerator(5);
    const auto plain = run(false);
    const char* names[] = {"scores", "slice", "eta", "d weight", "d bias", "d score weight", "d pattern weight",
                           "d pattern bias", "d chosen logits"};
    for (size_t i = 0; i < fused.size(); ++i) {
      INFO(names[i]);
      REQUIRE(fused[i].sizes() == plain[i].sizes());
      CHECK(torch::allclose(fused[i], plain[i], 1e-10, 1e-10));
    }
    CHECK(plain[3].abs().sum().item<double>() > 0);
    CHECK(plain[6].abs().sum().item<double>() > 0);
    if (kind > 0) CHECK(plain[8].abs().sum().item<double>() > 0);
  }
}

TEST_CASE("Edge head: float path (the training dtype's kernels) agrees with the ATen layer; no edges", "[model]") {
  Case c = Draw(500, 3, 128, torch::kFloat, 21);  // the paper's G = 3, R = 128
  auto run = [&](bool fused) {
    auto w = c.w.clone().requires_grad_(true), b = c.b.clone().requires_grad_(true);
    auto ws = c.ws.clone().requires_grad_(true), logits = c.logits.clone().requires_grad_(true);
    auto pw = c.pw.clone().requires_grad_(true), pb = c.pb.clone().requires_grad_(true);
    auto soft = torch::softmax(logits, -1);
    auto chosen = torch::one_hot(soft.argmax(-1), 3).to(torch::kFloat) - soft.detach() + soft;
    const Reference out = (fused ? Fused : Plain)(c.x, w, b, ws, chosen, pw, pb);
    (out.scores.pow(2).sum() + out.slice.pow(2).sum() + out.eta.pow(2).sum()).backward();
    return std::vector<torch::Tensor>{out.scores.detach(), out.slice.detach(), out.eta.detach(), w.grad(),
                                      b.grad(),           ws.grad(),           pw.grad(),         pb.grad(),
                                      logits.grad()};
  };
  const auto fused = run(true), plain = run(false);
  for (size_t i = 0; i < fused.size(); ++i) {
    INFO("output " << i);
    const double scale = plain[i].abs().max().item<double>();
    CHECK((fused[i] - plain[i]).abs().max().item<double>() <= 1e-5 * scale + 1e-6);
  }
  auto none = torch::zeros({0, 4});
  CHECK(ModeScores(none, {c.w, c.b}, c.ws, 3).sizes() == torch::IntArrayRef({0, 3}));
  const auto empty = ChosenSliceAndPatternEta(none, {c.w, c.b}, torch::zeros({0, 3}), {c.pw, c.pb},
                                              torch::zeros({0}, torch::kLong), 4);
  CHECK(empty.slice.sizes() == torch::IntArrayRef({0, 128}));
  CHECK(torch::equal(empty.eta, torch::zeros({4, 128})));
  // A row index outside eta is an error, not a write past its end.
  CHECK_THROWS(ChosenSliceAndPatternEta(c.x.narrow(0, 0, 2), {c.w, c.b}, torch::zeros({2, 3}), {c.pw, c.pb},
                                        torch::tensor(std::vector<int64_t>{0, 4}), 4));
}

TEST_CASE("Edge head: the training node equals scores, Gumbel draw and slice in a row, values and gradients", "[model]") {
  const int64_t edges = 41, g = 3, r = 19;
  for (const auto dtype : {torch::kDouble, torch::kFloat}) {
    INFO((dtype == torch::kDouble ? "double" : "float"));
    Case c = Draw(edges, g, r, dtype, 31);
    auto score_bias0 = torch::full({1}, 0.3, torch::TensorOptions().dtype(dtype));
    auto run = [&](bool fused) {
      auto w = c.w.clone().requires_grad_(true), b = c.b.clone().requires_grad_(true);
      auto ws = c.ws.clone().requires_grad_(true), sb = score_bias0.clone().requires_grad_(true);
      auto pw = c.pw.clone().requires_grad_(true), pb = c.pb.clone().requires_grad_(true);
      auto gen = MakeGenerator(8);
      const auto rows = RowsOf(edges);
      torch::Tensor log_p, chosen, slice, eta;
      if (fused) {
        auto noise = GumbelNoise(torch::empty({edges, g}, c.x.options()), gen);
        auto out = EdgeHeadForTraining(c.x, {w, b}, ws, sb, {pw, pb}, noise, 0.5, rows, kRows);
        std::tie(log_p, chosen, slice, eta) = std::make_tuple(out.log_p, out.chosen, out.slice, out.eta);
      } else {
        auto scores = ModeScores(c.x, {w, b}, ws, g) + sb;
        std::tie(log_p, chosen) = LogSoftmaxAndGumbelStraightThrough(scores, 0.5, gen);
        auto st = ChosenSliceAndPatternEta(c.x, {w, b}, chosen, {pw, pb}, rows, kRows);
        std::tie(slice, eta) = std::make_tuple(st.slice, st.eta);
      }
      // Every output in the loss with its own weights, as the rate reduction uses chosen and slice.
      auto weight = [&](int64_t n, int64_t m, double a, double z) {
        return torch::linspace(a, z, n * m, c.x.options()).view({n, m});
      };
      ((log_p * weight(edges, g, -1, 1)).sum() + (chosen * weight(edges, g, 2, -1)).sum() +
       (slice * weight(edges, r, 1, -2)).sum() + slice.pow(2).sum() + (eta * weight(kRows, r, -2, 1)).sum())
          .backward();
      return std::vector<torch::Tensor>{log_p.detach(), chosen.detach(), slice.detach(), eta.detach(), w.grad(),
                                        b.grad(), ws.grad(), sb.grad(), pw.grad(), pb.grad()};
    };
    const auto fused = run(true), plain = run(false);
    const char* names[] = {"log p", "chosen", "slice", "eta", "d weight", "d bias", "d score weight",
                           "d score bias", "d pattern weight", "d pattern bias"};
    for (size_t i = 0; i < fused.size(); ++i) {
      INFO(names[i]);
      REQUIRE(fused[i].sizes() == plain[i].sizes());
      const double scale = plain[i].abs().max().item<double>(), tol = dtype == torch::kDouble ? 1e-10 : 1e-5;
      CHECK((fused[i] - plain[i]).abs().max().item<double>() <= tol * scale + tol);
    }
    CHECK(plain[4].abs().sum().item<double>() > 0);
    CHECK(plain[6].abs().sum().item<double>() > 0);
  }
}
