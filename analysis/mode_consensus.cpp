#include "analysis/mode_consensus.h"

#include "base/user_error.h"

namespace modescope {

namespace {

// The consensus of one edge: `said` is each run's mode in the first run's numbering, runs in order.
// The mode most runs give wins, a tie goes to the earliest run's; *share is its share of the runs.
int Vote(const std::vector<int>& said, int modes, double* share) {
  std::vector<int> votes(modes, 0);
  for (int g : said) ++votes[g];
  int best = -1;
  for (int g : said)
    if (best < 0 || votes[g] > votes[best]) best = g;
  *share = static_cast<double>(votes[best]) / said.size();
  return best;
}

// One step's edges of the first run with the others' at the same step: each edge's mode becomes the
// consensus, and its agreement is returned per edge.
std::vector<double> Consensus(FrameModes& first, const std::vector<FrameModes>& others, const SceneRuns& runs) {
  const size_t n = first.edges.size();
  std::vector<double> agreement(n, 1.0);
  if (others.empty() || n == 0) return agreement;
  const int modes = static_cast<int>(first.edges[0].probs.size());
  for (size_t e = 0; e < n; ++e) {
    std::vector<int> said = {first.edges[e].mode};
    for (size_t m = 0; m < others.size(); ++m) {
      CheckUser(others[m].edges.size() == n && others[m].edges[e].agent == first.edges[e].agent &&
                    others[m].edges[e].neighbor == first.edges[e].neighbor,
                "--model: run " + std::to_string(m + 2) + " has other edges than the first at step " +
                    std::to_string(first.step));
      said.push_back(runs.to_first[m][others[m].edges[e].mode]);
    }
    first.edges[e].mode = Vote(said, modes, &agreement[e]);
  }
  return agreement;
}

}  // namespace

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
  std::vector<int> said(runs.size());
  double sum = 0;
  for (size_t e = 0; e < edges; ++e) {
    for (size_t m = 0; m < runs.size(); ++m) said[m] = c.relabel[m].second_to_first[runs[m][e]];
    c.mode[e] = Vote(said, modes, &c.agreement[e]);
    sum += c.agreement[e];
  }
  c.mean_agreement = edges ? sum / edges : 0;
  return c;
}

SceneRuns MatchRuns(const Scene& scene, const Predictor& first, const std::vector<const Predictor*>& others,
                    const Neighborhood* rule, double min_agreement) {
  const int modes = first.Options().modes;
  std::vector<std::vector<int>> labels(others.size() + 1);
  for (int step = 0; step < scene.num_steps; ++step) {
    if (scene.present[step].size() < 2) continue;
    const FrameModes a = ModesAtStep(first, scene, step, rule);
    for (const EdgeMode& e : a.edges) labels[0].push_back(e.mode);
    for (size_t m = 0; m < others.size(); ++m) {
      CheckUser(others[m]->Options().modes == modes, "--model: run " + std::to_string(m + 2) + " has " +
                                                         std::to_string(others[m]->Options().modes) + " modes, the first " +
                                                         std::to_string(modes));
      const FrameModes b = ModesAtStep(*others[m], scene, step, rule);
      CheckUser(b.edges.size() == a.edges.size(), "--model: run " + std::to_string(m + 2) +
                                                      " has other edges than the first (another neighbourhood rule? "
                                                      "--neighborhood gives every model one)");
      for (const EdgeMode& e : b.edges) labels[m + 1].push_back(e.mode);
    }
  }
  const ModeConsensus c = ConsensusOf(labels, modes);
  SceneRuns runs;
  runs.others = others;
  for (size_t m = 1; m < c.relabel.size(); ++m) runs.to_first.push_back(c.relabel[m].second_to_first);
  runs.min_agreement = min_agreement;
  runs.mean_agreement = c.mean_agreement;
  return runs;
}

FrameModes ConsensusModesAtStep(const Predictor& first, const SceneRuns& runs, const Scene& scene, int step,
                                const Neighborhood* rule, std::vector<double>* agreement) {
  FrameModes modes = ModesAtStep(first, scene, step, rule);
  std::vector<FrameModes> others;
  for (const Predictor* m : runs.others) others.push_back(ModesAtStep(*m, scene, step, rule));
  *agreement = Consensus(modes, others, runs);
  return modes;
}

}  // namespace modescope
