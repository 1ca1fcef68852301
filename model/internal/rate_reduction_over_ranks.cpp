// L_social over ranks from summed Grams (rate_reduction_over_ranks.h). The notation and the
// backward's formulas are rate_reduction.cpp's: S_k = (I + a_k Gram_k)^-1, c_m = tr(Pi^m) a_m / (2M),
//   dL/dz_i   = a_0 w_i0 S_0 z_i - 2 sum_m c_m pi_im S_m z_i
//   dL/dpi_im = a_0/2 z_i^T S_0 z_i - c_m z_i^T S_m z_i - (log det_m - [tr(Pi^m) >= 1] (d - tr S_m)) / (2M),
// with the Grams, counts and M the whole batch's and z_i, pi_i this rank's rows.
#include "model/internal/rate_reduction_over_ranks.h"

#include "model/internal/fast_linalg.h"
#include "model/internal/rate_reduction_rows.h"
#include "model/internal/social_term.h"

namespace modescope::internal {

namespace {

using torch::autograd::AutogradContext;
using torch::autograd::tensor_list;

int64_t Triangle(int64_t d) { return d * (d + 1) / 2; }

// Flat indices i * d + j of the upper triangle (i <= j), row by row.
torch::Tensor UpperIndex(int64_t d) {
  auto ij = torch::triu_indices(d, d);
  return ij[0] * d + ij[1];
}

// The rows z_i = s_i / |s_i| and 1 / |s_i| (rate_reduction_rows.h), without gradient.
void Normalised(const torch::Tensor& slices, torch::Tensor& z, torch::Tensor& inv_norm) {
  auto s = slices.detach().contiguous();
  z = torch::empty_like(s);
  inv_norm = torch::empty({s.size(0)}, s.options());
  AT_DISPATCH_FLOATING_TYPES(s.scalar_type(), "NormaliseRows", [&] {
    NormaliseRows<scalar_t>(s.data_ptr<scalar_t>(), s.size(0), s.size(1), z.data_ptr<scalar_t>(),
                            inv_norm.data_ptr<scalar_t>());
  });
}

std::vector<int64_t> Begins(const std::vector<int64_t>& rows_per_step) {
  std::vector<int64_t> begin(rows_per_step.size());
  for (size_t t = 0, b = 0; t < rows_per_step.size(); b += rows_per_step[t], ++t) begin[t] = static_cast<int64_t>(b);
  return begin;
}

// The steps with two rows or more, from the summed row counts.
std::vector<int64_t> IncludedSteps(const torch::Tensor& summed, int64_t steps, int64_t width) {
  TORCH_CHECK(summed.numel() == steps * width, "SocialTermFromSums: the sums do not fit the steps");
  auto counts = summed.view({steps, width}).select(1, width - 1).to(torch::kDouble).contiguous();
  std::vector<int64_t> out;
  for (int64_t t = 0; t < steps; ++t)
    if (counts.data_ptr<double>()[t] >= 2) out.push_back(t);
  return out;
}

// What every rank needs of the summed sums, for the included steps.
struct StepFactors {
  std::vector<int64_t> steps;  // the included steps
  torch::Tensor s;             // [F, G + 1, d, d] the inverses S_k
  torch::Tensor a;             // [F, G + 1]
  torch::Tensor counts;        // [F, G] tr(Pi^m)
  torch::Tensor m;             // [F] rows
  torch::Tensor logdets;       // [F, G + 1]
  torch::Tensor trace_s;       // [F, G] tr S_m
};

// The included steps' rows of the sums, their counts and scales a_k.
StepFactors Scales(const torch::Tensor& summed, int64_t steps, int64_t d, int64_t g, double eps2) {
  const int64_t tri = Triangle(d), width = g * tri + g + 1;
  StepFactors f;
  f.steps = IncludedSteps(summed, steps, width);
  if (f.steps.empty()) return f;
  auto rows = summed.view({steps, width}).index_select(0, torch::tensor(f.steps, torch::TensorOptions().dtype(torch::kLong)));
  f.m = rows.select(1, width - 1).contiguous();
  f.counts = rows.narrow(1, g * tri, g).contiguous();
  f.a = static_cast<double>(d) / (torch::cat({f.m.unsqueeze(1), f.counts.clamp_min(1.0)}, 1) * eps2);
  return f;
}

// Symmetric [n, k, d, d] from upper triangles [n, k, tri].
torch::Tensor FromTriangles(const torch::Tensor& tris, int64_t d) {
  const int64_t n = tris.size(0), k = tris.size(1);
  auto out = torch::zeros({n, k, d * d}, tris.options());
  auto ij = torch::triu_indices(d, d);
  out.index_copy_(2, ij[0] * d + ij[1], tris);
  out.index_copy_(2, ij[1] * d + ij[0], tris);
  return out.view({n, k, d, d});
}

}  // namespace

int64_t FactorWidth(const ModelOptions& o) { return (o.modes + 1) * (Triangle(o.mode_dim) + 1); }

torch::Tensor FactorsOfSums(const torch::Tensor& summed, int64_t steps, const ModelOptions& o, int part, int parts) {
  const int64_t d = o.mode_dim, g = o.modes, tri = Triangle(d);
  StepFactors f = Scales(summed, steps, d, g, o.eps2);
  const int64_t included = static_cast<int64_t>(f.steps.size()), share = (included + parts - 1) / parts;
  auto out = torch::zeros({std::max<int64_t>(share, 1), FactorWidth(o)}, summed.options());
  std::vector<int64_t> mine;  // indices into f.steps
  for (int64_t i = part; i < included; i += parts) mine.push_back(i);
  if (mine.empty()) return out;
  const int64_t n = static_cast<int64_t>(mine.size()), width = g * tri + g + 1;
  auto index = torch::tensor(mine, torch::TensorOptions().dtype(torch::kLong));
  std::vector<int64_t> step_rows;
  for (int64_t i : mine) step_rows.push_back(f.steps[i]);
  auto rows = summed.view({steps, width}).index_select(0, torch::tensor(step_rows, torch::TensorOptions().dtype(torch::kLong)));
  auto grams = torch::zeros({n, g + 1, d, d}, summed.options());
  grams.narrow(1, 1, g).copy_(FromTriangles(rows.narrow(1, 0, g * tri).reshape({n, g, tri}), d));
  grams.select(1, 0).copy_(grams.narrow(1, 1, g).sum(1));  // memberships sum to one
  auto mats = torch::eye(d, summed.options()) + f.a.index_select(0, index).view({n, g + 1, 1, 1}) * grams;
  auto chol = SpdCholesky(mats);
  auto s = InverseFromCholesky(chol).reshape({n, g + 1, d * d});
  auto logdets = 2.0 * torch::log(torch::diagonal(chol, 0, -2, -1)).sum(-1);  // [n, G + 1]
  out.narrow(0, 0, n).copy_(torch::cat({s.index_select(2, UpperIndex(d)).reshape({n, (g + 1) * tri}), logdets}, 1));
  return out;
}

namespace {

// Every rank's factors, gathered (part q's rows at q), back into one StepFactors.
StepFactors Factor(const torch::Tensor& summed, const std::vector<torch::Tensor>& factors, int64_t steps, int64_t d,
                   int64_t g, double eps2) {
  StepFactors f = Scales(summed, steps, d, g, eps2);
  if (f.steps.empty()) return f;
  const int64_t n = static_cast<int64_t>(f.steps.size()), parts = static_cast<int64_t>(factors.size()), tri = Triangle(d);
  std::vector<torch::Tensor> rows(n);
  for (int64_t i = 0; i < n; ++i) rows[i] = factors[i % parts][i / parts];
  auto all = torch::stack(rows);  // [F, FactorWidth]
  f.s = FromTriangles(all.narrow(1, 0, (g + 1) * tri).reshape({n, g + 1, tri}), d);
  f.logdets = all.narrow(1, (g + 1) * tri, g + 1).contiguous();
  f.trace_s = torch::diagonal(f.s, 0, -2, -1).sum(-1).narrow(1, 1, g).contiguous();
  return f;
}

// R - R_c of the included steps [F] (every rank's value), with the backward for this rank's rows.
struct RateFromSumsFn : torch::autograd::Function<RateFromSumsFn> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& slices, const torch::Tensor& pi,
                               const torch::Tensor& s, const torch::Tensor& a, const torch::Tensor& counts,
                               const torch::Tensor& m, const torch::Tensor& logdets, const torch::Tensor& trace_s,
                               const std::vector<int64_t>& steps, const std::vector<int64_t>& rows_per_step) {
    const int64_t g = counts.size(1);
    torch::Tensor z, inv_norm;
    Normalised(slices, z, inv_norm);
    ctx->save_for_backward({z, inv_norm, pi.detach().contiguous(), s, a, counts, m, logdets, trace_s});
    ctx->saved_data["steps"] = steps;
    ctx->saved_data["rows_per_step"] = rows_per_step;
    return 0.5 * logdets.select(1, 0) - (counts / (2.0 * m.unsqueeze(1)) * logdets.narrow(1, 1, g)).sum(1);
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto v = ctx->get_saved_variables();
    const auto &z = v[0], &inv_norm = v[1], &pi = v[2], &s = v[3], &a = v[4], &counts = v[5], &m = v[6],
               &logdets = v[7], &trace_s = v[8];
    const auto steps = ctx->saved_data["steps"].toIntVector();
    const auto rows_per_step = ctx->saved_data["rows_per_step"].toIntVector();
    const auto begin = Begins(rows_per_step);
    const int64_t d = z.size(1), g = pi.size(1);
    auto d_z = torch::zeros_like(z), d_pi = torch::zeros_like(pi);
    auto c = counts * a.narrow(1, 1, g) / (2.0 * m.unsqueeze(1));  // [F, G]
    auto d_count = (logdets.narrow(1, 1, g) - (counts >= 1.0).to(z.dtype()) * (static_cast<double>(d) - trace_s)) /
                   (2.0 * m.unsqueeze(1));
    auto row_scale = torch::zeros({z.size(0)}, z.options());
    for (size_t i = 0; i < steps.size(); ++i) {
      const int64_t t = steps[i], b = begin[t], n = rows_per_step[t];
      if (n == 0) continue;
      auto z_t = z.narrow(0, b, n), pi_t = pi.narrow(0, b, n);
      auto coef = torch::cat({a[i][0] * pi_t.sum(1, /*keepdim=*/true), -2.0 * c[i].unsqueeze(0) * pi_t}, 1).contiguous();
      auto y = MatMul(z_t, s[static_cast<int64_t>(i)].permute({1, 0, 2}).reshape({d, (g + 1) * d}));
      auto q = torch::empty({n, g + 1}, z.options());
      auto d_z_t = d_z.narrow(0, b, n);
      AT_DISPATCH_FLOATING_TYPES(z.scalar_type(), "RateFromSumsBackward", [&] {
        FormsAndRowGradients<scalar_t>(y, z_t, coef, q, d_z_t);
      });
      d_pi.narrow(0, b, n).copy_(grads[0][i] * (0.5 * a[i][0] * q.narrow(1, 0, 1) - c[i].unsqueeze(0) * q.narrow(1, 1, g) -
                                                d_count[i].unsqueeze(0)));
      row_scale.narrow(0, b, n).fill_(grads[0][i]);
    }
    AT_DISPATCH_FLOATING_TYPES(z.scalar_type(), "ScaleAndUnnormaliseRows", [&] {
      ScaleAndUnnormaliseRows<scalar_t>(z.data_ptr<scalar_t>(), row_scale.data_ptr<scalar_t>(),
                                        inv_norm.data_ptr<scalar_t>(), z.size(0), d, d_z.data_ptr<scalar_t>());
    });
    tensor_list out(10);
    out[0] = d_z;
    out[1] = d_pi;
    return out;
  }
};

}  // namespace

torch::Tensor RateSumsOfRows(const torch::Tensor& slices, const torch::Tensor& pi,
                             const std::vector<int64_t>& rows_per_step, const ModelOptions& o) {
  const int64_t steps = static_cast<int64_t>(rows_per_step.size()), d = o.mode_dim, g = o.modes, tri = Triangle(d);
  auto out = torch::zeros({steps, g * tri + g + 1}, slices.options().requires_grad(false));
  if (slices.size(0) == 0) return out.view({-1});
  TORCH_CHECK(slices.size(1) == d && pi.size(1) == g && pi.size(0) == slices.size(0), "RateSumsOfRows: shapes");
  torch::Tensor z, inv_norm;
  Normalised(slices, z, inv_norm);
  auto p = pi.detach().contiguous();
  const auto begin = Begins(rows_per_step);
  auto upper = UpperIndex(d);
  for (int64_t t = 0; t < steps; ++t) {
    const int64_t n = rows_per_step[t];
    if (n == 0) continue;
    auto z_t = z.narrow(0, begin[t], n), p_t = p.narrow(0, begin[t], n);
    for (int64_t k = 0; k < g; ++k) {
      AT_DISPATCH_FLOATING_TYPES(z.scalar_type(), "ModeGram", [&] {
        torch::Tensor rows, root_w;
        GramRows<scalar_t>(p_t, k + 1, rows, root_w);
        if (rows.size(0) == 0) return;
        auto x = WeightedRows<scalar_t>(z_t, rows, root_w);
        out[t].narrow(0, k * tri, tri).copy_(MatMul(x.t(), x).view({-1}).index_select(0, upper));
      });
    }
    out[t].narrow(0, g * tri, g).copy_(p_t.sum(0));
    out[t][g * tri + g] = static_cast<double>(n);
  }
  return out.view({-1});
}

torch::Tensor SocialTermFromSums(const torch::Tensor& slices, const torch::Tensor& pi,
                                 const std::vector<int64_t>& rows_per_step, const torch::Tensor& summed,
                                 const std::vector<torch::Tensor>& factors, const ModelOptions& o, int64_t* included) {
  const int64_t steps = static_cast<int64_t>(rows_per_step.size());
  StepFactors f = Factor(summed, factors, steps, o.mode_dim, o.modes, o.eps2);
  if (included) *included = static_cast<int64_t>(f.steps.size());
  if (f.steps.empty()) return torch::zeros({}, summed.options());
  auto z_in = o.social_detach ? slices.detach() : slices;
  auto rate = RateFromSumsFn::apply(z_in, pi, f.s, f.a, f.counts, f.m, f.logdets, f.trace_s, f.steps, rows_per_step);
  auto term = -o.lambda * rate;
  if (o.balance > 0) {
    // KL(mean pi || uniform) of the whole step; this rank's rows carry its gradient.
    const auto begin = Begins(rows_per_step);
    std::vector<torch::Tensor> local;
    for (int64_t t : f.steps)
      local.push_back(rows_per_step[t] > 0 ? pi.narrow(0, begin[t], rows_per_step[t]).sum(0)
                                           : torch::zeros({o.modes}, pi.options()));
    auto mine = torch::stack(local);
    auto mean = (f.counts - mine.detach() + mine) / f.m.unsqueeze(1);
    term = term + o.balance * ImbalanceOfMeans(mean);
  }
  return term.sum() / static_cast<double>(f.steps.size());
}

}  // namespace modescope::internal
