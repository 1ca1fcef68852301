// R(Z) - R_c(Z | Pi) of many steps at once, with a written-out backward: the
// social loss's hot path in training (coding_rate.h). coding_rate.cpp keeps the
// plain formulas, which the tests use as the reference.
#include <algorithm>

#include "model/internal/coding_rate.h"
#include "model/internal/fast_linalg.h"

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

// One pass over y = [Z S_0 ... Z S_G] ([M, (G + 1) d]): the quadratic forms
// q_ik = z_i^T S_k z_i and the row gradients dz_i = sum_k coef_ik S_k z_i, without
// the [G + 1, M, d] temporaries that elementwise ATen operations would write.
template <typename T>
void FormsAndRowGradients(const torch::Tensor& y, const torch::Tensor& z, const torch::Tensor& coef, torch::Tensor& q,
                          torch::Tensor& dz) {
  const int64_t m = z.size(0), d = z.size(1), k1 = coef.size(1);
  const T *py = y.data_ptr<T>(), *pz = z.data_ptr<T>(), *pc = coef.data_ptr<T>();
  T *pq = q.data_ptr<T>(), *pd = dz.data_ptr<T>();
  for (int64_t i = 0; i < m; ++i) {
    const T* zi = pz + i * d;
    T* di = pd + i * d;
    std::fill(di, di + d, T(0));
    for (int64_t k = 0; k < k1; ++k) {
      const T* yk = py + (i * k1 + k) * d;
      T acc = 0;
#pragma omp simd reduction(+ : acc)
      for (int64_t r = 0; r < d; ++r) acc += yk[r] * zi[r];
      pq[i * k1 + k] = acc;
      const T c = pc[i * k1 + k];
      if (c == 0) continue;  // one-hot memberships: only the whole Gram's and the edge's own mode's terms
#pragma omp simd
      for (int64_t r = 0; r < d; ++r) di[r] += c * yk[r];
    }
  }
}

// The M x M form of one of a step's Grams: the rows with w_ik > 0 and
// C = I + a_k W^1/2 Z Z^T W^1/2 over them, by its Cholesky factor.
struct SampleGram {
  torch::Tensor rows, root_w, chol;  // rows [n], sqrt(w) [n], chol(C) [n, n]
};

std::vector<SampleGram> SampleGrams(const torch::Tensor& zz, const torch::Tensor& w, const torch::Tensor& a) {
  std::vector<SampleGram> out(w.size(1));
  for (int64_t k = 0; k < w.size(1); ++k) {
    auto rows = torch::nonzero(w.select(1, k)).squeeze(1);
    if (rows.size(0) == 0) continue;
    auto root_w = w.select(1, k).index_select(0, rows).clamp_min(0).sqrt();
    auto block = zz.index_select(0, rows).index_select(1, rows) * root_w.unsqueeze(1) * root_w.unsqueeze(0);
    auto c = torch::eye(rows.size(0), zz.options()) + a[k] * block;
    out[k] = SampleGram{rows, root_w, SpdCholesky(c)};
  }
  return out;
}

// w [M, G + 1] of one step's rows: the whole set's weights, then the modes'.
torch::Tensor GramWeights(const torch::Tensor& pi) { return torch::cat({pi.sum(1, /*keepdim=*/true), pi}, 1); }

// For a step in the M x M form: q [M, G + 1] and dz [M, d] as FormsAndRowGradients
// gives them, by Woodbury: S_k = I - a_k Z_R^T W^1/2 C^-1 W^1/2 Z_R, so
// q_ik = |z_i|^2 - a_k p_i^T C^-1 p_i with p_i = W^1/2 Z_R z_i.
void SampleFormsAndRowGradients(const torch::Tensor& z, const torch::Tensor& zz, const std::vector<SampleGram>& grams,
                                const torch::Tensor& a, const torch::Tensor& coef, torch::Tensor q, torch::Tensor dz) {
  auto norms = zz.diagonal();
  q.zero_();
  dz.zero_();
  for (size_t k = 0; k < grams.size(); ++k) {
    const auto& s = grams[k];
    if (!s.rows.defined()) continue;
    auto p = s.root_w.unsqueeze(1) * zz.index_select(0, s.rows);  // [n, M]
    auto x = torch::cholesky_solve(p, s.chol);                    // C^-1 P
    q.select(1, k).copy_(norms - a[k] * (p * x).sum(0));
    // S_k z_i for the rows in this Gram (the only ones with coef_ik != 0).
    auto z_r = z.index_select(0, s.rows);
    auto sz = z_r - a[k] * torch::mm(x.index_select(1, s.rows).t(), s.root_w.unsqueeze(1) * z_r);
    dz.index_add_(0, s.rows, coef.select(1, k).index_select(0, s.rows).unsqueeze(1) * sz);
  }
}

struct RateReductionOverStepsFn : torch::autograd::Function<RateReductionOverStepsFn> {
  static torch::Tensor forward(AutogradContext* ctx, const torch::Tensor& z_in, const torch::Tensor& pi_in,
                               const std::vector<int64_t>& rows_per_step, double eps2, bool normalise) {
    const int64_t steps = static_cast<int64_t>(rows_per_step.size()), d = z_in.size(1), g = pi_in.size(1);
    auto z = z_in.contiguous(), pi = pi_in.contiguous();
    torch::Tensor inv_norm;  // 1 / |s_i| when the rows come in unnormalised
    if (normalise) {
      inv_norm = torch::rsqrt((z * z).sum(1, /*keepdim=*/true) + 1e-12);
      z = z * inv_norm;
    }
    auto sizes = torch::tensor(rows_per_step, torch::TensorOptions().dtype(torch::kLong));
    auto step_of_row = torch::repeat_interleave(sizes);                                    // [M]
    auto m_t = sizes.to(z.dtype());                                                         // [T]
    auto counts = torch::zeros({steps, g}, z.options()).index_add_(0, step_of_row, pi);    // tr(Pi_t^m) [T, G]
    auto a = static_cast<double>(d) / (torch::cat({m_t.unsqueeze(1), counts.clamp_min(1.0)}, 1) * eps2);  // [T, G + 1]
    auto logdets = torch::zeros({steps, g + 1}, z.options());
    std::vector<int64_t> begin(steps), feature_steps;
    for (int64_t t = 0, b = 0; t < steps; b += rows_per_step[t], ++t) {
      begin[t] = b;
      if (InFeatureForm(rows_per_step[t], d)) {
        feature_steps.push_back(t);
        continue;
      }
      auto z_t = z.narrow(0, b, rows_per_step[t]);
      const auto grams = SampleGrams(torch::mm(z_t, z_t.t()), GramWeights(pi.narrow(0, b, rows_per_step[t])), a[t]);
      for (int64_t k = 0; k <= g; ++k)
        if (grams[k].chol.defined()) logdets[t][k] = 2.0 * torch::log(grams[k].chol.diagonal()).sum();
    }
    torch::Tensor chol;  // [F, G + 1, d, d] for the steps in the d x d form
    if (!feature_steps.empty()) {
      const int64_t f = static_cast<int64_t>(feature_steps.size());
      auto grams = torch::zeros({f, g + 1, d, d}, z.options());
      for (int64_t k = 0; k < g; ++k) {
        // Each mode's Gram from its own rows (a third of the dense product for one-hot memberships).
        for (int64_t i = 0; i < f; ++i) {
          const int64_t t = feature_steps[i];
          auto w = pi.narrow(0, begin[t], rows_per_step[t]).select(1, k);
          auto rows = torch::nonzero(w).squeeze(1);
          if (rows.size(0) == 0) continue;
          auto zk = z.narrow(0, begin[t], rows_per_step[t]).index_select(0, rows);
          auto gram = grams.select(0, i).select(0, k + 1);
          MatMulInto(gram, (zk * w.index_select(0, rows).unsqueeze(1)).t(), zk);
        }
      }
      grams.select(1, 0).copy_(grams.narrow(1, 1, g).sum(1));  // memberships sum to one per edge
      auto index = torch::tensor(feature_steps, torch::TensorOptions().dtype(torch::kLong));
      auto mats = torch::eye(d, z.options()) + a.index_select(0, index).view({f, g + 1, 1, 1}) * grams;
      chol = SpdCholesky(mats);
      logdets.index_copy_(0, index, 2.0 * torch::log(torch::diagonal(chol, 0, -2, -1)).sum(-1));
    }
    // An empty mode has weight tr(Pi^m) = 0 and log det(I) = 0: it drops out, as SPEC.md asks.
    auto value = 0.5 * logdets.select(1, 0) - (counts / (2.0 * m_t.unsqueeze(1)) * logdets.narrow(1, 1, g)).sum(1);
    ctx->save_for_backward({z, pi, chol, logdets, counts, a, m_t, step_of_row, inv_norm});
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
    // The other steps: the same forms by Woodbury; tr S_m = d - a_m tr(S_m Gram_m) = d - a_m sum_i w_im q_im.
    for (int64_t t = 0; t < steps; ++t) {
      const int64_t b = begin[t], n = rows_per_step[t];
      if (InFeatureForm(n, d)) continue;
      auto z_t = z.narrow(0, b, n), w = GramWeights(pi.narrow(0, b, n)), zz = torch::mm(z_t, z_t.t());
      const auto grams = SampleGrams(zz, w, a[t]);
      auto q_t = q.narrow(0, b, n);
      SampleFormsAndRowGradients(z_t, zz, grams, a[t], coef.narrow(0, b, n), q_t, d_z.narrow(0, b, n));
      trace_s[t].copy_(static_cast<double>(d) - a[t].narrow(0, 1, g) * (w * q_t).sum(0).narrow(0, 1, g));
    }
    auto d_count = (logdets.narrow(1, 1, g) - (counts >= 1.0).to(z.dtype()) * (static_cast<double>(d) - trace_s)) /
                   (2.0 * m_t.unsqueeze(1));
    auto grad_row = grads[0].index_select(0, step_of_row).unsqueeze(1);  // [M, 1]
    auto d_pi = grad_row * (0.5 * a0_row * q.narrow(1, 0, 1) - c_row * q.narrow(1, 1, g) -
                            d_count.index_select(0, step_of_row));
    d_z.mul_(grad_row);
    // Through z = s / |s|: ds = (dz - z (z . dz)) / |s|.
    if (inv_norm.defined()) d_z = (d_z - z * (z * d_z).sum(1, /*keepdim=*/true)) * inv_norm;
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
