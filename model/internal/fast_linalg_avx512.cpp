#include "model/internal/fast_linalg_avx512.h"

#include "model/internal/avx512_eigen.h"

namespace modescope::internal {

namespace {

template <int Order>
using ConstMap = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Order>, 0, Eigen::OuterStride<>>;
using OutMap = Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>, 0, Eigen::OuterStride<>>;

template <int Order>
ConstMap<Order> MapOf(const FloatMatrix& m) {
  return ConstMap<Order>(m.data, m.rows, m.cols, Eigen::OuterStride<>(m.stride));
}

template <typename A, typename B>
void Product(OutMap& out, const A& a, const B& b, bool accumulate) {
  if (accumulate) out.noalias() += a * b;
  else out.noalias() = a * b;
}

}  // namespace

void Avx512MatMul(float* out, int64_t ldo, const FloatMatrix& a, const FloatMatrix& b, bool accumulate) {
  OutMap c(out, a.rows, b.cols, Eigen::OuterStride<>(ldo));
  if (a.row_major && b.row_major) Product(c, MapOf<Eigen::RowMajor>(a), MapOf<Eigen::RowMajor>(b), accumulate);
  else if (a.row_major) Product(c, MapOf<Eigen::RowMajor>(a), MapOf<Eigen::ColMajor>(b), accumulate);
  else if (b.row_major) Product(c, MapOf<Eigen::ColMajor>(a), MapOf<Eigen::RowMajor>(b), accumulate);
  else Product(c, MapOf<Eigen::ColMajor>(a), MapOf<Eigen::ColMajor>(b), accumulate);
}

void Avx512Cholesky(const float* a, float* l, int64_t d) {
  using Square = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<const Square> in(a, d, d);
  Eigen::Map<Square> out(l, d, d);
  out = in;
  Eigen::LLT<Eigen::Ref<Square>> llt(out);  // factorises out in place, L in its lower triangle
  out.triangularView<Eigen::StrictlyUpper>().setZero();
}

void Avx512InverseFromCholesky(const float* l, float* s, int64_t d) {
  using Square = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<const Square> factor(l, d, d);
  Eigen::Map<Square> out(s, d, d);
  Square inv_l = Square::Identity(d, d);
  factor.triangularView<Eigen::Lower>().solveInPlace(inv_l);  // L^-1
  out.noalias() = inv_l.transpose() * inv_l;                 // (L L^T)^-1 = L^-T L^-1
}

}  // namespace modescope::internal
