#include "model/data/collisions.h"

#include <string>

#include "base/user_error.h"

namespace modescope {

void CollisionOptions::Check() const {
  CheckUser(person_radius_m >= 0, "--collision-radius: expected a non-negative radius in metres");
  CheckUser(inter_parts >= 1, "collisions: inter_parts must be at least 1");
}

bool PathsCollide(const float* a, const float* b, int steps, const CollisionOptions& o) {
  const double limit2 = 4 * o.person_radius_m * o.person_radius_m;
  auto near = [&](double dx, double dy) { return dx * dx + dy * dy <= limit2; };
  if (steps == 1) return near(double(a[0]) - b[0], double(a[1]) - b[1]);
  // The points a fraction s of the way from step t to t + 1 (numpy's linspace of the two ends).
  auto close = [&](int t, double s) {
    const double ax = a[2 * t] + s * (double(a[2 * t + 2]) - a[2 * t]);
    const double ay = a[2 * t + 1] + s * (double(a[2 * t + 3]) - a[2 * t + 1]);
    const double bx = b[2 * t] + s * (double(b[2 * t + 2]) - b[2 * t]);
    const double by = b[2 * t + 1] + s * (double(b[2 * t + 3]) - b[2 * t + 1]);
    return near(ax - bx, ay - by);
  };
  for (int t = 0; t + 1 < steps; ++t)
    for (int p = 0; p <= o.inter_parts; ++p)
      if (close(t, static_cast<double>(p) / o.inter_parts)) return true;
  return false;
}

CollisionCounts& CollisionCounts::operator+=(const CollisionCounts& o) {
  agents += o.agents;
  col1 += o.col1;
  col2 += o.col2;
  col1_k += o.col1_k;
  col2_k += o.col2_k;
  truth += o.truth;
  return *this;
}

CollisionRates RatesOf(const CollisionCounts& c) {
  CollisionRates r;
  r.agents = c.agents;
  if (c.agents == 0) return r;
  const double n = static_cast<double>(c.agents);
  r.col1 = c.col1 / n;
  r.col2 = c.col2 / n;
  r.col1_k = c.col1_k / n;
  r.col2_k = c.col2_k / n;
  r.truth = c.truth / n;
  return r;
}

CollisionCounts CountCollisions(const Window& w, const Futures& f, int obs_steps, const CollisionOptions& o) {
  o.Check();
  const int n = w.NumAgents(), steps = f.pred_steps;
  CheckUser(f.agents == n && obs_steps + steps <= w.num_steps, "collisions: futures do not match the window");
  // The true futures [agent][step][xy].
  std::vector<float> truth(static_cast<size_t>(n) * steps * 2);
  for (int a = 0; a < n; ++a)
    for (int t = 0; t < steps; ++t)
      for (int xy = 0; xy < 2; ++xy) truth[(static_cast<size_t>(a) * steps + t) * 2 + xy] = w.Pos(a, obs_steps + t, xy);
  auto path = [&](const float* all, int a) { return all + static_cast<size_t>(a) * steps * 2; };
  // For each agent of `mine`, whether it collides with any other agent of `theirs`.
  auto any = [&](const float* mine, const float* theirs, int a) {
    for (int b = 0; b < n; ++b)
      if (b != a && PathsCollide(path(mine, a), path(theirs, b), steps, o)) return true;
    return false;
  };
  CollisionCounts c;
  c.agents = n;
  const size_t per_sample = static_cast<size_t>(n) * steps * 2;
  for (int a = 0; a < n; ++a) {
    c.col1 += any(f.most_likely_m.data(), f.most_likely_m.data(), a);
    c.col2 += any(f.most_likely_m.data(), truth.data(), a);
    c.truth += any(truth.data(), truth.data(), a);
    double k1 = 0, k2 = 0;
    for (int s = 0; s < f.k; ++s) {
      const float* sample = f.pos_m.data() + s * per_sample;
      k1 += any(sample, sample, a);
      k2 += any(sample, truth.data(), a);
    }
    if (f.k > 0) {
      c.col1_k += k1 / f.k;
      c.col2_k += k2 / f.k;
    }
  }
  return c;
}

CollisionRates ScoreCollisions(const std::vector<const Window*>& windows, const std::vector<Futures>& futures,
                               int obs_steps, const CollisionOptions& o) {
  CheckUser(windows.size() == futures.size(), "collisions: one set of futures per window expected");
  CollisionCounts c;
  for (size_t i = 0; i < windows.size(); ++i) c += CountCollisions(*windows[i], futures[i], obs_steps, o);
  return RatesOf(c);
}

}  // namespace modescope
