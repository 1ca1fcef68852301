#pragma once
// `agree`'s table: for every pair of labellings of the same edges (models' modes, reference
// partitions), the ARI, NMI, best relabelling and confusion matrix, as Markdown or JSON.
#include <string>
#include <vector>

#include "analysis/mode_agreement.h"
#include "analysis/shared_edges.h"

namespace modescope {

struct PairAgreement {
  size_t a = 0, b = 0;  // indices into the labellings
  double ari = 0, nmi = 0;
  Relabelling relabelling;
  Contingency confusion;
  // On the edges that matter in both runs (own effect >= AgreementTable::min_effect_m under each;
  // both models only): their count and the same measures; -1 without effects.
  long matter_edges = -1;
  double matter_ari = 0, matter_nmi = 0, matter_agreement = 0;
};

struct AgreementTable {
  std::string data, neighborhood;  // what was compared, under which rule
  size_t scenes = 0;
  long edges = 0;
  double min_effect_m = 0;  // > 0 with effects: the pairs' agreement on the edges that matter too
  std::vector<std::string> names;  // one per labelling
  std::vector<PairAgreement> pairs;
};

// Every pair (a < b) of the labellings in `shared`, `counts[i]` the mode count of labelling i.
// With shared.effect_m and min_effect_m > 0, each pair of models also on the edges that matter in both.
AgreementTable CompareLabellings(const SharedEdgeModes& shared, const std::vector<std::string>& names,
                                 const std::vector<int>& counts, double min_effect_m = 0);

std::string ToMarkdown(const AgreementTable& t);
std::string ToJson(const AgreementTable& t);

}  // namespace modescope
