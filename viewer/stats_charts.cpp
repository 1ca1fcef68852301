#include "viewer/stats_charts.h"

#include "analysis/interaction_types.h"
#include "base/user_error.h"
#include "renderer/chart.h"
#include "renderer/figure_file.h"
#include "viewer/scene_view.h"

namespace modescope {
namespace {

std::vector<std::string> ModeNames(const ModeStats& s) {
  std::vector<std::string> names;
  for (int m = 0; m < s.modes; ++m) names.push_back("mode " + std::to_string(m + 1) + " (" + s.labels[m] + ")");
  return names;
}

std::vector<Color> ModeColors(int modes) {
  std::vector<Color> c;
  for (int m = 0; m < modes; ++m) c.push_back(ModeColor(m));
  return c;
}

// P(mode | category) per category with its bootstrap whiskers (paper Fig. 5 and the TrajNet++ table).
BarChart ShareChart(const ModeStats& s, const std::string& title, const std::vector<std::string>& categories,
                    const std::vector<std::vector<long>>& counts, const TrackBootstrap& ci) {
  BarChart chart;
  chart.title = title;
  chart.y_label = "%";
  chart.series = ModeNames(s);
  chart.colors = ModeColors(s.modes);
  for (size_t k = 0; k < categories.size(); ++k) {
    long total = 0;
    for (int m = 0; m < s.modes; ++m) total += counts[m][k];
    chart.groups.push_back(categories[k] + " (" + std::to_string(total) + ")");
    std::vector<double> row;
    std::vector<std::pair<double, double>> whiskers;
    for (int m = 0; m < s.modes; ++m) {
      row.push_back(total ? 100.0 * counts[m][k] / total : 0.0);
      const Interval& iv = ci.share[m][k];
      whiskers.push_back(iv.valid ? std::make_pair(100 * iv.lo, 100 * iv.hi) : std::make_pair(row.back(), row.back()));
    }
    chart.values.push_back(row);
    chart.intervals.push_back(whiskers);
  }
  return chart;
}

}  // namespace

void CheckChartFormat(const std::string& format) {
  CheckUser(format == "png" || format == "svg" || format == "pdf", "--format: expected png, svg or pdf, got \"" + format + "\"");
}

void WriteStatsCharts(const ModeStats& s, const std::string& dir, const std::string& format) {
  CheckChartFormat(format);
  auto write = [&](const std::string& name, const BarChart& chart) {
    WriteFigure(dir + "/" + name + "." + format, 1280, 720, 1.0f, [&](Canvas& canvas) {
      canvas.Clear({1, 1, 1, 1});
      DrawBarChart(canvas, chart);
    });
  };
  const char* scen[] = {"A", "B", "C", "D", "none"};
  std::vector<std::vector<long>> scenario(s.modes);
  for (int m = 0; m < s.modes; ++m) scenario[m].assign(s.scenario[m].begin(), s.scenario[m].end());
  write("scenario_modes", ShareChart(s, "Mode share within each scenario, % (95 % intervals)",
                                    std::vector<std::string>(scen, scen + 5), scenario, s.scenario_ci));

  // The same against the TrajNet++ interaction types.
  // Short names: the full ones overlap under the bars (kInteractionTypes of them, in InteractionType order).
  const std::vector<std::string> types = {"static", "linear", "leader", "avoid", "group", "other"};
  write("interaction_modes", ShareChart(s, "Mode share per TrajNet++ type, % (leader-follower, collision avoidance; 95 % intervals)",
                                       types, s.interaction, s.interaction_ci));

  // Fig. 7: per transition type, the share of edges whose neighbour was in front / behind before and after.
  BarChart fig7;
  fig7.title = "Mode shifts: neighbour in front / behind, before and after (% of the shift's edges)";
  fig7.y_label = "%";
  fig7.series = {"front before", "front after", "back before", "back after"};
  fig7.colors = {Color::Rgb(120, 170, 230), Color::Rgb(30, 90, 180), Color::Rgb(240, 180, 120), Color::Rgb(200, 100, 20)};
  for (int a = 0; a < s.modes; ++a) {
    for (int b = 0; b < s.modes; ++b) {
      const ModeShift& m = s.shifts[a][b];
      if (a == b || m.n == 0) continue;
      std::array<long, 4> before{}, after{};
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          before[i] += m.position[i][j];
          after[j] += m.position[i][j];
        }
      const double n = static_cast<double>(m.n);
      fig7.groups.push_back(std::to_string(a + 1) + " -> " + std::to_string(b + 1) + " (" + std::to_string(m.n) + ")");
      fig7.values.push_back({100 * before[0] / n, 100 * after[0] / n, 100 * before[1] / n, 100 * after[1] / n});
    }
  }
  if (!fig7.groups.empty()) {
    write("shifts", fig7);
  }

  // Timeline: the scene cut into up to 60 equal stretches of frames, stacked mode shares.
  BarChart tl;
  tl.title = "Share of each mode over time";
  tl.y_label = "share";
  tl.series = ModeNames(s);
  tl.colors = ModeColors(s.modes);
  tl.stacked = true;
  tl.y_max = 1.0;
  const size_t n = s.timeline.size(), buckets = std::min<size_t>(60, n);
  for (size_t b = 0; b < buckets; ++b) {
    std::vector<double> counts(s.modes, 0.0);
    double total = 0;
    for (size_t i = b * n / buckets; i < (b + 1) * n / buckets; ++i) {
      for (int m = 0; m < s.modes; ++m) {
        counts[m] += s.timeline[i].second[m];
        total += s.timeline[i].second[m];
      }
    }
    for (double& c : counts) c = total > 0 ? c / total : 0.0;
    tl.values.push_back(counts);
    tl.groups.push_back(b % 10 == 0 ? std::to_string(s.timeline[b * n / buckets].first) : "");
  }
  if (buckets > 0) {
    write("timeline", tl);
  }
}

}  // namespace modescope
