#pragma once
// Collision rates of forecasts, as the TrajNet++ evaluator counts them (trajnetplusplustools,
// metrics.collision with person_radius 0.1 and inter_parts 2, the version since 2021): two
// pedestrians collide when, on the predicted steps, any of the points splitting each step's
// segment in two halves (its start, middle and end, the same fraction of the step for both)
// are at most two person radii apart. Col-I compares an agent's forecast with the other
// agents' forecasts of the same sample, Col-II with their true futures (docs/RESULTS.md,
// "Collisions"). No LibTorch.
#include <vector>

#include "model/data/futures.h"
#include "model/data/window.h"

namespace modescope {

struct CollisionOptions {
  double person_radius_m = 0.1;  // TrajNet++'s; centres at most 2 r apart collide
  int inter_parts = 2;           // each step's segment cut in this many parts
  void Check() const;            // throws UserError naming --collision-radius
};

// Whether two paths [step][xy] of the same steps come within 2 r at any of the interpolated points.
bool PathsCollide(const float* a, const float* b, int steps, const CollisionOptions& o = {});

// Sums over agent-windows; CollisionRates divides them by the agents.
struct CollisionCounts {
  long agents = 0;
  double col1 = 0, col2 = 0;      // the single forecast: agents in a collision
  double col1_k = 0, col2_k = 0;  // per agent the share of its K samples in a collision, summed
  double truth = 0;               // the true futures against each other: the floor of Col-II
  CollisionCounts& operator+=(const CollisionCounts& o);
};
struct CollisionRates {
  long agents = 0;
  double col1 = 0, col2 = 0, col1_k = 0, col2_k = 0, truth = 0;  // shares, 0-1
};
CollisionRates RatesOf(const CollisionCounts& c);

// The counts of one window's futures (its steps obs_steps.. are the truth).
CollisionCounts CountCollisions(const Window& w, const Futures& f, int obs_steps, const CollisionOptions& o = {});
// The rates over every window.
CollisionRates ScoreCollisions(const std::vector<const Window*>& windows, const std::vector<Futures>& futures,
                               int obs_steps, const CollisionOptions& o = {});

}  // namespace modescope
