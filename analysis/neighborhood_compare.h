#pragma once
// Compares neighbourhood rules over the frames of a set of scenes: neighbours
// per agent, the Jaccard overlap of each rule's edge set with the first
// rule's, and (with a model) the mode distribution under each rule.
#include <string>
#include <vector>

#include "analysis/neighborhood.h"
#include "analysis/rule_accuracy.h"
#include "model/predictor.h"
#include "model/data/scene.h"

namespace modescope {

struct RuleSummary {
  std::string rule;
  long edges = 0;                    // ordered (agent, neighbour) pairs over all frames
  double neighbors_per_agent = 0;    // mean over present agent-frames
  double jaccard_with_first = 0;     // |E ∩ E_first| / |E ∪ E_first| summed over frames
  std::vector<long> mode_counts;     // argmax modes of the edges (empty without a model)
};

std::vector<RuleSummary> CompareNeighborhoods(const std::vector<Scene>& scenes, const std::vector<Neighborhood>& rules,
                                              const Predictor* model);

// The comparison as one Markdown table (the neighborhoods command prints it, the report shows it
// as HTML): a row per rule, the mode shares when the summaries have them, the accuracy columns
// when `accuracy` has one entry per rule.
std::string NeighborhoodTableMarkdown(const std::vector<RuleSummary>& summary, const std::vector<RuleAccuracy>& accuracy);

}  // namespace modescope
