#pragma once
// How many threads LibTorch computes with, set once by each command before its work.

namespace modescope {

// LibTorch intra-op and inter-op threads; one is fastest on this 2-core machine (two oversubscribe).
void SetComputeThreads(int threads);

}  // namespace modescope
