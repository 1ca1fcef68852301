#pragma once
// Internal to model/: the per-row loops of the rate reduction's forward and backward, shared by
// one process's term (rate_reduction.cpp) and the term over ranks (rate_reduction_over_ranks.cpp).
// Templates on the float type; each loop is written to vectorise (-fopenmp-simd in their callers).
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace modescope::internal {

// One pass over y = [Z S_0 ... Z S_G] ([M, (G + 1) d]): the quadratic forms
// q_ik = z_i^T S_k z_i and the row gradients dz_i = sum_k coef_ik S_k z_i, without
// the [G + 1, M, d] temporaries that elementwise ATen operations would write.
template <typename T>
inline void FormsAndRowGradients(const torch::Tensor& y, const torch::Tensor& z, const torch::Tensor& coef, torch::Tensor& q,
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

// z_i = s_i / |s_i| and inv_norm_i = 1 / |s_i| in one pass over the rows.
template <typename T>
inline void NormaliseRows(const T* s, int64_t m, int64_t d, T* z, T* inv_norm) {
  for (int64_t i = 0; i < m; ++i) {
    const T* si = s + i * d;
    T sq = 0;
#pragma omp simd reduction(+ : sq)
    for (int64_t r = 0; r < d; ++r) sq += si[r] * si[r];
    const T inv = T(1) / std::sqrt(sq + T(1e-12));
    inv_norm[i] = inv;
#pragma omp simd
    for (int64_t r = 0; r < d; ++r) z[i * d + r] = si[r] * inv;
  }
}

// dz_i *= scale_i and, with inv_norm, back through z = s / |s|: ds_i = (dz_i - z_i (z_i . dz_i)) / |s_i|, in place.
template <typename T>
inline void ScaleAndUnnormaliseRows(const T* z, const T* scale, const T* inv_norm, int64_t m, int64_t d, T* dz) {
  for (int64_t i = 0; i < m; ++i) {
    T* di = dz + i * d;
    const T* zi = z + i * d;
    const T c = scale[i];
    if (!inv_norm) {
#pragma omp simd
      for (int64_t r = 0; r < d; ++r) di[r] *= c;
      continue;
    }
    T dot = 0;
#pragma omp simd reduction(+ : dot)
    for (int64_t r = 0; r < d; ++r) dot += zi[r] * di[r];
    const T inv = inv_norm[i];
#pragma omp simd
    for (int64_t r = 0; r < d; ++r) di[r] = c * (di[r] - zi[r] * dot) * inv;
  }
}

// sqrt(w_i) z_i for the given rows of a step: Gram = X^T X of the result.
template <typename T>
inline torch::Tensor WeightedRows(const torch::Tensor& z_t, const torch::Tensor& rows, const torch::Tensor& root_w) {
  const int64_t n = rows.size(0), d = z_t.size(1);
  auto out = torch::empty({n, d}, z_t.options());
  const T *pz = z_t.data_ptr<T>(), *pw = root_w.data_ptr<T>();
  const int64_t* pr = rows.data_ptr<int64_t>();
  T* po = out.data_ptr<T>();
  for (int64_t i = 0; i < n; ++i) {
    const T* zi = pz + pr[i] * d;
#pragma omp simd
    for (int64_t r = 0; r < d; ++r) po[i * d + r] = pw[i] * zi[r];
  }
  return out;
}

// The rows of Gram k (0: all rows, weight sum_m pi_im; m >= 1: mode m, weight pi_im) and
// the square roots of their weights, by a loop: these steps have fewer than 2d rows.
template <typename T>
inline void GramRows(const torch::Tensor& pi, int64_t k, torch::Tensor& rows, torch::Tensor& root_w) {
  const int64_t n = pi.size(0), g = pi.size(1);
  const T* p = pi.data_ptr<T>();
  std::vector<int64_t> idx;
  std::vector<T> roots;
  for (int64_t i = 0; i < n; ++i) {
    T w = 0;
    if (k == 0)
      for (int64_t m = 0; m < g; ++m) w += p[i * g + m];
    else
      w = p[i * g + k - 1];
    if (w == 0) continue;
    idx.push_back(i);
    roots.push_back(std::sqrt(std::max(w, T(0))));
  }
  rows = torch::tensor(idx, torch::TensorOptions().dtype(torch::kLong));
  root_w = torch::tensor(roots, pi.options());
}

}  // namespace modescope::internal
