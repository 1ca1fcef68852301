#include "model/compute_threads.h"

#include <torch/torch.h>

namespace modescope {

void SetComputeThreads(int threads) {
  torch::set_num_threads(threads);
  torch::set_num_interop_threads(threads);
}

}  // namespace modescope
