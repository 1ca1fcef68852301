#include "model/internal/edges.h"

#include <vector>

#include "model/edge_descriptor.h"  // kStandingStepM: the one definition of standing

namespace modescope::internal {

namespace {

// The edges of every step in the order EdgesOverSteps promises, by one pass over
// steps and pairs: as ATen operations the [P, T, 2] differences and their
// reductions over 2 coordinates were a few percent of a training step.
template <typename T>
void CollectEdges(const torch::Tensor& p, const torch::Tensor& present, const int64_t* pi, const int64_t* pj,
                  int64_t pairs, double radius2, bool radius, std::vector<int64_t>& step, std::vector<int64_t>& pair) {
  const int64_t steps = p.size(1), sn = p.stride(0), st = p.stride(1), sc = p.stride(2);
  const T* pp = p.data_ptr<T>();
  const bool* pr = present.defined() ? present.data_ptr<bool>() : nullptr;
  const int64_t rn = present.defined() ? present.stride(0) : 0, rt = present.defined() ? present.stride(1) : 0;
  for (int64_t t = 0; t < steps; ++t) {
    for (int64_t k = 0; k < pairs; ++k) {
      const int64_t i = pi[k], j = pj[k];
      if (pr && !(pr[i * rn + t * rt] && pr[j * rn + t * rt])) continue;
      if (radius) {
        const T dx = pp[i * sn + t * st] - pp[j * sn + t * st], dy = pp[i * sn + t * st + sc] - pp[j * sn + t * st + sc];
        if (!(dx * dx + dy * dy < static_cast<T>(radius2))) continue;  // compared in T, as the tensor form did
      }
      step.push_back(t);
      pair.push_back(k);
    }
  }
}

}  // namespace

Edges EdgesOverSteps(const torch::Tensor& pos, const torch::Tensor& pair_i, const torch::Tensor& pair_j,
                     const torch::Tensor& present, const Neighborhood& rule) {
  torch::NoGradGuard no_grad;
  const auto p = pos.dim() == 2 ? pos.unsqueeze(1) : pos;  // [N, T, 2]
  TORCH_CHECK(p.dim() == 3 && p.size(2) == 2, "positions must be [N, T, 2] or [N, 2]");
  torch::Tensor pr;
  if (present.defined()) pr = (present.dim() == 1 ? present.unsqueeze(1) : present).to(torch::kBool);  // [N, T]
  auto pi = pair_i.to(torch::kLong).contiguous(), pj = pair_j.to(torch::kLong).contiguous();
  std::vector<int64_t> step, pair;
  AT_DISPATCH_FLOATING_TYPES(p.scalar_type(), "EdgesOverSteps", [&] {
    CollectEdges<scalar_t>(p, pr, pi.data_ptr<int64_t>(), pj.data_ptr<int64_t>(), pi.size(0),
                           rule.radius_m * rule.radius_m, rule.kind == NeighborhoodKind::kRadius, step, pair);
  });
  auto pair_t = torch::tensor(pair, torch::TensorOptions().dtype(torch::kLong));
  return Edges{pi.index_select(0, pair_t), pj.index_select(0, pair_t),
               torch::tensor(step, torch::TensorOptions().dtype(torch::kLong))};
}

namespace {

// [d, w] in the frame whose x axis is the unit vector u (y: u turned left), per row.
torch::Tensor InFrame(const torch::Tensor& d, const torch::Tensor& w, const torch::Tensor& u) {
  auto ux = u.select(1, 0), uy = u.select(1, 1);
  auto along = [&](const torch::Tensor& x) { return x.select(1, 0) * ux + x.select(1, 1) * uy; };
  auto left = [&](const torch::Tensor& x) { return x.select(1, 1) * ux - x.select(1, 0) * uy; };
  return torch::stack({along(d), left(d), along(w), left(w)}, 1);
}

}  // namespace

torch::Tensor EdgeFeatures(const Edges& e, const torch::Tensor& pos, const torch::Tensor& offset, ReferenceFrame frame) {
  torch::Tensor pi, pj, vi, vj;
  if (pos.dim() == 2) {
    pi = pos.index_select(0, e.agent), pj = pos.index_select(0, e.neighbor);
    vi = offset.index_select(0, e.agent), vj = offset.index_select(0, e.neighbor);
  } else {
    const int64_t t = pos.size(1);
    auto flat_p = pos.reshape({-1, 2});
    auto flat_o = offset.reshape({-1, 2});
    auto ai = e.agent * t + e.step;
    auto ni = e.neighbor * t + e.step;
    pi = flat_p.index_select(0, ai), pj = flat_p.index_select(0, ni);
    vi = flat_o.index_select(0, ai), vj = flat_o.index_select(0, ni);
  }
  auto d = pi - pj, w = vi - vj;
  if (frame == ReferenceFrame::kWorld) return torch::cat({d, w}, 1);
  // The heading, or for a standing agent the direction to its neighbour (-d); the clamps keep the
  // branch torch::where does not take finite, so that its gradient is zero rather than NaN.
  auto speed = vi.norm(2, 1, /*keepdim=*/true);
  auto heading = vi / speed.clamp_min(kStandingStepM);
  auto toward = -d / d.norm(2, 1, true).clamp_min(1e-9);
  return InFrame(d, w, torch::where(speed >= kStandingStepM, heading, toward));
}

}  // namespace modescope::internal
