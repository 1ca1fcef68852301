#include "analysis/edges_that_matter.h"

#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "analysis/interaction_types.h"
#include "analysis/relation.h"
#include "base/user_error.h"

namespace modescope {

void CheckMinEffect(double min_effect_m) {
  CheckUser(min_effect_m >= 0 && std::isfinite(min_effect_m), "--min-effect: expected a distance in metres >= 0");
}

void EdgeEffectCounts::Add(double effect_m) {
  if (std::isnan(effect_m)) ++unknown;
  else if (Matters(effect_m)) ++matter;
  else ++nothing;
}

namespace {

// "12 %" of n / total, "–" when the total is 0.
std::string Share(long n, long total) {
  if (total == 0) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f %%", 100.0 * n / total);
  return buf;
}

std::string Cm(double m, long n) {
  if (n == 0) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.0f cm", 100 * m);
  return buf;
}

// Per mode its share of each category: a row per mode, a column per category, "all / matter".
template <class Counts>
void ShareRows(std::ostringstream& o, const Counts& all, const Counts& matter, const std::vector<std::string>& names,
               int modes) {
  o << "| mode |";
  for (const std::string& n : names) o << " " << n << " |";
  o << "\n|---|";
  for (size_t c = 0; c < names.size(); ++c) o << "---|";
  o << "\n";
  auto total = [&](const Counts& counts, size_t c) {
    long t = 0;
    for (int m = 0; m < modes; ++m) t += counts[m][c];
    return t;
  };
  for (int m = 0; m < modes; ++m) {
    o << "| " << m + 1 << " |";
    for (size_t c = 0; c < names.size(); ++c)
      o << " " << Share(all[m][c], total(all, c)) << " / " << Share(matter[m][c], total(matter, c)) << " |";
    o << "\n";
  }
}

}  // namespace

std::string SideBySideMarkdown(const ModeStats& all, const ModeStats& matter, const EdgeEffectCounts& c) {
  std::ostringstream o;
  const int modes = all.modes;
  o << "## All edges and the edges that matter, side by side\n\n"
    << "An edge matters when its own effect on the agent's forecast (the modes table's effect_m: the final position "
       "with the edge as the model has it against the neighbour left out) is at least "
    << std::lround(c.min_effect_m * 100) << " cm. Of " << all.edges << " edges, " << c.matter << " matter ("
    << Share(c.matter, all.edges) << "), " << c.nothing << " do nothing, and " << c.unknown
    << " have no window of the model's length to measure it (counted apart, in neither). Each cell: all edges / "
       "the edges that matter; the full tables of the edges that matter are in matter/stats.md.\n\n"
    << "| mode | edges | label by scenario | steps that keep the mode |\n|---|---|---|---|\n";
  for (int m = 0; m < modes; ++m) {
    long a = 0, b = 0;
    for (long n : all.scenario[m]) a += n;
    for (long n : matter.scenario[m]) b += n;
    auto keep = [&](const ModeStats& s) {
      const long out = std::accumulate(s.transitions[m].begin(), s.transitions[m].end(), 0L);
      return Share(s.transitions[m][m], out);
    };
    o << "| " << m + 1 << " | " << a << " / " << b << " | " << all.labels[m] << " / " << matter.labels[m] << " | "
      << keep(all) << " / " << keep(matter) << " |\n";
  }
  o << "\n### Share of each scenario's edges in each mode (paper Fig. 5)\n\n";
  ShareRows(o, all.scenario, matter.scenario, std::vector<std::string>(kScenarioNames.begin(), kScenarioNames.end()),
            modes);
  o << "\n### Share of each TrajNet++ type's edges in each mode\n\n";
  std::vector<std::string> types;
  for (int t = 0; t < kInteractionTypes; ++t) types.push_back(Name(static_cast<InteractionType>(t)));
  ShareRows(o, all.interaction, matter.interaction, types, modes);
  o << "\n### Mean change of distance at each shift (paper Fig. 7)\n\n| from \\ to |";
  for (int b = 0; b < modes; ++b) o << " " << b + 1 << " |";
  o << "\n|---|";
  for (int b = 0; b < modes; ++b) o << "---|";
  o << "\n";
  for (int a = 0; a < modes; ++a) {
    o << "| " << a + 1 << " |";
    for (int b = 0; b < modes; ++b) {
      if (a == b) {
        o << " |";
        continue;
      }
      const ModeShift& x = all.shifts[a][b];
      const ModeShift& y = matter.shifts[a][b];
      o << " " << Cm(x.d_distance_m, x.n) << " (" << x.n << ") / " << Cm(y.d_distance_m, y.n) << " (" << y.n << ") |";
    }
    o << "\n";
  }
  o << "\nTransitions and shifts on the edges that matter join an edge's consecutive steps that both matter.\n";
  return o.str();
}

}  // namespace modescope
