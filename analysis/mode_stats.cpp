#include "analysis/mode_stats.h"

#include <cstdio>
#include <filesystem>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "analysis/interaction_types.h"
#include "base/atomic_file.h"
#include "base/user_error.h"

namespace modescope {

const char* const kLabelRule =
    "a mode is \"aggressive\" when its share of scenario A is above its share of every other scenario "
    "(B, C, D, none) with the 95 % intervals apart, \"mild\" when the same holds for B, otherwise \"unlabelled\"";

void StatsOptions::Check() const {
  bootstrap.Check();
  CheckUser(permutations >= 0, "--permutations: expected 0 or more");
}

ModeStatsBuilder::ModeStatsBuilder(int modes, const StatsOptions& options) {
  options.Check();
  s_.modes = modes;
  s_.options = options;
  s_.scenario.assign(modes, {});
  s_.interaction.assign(modes, std::vector<long>(kInteractionTypes, 0));
  s_.transitions.assign(modes, std::vector<long>(modes, 0));
  s_.shifts.assign(modes, std::vector<ModeShift>(modes));
}

void ModeStatsBuilder::Add(const ModeRow& r) {
  CheckUser(r.mode >= 0 && r.mode < s_.modes, r.scene + ": mode " + std::to_string(r.mode + 1) + " out of range");
  if (r.scene != scene_) {
    scene_ = r.scene;
    step_ = -1;
    last_.clear();
    current_.clear();
    track_of_.clear();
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
  const auto [at, inserted] = track_of_.emplace(key, tracks_.size());
  if (inserted) {
    tracks_.emplace_back();
    interaction_tracks_.emplace_back();
  }
  EdgeTrack& track = tracks_[at->second];
  track.modes.push_back(r.mode);
  track.categories.push_back(static_cast<int>(r.rel.scenario));
  if (r.interaction >= 0 && r.interaction < kInteractionTypes) {
    ++s_.interaction[r.mode][r.interaction];
    interaction_tracks_[at->second].modes.push_back(r.mode);
    interaction_tracks_[at->second].categories.push_back(r.interaction);
  }
  auto it = last_.find(key);
  if (it != last_.end() && it->second.step == r.step - 1) {
    const Last& before = it->second;
    ++s_.transitions[before.mode][r.mode];
    if (before.mode != r.mode) {
      ModeShift& m = s_.shifts[before.mode][r.mode];
      const double dd = r.rel.distance_m - before.rel.distance_m, ds = r.rel.rel_speed_mps - before.rel.rel_speed_mps;
      ++m.n;
      m.d_distance_m += dd;
      m.d_rel_speed_mps += ds;
      m.direction_changed += before.rel.direction != r.rel.direction;
      m.position_changed += before.rel.position != r.rel.position;
      ++m.direction[static_cast<int>(before.rel.direction)][static_cast<int>(r.rel.direction)];
      ++m.position[static_cast<int>(before.rel.position)][static_cast<int>(r.rel.position)];
      track.shifts.push_back({before.mode, r.mode, dd, ds});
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
  const StatsOptions& o = s_.options;
  s_.tracks = static_cast<long>(tracks_.size());
  s_.scenario_ci = BootstrapTracks(tracks_, s_.modes, 5, o.bootstrap);
  s_.scenario_association = TestAssociation(tracks_, s_.modes, 5, o.permutations, o.bootstrap.seed);
  std::vector<EdgeTrack> typed;
  for (EdgeTrack& t : interaction_tracks_) {
    if (!t.modes.empty()) typed.push_back(std::move(t));
  }
  s_.interaction_ci = BootstrapTracks(typed, s_.modes, kInteractionTypes, o.bootstrap);
  s_.interaction_association = TestAssociation(typed, s_.modes, kInteractionTypes, o.permutations, o.bootstrap.seed);
  s_.labels = LabelModes(s_.scenario_ci.share);
  return s_;
}

std::vector<std::string> LabelModes(const std::vector<std::vector<Interval>>& share) {
  std::vector<std::string> labels(share.size(), "unlabelled");
  // Mode m's share of scenario `s` stands above its share of every other scenario, intervals apart.
  auto stands_out = [&](size_t m, size_t s) {
    if (!share[m][s].valid) return false;
    for (size_t other = 0; other < share[m].size(); ++other) {
      if (other != s && share[m][other].valid && share[m][s].lo <= share[m][other].hi) return false;
    }
    return true;
  };
  for (size_t m = 0; m < share.size(); ++m) {
    if (stands_out(m, 0)) labels[m] = "aggressive";
    else if (stands_out(m, 1)) labels[m] = "mild";
  }
  return labels;
}

namespace {

std::string Percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", 100 * v);
  return buf;
}

// The Markdown table of P(mode | category) with intervals, and its CSV.
void WriteShareTable(std::ostringstream& md, const std::vector<std::vector<long>>& counts, const TrackBootstrap& ci,
                     const std::vector<std::string>& names, const std::vector<std::string>& labels,
                     const std::string& csv_path, const char* column) {
  const size_t modes = counts.size(), cats = names.size();
  std::vector<long> per(cats, 0);
  for (const auto& row : counts)
    for (size_t k = 0; k < cats; ++k) per[k] += row[k];
  std::ostringstream csv;
  csv << "mode,label," << column << ",count,percent_of_" << column << ",ci_low_percent,ci_high_percent\n";
  md << "| mode | label |";
  for (const auto& n : names) md << " " << n << " |";
  md << "\n|---|---|";
  for (size_t k = 0; k < cats; ++k) md << "---|";
  md << "\n";
  for (size_t m = 0; m < modes; ++m) {
    md << "| " << m + 1 << " | " << labels[m];
    for (size_t k = 0; k < cats; ++k) {
      const double share = per[k] ? static_cast<double>(counts[m][k]) / per[k] : 0.0;
      const Interval& iv = ci.share[m][k];
      csv << m + 1 << "," << labels[m] << "," << names[k] << "," << counts[m][k] << "," << 100 * share << ","
          << (iv.valid ? std::to_string(100 * iv.lo) : "") << "," << (iv.valid ? std::to_string(100 * iv.hi) : "") << "\n";
      md << " | " << counts[m][k] << " (" << Percent(share) << "%";
      if (iv.valid) md << ", " << Percent(iv.lo) << "–" << Percent(iv.hi);
      md << ")";
    }
    md << " |\n";
  }
  WriteFileAtomically(csv_path, csv.str());
}

void WriteAssociation(std::ostringstream& md, const char* what, const Association& a) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "Association of mode and %s over %ld edges: Cramér's V %.3f, mutual information %.4f bits; "
                "permutation p = %.4g (%d permutations of whole tracks' mode sequences).\n",
                what, a.n, a.cramers_v, a.mi_bits, a.p_value, a.permutations);
  md << buf;
}

nlohmann::json AssociationJson(const Association& a) {
  return {{"edges", a.n}, {"cramers_v", a.cramers_v}, {"mutual_information_bits", a.mi_bits},
          {"permutations", a.permutations}, {"p_value", a.p_value}};
}

std::string IntervalText(const Interval& iv) {
  if (!iv.valid) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, " [%+.3f, %+.3f]", iv.lo, iv.hi);
  return buf;
}

}  // namespace

std::string WriteModeStats(const ModeStats& s, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  CheckUser(std::filesystem::is_directory(dir), dir + ": cannot create output folder");
  char buf[160];
  std::ostringstream md;
  const int level = static_cast<int>(std::lround(100 * s.options.bootstrap.level));
  md << "# Mode statistics\n\n" << s.edges << " edges in " << s.tracks << " agent-neighbour tracks. Intervals: "
     << level << " % percentile bootstrap over whole tracks (" << s.options.bootstrap.resamples
     << " resamples, seed " << s.options.bootstrap.seed << ").\n\n## Mode distribution within each scenario (paper Fig. 5)\n\n"
     << "A: opposite, approaching, close. B: same direction, close. C: opposite, approaching, far. D: opposite, "
        "receding, far. Each cell: edges of the mode, its share of the scenario's edges, and the interval of that share.\n\n";
  std::vector<std::vector<long>> scenario_counts(s.modes, std::vector<long>(5));
  for (int m = 0; m < s.modes; ++m) std::copy(s.scenario[m].begin(), s.scenario[m].end(), scenario_counts[m].begin());
  const std::vector<std::string> scenario_names(kScenarioNames.begin(), kScenarioNames.end());
  WriteShareTable(md, scenario_counts, s.scenario_ci, scenario_names, s.labels, dir + "/scenario_modes.csv", "scenario");
  md << "\nLabels: " << kLabelRule << ".\n\n";
  WriteAssociation(md, "scenario", s.scenario_association);

  std::vector<std::string> type_names;
  for (int t = 0; t < kInteractionTypes; ++t) type_names.push_back(Name(static_cast<InteractionType>(t)));
  long typed = 0;
  for (const auto& row : s.interaction) typed += std::accumulate(row.begin(), row.end(), 0L);
  md << "\n## Modes against the TrajNet++ interaction types\n\nAn independent labelling of the same edges "
        "(Kothari et al. 2021, their thresholds): the edge's agent is the primary pedestrian of the 8 + 12-step window "
        "whose observation ends at the edge's step, and the type is judged against the edge's neighbour. "
     << typed << " of the " << s.edges << " edges have such a full window.\n\n";
  WriteShareTable(md, s.interaction, s.interaction_ci, type_names, s.labels, dir + "/interaction_modes.csv", "interaction");
  md << "\n";
  WriteAssociation(md, "interaction type", s.interaction_association);
  nlohmann::json assoc = {{"scenario", AssociationJson(s.scenario_association)},
                          {"interaction", AssociationJson(s.interaction_association)},
                          {"label_rule", kLabelRule},
                          {"labels", s.labels},
                          {"bootstrap", {{"resamples", s.options.bootstrap.resamples},
                                         {"level", s.options.bootstrap.level},
                                         {"seed", s.options.bootstrap.seed},
                                         {"unit", "agent-neighbour track"}}}};
  WriteFileAtomically(dir + "/association.json", assoc.dump(2) + "\n");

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
  sh << "from,to,count,mean_d_distance_m,ci_low_d_distance_m,ci_high_d_distance_m,mean_d_rel_speed_mps,"
        "ci_low_d_rel_speed_mps,ci_high_d_rel_speed_mps,direction_changed_share,position_changed_share";
  for (const char* a : kPositionNames) sh << ",position_before_" << a;
  for (const char* a : kPositionNames) sh << ",position_after_" << a;
  for (const char* a : kDirectionNames) sh << ",direction_before_" << a;
  for (const char* a : kDirectionNames) sh << ",direction_after_" << a;
  sh << "\n";
  md << "\n## What changes when the mode changes (paper Fig. 7)\n\nMeans with their bootstrap interval in brackets.\n\n| a → b | n | Δ distance m | Δ rel. speed m/s | "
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
      const Interval& di = s.scenario_ci.d_distance[a][b];
      const Interval& si = s.scenario_ci.d_rel_speed[a][b];
      auto bound = [](const Interval& iv, double v) { return iv.valid ? std::to_string(v) : std::string(); };
      sh << a + 1 << "," << b + 1 << "," << m.n << "," << m.d_distance_m << "," << bound(di, di.lo) << ","
         << bound(di, di.hi) << "," << m.d_rel_speed_mps << "," << bound(si, si.lo) << "," << bound(si, si.hi) << ","
         << m.direction_changed / n << "," << m.position_changed / n;
      for (long v : pb) sh << "," << v;
      for (long v : pa) sh << "," << v;
      for (long v : db) sh << "," << v;
      for (long v : da) sh << "," << v;
      sh << "\n";
      std::snprintf(buf, sizeof buf, "| %d → %d | %ld | %+.3f%s | %+.3f%s | %.1f%% | %.1f%% | %ld → %ld | %ld → %ld |\n",
                    a + 1, b + 1, m.n, m.d_distance_m, IntervalText(di).c_str(), m.d_rel_speed_mps,
                    IntervalText(si).c_str(), 100 * m.direction_changed / n, 100 * m.position_changed / n, pb[0], pa[0],
                    pb[1], pa[1]);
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
  return md.str();
}

}  // namespace modescope
