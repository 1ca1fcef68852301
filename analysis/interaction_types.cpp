#include "analysis/interaction_types.h"

#include <algorithm>
#include <cmath>

#include "model/data/baselines.h"

namespace modescope {
namespace {

// Angle of b measured from a, in degrees within [0, 360).
double AngleFrom(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  double d = (std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x())) * 180.0 / M_PI;
  d = std::fmod(d, 360.0);
  return d < 0 ? d + 360.0 : d;
}

// TrajNet++'s window test: centre - range < angle <= centre + range, angles past 180 read as negative around 0.
bool Within(double angle, double centre, double range) {
  if (centre - range < 0 && angle > 180) angle -= 360;
  return centre - range < angle && angle <= centre + range;
}

}  // namespace

InteractionClassifier::InteractionClassifier(const Scene& scene, const InteractionOptions& o) : scene_(scene), o_(o) {}

std::vector<bool> InteractionClassifier::Path(int ped, int first, int count, std::vector<Eigen::Vector2d>* pos) const {
  std::vector<bool> present(count, false);
  pos->assign(count, Eigen::Vector2d::Zero());
  const auto it = std::lower_bound(scene_.tracks.begin(), scene_.tracks.end(), ped,
                                   [](const Track& t, int id) { return t.ped_id < id; });
  if (it == scene_.tracks.end() || it->ped_id != ped) return present;
  auto s = std::lower_bound(it->steps.begin(), it->steps.end(), first);
  for (; s != it->steps.end() && *s < first + count; ++s) {
    const int k = *s - first;
    present[k] = true;
    (*pos)[k] = it->pos_m[s - it->steps.begin()];
  }
  return present;
}

int InteractionClassifier::PrimaryType(int ped, int first) {
  const auto key = std::make_pair(ped, first);
  if (auto it = primary_.find(key); it != primary_.end()) return it->second;
  const int n = o_.obs_steps + o_.pred_steps;
  std::vector<Eigen::Vector2d> p;
  const std::vector<bool> present = Path(ped, first, n, &p);
  int type = -2;
  if (!std::all_of(present.begin(), present.end(), [](bool b) { return b; })) {
    type = -1;
  } else if ((p[n - 1] - p[0]).norm() < o_.static_m) {
    type = static_cast<int>(InteractionType::kStatic);
  } else {
    Window w;
    w.num_steps = n;
    w.ped_ids = {ped};
    for (const auto& q : p) w.pos_m.insert(w.pos_m.end(), {static_cast<float>(q.x()), static_cast<float>(q.y())});
    w.offset_m.assign(w.pos_m.size(), 0.0f);
    const Futures f = PredictKalman(w, o_.obs_steps, o_.pred_steps);
    const Eigen::Vector2d last(f.MostLikely(0, o_.pred_steps - 1, 0), f.MostLikely(0, o_.pred_steps - 1, 1));
    if ((last - p[n - 1]).norm() <= o_.linear_fde_m) type = static_cast<int>(InteractionType::kLinear);
  }
  primary_[key] = type;
  return type;
}

int InteractionClassifier::TypeAt(int step, int agent, int neighbor) {
  const int first = step - o_.obs_steps + 1, n = o_.obs_steps + o_.pred_steps;
  if (first < 0 || first + n > scene_.num_steps) return -1;
  const int primary = PrimaryType(agent, first);
  if (primary != -2) return primary;
  std::vector<Eigen::Vector2d> p, q;
  Path(agent, first, n, &p);
  const std::vector<bool> there = Path(neighbor, first, n, &q);
  int leader = 0, avoid = 0;
  bool beside = false;
  for (int i = o_.obs_steps; i < n; ++i) {
    if (!there[i]) continue;
    const Eigen::Vector2d rel = q[i] - p[i], heading = p[i] - p[i - o_.stride];
    if (rel.norm() >= o_.near_m) continue;
    const double bearing = AngleFrom(heading, rel);
    if (Within(bearing, 90, o_.side_deg) || Within(bearing, 270, o_.side_deg)) beside = true;
    if (!there[i - o_.stride] || !Within(bearing, 0, o_.front_deg)) continue;
    const double course = AngleFrom(heading, q[i] - q[i - o_.stride]);
    leader += Within(course, 0, o_.heading_deg);
    avoid += Within(course, 180, o_.heading_deg);
  }
  if (leader >= o_.leader_steps) return static_cast<int>(InteractionType::kLeaderFollower);
  if (avoid >= o_.avoidance_steps) return static_cast<int>(InteractionType::kCollisionAvoidance);
  // Group: close together over the whole window at a steady distance, side by side at some point.
  double sum = 0, sum2 = 0;
  int count = 0;
  for (int i = 0; i < n; ++i) {
    if (!there[i]) continue;
    const double d = (q[i] - p[i]).norm();
    sum += d;
    sum2 += d * d;
    ++count;
  }
  if (count > 0 && beside) {
    const double mean = sum / count, sd = std::sqrt(std::max(0.0, sum2 / count - mean * mean));
    if (mean < o_.group_mean_m && sd < o_.group_std_m) return static_cast<int>(InteractionType::kGroup);
  }
  return static_cast<int>(InteractionType::kOther);
}

}  // namespace modescope
