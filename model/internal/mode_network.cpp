#include "model/internal/mode_network.h"

#include "model/internal/coding_rate.h"

namespace modescope::internal {

namespace F = torch::nn::functional;

at::Generator MakeGenerator(uint64_t seed) { return at::detail::createCPUGenerator(seed); }

torch::Tensor GumbelStraightThrough(const torch::Tensor& log_p, double tau, at::Generator& gen) {
  auto u = torch::rand(log_p.sizes(), gen, log_p.options()).clamp(1e-10, 1.0 - 1e-7);
  auto g = -torch::log(-torch::log(u));
  auto soft = torch::softmax((log_p + g) / tau, -1);
  auto hard = F::one_hot(soft.argmax(-1), log_p.size(-1)).to(soft.dtype());
  return hard - soft.detach() + soft;
}

ModeNetworkImpl::ModeNetworkImpl(const ModelOptions& o) : o_(o) {
  const int g = o.modes, r = o.mode_dim;
  edge_embed_ = register_module("edge_embed", torch::nn::Linear(4, g * r));
  if (o.variant == "v4") {
    attn_score_ = register_module("attn_score", torch::nn::Linear(g * r, 1));
    attn_value_ = register_module("attn_value", torch::nn::Linear(g * r, r));
  } else {
    mode_score_ = register_module("mode_score", torch::nn::Linear(r, 1));
    pattern_embed_ = register_module("pattern_embed", torch::nn::Linear(g, r));
  }
  offset_embed_ = register_module("offset_embed", torch::nn::Linear(2, o.embed));
  lstm_ = register_module("lstm", torch::nn::LSTMCell(o.embed, o.hidden));
  head_ = register_module("head", torch::nn::Linear(o.hidden, o.components * 5));
}

SocialOutput ModeNetworkImpl::Social(const torch::Tensor& features, const torch::Tensor& row_of_edge, int64_t rows,
                                     bool training, ModePick pick, at::Generator& gen) {
  const int64_t e = features.size(0), g = o_.modes, r = o_.mode_dim;
  SocialOutput out;
  // Step 2: E_hat_ij = ReLU(FC(4 -> G*R)), reshaped (G, R).
  auto emb = torch::relu(edge_embed_(features)).view({e, g, r});
  torch::Tensor contribution;
  if (o_.variant == "v4") {
    // Ablation V4: attention over neighbours instead of modes (softmax per agent row).
    auto flat = emb.view({e, g * r});
    auto score = attn_score_(flat).squeeze(-1);
    auto ex = torch::exp(score - (e > 0 ? score.max().detach() : torch::zeros({})));
    auto denom = torch::zeros({rows}, ex.options()).index_add(0, row_of_edge, ex);
    auto weight = ex / denom.index_select(0, row_of_edge).clamp_min(1e-12);
    contribution = weight.unsqueeze(1) * attn_value_(flat);
  } else {
    // Step 3: p(G | E_ij) = softmax over modes of a shared FC(R -> 1) score of each slice.
    out.log_p = torch::log_softmax(mode_score_(emb).squeeze(-1), -1);
    // Step 4: the mode: Gumbel straight-through in training, argmax (or a draw) otherwise; V5 keeps it soft.
    if (o_.SoftModes()) {
      out.chosen = out.log_p.exp();
    } else if (training) {
      out.chosen = GumbelStraightThrough(out.log_p, o_.tau, gen);
    } else {
      torch::NoGradGuard no_grad;
      auto idx = pick == ModePick::kSample ? torch::multinomial(out.log_p.exp(), 1, true, gen).squeeze(-1)
                                            : out.log_p.argmax(-1);
      out.chosen = F::one_hot(idx, g).to(emb.dtype());
    }
    // Step 6: G_hat = FC(G -> R)(mode); eta_i = sum_j G_hat_ij * E_hat_ij,g(ij).
    out.slice = (out.chosen.unsqueeze(-1) * emb).sum(1);
    contribution = pattern_embed_(out.chosen) * out.slice;
  }
  out.eta = torch::zeros({rows, r}, emb.options()).index_add(0, row_of_edge, contribution);
  return out;
}

TeacherOutput ModeNetworkImpl::ForwardTeacher(const Batch& b, at::Generator& gen) {
  const int64_t n = b.NumAgents(), obs = o_.window.obs_steps, steps = o_.window.Steps();
  const int64_t inputs = steps - 1;  // the last step is only a target
  auto pos_in = b.pos.narrow(1, 0, inputs);
  auto off_in = b.offset.narrow(1, 0, inputs);
  TeacherOutput out;
  out.social = torch::zeros({});
  torch::Tensor eta;
  if (o_.UsesEdges()) {
    // Teacher forcing: every input step is known, so all edges are built at once.
    Edges edges = EdgesOverSteps(pos_in, b.pair_i, b.pair_j, torch::Tensor(), o_.neighborhood);
    auto features = EdgeFeatures(edges, pos_in, off_in);
    auto rows = edges.agent * inputs + edges.step;
    SocialOutput s = Social(features, rows, n * inputs, /*training=*/true, ModePick::kArgmax, gen);
    eta = s.eta.view({n, inputs, -1});
    if (o_.UsesSocialLoss()) {
      // Step 5: L_social = -lambda * sum_t (R - R_c) over the steps that predict the future.
      // Edges come sorted by step, so one split gives each step's rows (a single cat backward,
      // where per-step index_select would zero-fill the whole gradient every step).
      auto z = s.slice * torch::rsqrt((s.slice * s.slice).sum(1, /*keepdim=*/true) + 1e-12);
      auto counts = torch::bincount(edges.step, {}, inputs).to(torch::kCPU);
      std::vector<int64_t> sizes(counts.data_ptr<int64_t>(), counts.data_ptr<int64_t>() + inputs);
      auto z_t = z.split_with_sizes(sizes, 0);
      auto pi_t = s.chosen.split_with_sizes(sizes, 0);
      int counted = 0;
      auto sum = torch::zeros({});
      for (int64_t t = obs - 1; t < inputs; ++t) {
        if (sizes[t] < 2) continue;
        sum = sum + RateReduction(z_t[t], pi_t[t], o_.eps2);
        ++counted;
      }
      if (counted > 0) out.social = -o_.lambda * sum / counted;
    }
  }
  auto h = torch::zeros({n, o_.hidden});
  auto c = torch::zeros({n, o_.hidden});
  std::vector<torch::Tensor> raw;
  // unbind once: a select per step would zero-fill the whole eta gradient every step.
  std::vector<torch::Tensor> eta_t = eta.defined() ? eta.unbind(1) : std::vector<torch::Tensor>{};
  const auto off_t = off_in.unbind(1);
  for (int64_t t = 0; t < inputs; ++t) {
    // Step 7: f_i = ReLU(FC(2 -> 128)(u, v)); h_i = LSTM(f_i + eta_i, h_i).
    auto f = torch::relu(offset_embed_(off_t[t]));
    if (!eta_t.empty()) f = f + eta_t[t];
    auto hc = lstm_(f, std::make_tuple(h, c));
    h = std::get<0>(hc);
    c = std::get<1>(hc);
    if (t >= obs - 1) raw.push_back(head_(h));
  }
  auto mixture = SplitMixture(torch::stack(raw, 1), o_.components, o_.log_sigma_min);
  auto target = b.offset.narrow(1, obs, steps - obs);
  if (o_.MseLoss()) {
    out.mdn = (MixtureMean(mixture) - target).pow(2).sum(-1).mean();
  } else {
    // Step 8: L_mdn, averaged over agents and predicted steps (docs/MODEL.md).
    out.mdn = MixtureNll(mixture, target).mean();
  }
  return out;
}

torch::Tensor ModeNetworkImpl::Step(const torch::Tensor& pos, const torch::Tensor& offset, const Batch& b,
                                    torch::Tensor& h, torch::Tensor& c, ModePick pick, at::Generator& gen) {
  auto f = torch::relu(offset_embed_(offset));
  if (o_.UsesEdges()) {
    Edges edges = EdgesOverSteps(pos, b.pair_i, b.pair_j, torch::Tensor(), o_.neighborhood);
    if (edges.agent.size(0) > 0) {
      auto features = EdgeFeatures(edges, pos, offset);
      f = f + Social(features, edges.agent, pos.size(0), /*training=*/false, pick, gen).eta;
    }
  }
  auto hc = lstm_(f, std::make_tuple(h, c));
  h = std::get<0>(hc);
  c = std::get<1>(hc);
  return head_(h);
}

std::pair<torch::Tensor, torch::Tensor> ModeNetworkImpl::Encode(const Batch& b, ModePick pick, at::Generator& gen) {
  const int64_t n = b.NumAgents();
  auto h = torch::zeros({n, o_.hidden});
  auto c = torch::zeros({n, o_.hidden});
  for (int64_t t = 0; t < o_.window.obs_steps; ++t) {
    Step(b.pos.select(1, t), b.offset.select(1, t), b, h, c, pick, gen);
  }
  return {h, c};
}

torch::Tensor ModeNetworkImpl::Rollout(const Batch& b, torch::Tensor h, torch::Tensor c, bool sampled, ModePick pick,
                                       at::Generator& gen) {
  const int64_t obs = o_.window.obs_steps, pred = o_.window.pred_steps;
  auto pos = b.pos.select(1, obs - 1);
  // The state after the last observed step already predicts the first future offset.
  auto raw = head_(h);
  std::vector<torch::Tensor> out;
  for (int64_t t = 0; t < pred; ++t) {
    auto mixture = SplitMixture(raw, o_.components, o_.log_sigma_min);
    torch::Tensor offset;
    if (o_.MseLoss()) offset = MixtureMean(mixture);
    else offset = sampled ? SampleMixture(mixture, gen) : MostLikelyMean(mixture);
    pos = pos + offset;
    out.push_back(pos);
    if (t + 1 < pred) raw = Step(pos, offset, b, h, c, pick, gen);
  }
  return torch::stack(out, 1);
}

}  // namespace modescope::internal
