#pragma once
// Statistics of a modes table: the mode distribution within each scenario
// (paper Fig. 5), mode labels derived from it, mode transitions between
// consecutive steps and what changes with them (paper Fig. 7), and the share
// of each mode per frame.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "analysis/mode_table.h"
#include "analysis/track_bootstrap.h"

namespace modescope {

// What changes on the edges whose mode goes a -> b between consecutive steps.
struct ModeShift {
  long n = 0;
  double d_distance_m = 0, d_rel_speed_mps = 0;    // mean change
  long direction_changed = 0, position_changed = 0;
  std::array<std::array<long, 4>, 4> direction{};  // [before][after] counts
  std::array<std::array<long, 4>, 4> position{};
};

struct StatsOptions {
  BootstrapOptions bootstrap;  // intervals: resamples of whole agent-neighbour tracks
  int permutations = 1000;     // of the association test
  void Check() const;
};

// The rule of the labels, as printed with them.
extern const char* const kLabelRule;

struct ModeStats {
  int modes = 0;
  long edges = 0;
  long tracks = 0;                             // agent-neighbour pairs (per scene): the bootstrap's unit
  std::vector<std::array<long, 5>> scenario;   // [mode][A, B, C, D, none] counts
  std::vector<std::string> labels;             // per mode: aggressive, mild or unlabelled (kLabelRule)
  TrackBootstrap scenario_ci;                  // share[mode][scenario], shift means [from][to]
  Association scenario_association;
  // The same for the TrajNet++ interaction types (edges with a full window only).
  std::vector<std::vector<long>> interaction;  // [mode][InteractionType] counts
  TrackBootstrap interaction_ci;
  Association interaction_association;
  StatsOptions options;
  std::vector<std::vector<long>> transitions;  // [from][to] counts of consecutive steps
  std::vector<std::vector<ModeShift>> shifts;  // [from][to], from != to
  std::vector<std::pair<int, std::vector<long>>> timeline;  // (frame, count per mode), per scene in order
  std::vector<std::string> timeline_scene;
};

class ModeStatsBuilder {
 public:
  explicit ModeStatsBuilder(int modes, const StatsOptions& options = {});
  // Rows must come scene by scene, steps in order (as ForEachModeRow gives them).
  void Add(const ModeRow& row);
  ModeStats Finish();

 private:
  struct Last {
    int step;
    int mode;
    Relation rel;
  };
  ModeStats s_;
  std::string scene_;
  int step_ = -1;
  std::map<std::pair<int, int>, Last> last_;  // (agent, neighbour) -> previous step
  std::map<std::pair<int, int>, Last> current_;
  std::map<std::pair<int, int>, size_t> track_of_;  // (agent, neighbour) -> index in tracks_, this scene
  std::vector<EdgeTrack> tracks_, interaction_tracks_;
};

// Names the modes from the intervals of P(mode | scenario) (kLabelRule): a mode
// whose share of A is above its share of every other scenario, the intervals
// apart, is "aggressive"; the same for B is "mild"; any other is "unlabelled".
std::vector<std::string> LabelModes(const std::vector<std::vector<Interval>>& share);

// Writes scenario_modes.csv, interaction_modes.csv, transitions.csv, shifts.csv,
// timeline.csv, association.json and the readable stats.md (all atomically) into `dir`;
// returns stats.md's text (the report shows it as HTML without reading it back).
std::string WriteModeStats(const ModeStats& s, const std::string& dir);

}  // namespace modescope
