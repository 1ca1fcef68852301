#pragma once
// A second labelling of the edges, independent of any model: the interaction
// categories of TrajNet++ (Kothari, Kreiss and Alahi, "Human Trajectory
// Forecasting in Crowds: A Deep Learning Perspective", 2021), computed from the
// trajectories with their published thresholds. TrajNet++ types a scene by its
// primary pedestrian; here the primary is the edge's agent, the scene is the
// window whose observation ends at the edge's step (8 observed + 12 predicted
// steps), and the interaction is judged against the edge's neighbour only.
#include <map>
#include <array>
#include <vector>

#include "model/data/scene.h"

namespace modescope {

enum class InteractionType { kStatic, kLinear, kLeaderFollower, kCollisionAvoidance, kGroup, kOther };
constexpr int kInteractionTypes = 6;
// The enum's one name table, in enumerator order (TrajNet++'s types I-IV and their sub-types).
inline constexpr std::array<const char*, kInteractionTypes> kInteractionTypeNames = {
    "static", "linear", "leader-follower", "collision-avoidance", "group", "other"};
inline const char* Name(InteractionType t) { return kInteractionTypeNames[static_cast<int>(t)]; }

struct InteractionOptions {
  int obs_steps = 8, pred_steps = 12;
  double static_m = 1.0;        // Type I: the primary moves less than this over the window
  double linear_fde_m = 0.5;    // Type II: a Kalman filter's final error is at most this
  double near_m = 5.0;          // an interaction needs the neighbour closer than this
  double front_deg = 15.0;      // "in front": bearing within this of the primary's heading
  double heading_deg = 15.0;    // same (leader-follower) or opposite (collision avoidance) heading within this
  int leader_steps = 5;         // Type III a: leader-follower at this many predicted steps or more
  int avoidance_steps = 1;      // Type III b: collision avoidance at this many or more
  double group_mean_m = 0.8;    // Type III c: mean distance below this,
  double group_std_m = 0.2;     // its standard deviation below this,
  double side_deg = 45.0;       // and the neighbour beside (90 or 270 degrees, within this) at some predicted step
  int stride = 3;               // headings from the displacement over this many steps
};

class InteractionClassifier {
 public:
  explicit InteractionClassifier(const Scene& scene, const InteractionOptions& o = {});
  // The category of the edge agent -> neighbour (pedestrian ids) in the window
  // whose observation ends at `step`; -1 when the agent is not present at
  // every step of that window (no TrajNet++ scene exists there).
  int TypeAt(int step, int agent, int neighbor);

 private:
  // Positions of `ped` at steps [first, first + count); false where absent.
  std::vector<bool> Path(int ped, int first, int count, std::vector<Eigen::Vector2d>* pos) const;
  int PrimaryType(int ped, int first);  // -1 absent, static, linear or -2 (neither)
  const Scene& scene_;
  InteractionOptions o_;
  std::map<std::pair<int, int>, int> primary_;  // (ped, first step) -> PrimaryType
};

}  // namespace modescope
