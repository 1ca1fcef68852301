#include "model/internal/batch.h"

#include <cmath>

namespace modescope::internal {

Batch MakeBatch(const std::vector<const Window*>& windows) {
  int64_t n = 0;
  const int64_t t = windows.empty() ? 0 : windows[0]->num_steps;
  for (const Window* w : windows) n += w->NumAgents();
  Batch b;
  b.pos = torch::empty({n, t, 2});
  b.offset = torch::empty({n, t, 2});
  b.num_windows = static_cast<int>(windows.size());
  float* pp = b.pos.data_ptr<float>();
  float* po = b.offset.data_ptr<float>();
  int64_t a = 0;
  for (size_t wi = 0; wi < windows.size(); ++wi) {
    const Window& w = *windows[wi];
    b.first_agent.push_back(static_cast<int>(a));
    std::copy(w.pos_m.begin(), w.pos_m.end(), pp + a * t * 2);
    std::copy(w.offset_m.begin(), w.offset_m.end(), po + a * t * 2);
    a += w.NumAgents();
  }
  b.first_agent.push_back(static_cast<int>(n));
  MakePairs(b);
  return b;
}

void RotateWindows(Batch& b, const std::vector<double>& radians) {
  TORCH_CHECK(static_cast<int>(radians.size()) == b.num_windows, "one angle per window");
  auto cos_a = torch::empty({b.NumAgents(), 1, 1}), sin_a = torch::empty({b.NumAgents(), 1, 1});
  for (int w = 0; w < b.num_windows; ++w) {
    cos_a.narrow(0, b.first_agent[w], b.first_agent[w + 1] - b.first_agent[w]).fill_(std::cos(radians[w]));
    sin_a.narrow(0, b.first_agent[w], b.first_agent[w + 1] - b.first_agent[w]).fill_(std::sin(radians[w]));
  }
  auto turn = [&](const torch::Tensor& v) {  // (x, y) -> (c x - s y, s x + c y)
    auto x = v.select(2, 0).unsqueeze(2), y = v.select(2, 1).unsqueeze(2);
    return torch::cat({cos_a * x - sin_a * y, sin_a * x + cos_a * y}, 2);
  };
  b.pos = turn(b.pos);
  b.offset = turn(b.offset);
}

void MakePairs(Batch& b) {
  int64_t p = 0;
  for (size_t w = 0; w + 1 < b.first_agent.size(); ++w) {
    const int64_t a = b.first_agent[w + 1] - b.first_agent[w];
    p += a * (a - 1);
  }
  b.pair_i = torch::empty({p}, torch::kInt64);
  b.pair_j = torch::empty({p}, torch::kInt64);
  int64_t* pi = b.pair_i.data_ptr<int64_t>();
  int64_t* pj = b.pair_j.data_ptr<int64_t>();
  for (size_t w = 0; w + 1 < b.first_agent.size(); ++w) {
    for (int64_t i = b.first_agent[w]; i < b.first_agent[w + 1]; ++i) {
      for (int64_t j = b.first_agent[w]; j < b.first_agent[w + 1]; ++j) {
        if (i == j) continue;
        *pi++ = i;
        *pj++ = j;
      }
    }
  }
}

Batch Repeat(const Batch& b, int k) {
  Batch r;
  r.pos = b.pos.repeat({k, 1, 1});
  r.offset = b.offset.repeat({k, 1, 1});
  r.num_windows = b.num_windows * k;
  for (int c = 0; c < k; ++c) {
    for (int w = 0; w < b.num_windows; ++w) r.first_agent.push_back(b.first_agent[w] + c * static_cast<int>(b.NumAgents()));
  }
  r.first_agent.push_back(static_cast<int>(b.NumAgents()) * k);
  const int64_t n = b.NumAgents();
  auto shift = torch::arange(k, torch::kInt64).repeat_interleave(b.pair_i.size(0)) * n;
  r.pair_i = b.pair_i.repeat({k}) + shift;
  r.pair_j = b.pair_j.repeat({k}) + shift;
  r.edges_at = b.edges_at;
  return r;
}

}  // namespace modescope::internal
