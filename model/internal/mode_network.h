#pragma once
// Internal to model/: the interaction-mode network (paper Sec. III.B-III.E) as
// a LibTorch module. See docs/MODEL.md for the tensor shapes.
#include <torch/torch.h>

#include <functional>

#include "model/internal/batch.h"
#include "model/internal/edges.h"
#include "model/internal/mdn.h"
#include "model/model_options.h"

namespace modescope::internal {

// What the social layer gives for a set of edges.
struct SocialOutput {
  torch::Tensor eta;     // [rows, R] aggregated interaction feature per (agent[, step]) row
  torch::Tensor log_p;   // [E, G] log p(G | E_ij) (undefined for v4)
  torch::Tensor chosen;  // [E, G] one-hot (straight-through in training) or soft (v5)
  torch::Tensor slice;   // [E, R] feature of the chosen mode, E_hat_ij,g(ij)
};

struct TeacherOutput {
  torch::Tensor mdn;     // scalar, mean over predicted agent-steps (NLL, or MSE for v5)
  torch::Tensor social;  // scalar, L_social = -lambda * mean_t (R - R_c) (0 when unused)
  // scalar, the anchor term: the cross-entropy of p(G | E) against the reference partition's labels,
  // summed over the social term's edges, over the batch's predicted agent-steps (undefined when unused).
  torch::Tensor anchor;
  // scalar, the null-mode prior's term: null_prior_weight times KL(p(G | E) || prior) summed over every edge
  // of the pass, over the batch's agents times its input steps (undefined unless ModelOptions::null_prior).
  torch::Tensor null_prior;
  // scalar, the rollout term: the mean distance (m) of the single forecast fed back with gradients (the
  // mixture's mean, as Predictor::Sample makes it) to the true positions, over the batch's predicted
  // agent-steps (undefined unless asked for).
  torch::Tensor rollout;
  // scalar, the contrastive social term (social_nce.h) of the same fed-back single forecast, summed over
  // the batch's agents and the term's H steps over the batch's agents times H (undefined unless it weighs).
  torch::Tensor nce;
  // With a BatchShare: step 5's inputs of each predicted step, this share's rows only
  // (possibly none): the rows Z [E_t, R] and memberships Pi [E_t, G] (social_term.h).
  std::vector<torch::Tensor> step_slices, step_modes;
};

// One rank's share of a batch split over ranks (model/distributed/): its MDN term is
// its agent-steps' sum over the whole batch's count, and the social term, which
// needs every rank's edges of a step, is left to the caller (internal/train_step.h).
struct BatchShare {
  int64_t batch_agents = 0;  // agents of the whole batch
  // Called once, as soon as every step's rows are in step_slices and step_modes: in teacher
  // forcing before the recurrence, so that a collective started here travels while the LSTM runs.
  std::function<void(const TeacherOutput&)> rows_ready;
};

// How the modes are picked outside training.
enum class ModePick { kArgmax, kSample };

class ModeNetworkImpl : public torch::nn::Module {
 public:
  explicit ModeNetworkImpl(const ModelOptions& o);

  // Edge embedding, mode distribution, mode choice and pattern aggregation.
  // row_of_edge maps each edge to its output row of eta (agent, or agent*steps + step).
  // In training, `gumbel` [E, G] is step 4's noise (drawn from gen when undefined).
  SocialOutput Social(const torch::Tensor& features, const torch::Tensor& row_of_edge, int64_t rows, bool training,
                      ModePick pick, at::Generator& gen, const torch::Tensor& gumbel = {});

  // Inference only: eta of Social with argmax (or drawn) modes, computed in blocks of
  // edges that stay in cache and gathering only the chosen mode's slice. Equals
  // Social(...).eta; v4 and v5 fall back to Social.
  torch::Tensor Eta(const torch::Tensor& features, const torch::Tensor& row_of_edge, int64_t rows, ModePick pick,
                    at::Generator& gen);

  // Training pass over whole windows with the losses. Teacher-forced, or with
  // free_run the prediction steps feed back the model's own most likely offsets
  // (scheduled sampling against the K = 1 drift; docs/MODEL.md, "Scheduled sampling").
  // Step 4's noise comes from b.window_noise_seed's streams when b has them, else from gen.
  // With rollout, also the rollout term (TeacherOutput::rollout; docs/MODEL.md, "A rollout term"); with
  // the options' social_nce, the contrastive term of the same forecast (TeacherOutput::nce).
  TeacherOutput ForwardTeacher(const Batch& b, at::Generator& gen, bool free_run = false,
                               const BatchShare* share = nullptr, bool rollout = false);

  // Encodes the observed steps; returns the LSTM state after the last one.
  std::pair<torch::Tensor, torch::Tensor> Encode(const Batch& b, ModePick pick, at::Generator& gen);

  // Rolls the decoder forward jointly for all agents of b from state (h, c):
  // sampled = draw an offset from the mixture each step, else a point of it fed back (the
  // most probable component's mean, or with mixture_mean the mixture's mean). With
  // log_density, a sampled rollout also gives each agent's log density of its drawn offsets
  // under the mixtures as learned (sum over steps) [N]. Returns predicted positions [N, pred, 2].
  torch::Tensor Rollout(const Batch& b, torch::Tensor h, torch::Tensor c, bool sampled, ModePick pick,
                        at::Generator& gen, bool mixture_mean = false, torch::Tensor* log_density = nullptr);

  // Inference only: Eta with some edges' modes set from outside (docs/MODEL.md, "What a mode does"):
  // forced [E] int64, a network mode, kKeepMode for the argmax, kDropEdge to leave the edge out. v1, v3.
  static constexpr int64_t kKeepMode = -1, kDropEdge = -2;
  torch::Tensor EtaWithModes(const torch::Tensor& features, const torch::Tensor& row_of_edge, int64_t rows,
                             const torch::Tensor& forced);

  // Inference only: step 7 for rows whose eta is given (undefined: no edges); returns the head output.
  torch::Tensor CellStep(const torch::Tensor& offset, const torch::Tensor& eta, torch::Tensor& h, torch::Tensor& c);

  const ModelOptions& options() const { return o_; }
  void set_sample_sigma_scale(double scale) { o_.sample_sigma_scale = scale; }

  // E_hat of each edge, [E, G, R]: every mode's R-slice (paper step 2).
  torch::Tensor Slices(const torch::Tensor& features);

  // Each edge's mode outside training [E]: the argmax of its scores (paper step 4), from its slices
  // [E, G, R] (or their [E * G, R] view).
  torch::Tensor ArgmaxModes(const torch::Tensor& slices);

  // The mean of an edge's G slices of E_hat [E, R]: the social term's shared Z ("shared"), the same
  // whatever the edge's mode.
  torch::Tensor SharedFeature(const torch::Tensor& features);

  // The reference partition's label of each edge [E] (ModelOptions::reference): its features, or
  // in the agent frame the positions and offsets [N, 2] of the step the edges are of.
  torch::Tensor ReferenceLabels(const Edges& edges, const torch::Tensor& pos, const torch::Tensor& offset,
                                const torch::Tensor& features) const;

 private:
  // One LSTM step of all agents from (pos, offset) [N, 2], edges from b's pairs; returns the head output.
  torch::Tensor Step(const torch::Tensor& pos, const torch::Tensor& offset, const Batch& b, torch::Tensor& h,
                     torch::Tensor& c, ModePick pick, at::Generator& gen);

  // Step 8's loss of predicted offsets against targets, per agent (and step).
  torch::Tensor MdnLoss(const Mixture& mixture, const torch::Tensor& target) const;

  ModelOptions o_;
  torch::nn::Linear edge_embed_{nullptr}, mode_score_{nullptr}, pattern_embed_{nullptr};
  torch::nn::Linear attn_score_{nullptr}, attn_value_{nullptr};
  torch::nn::Linear offset_embed_{nullptr}, head_{nullptr};
  torch::nn::LSTMCell lstm_{nullptr};
};
TORCH_MODULE(ModeNetwork);

// A generator every random draw of a run comes from.
at::Generator MakeGenerator(uint64_t seed);

}  // namespace modescope::internal
