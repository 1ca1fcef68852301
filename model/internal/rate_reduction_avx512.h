#pragma once
// Internal to model/: the AVX-512 build of the rate reduction's M x M form
// (rate_reduction.cpp), for the steps with fewer than 2d rows. Like
// fast_linalg_avx512.h: its .cpp is built with AVX-512 flags and includes only
// Eigen; call it only where the CPU has AVX-512 F, DQ, BW and VL.
//
// One Gram of a step of n rows: its nk rows idx[] (the rows with weight w > 0),
// root_w[] = sqrt(w) of those rows, zz = Z Z^T of the step (n x n, row-major),
// and C = I + a W^1/2 Z_R Z_R^T W^1/2 (nk x nk).
#include <cstdint>

namespace modescope::internal {

// chol = the lower Cholesky factor of C (nk x nk, row-major); returns log det C.
double Avx512SampleGramCholesky(const float* zz, int64_t n, const int64_t* idx, const float* root_w, int64_t nk,
                                float a, float* chol);

// With P = W^1/2 Z_R Z^T (nk x n) and X = C^-1 P, for every row i of the step
// q[i * q_stride] = zz_ii - a P_i . X_i (= z_i^T S z_i, S = (I + a Z^T W Z)^-1 by Woodbury),
// and for the Gram's rows r: dz[idx_r] += coef[idx_r * coef_stride] * S z_r, where
// S z_r = z_r - a (X_R^T W^1/2 Z_R)_r; z is the step's n x d rows, dz n x d.
void Avx512SampleGramForms(const float* z, int64_t d, const float* zz, int64_t n, const int64_t* idx,
                           const float* root_w, int64_t nk, float a, const float* chol, const float* coef,
                           int64_t coef_stride, float* q, int64_t q_stride, float* dz);

}  // namespace modescope::internal
