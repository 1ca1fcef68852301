#pragma once
// The reference partition (docs/MODES.md): a plain clustering of the same edges the model
// labels, k-means on the standardised edge descriptors [dp, dv], so that every study of
// the learned modes has a baseline to compare with (agree, stats, gallery), and training
// can anchor its memberships to it (--anchor).
#include <array>
#include <cstdint>
#include <vector>

#include "analysis/frame_modes.h"
#include "analysis/neighborhood.h"
#include "model/model_options.h"
#include "model/scene.h"

namespace modescope {

using EdgeDescriptor = std::array<double, 4>;  // agent minus neighbour: dx, dy (m), du, dv (m per step)

// Every edge of every step of the scenes under `rule`.
std::vector<EdgeDescriptor> EdgeDescriptors(const std::vector<Scene>& scenes, const Neighborhood& rule);

// k-means with k-means++ starts (OpenCV, `attempts` restarts, the best kept) on the descriptors,
// each column standardised by its mean and standard deviation; the draws from `seed`. Of a
// solution and its mirror image, which fit the reverse-symmetric edges equally well, a fixed
// one is kept (reference_partition.cpp). Throws UserError with fewer descriptors than k.
ReferencePartition FitReferencePartition(const std::vector<EdgeDescriptor>& descriptors, int k, uint64_t seed,
                                         int attempts = 10);

// The reference's label of the edge (agent, neighbor), indices into f's pedestrians.
int ReferenceLabel(const ReferencePartition& reference, const FrameModes& f, int agent, int neighbor);

// The reference's modes of one step's edges under `rule`, as FrameModes (one-hot probabilities).
FrameModes ReferenceModesAtStep(const ReferencePartition& reference, const Scene& scene, int step,
                                const Neighborhood& rule);

}  // namespace modescope
