#include "model/edge_effects.h"

#include "base/user_error.h"
#include "model/internal/mdn.h"
#include "model/internal/offset_path.h"
#include "model/internal/predictor_impl.h"

namespace modescope {

using internal::ModeNetworkImpl;

namespace {

// One window chunk's counterfactual rows: a copy of an agent whose edge to one neighbour is held.
struct Rows {
  std::vector<int64_t> agent;     // batch index of the agent the row copies
  std::vector<int64_t> neighbor;  // batch index of the neighbour whose edge is held
  std::vector<int64_t> forced;    // a network mode, kDropEdge, or kKeepMode (as the model has it)
};

std::vector<std::vector<EdgeEffect>> EffectsOfChunk(const Predictor& model, internal::ModeNetwork& net,
                                                    const std::vector<const Window*>& windows) {
  const ModelOptions& o = model.Options();
  const int64_t obs = o.window.obs_steps, pred = o.window.pred_steps, g = o.modes;
  internal::Batch b = internal::MakeBatch(windows);
  const int64_t n = b.NumAgents();
  auto gen = internal::MakeGenerator(0);  // the argmax path draws nothing
  // The model's own joint single forecast: the other agents' positions in every counterfactual.
  auto [h0, c0] = net->Encode(b, internal::ModePick::kArgmax, gen);
  auto forecast = net->Rollout(b, h0, c0, /*sampled=*/false, internal::ModePick::kArgmax, gen, /*mixture_mean=*/true);
  auto pos = torch::cat({b.pos.narrow(1, 0, obs), forecast}, 1);  // [N, obs + pred, 2]
  auto offset = torch::cat({b.offset.narrow(1, 0, obs), pos.narrow(1, obs, pred) - pos.narrow(1, obs - 1, pred)}, 1);

  // The edges at the last observed step and the model's mode of each.
  internal::Edges last = internal::EdgesOverSteps(b.pos.select(1, obs - 1), b.pair_i, b.pair_j, torch::Tensor(),
                                                  o.neighborhood);
  const int64_t e = last.agent.size(0);
  std::vector<std::vector<EdgeEffect>> out(windows.size());
  if (e == 0) return out;
  auto own_mode = net->ArgmaxModes(
      net->Slices(internal::EdgeFeatures(last, b.pos.select(1, obs - 1), b.offset.select(1, obs - 1), o.edge_frame)));
  const int64_t* ea = last.agent.data_ptr<int64_t>();
  const int64_t* en = last.neighbor.data_ptr<int64_t>();
  const int64_t* em = own_mode.data_ptr<int64_t>();

  Rows rows;
  const int64_t per_edge = g + 2;
  for (int64_t k = 0; k < e; ++k)
    for (int64_t c = 0; c < per_edge; ++c) {
      rows.agent.push_back(ea[k]);
      rows.neighbor.push_back(en[k]);
      rows.forced.push_back(c < g ? o.NetworkMode(static_cast<int>(c))
                                  : (c == g ? ModeNetworkImpl::kDropEdge : ModeNetworkImpl::kKeepMode));
    }
  const int64_t r = static_cast<int64_t>(rows.agent.size());
  auto row_agent = torch::tensor(rows.agent, torch::kLong), row_neighbor = torch::tensor(rows.neighbor, torch::kLong);
  auto row_forced = torch::tensor(rows.forced, torch::kLong);
  // Candidate pairs: each row with every other agent of its window, in the pair order of MakePairs,
  // so that a row's sums run in its agent's order. Rows come first, agents after (index r + agent).
  std::vector<int64_t> pi, pj;
  std::vector<int> window_of(n);
  for (int w = 0; w < b.num_windows; ++w)
    for (int a = b.first_agent[w]; a < b.first_agent[w + 1]; ++a) window_of[a] = w;
  for (int64_t row = 0; row < r; ++row) {
    const int w = window_of[rows.agent[row]];
    for (int64_t j = b.first_agent[w]; j < b.first_agent[w + 1]; ++j)
      if (j != rows.agent[row]) {
        pi.push_back(row);
        pj.push_back(r + j);
      }
  }
  auto pair_i = torch::tensor(pi, torch::kLong), pair_j = torch::tensor(pj, torch::kLong);
  auto held_neighbor = row_neighbor + r;

  auto h = torch::zeros({r, o.hidden}), c = torch::zeros({r, o.hidden});
  // One step of the rows at (their positions, their offsets) with the agents at step t.
  auto step = [&](const torch::Tensor& row_pos, const torch::Tensor& row_offset, int64_t t) {
    auto all_pos = torch::cat({row_pos, pos.select(1, t)}, 0);
    auto all_offset = torch::cat({row_offset, offset.select(1, t)}, 0);
    internal::Edges edges = internal::EdgesOverSteps(all_pos, pair_i, pair_j, torch::Tensor(), o.neighborhood);
    torch::Tensor eta;
    if (edges.agent.size(0) > 0) {
      auto held = edges.neighbor == held_neighbor.index_select(0, edges.agent);
      auto forced = torch::where(held, row_forced.index_select(0, edges.agent),
                                 torch::full_like(edges.agent, ModeNetworkImpl::kKeepMode));
      eta = net->EtaWithModes(internal::EdgeFeatures(edges, all_pos, all_offset, o.edge_frame), edges.agent, r, forced);
    }
    return net->CellStep(row_offset, eta, h, c);
  };
  torch::Tensor raw;
  for (int64_t t = 0; t < obs; ++t)
    raw = step(pos.select(1, t).index_select(0, row_agent), offset.select(1, t).index_select(0, row_agent), t);
  // The rollout as ModeNetworkImpl::Rollout makes the single forecast (mixture mean fed back).
  internal::OffsetPath path(o.OffsetsFromCv(), pos.select(1, obs - 1).index_select(0, row_agent),
                            pos.select(1, obs - 2).index_select(0, row_agent),
                            offset.select(1, obs - 1).index_select(0, row_agent));
  std::vector<torch::Tensor> steps;
  for (int64_t t = 0; t < pred; ++t) {
    auto row_offset = path.Advance(internal::MixtureMean(internal::SplitMixture(raw, o.components, o.log_sigma_min)));
    steps.push_back(path.pos());
    if (t + 1 < pred) raw = step(path.pos(), row_offset, obs + t);
  }
  auto paths = torch::stack(steps, 1).contiguous();  // [R, pred, 2]
  const float* pp = paths.data_ptr<float>();
  for (int64_t k = 0; k < e; ++k) {
    const int w = window_of[ea[k]];
    EdgeEffect effect;
    effect.agent = static_cast<int>(ea[k] - b.first_agent[w]);
    effect.neighbor = static_cast<int>(en[k] - b.first_agent[w]);
    // The reported mode whose network mode this is.
    for (int m = 0; m < g; ++m)
      if (o.NetworkMode(m) == em[k]) effect.mode = m;
    for (int64_t cf = 0; cf < per_edge; ++cf) {
      const float* p = pp + (k * per_edge + cf) * pred * 2;
      effect.forecast_m.emplace_back(p, p + pred * 2);
    }
    out[w].push_back(std::move(effect));
  }
  return out;
}

}  // namespace

std::vector<std::vector<EdgeEffect>> EdgeEffects(const Predictor& model, const std::vector<const Window*>& windows) {
  const ModelOptions& o = model.Options();
  CheckUser(o.DiscreteModes(), std::string("effects: needs a model with discrete modes (v1 or v3), not ") + Name(o.variant));
  torch::NoGradGuard no_grad;
  auto& net = ImplOf(model).net;
  std::vector<std::vector<EdgeEffect>> out;
  // Chunks of windows: enough rows for the products to be efficient, few enough to stay in cache.
  constexpr size_t kChunk = 16;
  for (size_t i = 0; i < windows.size(); i += kChunk) {
    std::vector<const Window*> chunk(windows.begin() + i, windows.begin() + std::min(windows.size(), i + kChunk));
    for (const Window* w : chunk)
      CheckUser(w->num_steps >= o.window.obs_steps, "effects: window shorter than the model's observation");
    for (auto& effects : EffectsOfChunk(model, net, chunk)) out.push_back(std::move(effects));
  }
  return out;
}

}  // namespace modescope
