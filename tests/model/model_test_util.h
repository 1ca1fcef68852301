#pragma once
// What tests/model's cases share: a handle on a network's parameter by name, the small cv model the
// training tests train, and central differences against autograd.
#include <catch2/catch.hpp>
#include <functional>
#include <string>

#include "model/internal/mode_network.h"
#include "model/model_options.h"

namespace modescope::test {

// A handle on one of a network's own parameters by name (its storage, its gradient), for tests that set
// or nudge a weight: named_parameters() is a copy of the handles, so the handle is returned by value.
inline torch::Tensor Parameter(internal::ModeNetwork& net, const std::string& name) {
  for (const auto& p : net->named_parameters())
    if (p.key() == name) return p.value();
  FAIL("no parameter " << name);
  return {};
}

// The model options small enough to train in a test: offsets from constant velocity, R = 8, 16 hidden.
inline ModelOptions SmallCvModel(Variant variant = Variant::kV1) {
  ModelOptions o;
  o.variant = variant;
  o.offset_base = OffsetBase::kCv;
  o.mode_dim = o.embed = 8;
  o.hidden = 16;
  return o;
}

// Central differences (step 1e-6, double) of f along every entry of x0, against autograd's gradient,
// within `epsilon` (relative) or `margin` (absolute); returns the autograd gradient, flat.
inline torch::Tensor CheckGradient(const std::function<torch::Tensor(const torch::Tensor&)>& f, const torch::Tensor& x0,
                                   const char* name, double epsilon = 1e-5, double margin = 1e-7) {
  auto x = x0.detach().clone().requires_grad_(true);
  f(x).backward();
  auto grad = x.grad().clone().view(-1);
  auto flat = x0.detach().clone().view(-1);
  const double h = 1e-6;
  for (int64_t i = 0; i < flat.size(0); ++i) {
    auto plus = flat.clone(), minus = flat.clone();
    plus[i] += h;
    minus[i] -= h;
    const double numeric =
        (f(plus.view(x0.sizes())).item<double>() - f(minus.view(x0.sizes())).item<double>()) / (2 * h);
    INFO(name << "[" << i << "]");
    CHECK(grad[i].item<double>() == Approx(numeric).epsilon(epsilon).margin(margin));
  }
  return grad;
}

}  // namespace modescope::test
