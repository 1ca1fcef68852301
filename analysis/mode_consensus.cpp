#include "analysis/mode_consensus.h"

#include "base/user_error.h"

namespace modescope {

ModeConsensus ConsensusOf(const std::vector<std::vector<int>>& runs, int modes) {
  CheckUser(!runs.empty(), "consensus: no runs");
  const size_t edges = runs[0].size();
  ModeConsensus c;
  for (size_t m = 0; m < runs.size(); ++m) {
    CheckUser(runs[m].size() == edges, "consensus: run " + std::to_string(m + 1) + " labels " +
                                           std::to_string(runs[m].size()) + " edges, the first " + std::to_string(edges));
    c.relabel.push_back(BestRelabelling(CrossTabulate(runs[0], modes, runs[m], modes)));
  }
  c.mode.resize(edges);
  c.agreement.resize(edges);
  std::vector<int> votes(modes);
  double sum = 0;
  for (size_t e = 0; e < edges; ++e) {
    std::fill(votes.begin(), votes.end(), 0);
    for (size_t m = 0; m < runs.size(); ++m) ++votes[c.relabel[m].second_to_first[runs[m][e]]];
    int best = -1;
    for (size_t m = 0; m < runs.size(); ++m) {  // runs in order: the first run's mode wins a tie
      const int g = c.relabel[m].second_to_first[runs[m][e]];
      if (best < 0 || votes[g] > votes[best]) best = g;
    }
    c.mode[e] = best;
    c.agreement[e] = static_cast<double>(votes[best]) / runs.size();
    sum += c.agreement[e];
  }
  c.mean_agreement = edges ? sum / edges : 0;
  return c;
}

}  // namespace modescope
