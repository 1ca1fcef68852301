#pragma once
// Every hyperparameter of the interaction-mode model (docs/MODEL.md), with the
// paper's defaults and ours where it is silent ("Where we filled the paper's gaps").
// The same struct is stored in each checkpoint.
#include <cstdint>
#include <string>
#include <vector>

#include "base/name_table.h"
#include "model/data/neighborhood.h"
#include "model/data/window.h"

namespace modescope {

// The frame of the reference partition's edge descriptors (model/edge_descriptor.h): the world
// frame's [dp, dv], the network's own edge features; or the agent's own frame, invariant to the
// scene's orientation and to mirroring: distance, bearing, relative heading, closing speed.
enum class ReferenceFrame { kWorld, kAgent };
inline constexpr std::array<const char*, 2> kReferenceFrameNames = {"world", "agent"};
inline const char* Name(ReferenceFrame f) { return kReferenceFrameNames[static_cast<int>(f)]; }
// Parses "world" or "agent"; throws UserError naming `option`.
inline ReferenceFrame ParseReferenceFrame(const std::string& name, const std::string& option) {
  return ParseName<ReferenceFrame>(kReferenceFrameNames, name, option);
}

// The model's variants (docs/MODEL.md, "Ablations"): v1, the full model; v3, no social loss; v4,
// attention pooling, no modes; v5, MSE on offsets with soft modes; lstm, no social term at all.
enum class Variant { kV1, kV3, kV4, kV5, kLstm };
inline constexpr std::array<const char*, 5> kVariantNames = {"v1", "v3", "v4", "v5", "lstm"};
inline const char* Name(Variant v) { return kVariantNames[static_cast<int>(v)]; }

// The social term's Z (docs/MODEL.md, "Social-term options"): each edge's chosen mode's R-slice, or
// the mean of its G slices, the same whatever its mode, so that a mode's coding rate depends on
// which edges it holds.
enum class SocialFeature { kSlice, kShared };
inline constexpr std::array<const char*, 2> kSocialFeatureNames = {"slice", "shared"};
inline const char* Name(SocialFeature f) { return kSocialFeatureNames[static_cast<int>(f)]; }

// The social term's Pi: the straight-through Gumbel draw that also feeds eta, p(G | E), or the
// argmax with the straight-through gradient of p.
enum class SocialMembership { kSampled, kSoft, kHard };
inline constexpr std::array<const char*, 3> kSocialMembershipNames = {"sampled", "soft", "hard"};
inline const char* Name(SocialMembership m) { return kSocialMembershipNames[static_cast<int>(m)]; }

// What the mixture is over (docs/MODEL.md, "Offsets as corrections of constant velocity"): the
// next offset itself (the paper's), or its deviation from the agent's last observed offset.
enum class OffsetBase { kZero, kCv };
inline constexpr std::array<const char*, 2> kOffsetBaseNames = {"zero", "cv"};
inline const char* Name(OffsetBase b) { return kOffsetBaseNames[static_cast<int>(b)]; }

// A plain clustering of the edges (docs/MODES.md, "The reference partition"): k-means
// centroids on the standardised edge descriptors of `frame`. Fitted in analysis/;
// stored here so that training can anchor the memberships to it and a checkpoint says which.
struct ReferencePartition {
  ReferenceFrame frame = ReferenceFrame::kWorld;
  std::vector<double> mean, scale;  // 4 each
  std::vector<double> centroids;    // [k][4], standardised
  uint64_t seed = 0;                // the k-means seed it was fitted with
  double compactness = 0;           // k-means' mean squared distance to the nearest centroid (standardised)
  int Modes() const { return static_cast<int>(centroids.size() / 4); }
  bool Empty() const { return centroids.empty(); }
  // The nearest centroid of a descriptor (dx, dy, du, dv).
  int Label(const double* descriptor) const;
};

struct ModelOptions {
  Variant variant = Variant::kV1;
  int modes = 3;                 // G
  int mode_dim = 128;            // R
  int hidden = 128;              // LSTM hidden size
  int embed = 128;               // offset embedding size (= R so f + eta adds)
  int components = 5;            // B, mixture components
  double tau = 0.5;              // Gumbel-softmax temperature
  double eps2 = 0.5;             // coding-rate distortion epsilon^2
  double lambda = 1.0;           // weight inside L_social
  double beta = 0.1;             // weight of L_social in L_all
  // The social term's inputs (docs/MODEL.md, "Social-term options"); the defaults are the paper's.
  SocialFeature social_feature = SocialFeature::kSlice;
  SocialMembership social_membership = SocialMembership::kSampled;
  bool social_detach = false;    // stop L_social's gradient at Z: only the memberships learn from it
  double balance = 0.0;          // weight of KL(mean membership of a step || uniform), against collapse
  // Weight of the anchor term: the cross-entropy of p(G | E) against the reference partition's
  // label of each edge of the social term's steps (0: none). Needs `reference`.
  double anchor = 0.0;
  ReferencePartition reference;
  // The null mode (docs/MODEL.md, "The null mode"): network mode 0 adds exactly nothing to the agent's
  // social state, as NRI's "no interaction" edge type; its R-slice of E_hat is zero by construction.
  bool null_mode = false;
  // A prior on the modes after NRI's sparsity prior (docs/MODEL.md, "The null mode"): the probability of
  // the null mode, the others sharing the rest; training adds KL(p(G | E_ij) || prior) of every edge (0: none).
  double null_prior = 0.0;
  double null_prior_weight = 1.0;  // its weight in L_all (1: NRI's evidence bound, where the KL comes once per edge)
  // The contrastive social term after Social-NCE (docs/MODEL.md, "A contrastive social term"): its weight
  // in L_all (0: none) and, with the paper's defaults, its temperature (m), horizon (predicted steps), the
  // radius (m) of the negatives around each neighbour's future position and the noise (m) on every sample.
  double social_nce = 0.0;
  double nce_temperature = 0.1;
  int nce_horizon = 4;
  double nce_radius = 0.2;
  double nce_noise = 0.1;
  double log_sigma_min = -2.5;   // floor of log sigma, 0.08 m (SPEC pitfall: sigma keeps shrinking)
  // What the mixture is over: with kCv a model whose mixture means are zero forecasts constant velocity.
  OffsetBase offset_base = OffsetBase::kZero;
  // The frame of the network's edge features E_ij (docs/MODEL.md, "Edges in the agent's frame"):
  // world, the paper's [p_i - p_j, v_i - v_j]; agent, the same two vectors in agent i's frame (its
  // heading along x; a standing agent's x points at its neighbour), so that a mode can depend on
  // where the neighbour is and how it moves relative to where i is going.
  ReferenceFrame edge_frame = ReferenceFrame::kWorld;
  // Inference only: each drawn offset's sigma is multiplied by this (1: the mixture as
  // learned). Best-of-K rewards a spread matched to the error; choose it on val.
  double sample_sigma_scale = 1.0;
  // Inference only: the order in which modes are reported. Reported mode k is the
  // network's mode mode_order[k]; empty means the network's own order. A pure
  // relabelling (docs/MODEL.md, "Mode order"): futures and losses do not change.
  std::vector<int> mode_order;
  Neighborhood neighborhood;  // the model's own rule: radius or all
  WindowOptions window;

  bool UsesModes() const { return variant == Variant::kV1 || variant == Variant::kV3 || variant == Variant::kV5; }
  // Discrete modes, one per edge (not v5's soft ones): what `effects` holds an edge in.
  bool DiscreteModes() const { return variant == Variant::kV1 || variant == Variant::kV3; }
  bool UsesSocialLoss() const { return variant == Variant::kV1 && beta > 0; }
  bool PaperSocialTerm() const {
    return social_feature == SocialFeature::kSlice && social_membership == SocialMembership::kSampled && !social_detach && balance == 0 &&
           anchor == 0 && reference.Empty();
  }
  bool UsesEdges() const { return variant != Variant::kLstm; }
  bool AttentionPooling() const { return variant == Variant::kV4; }
  bool UsesSocialNce() const { return social_nce > 0; }
  // The network mode that adds nothing (-1: none).
  int NullNetworkMode() const { return null_mode ? 0 : -1; }
  bool SoftModes() const { return variant == Variant::kV5; }
  bool MseLoss() const { return variant == Variant::kV5; }
  bool OffsetsFromCv() const { return offset_base == OffsetBase::kCv; }
  // The network's mode reported as mode k (0-based).
  int NetworkMode(int k) const { return mode_order.empty() ? k : mode_order[k]; }
  void Check() const;
  std::string ToJson() const;
  static ModelOptions FromJson(const std::string& json, const std::string& source);
};

}  // namespace modescope
