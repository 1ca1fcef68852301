#include "model/rate_reduction.h"

#include "base/user_error.h"
#include "model/internal/coding_rate.h"

namespace modescope {

double RateReductionOfRows(const Eigen::MatrixXf& rows, const std::vector<int>& mode, int modes, double eps2) {
  const int64_t m = rows.rows(), d = rows.cols();
  CheckUser(m >= 2 && static_cast<int64_t>(mode.size()) == m, "RateReductionOfRows: expected two or more rows, one mode each");
  torch::NoGradGuard no_grad;
  auto z = torch::empty({m, d}, torch::kDouble);
  auto pi = torch::zeros({m, modes}, torch::kDouble);
  auto pz = z.accessor<double, 2>();
  auto pp = pi.accessor<double, 2>();
  for (int64_t i = 0; i < m; ++i) {
    CheckUser(mode[i] >= 0 && mode[i] < modes, "RateReductionOfRows: mode out of range");
    for (int64_t c = 0; c < d; ++c) pz[i][c] = rows(i, c);
    pp[i][mode[i]] = 1.0;
  }
  return internal::RateReductionOfSlices(z, pi, {m}, eps2).item<double>();
}

}  // namespace modescope
