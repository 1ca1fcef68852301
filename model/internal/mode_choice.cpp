#include "model/internal/mode_choice.h"

#include "model/internal/mode_choice_rows.h"

namespace modescope::internal {

namespace {

template <typename T>
void ChooseRows(int64_t rows, int64_t g, T tau, const T* s, const T* noise, T* log_p, T* p, T* soft, T* chosen) {
  for (int64_t e = 0; e < rows; ++e)
    ChooseRow(g, tau, s + e * g, noise + e * g, log_p + e * g, p + e * g, soft + e * g, chosen + e * g);
}

template <typename T>
void ChooseRowsBackward(int64_t rows, int64_t g, T tau, const T* p, const T* soft, const T* d_chosen, const T* d_log_p,
                        T* d_scores) {
  for (int64_t e = 0; e < rows; ++e)
    ChooseRowBackward(g, tau, p + e * g, soft + e * g, d_chosen ? d_chosen + e * g : nullptr,
                      d_log_p ? d_log_p + e * g : nullptr, d_scores + e * g);
}

using torch::autograd::AutogradContext;
using torch::autograd::tensor_list;

struct LogSoftmaxAndGumbelFn : torch::autograd::Function<LogSoftmaxAndGumbelFn> {
  static tensor_list forward(AutogradContext* ctx, const torch::Tensor& scores_in, const torch::Tensor& noise_in,
                             double tau) {
    TORCH_CHECK(scores_in.dim() == 2 && noise_in.sizes() == scores_in.sizes(), "scores and noise must be [E, G]");
    auto scores = scores_in.contiguous(), noise = noise_in.contiguous();
    auto log_p = torch::empty_like(scores), p = torch::empty_like(scores);
    auto soft = torch::empty_like(scores), chosen = torch::empty_like(scores);
    AT_DISPATCH_FLOATING_TYPES(scores.scalar_type(), "LogSoftmaxAndGumbel", [&] {
      ChooseRows<scalar_t>(scores.size(0), scores.size(1), static_cast<scalar_t>(tau), scores.data_ptr<scalar_t>(),
                           noise.data_ptr<scalar_t>(), log_p.data_ptr<scalar_t>(), p.data_ptr<scalar_t>(),
                           soft.data_ptr<scalar_t>(), chosen.data_ptr<scalar_t>());
    });
    ctx->save_for_backward({p, soft});
    ctx->saved_data["tau"] = tau;
    return {log_p, chosen};
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    const auto &p = saved[0], &soft = saved[1];
    const double tau = ctx->saved_data["tau"].toDouble();
    if (!grads[0].defined() && !grads[1].defined()) return {torch::Tensor(), torch::Tensor(), torch::Tensor()};
    auto d_log_p = grads[0].defined() ? grads[0].contiguous() : torch::Tensor();
    auto d_chosen = grads[1].defined() ? grads[1].contiguous() : torch::Tensor();
    auto d_scores = torch::empty_like(p);
    AT_DISPATCH_FLOATING_TYPES(p.scalar_type(), "LogSoftmaxAndGumbelBackward", [&] {
      ChooseRowsBackward<scalar_t>(p.size(0), p.size(1), static_cast<scalar_t>(tau), p.data_ptr<scalar_t>(),
                                   soft.data_ptr<scalar_t>(),
                                   d_chosen.defined() ? d_chosen.data_ptr<scalar_t>() : nullptr,
                                   d_log_p.defined() ? d_log_p.data_ptr<scalar_t>() : nullptr,
                                   d_scores.data_ptr<scalar_t>());
    });
    return {d_scores, torch::Tensor(), torch::Tensor()};
  }
};

torch::Tensor OneHotOfMax(const torch::Tensor& soft) { return OneHot(soft.argmax(-1), soft); }

}  // namespace

torch::Tensor GumbelNoise(const torch::Tensor& like, at::Generator& gen) {
  auto u = torch::rand(like.sizes(), gen, like.options()).clamp(1e-10, 1.0 - 1e-7);
  return -torch::log(-torch::log(u));
}

// scatter, not F::one_hot: that checks its indices' range with two reductions and a sync per call.
torch::Tensor OneHot(const torch::Tensor& idx, const torch::Tensor& like) {
  return torch::zeros_like(like).scatter_(-1, idx.unsqueeze(-1), 1.0);
}

torch::Tensor GumbelStraightThrough(const torch::Tensor& log_p, double tau, at::Generator& gen) {
  auto soft = torch::softmax((log_p + GumbelNoise(log_p, gen)) / tau, -1);
  return OneHotOfMax(soft) - soft.detach() + soft;
}

std::pair<torch::Tensor, torch::Tensor> LogSoftmaxAndGumbelStraightThrough(const torch::Tensor& scores, double tau,
                                                                          at::Generator& gen) {
  auto out = LogSoftmaxAndGumbelFn::apply(scores, GumbelNoise(scores, gen), tau);
  return {out[0], out[1]};
}

}  // namespace modescope::internal
