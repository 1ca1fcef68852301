#include "analysis/agreement_table.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace modescope {
namespace {

// "1->3, 2->1, 3->2", 1-based, with " (many-to-one)" when the counts differ.
std::string MapText(const Relabelling& r) {
  std::string map;
  for (size_t m = 0; m < r.second_to_first.size(); ++m)
    map += (m ? ", " : "") + std::to_string(m + 1) + "->" + std::to_string(r.second_to_first[m] + 1);
  if (!r.one_to_one) map += " (many-to-one)";
  return map;
}

}  // namespace

AgreementTable CompareLabellings(const SharedEdgeModes& shared, const std::vector<std::string>& names,
                                 const std::vector<int>& counts, double min_effect_m) {
  AgreementTable t;
  t.edges = shared.edges;
  t.names = names;
  t.min_effect_m = shared.effect_m.empty() ? 0 : min_effect_m;
  for (size_t a = 0; a < names.size(); ++a) {
    for (size_t b = a + 1; b < names.size(); ++b) {
      PairAgreement p;
      p.a = a;
      p.b = b;
      p.confusion = CrossTabulate(shared.modes[a], counts[a], shared.modes[b], counts[b]);
      p.ari = AdjustedRandIndex(p.confusion);
      p.nmi = NormalizedMutualInformation(p.confusion);
      p.relabelling = BestRelabelling(p.confusion);
      if (t.min_effect_m > 0 && b < shared.effect_m.size()) {
        // The edges that move the forecast by min_effect_m or more under both runs (NaN: never).
        std::vector<int> first, second;
        for (size_t e = 0; e < shared.modes[a].size(); ++e)
          if (shared.effect_m[a][e] >= t.min_effect_m && shared.effect_m[b][e] >= t.min_effect_m) {
            first.push_back(shared.modes[a][e]);
            second.push_back(shared.modes[b][e]);
          }
        p.matter_edges = static_cast<long>(first.size());
        if (!first.empty()) {
          const Contingency c = CrossTabulate(first, counts[a], second, counts[b]);
          p.matter_ari = AdjustedRandIndex(c);
          p.matter_nmi = NormalizedMutualInformation(c);
          p.matter_agreement = BestRelabelling(c).agreement;
        }
      }
      t.pairs.push_back(std::move(p));
    }
  }
  return t;
}

std::string ToMarkdown(const AgreementTable& t) {
  std::ostringstream text, confusions;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%ld shared edges of %zu scene(s), %zu labellings\n\n", t.edges, t.scenes, t.names.size());
  text << buf << "| A | B | ARI | NMI | agreement after relabelling | B's modes -> A's |\n|---|---|---|---|---|---|\n";
  for (const PairAgreement& p : t.pairs) {
    std::snprintf(buf, sizeof buf, "| %zu | %zu | %.3f | %.3f | %.1f%% | %s |\n", p.a + 1, p.b + 1, p.ari, p.nmi,
                  100 * p.relabelling.agreement, MapText(p.relabelling).c_str());
    text << buf;
    const size_t gb = p.relabelling.second_to_first.size();
    if (p.matter_edges >= 0) {
      std::snprintf(buf, sizeof buf, "| | on the %ld edges that matter in both | %.3f | %.3f | %.1f%% | |\n",
                    p.matter_edges, p.matter_ari, p.matter_nmi, 100 * p.matter_agreement);
      text << buf;
    }
    confusions << "\nConfusion, rows: modes of A = " << t.names[p.a] << ", columns: modes of B = " << t.names[p.b]
               << "\n\n| A \\ B |";
    for (size_t m = 0; m < gb; ++m) confusions << " " << m + 1 << " |";
    confusions << "\n|---|";
    for (size_t m = 0; m < gb; ++m) confusions << "---|";
    confusions << "\n";
    for (size_t m = 0; m < p.confusion.size(); ++m) {
      confusions << "| " << m + 1 << " |";
      for (long v : p.confusion[m]) confusions << " " << v << " |";
      confusions << "\n";
    }
  }
  if (t.min_effect_m > 0)
    text << "\nAn edge matters in a run when its own effect on the agent's forecast under that run (the modes table's "
            "effect_m) is at least "
         << t.min_effect_m * 100 << " cm; edges without a full window are in no such row.\n";
  text << "\nLabellings:\n";
  for (size_t i = 0; i < t.names.size(); ++i) text << "  " << i + 1 << ": " << t.names[i] << "\n";
  return text.str() + confusions.str();
}

std::string ToJson(const AgreementTable& t) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const PairAgreement& p : t.pairs) {
    std::vector<int> map_1based;
    for (int m : p.relabelling.second_to_first) map_1based.push_back(m + 1);
    pairs.push_back({{"a", t.names[p.a]}, {"b", t.names[p.b]}, {"ari", p.ari}, {"nmi", p.nmi},
                     {"agreement_after_relabelling", p.relabelling.agreement}, {"one_to_one", p.relabelling.one_to_one},
                     {"b_mode_to_a_mode", map_1based}, {"confusion", p.confusion}});
    if (p.matter_edges >= 0)
      pairs.back()["edges_that_matter"] = {{"edges", p.matter_edges}, {"ari", p.matter_ari}, {"nmi", p.matter_nmi},
                                           {"agreement_after_relabelling", p.matter_agreement}};
  }
  nlohmann::json j = {{"data", t.data}, {"edges", t.edges}, {"models", t.names}, {"pairs", pairs},
                      {"neighborhood", t.neighborhood}};
  if (t.min_effect_m > 0) j["min_effect_m"] = t.min_effect_m;
  return j.dump(2) + "\n";
}

}  // namespace modescope
