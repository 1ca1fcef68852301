#pragma once
// Joining a data-parallel run: the ranks of one training, their store and their
// collectives, on LibTorch's c10d with the Gloo backend (docs/DISTRIBUTED.md).
// Internal to model/ (LibTorch in its interface); the options are in rank_options.h.
#include <torch/torch.h>

#include <functional>
#include <memory>
#include <string>

#include "model/distributed/rank_options.h"

namespace modescope {

class Ranks {
 public:
  // Meets the other ranks; UserError (one line) when they cannot be reached or the port is taken.
  explicit Ranks(const RankOptions& o);
  ~Ranks();
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Every rank's t becomes the sum over ranks (float or double, contiguous).
  void SumInPlace(torch::Tensor& t);
  // The same, started now and finished by the returned call, so that this rank computes while
  // the sum travels; t must stay alive and untouched until then. The call is timed, not the start.
  std::function<void()> StartSum(torch::Tensor& t);
  // Every rank's t (the same shape everywhere), rank 0's first.
  std::vector<torch::Tensor> Gather(const torch::Tensor& t);
  // Every rank names what must be the same everywhere (options, data, resume point) as
  // "key=value" lines; a rank that differs stops every rank with a line naming the key.
  void CheckSameEverywhere(const std::string& fingerprint);
  // The waiting and collective time so far (RankOptions::timed splits the two; else all is comm_s).
  const RankTiming& timing() const { return timing_; }
  void ResetTiming() { timing_ = RankTiming{}; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int rank_ = 0, size_ = 1;
  bool timed_ = false;
  RankTiming timing_;
  // Runs one collective, timing it (and, timed, the barrier before it).
  void Timed(const std::function<void()>& collective, double bytes);
};

}  // namespace modescope
