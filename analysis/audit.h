#pragma once
// Dataset audit: what is in a set of trajectory files and what looks wrong,
// per file, per split folder and in total.
#include <map>
#include <string>
#include <vector>

#include "model/data/scene.h"
#include "model/data/window.h"

namespace modescope {

struct AuditOptions {
  double teleport_mps = 6.0;     // a step faster than this is a teleport
  double collision_m = 0.2;      // two people closer than this in one frame
  double still_m = 0.1;          // a track that never leaves this radius never moves
  int max_warnings = 20;         // warnings listed per file (all are counted)
  SceneOptions scene;
  WindowOptions window;
  bool keep_going = false;       // a file that cannot be read is listed as skipped, not fatal
  void Check() const;
};

// A file the audit could not read (keep_going): the reader's one line, naming file and line.
struct SkippedFile {
  std::string file;
  std::string reason;
};

// min / mean / median / p95 / max of a sample.
struct Distribution {
  long n = 0;
  double min = 0, mean = 0, median = 0, p5 = 0, p95 = 0, max = 0;
};
Distribution Summarize(std::vector<double> values);

struct FrameGap {
  int after_frame = 0;   // last frame id before the gap
  int missing_steps = 0; // grid steps with nobody in view
};

struct AuditWarning {
  std::string kind;  // teleport, near-collision, never-moves, track-gap
  std::string file;
  int frame = 0;
  int ped = 0;
  int other_ped = -1;  // near-collision partner
  double value = 0;    // speed (m/s), distance (m), radius (m) or missing steps
};

// Raw samples kept so that medians of a split or the whole tree are exact.
struct AuditSamples {
  std::vector<double> track_len_rows, speed_mps, accel_mps2, people_per_frame, nn_distance_m, path_efficiency;
  void Append(const AuditSamples& o);
};

// The audit of one file, one split or the total.
struct AuditSummary {
  std::string name;   // file path, split folder or "total"
  int frame_step = 0; // files only: frame ids per step, as given or found
  int files = 0;
  long rows = 0;
  long steps = 0;         // steps on the grid with somebody in view
  double time_span_s = 0; // sum over files of (last - first step) * step_s
  long pedestrians = 0;   // distinct per file, summed
  std::vector<FrameGap> gaps;  // files only
  long gap_count = 0;
  int max_gap_steps = 0;
  long never_moving = 0, teleports = 0, near_collisions = 0, track_gaps = 0;
  double max_people_per_frame = 0;
  Distribution track_len, speed, accel, people, nn_distance, efficiency;
  WindowCounts windows;
  std::vector<AuditWarning> warnings;  // first max_warnings per file
};

struct AuditReport {
  AuditOptions options;
  std::vector<AuditSummary> files, splits;
  AuditSummary total;
  std::vector<SkippedFile> skipped;  // keep_going only
};

// Audits every trajectory file under each path (files, split folders or trees).
// Files are grouped into splits by their parent folder.
AuditReport Audit(const std::vector<std::string>& paths, const AuditOptions& options = {});

// The report as readable Markdown tables, or as JSON.
std::string FormatAuditMarkdown(const AuditReport& report);
std::string FormatAuditJson(const AuditReport& report);

}  // namespace modescope
