#include "model/internal/edges.h"

namespace modescope::internal {

Edges EdgesOverSteps(const torch::Tensor& pos, const torch::Tensor& pair_i, const torch::Tensor& pair_j,
                     const torch::Tensor& present, const NeighborhoodRule& rule) {
  torch::NoGradGuard no_grad;
  const auto p = pos.dim() == 2 ? pos.unsqueeze(1) : pos;  // [N, T, 2]
  const int64_t steps = p.size(1);
  auto m = torch::ones({steps, pair_i.size(0)}, torch::kBool);  // [T, P]
  if (rule.kind == "radius") {
    auto d2 = (p.index_select(0, pair_i) - p.index_select(0, pair_j)).pow(2).sum(-1);  // [P, T]
    m = m & (d2 < rule.radius_m * rule.radius_m).t();
  }
  if (present.defined()) {
    auto pr = present.dim() == 1 ? present.unsqueeze(1) : present;  // [N, T]
    m = m & (pr.index_select(0, pair_i) & pr.index_select(0, pair_j)).t();
  }
  auto idx = torch::nonzero(m);  // [E, 2]: t, pair
  auto pair = idx.select(1, 1);
  return Edges{pair_i.index_select(0, pair), pair_j.index_select(0, pair), idx.select(1, 0).contiguous()};
}

torch::Tensor EdgeFeatures(const Edges& e, const torch::Tensor& pos, const torch::Tensor& offset) {
  if (pos.dim() == 2) {
    return torch::cat({pos.index_select(0, e.agent) - pos.index_select(0, e.neighbor),
                       offset.index_select(0, e.agent) - offset.index_select(0, e.neighbor)},
                      1);
  }
  const int64_t t = pos.size(1);
  auto flat_p = pos.reshape({-1, 2});
  auto flat_o = offset.reshape({-1, 2});
  auto ai = e.agent * t + e.step;
  auto ni = e.neighbor * t + e.step;
  return torch::cat({flat_p.index_select(0, ai) - flat_p.index_select(0, ni),
                     flat_o.index_select(0, ai) - flat_o.index_select(0, ni)},
                    1);
}

}  // namespace modescope::internal
