#include "analysis/mode_stats.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "model/atomic_file.h"
#include "model/user_error.h"

namespace modescope {

ModeStatsBuilder::ModeStatsBuilder(int modes) {
  s_.modes = modes;
  s_.scenario.assign(modes, {});
  s_.transitions.assign(modes, std::vector<long>(modes, 0));
  s_.shifts.assign(modes, std::vector<ModeShift>(modes));
}

void ModeStatsBuilder::Add(const ModeRow& r) {
  if (r.scene != scene_) {
    scene_ = r.scene;
    step_ = -1;
    last_.clear();
    current_.clear();
  }
  if (r.step != step_) {
    // A new step: what was current becomes the previous step.
    last_.swap(current_);
    current_.clear();
    step_ = r.step;
    s_.timeline.push_back({r.frame, std::vector<long>(s_.modes, 0)});
    s_.timeline_scene.push_back(r.scene);
  }
  ++s_.edges;
  ++s_.scenario[r.mode][static_cast<int>(r.rel.scenario)];
  ++s_.timeline.back().second[r.mode];
  const auto key = std::make_pair(r.agent, r.neighbor);
  auto it = last_.find(key);
  if (it != last_.end() && it->second.step == r.step - 1) {
    const Last& before = it->second;
    ++s_.transitions[before.mode][r.mode];
    if (before.mode != r.mode) {
      ModeShift& m = s_.shifts[before.mode][r.mode];
      ++m.n;
      m.d_distance_m += r.rel.distance_m - before.rel.distance_m;
      m.d_rel_speed_mps += r.rel.rel_speed_mps - before.rel.rel_speed_mps;
      m.direction_changed += before.rel.direction != r.rel.direction;
      m.position_changed += before.rel.position != r.rel.position;
      ++m.direction[static_cast<int>(before.rel.direction)][static_cast<int>(r.rel.direction)];
      ++m.position[static_cast<int>(before.rel.position)][static_cast<int>(r.rel.position)];
    }
  }
  current_[key] = {r.step, r.mode, r.rel};
}

ModeStats ModeStatsBuilder::Finish() {
  for (auto& row : s_.shifts) {
    for (ModeShift& m : row) {
      if (m.n == 0) continue;
      m.d_distance_m /= m.n;
      m.d_rel_speed_mps /= m.n;
    }
  }
  s_.labels = LabelModes(s_.scenario);
  return s_;
}

std::vector<std::string> LabelModes(const std::vector<std::array<long, 5>>& scenario) {
  const int g = static_cast<int>(scenario.size());
  std::vector<std::string> labels(g, "none");
  long total = 0;
  std::array<long, 5> per_scenario{};
  std::vector<long> per_mode(g, 0);
  for (int m = 0; m < g; ++m) {
    for (int s = 0; s < 5; ++s) {
      total += scenario[m][s];
      per_scenario[s] += scenario[m][s];
      per_mode[m] += scenario[m][s];
    }
  }
  auto lift = [&](int m, int s) {
    if (per_scenario[s] == 0 || per_mode[m] == 0) return 0.0;
    return (static_cast<double>(scenario[m][s]) / per_scenario[s]) / (static_cast<double>(per_mode[m]) / total);
  };
  int aggressive = -1, mild = -1;
  for (int m = 0; m < g; ++m) {
    if (aggressive < 0 || lift(m, 0) > lift(aggressive, 0)) aggressive = m;
  }
  for (int m = 0; m < g; ++m) {
    if (m != aggressive && (mild < 0 || lift(m, 1) > lift(mild, 1))) mild = m;
  }
  if (aggressive >= 0 && total > 0) labels[aggressive] = "aggressive";
  if (mild >= 0 && total > 0) labels[mild] = "mild";
  return labels;
}

void WriteModeStats(const ModeStats& s, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  CheckUser(std::filesystem::is_directory(dir), dir + ": cannot create output folder");
  const char* scen[] = {"A", "B", "C", "D", "none"};
  const char* dirs[] = {"same", "opposite", "crossing", "standing"};
  const char* poss[] = {"front", "back", "side", "unknown"};
  char buf[128];
  std::ostringstream csv, md;
  csv << "mode,label,scenario,count,percent_of_scenario\n";
  md << "# Mode statistics\n\n" << s.edges << " edges.\n\n## Mode distribution within each scenario (paper Fig. 5)\n\n"
     << "A: opposite, approaching, close. B: same direction, close. C: opposite, approaching, far. D: opposite, "
        "receding, far.\n\n| mode | label | A | B | C | D | none |\n|---|---|---|---|---|---|---|\n";
  std::array<long, 5> per{};
  for (int m = 0; m < s.modes; ++m)
    for (int k = 0; k < 5; ++k) per[k] += s.scenario[m][k];
  for (int m = 0; m < s.modes; ++m) {
    md << "| " << m + 1 << " | " << s.labels[m];
    for (int k = 0; k < 5; ++k) {
      const double pct = per[k] ? 100.0 * s.scenario[m][k] / per[k] : 0.0;
      csv << m + 1 << "," << s.labels[m] << "," << scen[k] << "," << s.scenario[m][k] << "," << pct << "\n";
      std::snprintf(buf, sizeof buf, " | %ld (%.1f%%)", s.scenario[m][k], pct);
      md << buf;
    }
    md << " |\n";
  }
  WriteFileAtomically(dir + "/scenario_modes.csv", csv.str());

  std::ostringstream tr;
  tr << "from\\to";
  for (int b = 0; b < s.modes; ++b) tr << "," << b + 1;
  tr << "\n";
  md << "\n## Mode transitions between consecutive steps\n\n| from \\ to |";
  for (int b = 0; b < s.modes; ++b) md << " " << b + 1 << " |";
  md << "\n|---|";
  for (int b = 0; b < s.modes; ++b) md << "---|";
  md << "\n";
  for (int a = 0; a < s.modes; ++a) {
    tr << a + 1;
    md << "| " << a + 1 << " |";
    for (int b = 0; b < s.modes; ++b) {
      tr << "," << s.transitions[a][b];
      md << " " << s.transitions[a][b] << " |";
    }
    tr << "\n";
    md << "\n";
  }
  WriteFileAtomically(dir + "/transitions.csv", tr.str());

  std::ostringstream sh;
  sh << "from,to,count,mean_d_distance_m,mean_d_rel_speed_mps,direction_changed_share,position_changed_share";
  for (const char* a : poss) sh << ",position_before_" << a;
  for (const char* a : poss) sh << ",position_after_" << a;
  for (const char* a : dirs) sh << ",direction_before_" << a;
  for (const char* a : dirs) sh << ",direction_after_" << a;
  sh << "\n";
  md << "\n## What changes when the mode changes (paper Fig. 7)\n\n| a → b | n | Δ distance m | Δ rel. speed m/s | "
        "direction changed | position changed | front before → after | back before → after |\n|---|---|---|---|---|---|---|---|\n";
  for (int a = 0; a < s.modes; ++a) {
    for (int b = 0; b < s.modes; ++b) {
      if (a == b) continue;
      const ModeShift& m = s.shifts[a][b];
      std::array<long, 4> pb{}, pa{}, db{}, da{};
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          pb[i] += m.position[i][j];
          pa[j] += m.position[i][j];
          db[i] += m.direction[i][j];
          da[j] += m.direction[i][j];
        }
      const double n = std::max<long>(1, m.n);
      sh << a + 1 << "," << b + 1 << "," << m.n << "," << m.d_distance_m << "," << m.d_rel_speed_mps << ","
         << m.direction_changed / n << "," << m.position_changed / n;
      for (long v : pb) sh << "," << v;
      for (long v : pa) sh << "," << v;
      for (long v : db) sh << "," << v;
      for (long v : da) sh << "," << v;
      sh << "\n";
      std::snprintf(buf, sizeof buf, "| %d → %d | %ld | %+.3f | %+.3f | %.1f%% | %.1f%% | %ld → %ld | %ld → %ld |\n", a + 1,
                    b + 1, m.n, m.d_distance_m, m.d_rel_speed_mps, 100 * m.direction_changed / n,
                    100 * m.position_changed / n, pb[0], pa[0], pb[1], pa[1]);
      md << buf;
    }
  }
  WriteFileAtomically(dir + "/shifts.csv", sh.str());

  std::ostringstream tl;
  tl << "scene,frame";
  for (int m = 0; m < s.modes; ++m) tl << ",share_mode" << m + 1;
  tl << "\n";
  for (size_t i = 0; i < s.timeline.size(); ++i) {
    long sum = 0;
    for (long c : s.timeline[i].second) sum += c;
    tl << s.timeline_scene[i] << "," << s.timeline[i].first;
    for (long c : s.timeline[i].second) tl << "," << (sum ? static_cast<double>(c) / sum : 0.0);
    tl << "\n";
  }
  WriteFileAtomically(dir + "/timeline.csv", tl.str());
  md << "\nPer-frame shares of each mode: timeline.csv. Tables as CSV: scenario_modes.csv, transitions.csv, shifts.csv.\n";
  WriteFileAtomically(dir + "/stats.md", md.str());
}

}  // namespace modescope
