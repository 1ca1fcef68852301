#include "model/internal/mode_network.h"

#include "model/edge_descriptor.h"
#include "model/internal/coding_rate.h"
#include "model/internal/edge_head.h"
#include "model/internal/lstm_sequence.h"
#include "model/internal/mode_choice.h"
#include "model/internal/offset_path.h"
#include "model/internal/social_nce.h"
#include "model/internal/social_term.h"

namespace modescope::internal {

at::Generator MakeGenerator(uint64_t seed) { return at::detail::createCPUGenerator(seed); }

ModeNetworkImpl::ModeNetworkImpl(const ModelOptions& o) : o_(o) {
  const int g = o.modes, r = o.mode_dim;
  edge_embed_ = register_module("edge_embed", torch::nn::Linear(4, g * r));
  if (o.AttentionPooling()) {
    attn_score_ = register_module("attn_score", torch::nn::Linear(g * r, 1));
    attn_value_ = register_module("attn_value", torch::nn::Linear(g * r, r));
  } else {
    mode_score_ = register_module("mode_score", torch::nn::Linear(r, 1));
    pattern_embed_ = register_module("pattern_embed", torch::nn::Linear(g, r));
  }
  offset_embed_ = register_module("offset_embed", torch::nn::Linear(2, o.embed));
  lstm_ = register_module("lstm", torch::nn::LSTMCell(o.embed, o.hidden));
  head_ = register_module("head", torch::nn::Linear(o.hidden, o.components * 5));
  if (o.null_mode) {
    // The null mode's R-slice of E_hat = ReLU(FC(4 -> G*R)) is ReLU(0) = 0 for every edge, so its edges
    // add exactly nothing to eta; ReLU's gradient at 0 is 0, so training never moves these weights.
    torch::NoGradGuard no_grad;
    edge_embed_->weight.narrow(0, o.NullNetworkMode() * r, r).zero_();
    edge_embed_->bias.narrow(0, o.NullNetworkMode() * r, r).zero_();
  }
}

namespace {

// Step 4's noise for edges whose agents are `agent`: from each window's own stream
// when the batch has them (batch.h), else from gen.
torch::Tensor EdgeGumbel(const torch::Tensor& agent, int64_t modes, const torch::Tensor& window_of_agent,
                         std::vector<at::Generator>& window_gen, at::Generator& gen) {
  auto noise = torch::empty({agent.size(0), modes});
  if (window_gen.empty()) return GumbelNoise(noise, gen);
  auto window = window_of_agent.index_select(0, agent);
  for (size_t w = 0; w < window_gen.size(); ++w) {
    // nonzero keeps the edges' order, which inside a window is the same in any batch.
    auto idx = (window == static_cast<int64_t>(w)).nonzero().squeeze(1);
    if (idx.size(0) > 0) noise.index_copy_(0, idx, GumbelNoise(torch::empty({idx.size(0), modes}), window_gen[w]));
  }
  return noise;
}

}  // namespace

SocialOutput ModeNetworkImpl::Social(const torch::Tensor& features, const torch::Tensor& row_of_edge, int64_t rows,
                                     bool training, ModePick pick, at::Generator& gen, const torch::Tensor& gumbel) {
  const int64_t e = features.size(0), g = o_.modes, r = o_.mode_dim;
  SocialOutput out;
  if (o_.AttentionPooling()) {
    // Step 2: E_hat_ij = ReLU(FC(4 -> G*R)).
    // Ablation V4: attention over neighbours instead of modes (softmax per agent row).
    auto flat = torch::relu(edge_embed_(features));
    auto score = attn_score_(flat).squeeze(-1);
    auto ex = torch::exp(score - (e > 0 ? score.max().detach() : torch::zeros({})));
    auto denom = torch::zeros({rows}, ex.options()).index_add(0, row_of_edge, ex);
    auto weight = ex / denom.index_select(0, row_of_edge).clamp_min(1e-12);
    out.eta = torch::zeros({rows, r}, features.options())
                  .index_add(0, row_of_edge, weight.unsqueeze(1) * attn_value_(flat));
    return out;
  }
  // Steps 2-3: E_hat_ij = ReLU(FC(4 -> G*R)) as (G, R); p(G | E_ij) = softmax over modes of a
  // shared FC(R -> 1) score of each slice. Fused (edge_head.h): E_hat is recomputed, never stored.
  const EdgeEmbedWeights embed{edge_embed_->weight, edge_embed_->bias};
  const PatternGateWeights pattern{pattern_embed_->weight, pattern_embed_->bias};
  if (training && !o_.SoftModes()) {
    // Steps 2-6 with step 4's Gumbel straight-through draw, as one node.
    auto head = EdgeHeadForTraining(features, embed, mode_score_->weight.view({r}), mode_score_->bias, pattern,
                                    gumbel.defined() ? gumbel : GumbelNoise(torch::empty({e, g}, features.options()), gen),
                                    o_.tau, row_of_edge,
                                    rows);
    out.log_p = head.log_p;
    out.chosen = head.chosen;
    out.slice = head.slice;
    out.eta = head.eta;
    return out;
  }
  auto scores = ModeScores(features, embed, mode_score_->weight.view({r}), g) + mode_score_->bias;
  // Step 4: the mode: argmax (or a draw) outside training; V5 keeps it soft.
  out.log_p = torch::log_softmax(scores, -1);
  if (o_.SoftModes()) {
    out.chosen = out.log_p.exp();
  } else {
    torch::NoGradGuard no_grad;
    auto idx = pick == ModePick::kSample ? torch::multinomial(out.log_p.exp(), 1, true, gen).squeeze(-1)
                                          : out.log_p.argmax(-1);
    out.chosen = OneHot(idx, out.log_p);
  }
  // Step 6: G_hat = FC(G -> R)(mode); eta_i = sum_j G_hat_ij * E_hat_ij,g(ij).
  auto slice_and_eta = ChosenSliceAndPatternEta(features, embed, out.chosen, pattern, row_of_edge, rows);
  out.slice = slice_and_eta.slice;
  out.eta = slice_and_eta.eta;
  return out;
}

torch::Tensor ModeNetworkImpl::Eta(const torch::Tensor& features, const torch::Tensor& row_of_edge, int64_t rows,
                                   ModePick pick, at::Generator& gen) {
  if (o_.AttentionPooling() || o_.SoftModes()) return Social(features, row_of_edge, rows, false, pick, gen).eta;
  torch::NoGradGuard no_grad;
  const int64_t e = features.size(0), g = o_.modes, r = o_.mode_dim;
  auto eta = torch::zeros({rows, r}, features.options());
  // FC(G -> R) of a one-hot mode is its weight column plus the bias: one row per mode.
  auto pattern = (pattern_embed_->weight.t() + pattern_embed_->bias).contiguous();  // [G, R]
  // The score's bias is shared by all modes, so softmax and argmax ignore it.
  auto w_score = mode_score_->weight.reshape({r});
  // About 6 MB of [block, G*R] features: a crowded univ step has hundreds of thousands of edges.
  constexpr int64_t kBlock = 4096;
  for (int64_t s = 0; s < e; s += kBlock) {
    const int64_t n = std::min(kBlock, e - s);
    auto emb = edge_embed_(features.narrow(0, s, n));
    emb = emb.relu_().view({n * g, r});
    auto score = emb.mv(w_score).view({n, g});
    auto idx = pick == ModePick::kSample ? torch::multinomial(torch::softmax(score, -1), 1, true, gen).squeeze(-1)
                                          : score.argmax(-1);
    auto slice = emb.index_select(0, torch::arange(n, idx.options()) * g + idx);  // [n, R]
    eta.index_add_(0, row_of_edge.narrow(0, s, n), slice * pattern.index_select(0, idx));
  }
  return eta;
}

torch::Tensor ModeNetworkImpl::EtaWithModes(const torch::Tensor& features, const torch::Tensor& row_of_edge,
                                           int64_t rows, const torch::Tensor& forced) {
  TORCH_CHECK(o_.DiscreteModes(), "modes can be set only in v1 and v3");
  torch::NoGradGuard no_grad;
  const int64_t e = features.size(0), g = o_.modes, r = o_.mode_dim;
  auto eta = torch::zeros({rows, r}, features.options());
  if (e == 0) return eta;
  // As in Eta: the chosen slice times its pattern row, summed per row in edge order.
  auto pattern = (pattern_embed_->weight.t() + pattern_embed_->bias).contiguous();  // [G, R]
  auto emb = edge_embed_(features).relu_().view({e * g, r});
  auto idx = torch::where(forced >= 0, forced, ArgmaxModes(emb));
  auto kept = (forced != kDropEdge).nonzero().squeeze(1);
  idx = idx.index_select(0, kept);
  auto slice = emb.index_select(0, kept * g + idx);
  eta.index_add_(0, row_of_edge.index_select(0, kept), slice * pattern.index_select(0, idx));
  return eta;
}

torch::Tensor ModeNetworkImpl::CellStep(const torch::Tensor& offset, const torch::Tensor& eta, torch::Tensor& h,
                                        torch::Tensor& c) {
  auto f = torch::relu(offset_embed_(offset));
  if (eta.defined()) f = f + eta;
  auto hc = lstm_(f, std::make_tuple(h, c));
  h = std::get<0>(hc);
  c = std::get<1>(hc);
  return head_(h);
}

torch::Tensor ModeNetworkImpl::Slices(const torch::Tensor& features) {
  return torch::relu(edge_embed_(features)).view({features.size(0), o_.modes, o_.mode_dim});
}

torch::Tensor ModeNetworkImpl::ArgmaxModes(const torch::Tensor& slices) {
  // The score's bias is shared by all modes: the argmax ignores it.
  const int64_t r = o_.mode_dim, g = o_.modes;
  return slices.reshape({-1, r}).mv(mode_score_->weight.reshape({r})).view({-1, g}).argmax(-1);
}

torch::Tensor ModeNetworkImpl::SharedFeature(const torch::Tensor& features) { return Slices(features).mean(1); }

torch::Tensor ModeNetworkImpl::ReferenceLabels(const Edges& edges, const torch::Tensor& pos, const torch::Tensor& offset,
                                              const torch::Tensor& features) const {
  const ReferencePartition& r = o_.reference;
  auto labels = torch::empty({features.size(0)}, torch::kLong);
  int64_t* out = labels.data_ptr<int64_t>();
  if (r.frame == ReferenceFrame::kWorld) {
    // The world frame's descriptors are the paper's features, whatever frame the network's are in.
    auto f = (o_.edge_frame == ReferenceFrame::kWorld ? features : EdgeFeatures(edges, pos, offset, ReferenceFrame::kWorld))
                 .detach().to(torch::kDouble).contiguous();
    const double* x = f.data_ptr<double>();
    for (int64_t e = 0; e < f.size(0); ++e) out[e] = r.Label(x + 4 * e);
    return labels;
  }
  auto p = pos.detach().to(torch::kDouble).contiguous(), v = offset.detach().to(torch::kDouble).contiguous();
  const double* pp = p.data_ptr<double>();
  const double* pv = v.data_ptr<double>();
  const int64_t* ea = edges.agent.data_ptr<int64_t>();
  const int64_t* en = edges.neighbor.data_ptr<int64_t>();
  auto vec = [](const double* base, int64_t i) { return Eigen::Vector2d(base[2 * i], base[2 * i + 1]); };
  for (int64_t e = 0; e < edges.agent.size(0); ++e) {
    const EdgeDescriptor d =
        DescribeEdge(r.frame, vec(pp, ea[e]), vec(pv, ea[e]), vec(pp, en[e]), vec(pv, en[e]));
    out[e] = r.Label(d.data());
  }
  return labels;
}

torch::Tensor ModeNetworkImpl::MdnLoss(const Mixture& mixture, const torch::Tensor& target) const {
  // Step 8: L_mdn (or MSE for V5) per agent and step; averaged over both by the caller (docs/MODEL.md).
  return o_.MseLoss() ? (MixtureMean(mixture) - target).pow(2).sum(-1) : MixtureNll(mixture, target);
}

TeacherOutput ModeNetworkImpl::ForwardTeacher(const Batch& b, at::Generator& gen, bool free_run,
                                             const BatchShare* share, bool rollout) {
  const int64_t n = b.NumAgents(), obs = o_.window.obs_steps, steps = o_.window.Steps();
  TeacherOutput out;
  out.social = torch::zeros({});
  std::vector<at::Generator> window_gen;
  torch::Tensor window_of_agent;
  if (!b.window_noise_seed.empty()) {
    for (uint64_t s : b.window_noise_seed) window_gen.push_back(MakeGenerator(s));
    window_of_agent = torch::empty({n}, torch::kLong);
    for (int w = 0; w < b.num_windows; ++w) window_of_agent.narrow(0, b.first_agent[w], b.first_agent[w + 1] - b.first_agent[w]).fill_(w);
  }
  auto noise_for = [&](const Edges& edges) {
    return o_.AttentionPooling() || o_.SoftModes() ? torch::Tensor()
                                                 : EdgeGumbel(edges.agent, o_.modes, window_of_agent, window_gen, gen);
  };
  // Observed steps before the last: every input is known, so their edges are built at once.
  const int64_t early = obs - 1, inputs = steps - 1;
  std::vector<torch::Tensor> eta_t;  // per input step; undefined where a step has no edges
  std::vector<torch::Tensor> prior_terms;  // the null-mode prior's KL, per block of edges
  if (o_.UsesEdges() && early > 0) {
    auto pos_in = b.pos.narrow(1, 0, early);
    auto off_in = b.offset.narrow(1, 0, early);
    Edges edges = EdgesOverSteps(pos_in, b.pair_i, b.pair_j, torch::Tensor(), o_.neighborhood);
    auto rows = edges.agent * early + edges.step;
    SocialOutput s = Social(EdgeFeatures(edges, pos_in, off_in, o_.edge_frame), rows, n * early, /*training=*/true,
                            ModePick::kArgmax, gen, noise_for(edges));
    eta_t = s.eta.view({n, early, -1}).unbind(1);  // one unbind: per-step selects would zero-fill gradients
    if (o_.null_prior > 0 && s.log_p.defined()) prior_terms.push_back(NullPriorKl(s.log_p, o_.null_prior));
  } else {
    eta_t.resize(early);
  }

  // From the last observed step on, step by step: each step's edges come from the positions fed in,
  // which in a free-running pass are the model's own predictions. Step 5's inputs are kept per step;
  // the coding rates of all steps are one call at the end.
  std::vector<torch::Tensor> social_slices, social_modes, anchor_terms;
  std::vector<int64_t> social_rows;
  auto social_step = [&](const torch::Tensor& pos, const torch::Tensor& offset) {
    torch::Tensor eta;
    if (!o_.UsesEdges()) return eta;
    Edges edges = EdgesOverSteps(pos, b.pair_i, b.pair_j, torch::Tensor(), o_.neighborhood);
    if (edges.agent.size(0) == 0) {
      if (share && o_.UsesSocialLoss()) {  // every step, so that the ranks' steps line up
        out.step_slices.push_back(torch::empty({0, o_.mode_dim}));
        out.step_modes.push_back(torch::empty({0, o_.modes}));
      }
      return eta;
    }
    auto features = EdgeFeatures(edges, pos, offset, o_.edge_frame);
    SocialOutput s = Social(features, edges.agent, n, /*training=*/true, ModePick::kArgmax, gen, noise_for(edges));
    if (o_.null_prior > 0 && s.log_p.defined()) prior_terms.push_back(NullPriorKl(s.log_p, o_.null_prior));
    if (o_.anchor > 0 && s.log_p.defined())
      anchor_terms.push_back(-s.log_p.gather(1, ReferenceLabels(edges, pos, offset, features).unsqueeze(1)).sum());
    if (o_.UsesSocialLoss() && (share || edges.agent.size(0) >= 2)) {
      auto z = o_.social_feature == SocialFeature::kShared ? SharedFeature(features) : s.slice;
      auto pi = SocialMemberships(s.log_p, s.chosen, o_);
      (share ? out.step_slices : social_slices).push_back(z);
      (share ? out.step_modes : social_modes).push_back(pi);
      if (!share) social_rows.push_back(edges.agent.size(0));
    }
    return s.eta;
  };

  // With offset_base "cv" the mixture is over each offset's deviation from the agent's last observed one.
  const torch::Tensor base = o_.OffsetsFromCv() ? b.offset.select(1, early) : torch::Tensor();
  auto lstm_cell = [&](const torch::Tensor& offset, const torch::Tensor& eta, torch::Tensor& h, torch::Tensor& c) {
    auto f = torch::relu(offset_embed_(offset));
    if (eta.defined()) f = f + eta;
    auto hc = lstm_(f, std::make_tuple(h, c));
    h = std::get<0>(hc);
    c = std::get<1>(hc);
  };
  std::vector<torch::Tensor> losses;
  if (!free_run) {
    // Teacher forcing: every step's input is known before the recurrence starts, so the LSTM
    // runs over the whole sequence in one call and the head once over all predicted steps.
    for (int64_t t = early; t < inputs; ++t) eta_t.push_back(social_step(b.pos.select(1, t), b.offset.select(1, t)));
    if (share && share->rows_ready) share->rows_ready(out);
    // Step 7: f_i = ReLU(FC(2 -> 128)(u, v)); h_i = LSTM(f_i + eta_i, h_i).
    auto f = torch::relu(offset_embed_(b.offset.narrow(1, 0, inputs)));  // [N, T, E]
    if (o_.UsesEdges()) {
      for (auto& eta : eta_t)
        if (!eta.defined()) eta = torch::zeros({n, o_.mode_dim}, f.options());
      f = f + torch::stack(eta_t, 1);
    }
    auto hs = LstmSequence(f, {lstm_->weight_ih, lstm_->weight_hh, lstm_->bias_ih, lstm_->bias_hh});  // [T, N, H]
    const int64_t pred = inputs - early;
    auto mixture = SplitMixture(head_(hs.narrow(0, early, pred).transpose(0, 1)), o_.components, o_.log_sigma_min);
    auto target = b.pos.narrow(1, early + 1, pred) - b.pos.narrow(1, early, pred);
    if (base.defined()) target = target - base.unsqueeze(1);
    losses = {MdnLoss(mixture, target)};
  } else {
    auto h = torch::zeros({n, o_.hidden});
    auto c = torch::zeros({n, o_.hidden});
    for (int64_t t = 0; t < early; ++t) lstm_cell(b.offset.select(1, t), eta_t[t], h, c);
    auto pos = b.pos.select(1, early);
    auto offset = b.offset.select(1, early);
    for (int64_t t = early; t < inputs; ++t) {
      lstm_cell(offset, social_step(pos, offset), h, c);
      auto mixture = SplitMixture(head_(h), o_.components, o_.log_sigma_min);
      // The target is the offset that reaches the true next position from where the agent is now,
      // which corrects the drift of a free-running pass.
      auto target = b.pos.select(1, t + 1) - pos;
      losses.push_back(MdnLoss(mixture, base.defined() ? target - base : target));
      torch::NoGradGuard no_grad;
      offset = o_.MseLoss() ? MixtureMean(mixture) : MostLikelyMean(mixture);
      if (base.defined()) offset = offset + base;
      pos = pos + offset;
    }
    if (share && share->rows_ready) share->rows_ready(out);
  }
  if (rollout || o_.UsesSocialNce()) {
    // The single forecast as Predictor::Sample makes it by default (the mixture's mean, fed back; each
    // predicted step's edges from the fed-back positions), with its gradient, scored by its distance to
    // the true positions: unlike scheduled sampling's NLL of correction targets, this cannot be lowered
    // by widening sigma. Step 4's noise continues each window's stream, so the teacher pass is unchanged.
    auto rollout_eta = [&](const torch::Tensor& pos, const torch::Tensor& offset) {
      torch::Tensor eta;
      if (!o_.UsesEdges()) return eta;
      Edges edges = EdgesOverSteps(pos, b.pair_i, b.pair_j, torch::Tensor(), o_.neighborhood);
      if (edges.agent.size(0) == 0) return eta;
      return Social(EdgeFeatures(edges, pos, offset, o_.edge_frame), edges.agent, n, /*training=*/true, ModePick::kArgmax, gen,
                    noise_for(edges))
          .eta;
    };
    auto h = torch::zeros({n, o_.hidden});
    auto c = torch::zeros({n, o_.hidden});
    for (int64_t t = 0; t < early; ++t) lstm_cell(b.offset.select(1, t), eta_t[t], h, c);
    auto pos = b.pos.select(1, early);
    auto offset = b.offset.select(1, early);
    std::vector<torch::Tensor> errors, forecast;
    for (int64_t t = early; t < inputs; ++t) {
      // The last observed step's inputs are true ones: a teacher pass has its eta already.
      const bool known = t == early && !free_run && static_cast<int64_t>(eta_t.size()) > early;
      lstm_cell(offset, known ? eta_t[early] : rollout_eta(pos, offset), h, c);
      auto mixture = SplitMixture(head_(h), o_.components, o_.log_sigma_min);
      offset = MixtureMean(mixture);
      if (base.defined()) offset = offset + base;
      pos = pos + offset;
      // + 1e-12 keeps the square root's gradient finite where a forecast is exact.
      errors.push_back(((pos - b.pos.select(1, t + 1)).pow(2).sum(-1) + 1e-12).sqrt());
      if (static_cast<int64_t>(forecast.size()) < o_.nce_horizon) forecast.push_back(pos);
    }
    auto error = torch::stack(errors, 1);  // [N, pred]
    if (rollout)
      out.rollout = share ? error.sum() / static_cast<double>(share->batch_agents * (inputs - early)) : error.mean();
    if (o_.UsesSocialNce()) {
      const int64_t steps_h = o_.nce_horizon, p = b.pair_i.size(0);
      // The keys' noise continues each window's stream after step 4's, as the rollout's draws do.
      NceNoise noise;
      if (o_.nce_noise > 0) {
        noise.positive = torch::empty({n, steps_h, 2});
        noise.negative = torch::empty({p, steps_h, 9, 2});
        int64_t pair = 0;
        for (int w = 0; w < b.num_windows; ++w) {
          const int64_t lo = b.first_agent[w], a = b.first_agent[w + 1] - lo;
          at::Generator& g = window_gen.empty() ? gen : window_gen[w];
          noise.positive.narrow(0, lo, a).copy_(torch::randn({a, steps_h, 2}, g));
          noise.negative.narrow(0, pair, a * (a - 1)).copy_(torch::randn({a * (a - 1), steps_h, 9, 2}, g));
          pair += a * (a - 1);
        }
      }
      auto loss = SocialNceLoss(torch::stack(forecast, 1), b.pos.narrow(1, early + 1, steps_h), b.pair_i, b.pair_j,
                                o_.nce_temperature, o_.nce_radius, o_.nce_noise, noise);
      out.nce = loss.sum() / static_cast<double>((share ? share->batch_agents : n) * steps_h);
    }
  }
  auto mdn = torch::stack(losses, 1);
  // A share's part of the whole batch's mean: the ranks' parts sum to it.
  out.mdn = share ? mdn.sum() / static_cast<double>(share->batch_agents * (inputs - early)) : mdn.mean();
  if (o_.null_prior > 0) {
    // Per agent and input step (a share of the batch's with ranks, as the MDN term).
    const double agent_steps = static_cast<double>((share ? share->batch_agents : n) * inputs);
    out.null_prior = prior_terms.empty() ? torch::zeros({})
                                         : o_.null_prior_weight * torch::stack(prior_terms).sum() / agent_steps;
  }
  if (o_.anchor > 0) {
    const double agent_steps = static_cast<double>((share ? share->batch_agents : n) * (inputs - early));
    out.anchor = anchor_terms.empty() ? torch::zeros({}) : torch::stack(anchor_terms).sum() / agent_steps;
  }
  if (!social_rows.empty()) {
    // Step 5: the coding-rate reduction of each step's edge features (L2-normalised), averaged over steps.
    out.social = SocialTermOverSteps(torch::cat(social_slices, 0), torch::cat(social_modes, 0), social_rows, o_).mean();
  }
  return out;
}

torch::Tensor ModeNetworkImpl::Step(const torch::Tensor& pos, const torch::Tensor& offset, const Batch& b,
                                    torch::Tensor& h, torch::Tensor& c, ModePick pick, at::Generator& gen) {
  auto f = torch::relu(offset_embed_(offset));
  if (o_.UsesEdges()) {
    Edges edges = b.edges_at ? b.edges_at(pos, b.first_agent)
                             : EdgesOverSteps(pos, b.pair_i, b.pair_j, torch::Tensor(), o_.neighborhood);
    if (edges.agent.size(0) > 0) {
      auto features = EdgeFeatures(edges, pos, offset, o_.edge_frame);
      f = f + Eta(features, edges.agent, pos.size(0), pick, gen);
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
                                       at::Generator& gen, bool mixture_mean, torch::Tensor* log_density) {
  const int64_t obs = o_.window.obs_steps, pred = o_.window.pred_steps;
  OffsetPath path(o_.OffsetsFromCv(), b.pos.select(1, obs - 1), b.pos.select(1, obs - 2), b.offset.select(1, obs - 1));
  // The state after the last observed step already predicts the first future offset.
  auto raw = head_(h);
  std::vector<torch::Tensor> out;
  for (int64_t t = 0; t < pred; ++t) {
    auto mixture = SplitMixture(raw, o_.components, o_.log_sigma_min);
    torch::Tensor offset;
    if (o_.MseLoss() || (!sampled && mixture_mean)) offset = MixtureMean(mixture);
    else offset = sampled ? SampleMixture(mixture, gen, o_.sample_sigma_scale) : MostLikelyMean(mixture);
    if (log_density) {
      auto ll = -MixtureNll(mixture, offset);
      *log_density = t == 0 ? ll : *log_density + ll;
    }
    offset = path.Advance(offset);
    out.push_back(path.pos());
    if (t + 1 < pred) raw = Step(path.pos(), offset, b, h, c, pick, gen);
  }
  return torch::stack(out, 1);
}

}  // namespace modescope::internal
