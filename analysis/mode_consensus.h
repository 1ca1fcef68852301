#pragma once
// What several runs of one recipe agree on (docs/MODES.md, "What the seeds agree on"): mode
// numbers are arbitrary per run, so each run's modes are relabelled to the first run's by agree's
// best matching (BestRelabelling on the whole table), then each edge gets the mode most runs give
// it and the share of runs that give it that mode.
#include <vector>

#include "analysis/mode_agreement.h"

namespace modescope {

struct ModeConsensus {
  std::vector<Relabelling> relabel;  // per run: its modes onto the first run's (run 0: the identity)
  std::vector<int> mode;             // per edge: the consensus mode, in the first run's numbering
  std::vector<double> agreement;     // per edge: the share of runs whose relabelled mode it is
  double mean_agreement = 0;         // over the edges
};

// runs[m][e]: run m's mode (0-based, below `modes`) of edge e; every run labels the same edges.
// The consensus is the mode with the most runs; a tie goes to the first run's mode, else to the
// tied mode of the earliest run. Throws UserError when the runs differ in length.
ModeConsensus ConsensusOf(const std::vector<std::vector<int>>& runs, int modes);

}  // namespace modescope
