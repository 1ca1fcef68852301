#pragma once
// The trained interaction-mode model behind a small API that speaks std and
// Eigen types: load a checkpoint, ask for per-edge mode distributions, sample
// futures. LibTorch stays behind the pointer.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model/data/futures.h"
#include "model/data/window.h"
#include "model/model_options.h"

namespace modescope {

// What a checkpoint says about how it was made.
struct CheckpointInfo {
  int format_version = 0;
  std::string train_set;       // e.g. "zara1"
  std::string train_checksum;  // SHA-256 of the training files, in order, hex (16-digit FNV-1a before)
  int epoch = 0;
  double val_ade = 0;          // the model-selection metric at that epoch
  std::string command;         // the command line that trained it
  int world_size = 1;          // the ranks that trained it (train --nproc / --world-size)
  bool verified = false;       // loaded and its payload digest matched (false: saved without one)
  std::string provenance;      // what made it, one JSON object (model/provenance.h); empty: not recorded
  std::string payload_digest;  // the SHA-256 of what it means, as stored (empty: saved without one)
};

// One agent-neighbour edge at one step and its mode distribution.
struct EdgeMode {
  int agent = 0;     // index into the positions given
  int neighbor = 0;
  std::vector<float> probs;  // G probabilities, summing to 1
  int mode = 0;              // argmax, 0-based
};

// A neighbourhood the model cannot compute itself (Voronoi, in analysis/): the
// ordered edges (agent, neighbour) among one window's agents at one step, from
// their positions in metres. Replaces the model's own rule in Sample.
using EdgeRule = std::function<std::vector<std::pair<int, int>>(const std::vector<Eigen::Vector2d>& pos_m)>;

class Predictor {
 public:
  // A freshly initialised network (weights drawn from `seed`).
  Predictor(const ModelOptions& options, uint64_t seed);
  // Loads a checkpoint; throws UserError for a missing, truncated, foreign,
  // wrong-version or damaged file (its SHA-256 payload digest does not match).
  // A checkpoint saved before digests existed loads with a warning on stderr.
  static Predictor Load(const std::string& path);
  ~Predictor();
  Predictor(Predictor&&) noexcept;
  Predictor& operator=(Predictor&&) noexcept;

  const ModelOptions& Options() const;
  const CheckpointInfo& Info() const;
  void SetInfo(const CheckpointInfo& info);
  // Inference only (ModelOptions::sample_sigma_scale); throws UserError unless positive.
  void SetSampleSigmaScale(double scale);
  // Inference only (ModelOptions::mode_order): reported mode k becomes the
  // network's mode order[k]; throws UserError unless a permutation of the modes.
  void SetModeOrder(const std::vector<int>& order);

  // Writes the checkpoint atomically (one file: weights, options, info, format
  // version, and the SHA-256 digest of them all).
  void Save(const std::string& path) const;

  // The SHA-256 of the network's parameters (their bytes, in the network's order), hex: equal for
  // two checkpoints with the same weights whatever else they record.
  std::string WeightsDigest() const;

  // Mode distribution of every edge of the neighbourhood rule among the given
  // agents at one step: positions and offsets (displacement since the
  // previous step) in metres. Deterministic. Modes are reported in the
  // checkpoint's mode order (ModelOptions::mode_order).
  // `rule` overrides the model's own neighbourhood rule when given.
  std::vector<EdgeMode> EdgeModes(const std::vector<Eigen::Vector2d>& pos_m,
                                  const std::vector<Eigen::Vector2d>& offset_m,
                                  const Neighborhood* rule = nullptr) const;

  // The same for an explicit edge set (ordered pairs of indices), e.g. Voronoi
  // neighbours computed elsewhere; no neighbourhood rule is applied.
  std::vector<EdgeMode> EdgeModesOnPairs(const std::vector<Eigen::Vector2d>& pos_m,
                                         const std::vector<Eigen::Vector2d>& offset_m,
                                         const std::vector<std::pair<int, int>>& pairs) const;

  // Every mode's R-slice of E_hat (paper step 2) for each edge (agent, neighbour) of `pairs`:
  // [E, G * R], reported mode k's slice in columns [k R, (k + 1) R) (ModelOptions::mode_order).
  // Empty for a model without modes (v4, lstm).
  Eigen::MatrixXf ModeSlices(const std::vector<Eigen::Vector2d>& pos_m, const std::vector<Eigen::Vector2d>& offset_m,
                             const std::vector<std::pair<int, int>>& pairs) const;

  // K joint futures of each window (observation part used), plus the single
  // forecast made as `single` says; the same seed gives the same samples. With
  // `edge_rule`, every observed and predicted step takes its edges from it.
  std::vector<Futures> Sample(const std::vector<const Window*>& windows, int k, uint64_t seed,
                              const EdgeRule& edge_rule = {}, SingleForecast single = kDefaultSingleForecast) const;

 private:
  struct Impl;  // model/internal/predictor_impl.h: the network behind it, for model/ and its tests only
  friend Impl& ImplOf(const Predictor& p);
  explicit Predictor(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace modescope
