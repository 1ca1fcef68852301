#include "model/internal/fast_linalg.h"

#include <cstdlib>
#include <cstring>

#include "model/internal/fast_linalg_avx512.h"

namespace modescope::internal {

bool CpuHasAvx512() {
#if defined(__x86_64__) && defined(__GNUC__)
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
#else
  return false;
#endif
}

bool UseAvx512Kernels() {
  // The environment is fixed for the process's life (the launcher pins it before start), so it is read once.
  static const bool use = [] {
    const char* v = std::getenv("MODESCOPE_AVX512");
    return CpuHasAvx512() && !(v && std::strcmp(v, "0") == 0);
  }();
  return use;
}

namespace {

// A view Eigen can read directly: unit stride along one of the two dimensions.
bool AsFloatMatrix(const torch::Tensor& t, FloatMatrix& m) {
  if (t.stride(1) == 1 || t.size(1) == 1) m.row_major = true;
  else if (t.stride(0) == 1 || t.size(0) == 1) m.row_major = false;
  else return false;
  m.data = t.data_ptr<float>();
  m.rows = t.size(0);
  m.cols = t.size(1);
  m.stride = std::max<int64_t>(1, m.row_major ? (t.size(0) > 1 ? t.stride(0) : t.size(1))
                                              : (t.size(1) > 1 ? t.stride(1) : t.size(0)));
  return true;
}

}  // namespace

void MatMulInto(torch::Tensor out, const torch::Tensor& a, const torch::Tensor& b, bool accumulate) {
  TORCH_CHECK(a.dim() == 2 && b.dim() == 2 && out.dim() == 2 && a.size(1) == b.size(0) && out.size(0) == a.size(0) &&
                  out.size(1) == b.size(1),
              "MatMulInto: shapes do not fit");
  FloatMatrix fa, fb;
  const bool eigen = a.scalar_type() == torch::kFloat && b.scalar_type() == torch::kFloat &&
                     out.scalar_type() == torch::kFloat && a.size(1) > 0 && (out.stride(1) == 1 || out.size(1) == 1) &&
                     AsFloatMatrix(a, fa) && AsFloatMatrix(b, fb) && UseAvx512Kernels();
  if (!eigen) {
    if (accumulate) out.addmm_(a, b);
    else at::mm_out(out, a, b);
    return;
  }
  const int64_t ldo = out.size(0) > 1 ? out.stride(0) : out.size(1);
  Avx512MatMul(out.data_ptr<float>(), std::max<int64_t>(1, ldo), fa, fb, accumulate);
}

namespace {

// Applies f(in, out, d) to each d x d matrix of a contiguous float batch.
template <typename F>
torch::Tensor EachSquare(const torch::Tensor& in, F f) {
  auto src = in.contiguous();
  auto out = torch::empty_like(src);
  const int64_t d = src.size(-1), count = src.numel() / (d * d);
  const float* p = src.data_ptr<float>();
  float* q = out.data_ptr<float>();
  for (int64_t i = 0; i < count; ++i) f(p + i * d * d, q + i * d * d, d);
  return out;
}

bool Avx512Floats(const torch::Tensor& t) { return t.scalar_type() == torch::kFloat && t.numel() > 0 && UseAvx512Kernels(); }

}  // namespace

torch::Tensor SpdCholesky(const torch::Tensor& mats) {
  if (!Avx512Floats(mats)) return std::get<0>(torch::linalg_cholesky_ex(mats, /*upper=*/false, /*check_errors=*/false));
  return EachSquare(mats, Avx512Cholesky);
}

torch::Tensor InverseFromCholesky(const torch::Tensor& chol) {
  if (!Avx512Floats(chol)) return torch::cholesky_inverse(chol);
  return EachSquare(chol, Avx512InverseFromCholesky);
}

torch::Tensor MatMul(const torch::Tensor& a, const torch::Tensor& b) {
  auto out = torch::empty({a.size(0), b.size(1)}, a.options());
  MatMulInto(out, a, b);
  return out;
}

}  // namespace modescope::internal
