#pragma once
// What `agree` measures, as one request: the models (and reference partitions) whose modes are
// compared on the same edges of some data, and the table that comes of it.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "analysis/agreement_table.h"
#include "model/model_options.h"

namespace modescope {

struct AgreementRequest {
  std::vector<std::string> model_paths;
  std::string data;
  std::string neighborhood;             // a rule's text; empty: the first model's
  std::string reference_fit;            // also the reference partition fitted on this (a training split)
  std::vector<uint64_t> reference_seeds;  // one reference per seed (empty: seed 1)
  ReferenceFrame reference_frame = ReferenceFrame::kWorld;
  double min_effect_m = 0.05;           // > 0: each pair also on the edges that matter in both
  // Throws UserError naming the option at fault (the CLI's names).
  void Check() const;
};

// Loads the models and the data, fits the references, and compares every pair of labellings;
// `on_labelling` sees each model's edge count as its modes are read (progress).
AgreementTable MeasureAgreement(const AgreementRequest& r,
                                const std::function<void(const std::string& name, long edges)>& on_labelling = {});

}  // namespace modescope
