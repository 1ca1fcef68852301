#pragma once
// The reference partition (docs/MODES.md): a plain clustering of the same edges the model
// labels, k-means on the standardised edge descriptors (model/edge_descriptor.h: the world
// frame's [dp, dv] or the agent frame's), so that every study of
// the learned modes has a baseline to compare with (agree, stats, gallery), and training
// can anchor its memberships to it (--anchor).
#include <array>
#include <cstdint>
#include <vector>

#include "analysis/frame_modes.h"
#include "analysis/neighborhood.h"
#include "model/edge_descriptor.h"
#include "model/model_options.h"
#include "model/data/scene.h"

namespace modescope {

// Every edge of every step of the scenes under `rule`, described in `frame`.
std::vector<EdgeDescriptor> EdgeDescriptors(const std::vector<Scene>& scenes, const Neighborhood& rule,
                                            ReferenceFrame frame = ReferenceFrame::kWorld);

// k-means with k-means++ starts (OpenCV, `attempts` restarts, the best kept) on the descriptors
// (of `frame`), each column standardised by its mean and standard deviation; the draws from
// `seed`. One fixed numbering of a solution is kept (reference_partition.cpp): in the world
// frame, of a solution and its mirror image, which fit the reverse-symmetric edges equally
// well; in the agent frame, the clusters by their centroid's relative heading, then distance.
// Throws UserError with fewer descriptors than k.
ReferencePartition FitReferencePartition(const std::vector<EdgeDescriptor>& descriptors, int k, uint64_t seed,
                                         ReferenceFrame frame = ReferenceFrame::kWorld, int attempts = 10);

// The reference's label of the edge (agent, neighbor), indices into f's pedestrians.
int ReferenceLabel(const ReferencePartition& reference, const FrameModes& f, int agent, int neighbor);

// The reference's modes of one step's edges under `rule`, as FrameModes (one-hot probabilities).
FrameModes ReferenceModesAtStep(const ReferencePartition& reference, const Scene& scene, int step,
                                const Neighborhood& rule);

}  // namespace modescope
