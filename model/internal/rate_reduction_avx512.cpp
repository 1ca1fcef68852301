#include "model/internal/rate_reduction_avx512.h"

#include "model/internal/avx512_eigen.h"

namespace modescope::internal {

namespace {

using Rows = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstRows = Eigen::Map<const Rows>;

}  // namespace

double Avx512SampleGramCholesky(const float* zz, int64_t n, const int64_t* idx, const float* root_w, int64_t nk,
                                float a, float* chol) {
  Eigen::Map<Rows> c(chol, nk, nk);
  for (int64_t r = 0; r < nk; ++r) {
    const float* zz_r = zz + idx[r] * n;
    const float ar = a * root_w[r];
    for (int64_t s = 0; s <= r; ++s) c(r, s) = ar * root_w[s] * zz_r[idx[s]];
    c(r, r) += 1.0f;
  }
  Eigen::LLT<Eigen::Ref<Rows>> llt(c);  // factorises in place from the lower triangle
  c.triangularView<Eigen::StrictlyUpper>().setZero();
  double logdet = 0;
  for (int64_t r = 0; r < nk; ++r) logdet += 2.0 * std::log(static_cast<double>(c(r, r)));
  return logdet;
}

void Avx512SampleGramForms(const float* z, int64_t d, const float* zz, int64_t n, const int64_t* idx,
                           const float* root_w, int64_t nk, float a, const float* chol, const float* coef,
                           int64_t coef_stride, float* q, int64_t q_stride, float* dz) {
  ConstRows l(chol, nk, nk), zz_m(zz, n, n), z_m(z, n, d);
  Rows p(nk, n), zr(nk, d);
  for (int64_t r = 0; r < nk; ++r) {
    p.row(r) = root_w[r] * zz_m.row(idx[r]);
    zr.row(r) = root_w[r] * z_m.row(idx[r]);
  }
  Rows x = p;
  l.triangularView<Eigen::Lower>().solveInPlace(x);
  l.transpose().triangularView<Eigen::Upper>().solveInPlace(x);  // C^-1 P
  const Eigen::RowVectorXf px = p.cwiseProduct(x).colwise().sum();
  for (int64_t i = 0; i < n; ++i) q[i * q_stride] = zz_m(i, i) - a * px(i);
  Rows x_r(nk, nk);  // X's columns at the Gram's own rows
  for (int64_t r = 0; r < nk; ++r) x_r.col(r) = x.col(idx[r]);
  Rows sz(nk, d);
  sz.noalias() = x_r.transpose() * zr;
  for (int64_t r = 0; r < nk; ++r) {
    const float c = coef[idx[r] * coef_stride];
    Eigen::Map<Eigen::RowVectorXf>(dz + idx[r] * d, d) += c * (z_m.row(idx[r]) - a * sz.row(r));
  }
}

}  // namespace modescope::internal
