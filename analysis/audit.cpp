#include "analysis/audit.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "base/user_error.h"

namespace modescope {
namespace {

double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * (sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - lo) * (sorted[hi] - sorted[lo]);
}

struct FileAudit {
  AuditSummary summary;
  AuditSamples samples;
};

void AddWarning(AuditSummary& s, const AuditOptions& o, AuditWarning w) {
  if (static_cast<int>(s.warnings.size()) < o.max_warnings) s.warnings.push_back(std::move(w));
}

// Per-track statistics: length, speeds, accelerations, efficiency, never-moving, teleports, gaps.
void AuditTracks(const Scene& scene, const AuditOptions& o, FileAudit& fa) {
  AuditSummary& s = fa.summary;
  const double dt = scene.options.step_s;
  for (const Track& t : scene.tracks) {
    const int n = static_cast<int>(t.steps.size());
    fa.samples.track_len_rows.push_back(n);
    double path_len = 0.0, max_from_start = 0.0;
    for (int k = 0; k < n; ++k) {
      max_from_start = std::max(max_from_start, (t.pos_m[k] - t.pos_m[0]).norm());
      if (k == 0) continue;
      const int frame = scene.FrameOfStep(t.steps[k]);
      if (t.steps[k] != t.steps[k - 1] + 1) {
        ++s.track_gaps;
        AddWarning(s, o, {"track-gap", scene.path, frame, t.ped_id, -1, double(t.steps[k] - t.steps[k - 1] - 1)});
        path_len += (t.pos_m[k] - t.pos_m[k - 1]).norm();  // straight across the gap: keeps efficiency <= 1
        continue;
      }
      const double step_m = t.offset_m[k].norm();
      path_len += step_m;
      const double speed = step_m / dt;
      fa.samples.speed_mps.push_back(speed);
      if (speed > o.teleport_mps) {
        ++s.teleports;
        AddWarning(s, o, {"teleport", scene.path, frame, t.ped_id, -1, speed});
      }
      if (k >= 2 && t.steps[k - 1] == t.steps[k - 2] + 1) {
        fa.samples.accel_mps2.push_back((t.offset_m[k] - t.offset_m[k - 1]).norm() / (dt * dt));
      }
    }
    if (n >= 2 && max_from_start < o.still_m) {
      ++s.never_moving;
      AddWarning(s, o, {"never-moves", scene.path, scene.FrameOfStep(t.steps[0]), t.ped_id, -1, max_from_start});
    }
    if (path_len > 1e-9) fa.samples.path_efficiency.push_back((t.pos_m[n - 1] - t.pos_m[0]).norm() / path_len);
  }
}

// Per-frame statistics: people per frame, nearest neighbours, near-collisions, grid gaps.
void AuditFrames(const Scene& scene, const AuditOptions& o, FileAudit& fa) {
  AuditSummary& s = fa.summary;
  int last_busy = -1;
  for (int step = 0; step < scene.num_steps; ++step) {
    const auto& here = scene.present[step];
    if (here.empty()) continue;
    ++s.steps;
    if (last_busy >= 0 && step > last_busy + 1) s.gaps.push_back({scene.FrameOfStep(last_busy), step - last_busy - 1});
    last_busy = step;
    fa.samples.people_per_frame.push_back(static_cast<double>(here.size()));
    for (size_t a = 0; a < here.size(); ++a) {
      const Track& ta = scene.tracks[here[a].track];
      const Eigen::Vector2d& pa = ta.pos_m[here[a].index];
      double nearest = std::numeric_limits<double>::infinity();
      for (size_t b = 0; b < here.size(); ++b) {
        if (a == b) continue;
        const Track& tb = scene.tracks[here[b].track];
        const double d = (pa - tb.pos_m[here[b].index]).norm();
        nearest = std::min(nearest, d);
        if (b > a && d < o.collision_m) {
          ++s.near_collisions;
          AddWarning(s, o, {"near-collision", scene.path, scene.FrameOfStep(step), ta.ped_id, tb.ped_id, d});
        }
      }
      if (std::isfinite(nearest)) fa.samples.nn_distance_m.push_back(nearest);
    }
  }
  s.gap_count = static_cast<long>(s.gaps.size());
  for (const FrameGap& g : s.gaps) s.max_gap_steps = std::max(s.max_gap_steps, g.missing_steps);
  // First to last frame id of the file.
  s.time_span_s = (scene.num_steps - 1) * scene.options.step_s;
}

void Finish(AuditSummary& s, const AuditSamples& x) {
  s.track_len = Summarize(x.track_len_rows);
  s.speed = Summarize(x.speed_mps);
  s.accel = Summarize(x.accel_mps2);
  s.people = Summarize(x.people_per_frame);
  s.max_people_per_frame = s.people.max;
  s.nn_distance = Summarize(x.nn_distance_m);
  s.efficiency = Summarize(x.path_efficiency);
}

FileAudit AuditScene(const Scene& scene, const AuditOptions& o) {
  FileAudit fa;
  AuditSummary& s = fa.summary;
  s.name = scene.path;
  s.files = 1;
  s.rows = scene.rows;
  s.pedestrians = static_cast<long>(scene.tracks.size());
  AuditTracks(scene, o, fa);
  AuditFrames(scene, o, fa);
  s.windows = CountWindows(scene, o.window);
  Finish(s, fa.samples);
  return fa;
}

// Adds a file's counts (not its distributions) into a split or total summary.
void Accumulate(AuditSummary& into, const AuditSummary& f) {
  into.files += f.files;
  into.rows += f.rows;
  into.steps += f.steps;
  into.time_span_s += f.time_span_s;
  into.pedestrians += f.pedestrians;
  into.gap_count += f.gap_count;
  into.max_gap_steps = std::max(into.max_gap_steps, f.max_gap_steps);
  into.never_moving += f.never_moving;
  into.teleports += f.teleports;
  into.near_collisions += f.near_collisions;
  into.track_gaps += f.track_gaps;
  into.windows += f.windows;
}

}  // namespace

void AuditOptions::Check() const {
  CheckUser(teleport_mps > 0, "--teleport-mps: expected a positive speed, got " + std::to_string(teleport_mps));
  CheckUser(collision_m > 0, "--collision-m: expected a positive distance, got " + std::to_string(collision_m));
  CheckUser(still_m > 0, "--still-m: expected a positive distance, got " + std::to_string(still_m));
  CheckUser(max_warnings >= 0, "--max-warnings: expected 0 or more, got " + std::to_string(max_warnings));
  scene.Check();
  window.Check();
}

Distribution Summarize(std::vector<double> v) {
  Distribution d;
  d.n = static_cast<long>(v.size());
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  d.min = v.front();
  d.max = v.back();
  d.mean = sum / v.size();
  d.median = Quantile(v, 0.5);
  d.p5 = Quantile(v, 0.05);
  d.p95 = Quantile(v, 0.95);
  return d;
}

void AuditSamples::Append(const AuditSamples& o) {
  auto add = [](std::vector<double>& a, const std::vector<double>& b) { a.insert(a.end(), b.begin(), b.end()); };
  add(track_len_rows, o.track_len_rows);
  add(speed_mps, o.speed_mps);
  add(accel_mps2, o.accel_mps2);
  add(people_per_frame, o.people_per_frame);
  add(nn_distance_m, o.nn_distance_m);
  add(path_efficiency, o.path_efficiency);
}

AuditReport Audit(const std::vector<std::string>& paths, const AuditOptions& options) {
  options.Check();
  CheckUser(!paths.empty(), "audit: expected at least one file or folder");
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    for (std::string& f : ListSceneFiles(p)) files.push_back(std::move(f));
  }
  AuditReport report;
  report.options = options;
  report.total.name = "total";
  std::map<std::string, std::pair<AuditSummary, AuditSamples>> splits;
  AuditSamples all;
  for (const std::string& f : files) {
    Scene scene;
    try {
      scene = LoadScene(f, options.scene);
    } catch (const UserError& e) {
      if (!options.keep_going) throw;
      report.skipped.push_back({f, e.what()});
      continue;
    }
    FileAudit fa = AuditScene(scene, options);
    fa.summary.frame_step = scene.options.frame_step;
    const std::string split = std::filesystem::path(f).parent_path().string();
    auto& [ss, sx] = splits[split];
    ss.name = split;
    Accumulate(ss, fa.summary);
    sx.Append(fa.samples);
    Accumulate(report.total, fa.summary);
    all.Append(fa.samples);
    report.files.push_back(std::move(fa.summary));
  }
  for (auto& [name, entry] : splits) {
    Finish(entry.first, entry.second);
    report.splits.push_back(std::move(entry.first));
  }
  Finish(report.total, all);
  return report;
}

}  // namespace modescope
