#pragma once
// Internal to model/: L_social of a batch whose edges are spread over the ranks of a
// data-parallel run (docs/DISTRIBUTED.md). Each step goes the cheaper of two ways,
// chosen alike on every rank from the step's edge count over all ranks:
// - a step with 2d edges or more (one process's d x d form): by its summed Grams
//   (rate_reduction_over_ranks.h), so that no edge row leaves its rank;
// - a smaller step (one process's M x M form): its rows gathered on every rank, which
//   takes the step's coding rates as one process would (SocialTermOverSteps).
// Either way every rank has the batch's value and the gradient for its own rows.
#include <torch/torch.h>

#include <functional>
#include <vector>

#include "model/internal/mode_network.h"

namespace modescope {
class Ranks;
}

namespace modescope::internal {

class SocialOverRanks {
 public:
  SocialOverRanks(const ModelOptions& o, Ranks& ranks) : o_(o), ranks_(ranks) {}
  // As soon as this rank's rows of every step exist (BatchShare::rows_ready): the edge counts
  // of all ranks, then the Gram sums started, to travel while the rank goes on computing.
  void Start(const TeacherOutput& out);
  bool started() const { return started_; }
  // The batch's L_social, the mean over steps with two edges or more (the same value on every
  // rank), with its gradient to this rank's rows. Starts first if Start was not called.
  torch::Tensor Finish(const TeacherOutput& out);

 private:
  // This rank's rows of the steps `keep` marks (0 rows for the others), one step after the other.
  struct StepRows {
    torch::Tensor z, pi;
    std::vector<int64_t> rows;
  };
  StepRows RowsOf(const TeacherOutput& out, const std::vector<bool>& keep) const;
  torch::Tensor SmallSteps();  // sum over the small steps of their terms

  const ModelOptions& o_;
  Ranks& ranks_;
  bool started_ = false;
  std::vector<std::vector<int64_t>> n_;  // n_[q][t]: rank q's rows of step t
  std::vector<bool> large_, small_;
  int64_t included_ = 0;
  StepRows big_, little_;
  torch::Tensor sums_;
  std::function<void()> finish_sum_;
};

}  // namespace modescope::internal
