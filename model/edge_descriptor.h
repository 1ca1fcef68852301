#pragma once
// What the reference partition clusters (docs/MODES.md, "The reference partition"): one
// descriptor per edge (agent i -> neighbour j), from the two positions (m) and offsets (m per
// step) at a step. The one definition for training's anchor (model/) and analysis/.
#include <Eigen/Core>
#include <array>

#include "model/model_options.h"

namespace modescope {

using EdgeDescriptor = std::array<double, 4>;

// Below this offset (m per step) an agent stands and has no heading: 0.1 m/s at 0.4 s steps.
constexpr double kStandingStepM = 0.04;

// World frame: [p_i - p_j, v_i - v_j], the network's own edge features.
// Agent frame: [distance (m); the neighbour's bearing from i's heading, folded to [0, pi] so that
// left and right are one; the angle between the two headings, in [0, pi]; the closing speed,
// -d|p_j - p_i|/dt (m per step)]. Invariant to the scene's rotation and to mirroring. An angle
// that needs a standing agent's heading is pi / 2, halfway.
EdgeDescriptor DescribeEdge(ReferenceFrame frame, const Eigen::Vector2d& pos_i, const Eigen::Vector2d& offset_i,
                            const Eigen::Vector2d& pos_j, const Eigen::Vector2d& offset_j);

}  // namespace modescope
