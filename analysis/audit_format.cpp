#include <cstdio>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <map>
#include <sstream>

#include "analysis/audit.h"

namespace modescope {
namespace {

std::string Num(double v, int digits = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string Dist(const Distribution& d, int digits = 2) {
  return Num(d.mean, digits) + " / " + Num(d.median, digits) + " / " + Num(d.p95, digits) + " / " + Num(d.max, digits);
}

void CountsTable(std::ostringstream& out, const std::vector<const AuditSummary*>& rows) {
  out << "| name | files | rows | steps | span (s) | peds | track len min/med/max | gaps (max steps) | "
         "people/frame mean/max | A / B / windows |\n"
      << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const AuditSummary* s : rows) {
    out << "| " << s->name << " | " << s->files << " | " << s->rows << " | " << s->steps << " | "
        << Num(s->time_span_s, 1) << " | " << s->pedestrians << " | " << Num(s->track_len.min, 0) << " / "
        << Num(s->track_len.median, 0) << " / " << Num(s->track_len.max, 0) << " | " << s->gap_count << " ("
        << s->max_gap_steps << ") | " << Num(s->people.mean, 1) << " / " << Num(s->max_people_per_frame, 0) << " | "
        << s->windows.full << " / " << s->windows.min2 << " / " << s->windows.count << " |\n";
  }
}

void MotionTable(std::ostringstream& out, const std::vector<const AuditSummary*>& rows) {
  out << "| name | speed m/s mean/med/p95/max | accel m/s² mean/med/p95/max | nearest neighbour m "
         "p5/med/mean | path efficiency mean/med | never move | teleports | near-collisions | track gaps |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
  for (const AuditSummary* s : rows) {
    out << "| " << s->name << " | " << Dist(s->speed) << " | " << Dist(s->accel) << " | " << Num(s->nn_distance.p5)
        << " / " << Num(s->nn_distance.median) << " / " << Num(s->nn_distance.mean) << " | "
        << Num(s->efficiency.mean, 3) << " / " << Num(s->efficiency.median, 3) << " | " << s->never_moving << " | "
        << s->teleports << " | " << s->near_collisions << " | " << s->track_gaps << " |\n";
  }
}

std::string WarningText(const AuditWarning& w) {
  std::ostringstream m;
  m << w.file << ": frame " << w.frame << ", pedestrian " << w.ped << ": ";
  if (w.kind == "teleport") m << "teleport, step speed " << Num(w.value) << " m/s";
  else if (w.kind == "near-collision") m << "near-collision with pedestrian " << w.other_ped << " at " << Num(w.value, 3) << " m";
  else if (w.kind == "never-moves") m << "never moves (stays within " << Num(w.value, 3) << " m)";
  else m << "track gap of " << Num(w.value, 0) << " steps before this frame";
  return m.str();
}

nlohmann::json DistJson(const Distribution& d) {
  return {{"n", d.n}, {"min", d.min}, {"mean", d.mean}, {"median", d.median}, {"p5", d.p5}, {"p95", d.p95}, {"max", d.max}};
}

nlohmann::json SummaryJson(const AuditSummary& s) {
  nlohmann::json j = {
      {"name", s.name},
      {"files", s.files},
      {"rows", s.rows},
      {"steps", s.steps},
      {"time_span_s", s.time_span_s},
      {"pedestrians", s.pedestrians},
      {"track_length_rows", DistJson(s.track_len)},
      {"frame_gaps", {{"count", s.gap_count}, {"max_missing_steps", s.max_gap_steps}}},
      {"speed_mps", DistJson(s.speed)},
      {"acceleration_mps2", DistJson(s.accel)},
      {"people_per_frame", DistJson(s.people)},
      {"nearest_neighbour_m", DistJson(s.nn_distance)},
      {"path_efficiency", DistJson(s.efficiency)},
      {"never_moving", s.never_moving},
      {"teleports", s.teleports},
      {"near_collisions", s.near_collisions},
      {"track_gaps", s.track_gaps},
      {"windows", {{"full", s.windows.full}, {"min2", s.windows.min2}, {"count", s.windows.count}}},
  };
  if (!s.gaps.empty()) {
    nlohmann::json gaps = nlohmann::json::array();
    for (const FrameGap& g : s.gaps) gaps.push_back({{"after_frame", g.after_frame}, {"missing_steps", g.missing_steps}});
    j["frame_gaps"]["list"] = gaps;
  }
  if (s.files == 1) {
    nlohmann::json warnings = nlohmann::json::array();
    for (const AuditWarning& w : s.warnings) {
      nlohmann::json jw = {{"kind", w.kind}, {"frame", w.frame}, {"pedestrian", w.ped}, {"value", w.value}};
      if (w.other_ped >= 0) jw["other_pedestrian"] = w.other_ped;
      warnings.push_back(jw);
    }
    j["warnings"] = warnings;
  }
  return j;
}

}  // namespace

std::string FormatAuditMarkdown(const AuditReport& r) {
  std::ostringstream out;
  const AuditOptions& o = r.options;
  out << "# modescope audit\n\n"
      << "Step " << (o.scene.frame_step > 0 ? std::to_string(o.scene.frame_step) : std::string("found per file (the common step of its frame ids)"))
      << " frame ids = " << o.scene.step_s << " s. Windows " << o.window.obs_steps
      << " + " << o.window.pred_steps << " steps; A = agent-windows, B = those in windows with >= "
      << o.window.min_agents << " agents. Teleport > " << o.teleport_mps << " m/s, near-collision < " << o.collision_m
      << " m, never moves = stays within " << o.still_m << " m.\n\n";
  std::vector<const AuditSummary*> top{&r.total};
  std::vector<const AuditSummary*> splits, files;
  for (const auto& s : r.splits) splits.push_back(&s);
  for (const auto& s : r.files) files.push_back(&s);
  out << "## Total\n\n";
  CountsTable(out, top);
  out << "\n";
  MotionTable(out, top);
  out << "\n## Per split\n\n";
  CountsTable(out, splits);
  out << "\n";
  MotionTable(out, splits);
  out << "\n## Per file\n\n";
  CountsTable(out, files);
  out << "\n";
  MotionTable(out, files);
  out << "\n## Frame steps\n\n";
  std::map<int, std::vector<std::string>> by_step;
  for (const auto& f : r.files) by_step[f.frame_step].push_back(std::filesystem::path(f.name).filename().string());
  for (const auto& [step, names] : by_step) {
    out << "- " << step << " frame ids per step: " << names.size() << " file(s)";
    if (names.size() <= 8) {
      out << " (";
      for (size_t i = 0; i < names.size(); ++i) out << (i ? ", " : "") << names[i];
      out << ")";
    }
    out << "\n";
  }
  if (!r.skipped.empty()) {
    out << "\n## Files that could not be read (skipped)\n\n";
    for (const SkippedFile& f : r.skipped) out << "- " << f.reason << "\n";
  }
  out << "\n## Frame-grid gaps\n\n";
  bool any_gap = false;
  for (const auto& f : r.files) {
    if (f.gaps.empty()) continue;
    any_gap = true;
    out << "- " << f.name << ":";
    for (const FrameGap& g : f.gaps) out << " after frame " << g.after_frame << " (" << g.missing_steps << " steps)";
    out << "\n";
  }
  if (!any_gap) out << "None.\n";
  out << "\n## Warnings\n\n";
  long listed = 0;
  for (const auto& f : r.files) {
    const long total = f.teleports + f.near_collisions + f.never_moving + f.track_gaps;
    for (const AuditWarning& w : f.warnings) out << "- " << WarningText(w) << "\n";
    listed += static_cast<long>(f.warnings.size());
    if (total > static_cast<long>(f.warnings.size())) {
      out << "- " << f.name << ": " << (total - static_cast<long>(f.warnings.size()))
          << " more warnings not listed (--max-warnings " << o.max_warnings << ")\n";
    }
  }
  if (listed == 0) out << "None.\n";
  return out.str();
}

std::string FormatAuditJson(const AuditReport& r) {
  const AuditOptions& o = r.options;
  nlohmann::json j;
  j["options"] = {{"frame_step", o.scene.frame_step}, {"step_s", o.scene.step_s},   {"teleport_mps", o.teleport_mps},
                  {"collision_m", o.collision_m},     {"still_m", o.still_m},       {"obs_steps", o.window.obs_steps},
                  {"pred_steps", o.window.pred_steps}, {"min_agents", o.window.min_agents}};
  j["total"] = SummaryJson(r.total);
  j["splits"] = nlohmann::json::array();
  for (const auto& s : r.splits) j["splits"].push_back(SummaryJson(s));
  j["files"] = nlohmann::json::array();
  for (const auto& s : r.files) {
    j["files"].push_back(SummaryJson(s));
    j["files"].back()["frame_step"] = s.frame_step;
  }
  j["skipped"] = nlohmann::json::array();
  for (const SkippedFile& f : r.skipped) j["skipped"].push_back({{"file", f.file}, {"reason", f.reason}});
  return j.dump(2) + "\n";
}

}  // namespace modescope
