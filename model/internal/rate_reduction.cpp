// R(Z) - R_c(Z | Pi) of many steps at once, with a written-out backward: the
// social loss's hot path in training (coding_rate.h). coding_rate.cpp keeps the
// plain formulas, which the tests use as the reference.
#include <algorithm>
#include <cmath>

#include "model/internal/coding_rate.h"
#include "model/internal/fast_linalg.h"
#include "model/internal/rate_reduction_avx512.h"
#include "model/internal/rate_reduction_rows.h"

namespace modescope::internal {

namespace {

using torch::autograd::AutogradContext;
using torch::autograd::tensor_list;

// Notation (k = 0 the whole set of rows, k = 1..G the modes): a step's rows z_i
// with memberships pi_im, weights w_i0 = sum_m pi_im and w_ik = pi_ik, Gram_k =
// Z^T diag(w_k) Z, a_0 = d / (M eps^2), a_k = d / (tr(Pi^k) eps^2), S_k =
// (I + a_k Gram_k)^-1, and c_m = tr(Pi^m) a_m / (2M) = d / (2M eps^2) for a
// non-empty mode. The value is 1/2 log det_0 - sum_m tr(Pi^m)/(2M) log det_m and
//   dL/dz_i     = a_0 w_i0 S_0 z_i - 2 sum_m c_m pi_im S_m z_i
//   dL/dpi_im   = a_0/2 z_i^T S_0 z_i - c_m z_i^T S_m z_i - dT_m/dtr(Pi^m)
//   dT_m/dtr(Pi^m) = (log det_m - [tr(Pi^m) >= 1] (d - tr S_m)) / (2M).
// Autograd of the same forward took about twice the flops (docs/BENCHMARKS.md).
//
// A step with M >= 2d rows uses the d x d form; a smaller one the M x M form
// (Sylvester and Woodbury give the same values). The eth training set has a median
// of about 110 edges per step, where the d x d form's four 128 x 128 Choleskys
// and inverses cost more in LAPACK calls than the step's arithmetic; up to about
// 2d the M x M form's products are still cheaper than them.
bool InFeatureForm(int64_t rows, int64_t d) { return rows >= 2 * d; }

// The M x M form of one of a step's Grams: the rows with w_ik > 0 and
// C = I + a_k W^1/2 Z Z^T W^1/2 over them, by its Cholesky factor. Kept from the
// forward pass for the backward (empty tensors for an empty Gram).
struct SampleGram {
  torch::Tensor rows, root_w, chol;  // rows [n], sqrt(w) [n], chol(C) [n, n]
};

// A step in the M x M form: Z Z^T and its G + 1 Grams.
struct SampleStep {
  torch::Tensor zz;
  std::vector<SampleGram> grams;
};

bool FastSampleForm(const torch::Tensor& zz) { return zz.scalar_type() == torch::kFloat && UseAvx512Kernels(); }

// The step's Grams, and their log det C_k into logdets [G + 1] (0 for an empty Gram).
SampleStep SampleGrams(const torch::Tensor& z_t, const torch::Tensor& pi_t, const std::vector<double>& a,
                       double* logdets) {
  SampleStep step{MatMul(z_t, z_t.t()), std::vector<SampleGram>(a.size())};
  const torch::Tensor& zz = step.zz;
  for (size_t k = 0; k < a.size(); ++k) {
    auto& s = step.grams[k];
    AT_DISPATCH_FLOATING_TYPES(pi_t.scalar_type(), "GramRows", [&] { GramRows<scalar_t>(pi_t, k, s.rows, s.root_w); });
    const int64_t nk = s.rows.size(0);
    logdets[k] = 0;
    s.chol = torch::empty({nk, nk}, zz.options());
    if (nk == 0) continue;
    if (FastSampleForm(zz)) {
      logdets[k] = Avx512SampleGramCholesky(zz.data_ptr<float>(), zz.size(0), s.rows.data_ptr<int64_t>(),
                                            s.root_w.data_ptr<float>(), nk, static_cast<float>(a[k]),
                                            s.chol.data_ptr<float>());
    } else {
      auto block = zz.index_select(0, s.rows).index_select(1, s.rows) * s.root_w.unsqueeze(1) * s.root_w.unsqueeze(0);
      s.chol.copy_(SpdCholesky(torch::eye(nk, zz.options()) + a[k] * block));
      logdets[k] = 2.0 * torch::log(s.chol.diagonal()).sum().item<double>();
    }
  }
  return step;
}

// For a step in the M x M form: q [M, G + 1] and dz [M, d] as FormsAndRowGradients
// gives them, by Woodbury: S_k = I - a_k Z_R^T W^1/2 C^-1 W^1/2 Z_R, so
// q_ik = |z_i|^2 - a_k p_i^T C^-1 p_i with p_i = W^1/2 Z_R z_i.
void SampleFormsAndRowGradients(const torch::Tensor& z, const SampleStep& step, const std::vector<double>& a,
                                const torch::Tensor& coef, torch::Tensor q, torch::Tensor dz) {
  const auto& zz = step.zz;
  q.zero_();
  dz.zero_();
  const int64_t n = z.size(0), d = z.size(1), k1 = q.size(1);
  for (size_t k = 0; k < step.grams.size(); ++k) {
    const auto& s = step.grams[k];
    const int64_t nk = s.rows.size(0);
    if (nk == 0) continue;
    if (FastSampleForm(zz)) {
      Avx512SampleGramForms(z.data_ptr<float>(), d, zz.data_ptr<float>(), n, s.rows.data_ptr<int64_t>(),
                            s.root_w.data_ptr<float>(), nk, static_cast<float>(a[k]), s.chol.data_ptr<float>(),
                            coef.data_ptr<float>() + k, k1, q.data_ptr<float>() + k, k1, dz.data_ptr<float>());
      continue;
    }
    auto p = s.root_w.unsqueeze(1) * zz.index_select(0, s.rows);  // [n, M]
    auto x = torch::cholesky_solve(p, s.chol);                    // C^-1 P
    q.select(1, k).copy_(zz.diagonal() - a[k] * (p * x).sum(0));
    // S_k z_i for the rows in this Gram (the only ones with coef_ik != 0).
    auto z_r = z.index_select(0, s.rows);
    auto sz = z_r - a[k] * torch::mm(x.index_select(1, s.rows).t(), s.root_w.unsqueeze(1) * z_r);
    dz.index_add_(0, s.rows, coef.select(1, k).index_select(0, s.rows).unsqueeze(1) * sz);
  }
}

// The saved M x M steps as one flat list for the autograd context: per step zz, then
// rows, root_w and chol of each Gram.
std::vector<torch::Tensor> Flatten(const std::vector<SampleStep>& steps) {
  std::vector<torch::Tensor> out;
  for (const auto& s : steps) {
    out.push_back(s.zz);
    for (const auto& g : s.grams) out.insert(out.end(), {g.rows, g.root_w, g.chol});
  }
  return out;
}

std::vector<SampleStep> Unflatten(const std::vector<torch::Tensor>& flat, int64_t grams) {
  std::vector<SampleStep> out;
  for (size_t i = 0; i < flat.size();) {
    SampleStep s{flat[i++], {}};
    for (int64_t k = 0; k < grams; ++k, i += 3) s.grams.push_back(SampleGram{flat[i], flat[i + 1], flat[i + 2]});
    out.push_back(std::move(s));
  }
  return out;
}

// a_t,k of one step as doubles.
std::vector<double> StepScales(const torch::Tensor& a, int64_t t) {
  auto row = a[t].to(torch::kDouble).contiguous();
  return std::vector<double>(row.data_ptr<double>(), row.data_ptr<double>() + row.numel());
}

struct RateReductionOverStepsFn : torch::autograd::Function<RateReductionOverStepsFn> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& z_in, const torch::Tensor& pi_in,
                               const std::vector<int64_t>& rows_per_step, double eps2, bool normalise) {
    const int64_t steps = static_cast<int64_t>(rows_per_step.size()), d = z_in.size(1), g = pi_in.size(1);
    auto z = z_in.contiguous(), pi = pi_in.contiguous();
    torch::Tensor inv_norm;  // 1 / |s_i| when the rows come in unnormalised
    if (normalise) {
      auto s = z;
      z = torch::empty_like(s);
      inv_norm = torch::empty({s.size(0)}, s.options());
      AT_DISPATCH_FLOATING_TYPES(s.scalar_type(), "NormaliseRows", [&] {
        NormaliseRows<scalar_t>(s.data_ptr<scalar_t>(), s.size(0), d, z.data_ptr<scalar_t>(),
                                inv_norm.data_ptr<scalar_t>());
      });
    }
    auto sizes = torch::tensor(rows_per_step, torch::TensorOptions().dtype(torch::kLong));
    auto step_of_row = torch::repeat_interleave(sizes);                                    // [M]
    auto m_t = sizes.to(z.dtype());                                                         // [T]
    auto counts = torch::zeros({steps, g}, z.options());  // tr(Pi_t^m) [T, G]
    AT_DISPATCH_FLOATING_TYPES(z.scalar_type(), "ModeCounts", [&] {
      const scalar_t* p = pi.data_ptr<scalar_t>();
      scalar_t* c = counts.data_ptr<scalar_t>();
      for (int64_t t = 0, i = 0; t < steps; ++t)  // a step's rows are consecutive
        for (int64_t end = i + rows_per_step[t]; i < end; ++i)
          for (int64_t k = 0; k < g; ++k) c[t * g + k] += p[i * g + k];
    });
    auto a = static_cast<double>(d) / (torch::cat({m_t.unsqueeze(1), counts.clamp_min(1.0)}, 1) * eps2);  // [T, G + 1]
    auto sample_logdets = torch::zeros({steps, g + 1}, torch::kDouble);
    std::vector<int64_t> begin(steps), feature_steps;
    std::vector<SampleStep> sample_steps;
    for (int64_t t = 0, b = 0; t < steps; b += rows_per_step[t], ++t) {
      begin[t] = b;
      if (InFeatureForm(rows_per_step[t], d)) {
        feature_steps.push_back(t);
        continue;
      }
      sample_steps.push_back(SampleGrams(z.narrow(0, b, rows_per_step[t]), pi.narrow(0, b, rows_per_step[t]),
                                         StepScales(a, t), sample_logdets[t].data_ptr<double>()));
    }
    auto logdets = sample_logdets.to(z.dtype());
    torch::Tensor chol;  // [F, G + 1, d, d] for the steps in the d x d form
    if (!feature_steps.empty()) {
      const int64_t f = static_cast<int64_t>(feature_steps.size());
      auto grams = torch::zeros({f, g + 1, d, d}, z.options());
      for (int64_t k = 0; k < g; ++k) {
        // Each mode's Gram from its own rows (a third of the dense product for one-hot memberships).
        for (int64_t i = 0; i < f; ++i) {
          const int64_t t = feature_steps[i];
          AT_DISPATCH_FLOATING_TYPES(z.scalar_type(), "ModeGram", [&] {
            torch::Tensor rows, root_w;
            GramRows<scalar_t>(pi.narrow(0, begin[t], rows_per_step[t]), k + 1, rows, root_w);
            if (rows.size(0) == 0) return;
            auto x = WeightedRows<scalar_t>(z.narrow(0, begin[t], rows_per_step[t]), rows, root_w);
            MatMulInto(grams.select(0, i).select(0, k + 1), x.t(), x);
          });
        }
      }
      grams.select(1, 0).copy_(grams.narrow(1, 1, g).sum(1));  // memberships sum to one per edge
      auto index = torch::tensor(feature_steps, torch::TensorOptions().dtype(torch::kLong));
      auto mats = torch::eye(d, z.options()) + a.index_select(0, index).view({f, g + 1, 1, 1}) * grams;
      chol = SpdCholesky(mats);
      logdets.index_copy_(0, index, 2.0 * torch::log(torch::diagonal(chol, 0, -2, -1)).sum(-1));
    }
    // An empty mode has weight tr(Pi^m) = 0 and log det(I) = 0: it drops out of the sum over modes.
    auto value = 0.5 * logdets.select(1, 0) - (counts / (2.0 * m_t.unsqueeze(1)) * logdets.narrow(1, 1, g)).sum(1);
    ctx->save_for_backward({z, pi, chol, logdets, counts, a, m_t, step_of_row, inv_norm});
    ctx->saved_data["sample_steps"] = Flatten(sample_steps);
    ctx->saved_data["rows_per_step"] = rows_per_step;
    ctx->saved_data["feature_steps"] = feature_steps;
    return value;  // [T]
  }

  static tensor_list backward(AutogradContext* ctx, tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    const auto &z = saved[0], &pi = saved[1], &chol = saved[2], &logdets = saved[3], &counts = saved[4], &a = saved[5],
               &m_t = saved[6], &step_of_row = saved[7], &inv_norm = saved[8];
    const auto rows_per_step = ctx->saved_data["rows_per_step"].toIntVector();
    const auto feature_steps = ctx->saved_data["feature_steps"].toIntVector();
    const int64_t steps = m_t.size(0), m = z.size(0), d = z.size(1), g = pi.size(1);
    auto c = counts * a.narrow(1, 1, g) / (2.0 * m_t.unsqueeze(1));                     // [T, G]
    auto a0_row = a.select(1, 0).index_select(0, step_of_row).unsqueeze(1);             // [M, 1]
    auto c_row = c.index_select(0, step_of_row);                                        // [M, G]
    auto coef = torch::cat({a0_row * pi.sum(1, /*keepdim=*/true), -2.0 * c_row * pi}, 1).contiguous();
    auto q = torch::empty({m, g + 1}, z.options());
    auto d_z = torch::empty({m, d}, z.options());
    auto trace_s = torch::empty({steps, g}, z.options());  // tr S_m
    std::vector<int64_t> begin(steps);
    for (int64_t t = 0, b = 0; t < steps; b += rows_per_step[t], ++t) begin[t] = b;
    // d x d steps: one product Z_t [S_0 ... S_G] per step (S is symmetric) and one pass over it.
    for (size_t i = 0; i < feature_steps.size(); ++i) {
      const int64_t t = feature_steps[i], b = begin[t], n = rows_per_step[t];
      auto s = InverseFromCholesky(chol.select(0, i));                             // [G + 1, d, d]
      auto y = MatMul(z.narrow(0, b, n), s.permute({1, 0, 2}).reshape({d, (g + 1) * d}));
      auto q_t = q.narrow(0, b, n), d_z_t = d_z.narrow(0, b, n);
      AT_DISPATCH_FLOATING_TYPES(z.scalar_type(), "RateReductionBackward", [&] {
        FormsAndRowGradients<scalar_t>(y, z.narrow(0, b, n), coef.narrow(0, b, n), q_t, d_z_t);
      });
      trace_s[t].copy_(torch::diagonal(s, 0, -2, -1).sum(-1).narrow(0, 1, g));
    }
    // The other steps, from the forward's factors: the same forms by Woodbury;
    // tr S_m = d - a_m tr(S_m Gram_m) = d - a_m sum_i pi_im q_im.
    const auto sample_steps = Unflatten(ctx->saved_data["sample_steps"].toTensorVector(), g + 1);
    for (int64_t t = 0, i = 0; t < steps; ++t) {
      const int64_t b = begin[t], n = rows_per_step[t];
      if (InFeatureForm(n, d)) continue;
      auto q_t = q.narrow(0, b, n);
      SampleFormsAndRowGradients(z.narrow(0, b, n), sample_steps[i++], StepScales(a, t), coef.narrow(0, b, n), q_t,
                                 d_z.narrow(0, b, n));
      auto weighted = (pi.narrow(0, b, n) * q_t.narrow(1, 1, g)).sum(0);  // sum_i pi_im q_im [G]
      trace_s[t].copy_(static_cast<double>(d) - a[t].narrow(0, 1, g) * weighted);
    }
    auto d_count = (logdets.narrow(1, 1, g) - (counts >= 1.0).to(z.dtype()) * (static_cast<double>(d) - trace_s)) /
                   (2.0 * m_t.unsqueeze(1));
    auto grad_row = grads[0].index_select(0, step_of_row).unsqueeze(1);  // [M, 1]
    auto d_pi = grad_row * (0.5 * a0_row * q.narrow(1, 0, 1) - c_row * q.narrow(1, 1, g) -
                            d_count.index_select(0, step_of_row));
    auto row_scale = grad_row.contiguous();
    AT_DISPATCH_FLOATING_TYPES(z.scalar_type(), "ScaleAndUnnormaliseRows", [&] {
      ScaleAndUnnormaliseRows<scalar_t>(z.data_ptr<scalar_t>(), row_scale.data_ptr<scalar_t>(),
                                        inv_norm.defined() ? inv_norm.data_ptr<scalar_t>() : nullptr, m, d,
                                        d_z.data_ptr<scalar_t>());
    });
    return {d_z, d_pi, torch::Tensor(), torch::Tensor(), torch::Tensor()};
  }
};

}  // namespace

namespace {

torch::Tensor ApplyOverSteps(const torch::Tensor& z, const torch::Tensor& pi, const std::vector<int64_t>& rows_per_step,
                             double eps2, bool normalise) {
  TORCH_CHECK(z.dim() == 2 && pi.dim() == 2 && pi.size(0) == z.size(0), "z [M, d] and pi [M, G] expected");
  int64_t total = 0;
  for (int64_t rows : rows_per_step) {
    TORCH_CHECK(rows >= 1, "every step needs at least one row");
    total += rows;
  }
  TORCH_CHECK(total == z.size(0), "rows_per_step must add up to z's rows");
  return RateReductionOverStepsFn::apply(z, pi, rows_per_step, eps2, normalise);
}

}  // namespace

torch::Tensor RateReductionOverSteps(const torch::Tensor& z, const torch::Tensor& pi,
                                     const std::vector<int64_t>& rows_per_step, double eps2) {
  return ApplyOverSteps(z, pi, rows_per_step, eps2, /*normalise=*/false);
}

torch::Tensor RateReductionOfSlices(const torch::Tensor& slices, const torch::Tensor& pi,
                                    const std::vector<int64_t>& rows_per_step, double eps2) {
  return ApplyOverSteps(slices, pi, rows_per_step, eps2, /*normalise=*/true);
}

torch::Tensor RateReduction(const torch::Tensor& z, const torch::Tensor& pi, double eps2) {
  return RateReductionOverSteps(z, pi, {z.size(0)}, eps2).squeeze(0);
}

}  // namespace modescope::internal
