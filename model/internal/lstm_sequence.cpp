#include "model/internal/lstm_sequence.h"

#include "model/internal/fast_linalg.h"

namespace modescope::internal {

namespace {

using torch::autograd::AutogradContext;
using torch::autograd::tensor_list;

// One step back through the gate nonlinearities, elementwise over [N, H]:
// from dh (the output's gradient plus the next step's) and dc (the next step's),
// the pre-activation gradients of the four gates and dc for the step before.
template <typename T>
void GateBackward(int64_t n, int64_t hidden, const T* act, const T* tanh_c, const T* c_prev, const T* dh, T* dc,
                  T* dgates) {
  for (int64_t r = 0; r < n; ++r) {
    const T *i = act + r * 4 * hidden, *f = i + hidden, *g = f + hidden, *o = g + hidden;
    const T *tc = tanh_c + r * hidden, *cp = c_prev ? c_prev + r * hidden : nullptr, *dhr = dh + r * hidden;
    T* dcr = dc + r * hidden;
    T *di = dgates + r * 4 * hidden, *df = di + hidden, *dg = df + hidden, *dout = dg + hidden;
#pragma omp simd
    for (int64_t k = 0; k < hidden; ++k) {
      const T d_c = dcr[k] + dhr[k] * o[k] * (T(1) - tc[k] * tc[k]);
      dout[k] = dhr[k] * tc[k] * o[k] * (T(1) - o[k]);
      di[k] = d_c * g[k] * i[k] * (T(1) - i[k]);
      df[k] = (cp ? d_c * cp[k] : T(0)) * f[k] * (T(1) - f[k]);
      dg[k] = d_c * i[k] * (T(1) - g[k] * g[k]);
      dcr[k] = d_c * f[k];
    }
  }
}

struct LstmSequenceFn : torch::autograd::Function<LstmSequenceFn> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& x, const torch::Tensor& w_ih,
                               const torch::Tensor& w_hh, const torch::Tensor& b_ih, const torch::Tensor& b_hh) {
    const int64_t n = x.size(0), steps = x.size(1), in = x.size(2), hidden = w_hh.size(1);
    // Time-major inputs, so that each step's rows are contiguous.
    auto x_tm = x.transpose(0, 1).reshape({steps * n, in});
    auto xw = MatMul(x_tm, w_ih.t()).add_(b_ih + b_hh).view({steps, n, 4 * hidden});
    auto act = torch::empty({steps, n, 4 * hidden}, x.options());  // activated gates i, f, g, o
    auto cs = torch::empty({steps, n, hidden}, x.options());
    auto tanh_cs = torch::empty({steps, n, hidden}, x.options());
    auto hs = torch::empty({steps, n, hidden}, x.options());
    auto w_hh_t = w_hh.t();
    for (int64_t t = 0; t < steps; ++t) {
      auto gates = act[t];
      gates.copy_(xw[t]);
      if (t > 0) MatMulInto(gates, hs[t - 1], w_hh_t, /*accumulate=*/true);
      auto ifgo = gates.chunk(4, 1);
      ifgo[0].sigmoid_();
      ifgo[1].sigmoid_();
      ifgo[2].tanh_();
      ifgo[3].sigmoid_();
      auto c = cs[t];
      if (t == 0) at::mul_out(c, ifgo[0], ifgo[2]);
      else at::mul_out(c, ifgo[1], cs[t - 1]).addcmul_(ifgo[0], ifgo[2]);
      auto tanh_c = tanh_cs[t];
      at::tanh_out(tanh_c, c);
      auto h = hs[t];
      at::mul_out(h, ifgo[3], tanh_c);
    }
    ctx->save_for_backward({x_tm, w_ih, w_hh, act, cs, tanh_cs, hs});
    return hs;
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    const auto &x_tm = saved[0], &w_ih = saved[1], &w_hh = saved[2], &act = saved[3], &cs = saved[4],
               &tanh_cs = saved[5], &hs = saved[6];
    const int64_t steps = hs.size(0), n = hs.size(1), hidden = hs.size(2), in = x_tm.size(1);
    auto grad = grads[0].contiguous();
    auto dgates = torch::empty({steps, n, 4 * hidden}, hs.options());
    auto dc = torch::zeros({n, hidden}, hs.options());
    auto dh = torch::empty({n, hidden}, hs.options());
    for (int64_t t = steps - 1; t >= 0; --t) {
      // dh_t = the output's gradient + dgates_t+1 W_hh.
      dh.copy_(grad[t]);
      if (t < steps - 1) MatMulInto(dh, dgates[t + 1], w_hh, /*accumulate=*/true);
      AT_DISPATCH_FLOATING_TYPES(hs.scalar_type(), "LstmSequenceBackward", [&] {
        GateBackward<scalar_t>(n, hidden, act[t].data_ptr<scalar_t>(), tanh_cs[t].data_ptr<scalar_t>(),
                               t > 0 ? cs[t - 1].data_ptr<scalar_t>() : nullptr, dh.data_ptr<scalar_t>(),
                               dc.data_ptr<scalar_t>(), dgates[t].data_ptr<scalar_t>());
      });
    }
    auto dg = dgates.view({steps * n, 4 * hidden});
    auto d_x = MatMul(dg, w_ih).view({steps, n, in}).transpose(0, 1);
    // Both weight gradients from one product, dg^T [x_t | h_t-1] (h_-1 = 0): a little faster than two.
    auto xh = torch::empty({steps * n, in + hidden}, hs.options());
    xh.narrow(1, 0, in).copy_(x_tm);
    xh.narrow(1, in, hidden).narrow(0, 0, n).zero_();
    xh.narrow(1, in, hidden).narrow(0, n, (steps - 1) * n).copy_(hs.narrow(0, 0, steps - 1).reshape({-1, hidden}));
    auto d_w = MatMul(dg.t(), xh);
    auto d_b = dg.sum(0);
    return {d_x, d_w.narrow(1, 0, in).contiguous(), d_w.narrow(1, in, hidden).contiguous(), d_b, d_b.clone()};
  }
};

}  // namespace

torch::Tensor LstmSequence(const torch::Tensor& x, const LstmWeights& w) {
  TORCH_CHECK(x.dim() == 3 && x.size(1) >= 1, "LSTM input must be [N, T, I] with T >= 1");
  TORCH_CHECK(w.w_ih.size(1) == x.size(2) && w.w_hh.size(0) == 4 * w.w_hh.size(1), "LSTM weights do not fit");
  return LstmSequenceFn::apply(x, w.w_ih, w.w_hh, w.b_ih, w.b_hh);
}

}  // namespace modescope::internal
