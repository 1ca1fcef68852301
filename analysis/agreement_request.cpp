#include "analysis/agreement_request.h"

#include <algorithm>
#include <memory>

#include "analysis/edges_that_matter.h"
#include "analysis/reference_partition.h"
#include "analysis/shared_edges.h"
#include "base/user_error.h"

namespace modescope {

void AgreementRequest::Check() const {
  CheckUser(reference_fit.empty() || !model_paths.empty(), "agree: --reference needs a --model (its edges are compared)");
  CheckUser(model_paths.size() + (reference_fit.empty() ? 0 : std::max<size_t>(1, reference_seeds.size())) >= 2,
            "agree: expected two or more --model checkpoints (or one with --reference), got " +
                std::to_string(model_paths.size()) + " (modescope agree --help)");
  CheckUser(!data.empty(), "agree: --data FILE|FOLDER is required");
  CheckMinEffect(min_effect_m);
}

AgreementTable MeasureAgreement(const AgreementRequest& r,
                                const std::function<void(const std::string& name, long edges)>& on_labelling) {
  r.Check();
  std::vector<Predictor> models;
  for (const std::string& p : r.model_paths) models.push_back(Predictor::Load(p));
  std::vector<const Predictor*> ptrs;
  for (const Predictor& m : models) ptrs.push_back(&m);
  const std::vector<Scene> scenes = LoadScenes(r.data);
  std::unique_ptr<Neighborhood> rule;
  if (!r.neighborhood.empty()) rule = std::make_unique<Neighborhood>(Neighborhood::Parse(r.neighborhood));
  std::vector<ReferencePartition> references;
  std::vector<std::string> names = r.model_paths;
  std::vector<int> counts;
  for (const Predictor& m : models) counts.push_back(m.Options().modes);
  if (!r.reference_fit.empty()) {
    const Neighborhood fit_rule = rule ? *rule : models[0].Options().neighborhood;  // the edges the labels are compared on
    const std::vector<uint64_t> seeds = r.reference_seeds.empty() ? std::vector<uint64_t>{1} : r.reference_seeds;
    const auto descriptors = EdgeDescriptors(LoadScenes(r.reference_fit), fit_rule, r.reference_frame);
    for (uint64_t seed : seeds) {
      references.push_back(FitReferencePartition(descriptors, models[0].Options().modes, seed, r.reference_frame));
      names.push_back("reference (k-means on " + r.reference_fit + ", " + Name(r.reference_frame) + " frame, seed " +
                      std::to_string(seed) + ")");
      counts.push_back(references.back().Modes());
    }
  }
  const SharedEdgeModes shared =
      ModesOnSharedEdges(ptrs, r.model_paths, scenes, rule.get(), on_labelling, references, r.min_effect_m > 0);
  CheckUser(shared.edges > 0, r.data + ": no edges (fewer than two pedestrians at every step?)");
  AgreementTable table = CompareLabellings(shared, names, counts, r.min_effect_m);
  table.data = r.data;
  table.scenes = scenes.size();
  table.neighborhood = rule ? rule->ToString() : models[0].Options().neighborhood.ToString();
  return table;
}

}  // namespace modescope
