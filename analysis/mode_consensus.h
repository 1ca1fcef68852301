#pragma once
// What several runs of one recipe agree on (docs/MODES.md, "What the seeds agree on"): mode
// numbers are arbitrary per run, so each run's modes are relabelled to the first run's by agree's
// best matching (BestRelabelling on the whole table), then each edge gets the mode most runs give
// it and the share of runs that give it that mode.
#include <vector>

#include "analysis/frame_modes.h"
#include "analysis/mode_agreement.h"
#include "model/predictor.h"
#include "model/data/scene.h"

namespace modescope {

struct ModeConsensus {
  std::vector<Relabelling> relabel;  // per run: its modes onto the first run's (run 0: the identity)
  std::vector<int> mode;             // per edge: the consensus mode, in the first run's numbering
  std::vector<double> agreement;     // per edge: the share of runs whose relabelled mode it is
  double mean_agreement = 0;         // over the edges
  // Over the edges that matter in every run (each run's own effect, ModeRow::effect_m, at least a
  // threshold; StreamConsensusModeRows with effects): their count (-1: not measured) and mean agreement.
  long matter_edges = -1;
  double matter_mean_agreement = 0;
};

// runs[m][e]: run m's mode (0-based, below `modes`) of edge e; every run labels the same edges.
// The consensus is the mode with the most runs; a tie goes to the first run's mode, else to the
// tied mode of the earliest run. Throws UserError when the runs differ in length.
ModeConsensus ConsensusOf(const std::vector<std::vector<int>>& runs, int modes);

// The other runs of one scene's views, matched to the first run on every edge of the scene (so a
// frame's relabelling is the whole scene's, as in `modes`), and the share of runs an edge needs to
// count as agreed.
struct SceneRuns {
  std::vector<const Predictor*> others;
  std::vector<std::vector<int>> to_first;  // per other run: its mode g -> the first run's mode
  double min_agreement = 1;
  double mean_agreement = 0;               // over the scene's edges
};
// Throws UserError when a run has another mode count or other edges (another neighbourhood rule).
SceneRuns MatchRuns(const Scene& scene, const Predictor& first, const std::vector<const Predictor*>& others,
                    const Neighborhood* rule, double min_agreement);

// One step's edges under `rule` (null: the first run's own), each in its consensus mode (every run's
// mode at the step relabelled to the first's; ties to the first run), and in *agreement the share
// of runs that give each edge that mode.
FrameModes ConsensusModesAtStep(const Predictor& first, const SceneRuns& runs, const Scene& scene, int step,
                                const Neighborhood* rule, std::vector<double>* agreement);

}  // namespace modescope
