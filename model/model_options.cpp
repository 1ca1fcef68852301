#include "model/model_options.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "base/user_error.h"

namespace modescope {

int ReferencePartition::Label(const double* x) const {
  int best = 0;
  double best_d = 0;
  for (int k = 0; k < Modes(); ++k) {
    double d = 0;
    for (int c = 0; c < 4; ++c) {
      const double u = (x[c] - mean[c]) / scale[c] - centroids[k * 4 + c];
      d += u * u;
    }
    if (k == 0 || d < best_d) {
      best = k;
      best_d = d;
    }
  }
  return best;
}

void ModelOptions::Check() const {
  CheckUser(modes >= 1, "--modes: expected at least 1, got " + std::to_string(modes));
  CheckUser(mode_dim >= 1 && hidden >= 1 && components >= 1, "--mode-dim/--hidden/--components: expected positive sizes");
  CheckUser(embed == mode_dim, "--embed: must equal --mode-dim (f_i + eta_i adds them)");
  CheckUser(tau > 0, "--tau: expected a positive temperature");
  CheckUser(eps2 > 0, "--eps2: expected a positive distortion");
  CheckUser(sample_sigma_scale > 0, "--sample-sigma-scale: expected a positive factor");
  if (!mode_order.empty()) {
    std::vector<int> sorted = mode_order;
    std::sort(sorted.begin(), sorted.end());
    bool permutation = static_cast<int>(sorted.size()) == modes;
    for (int k = 0; permutation && k < modes; ++k) permutation = sorted[k] == k;
    CheckUser(permutation, "mode order: expected a permutation of the " + std::to_string(modes) + " modes");
  }
  CheckUser(beta >= 0 && lambda >= 0, "--beta/--lambda: expected non-negative weights");
  CheckUser(balance >= 0, "--balance: expected a non-negative weight");
  CheckUser(anchor >= 0, "--anchor: expected a non-negative weight");
  CheckUser(anchor == 0 || reference.Modes() == modes,
            "--anchor: needs a reference partition with one centroid per mode (" + std::to_string(modes) + ")");
  CheckUser(reference.Empty() || (reference.mean.size() == 4 && reference.scale.size() == 4 &&
                                  reference.centroids.size() % 4 == 0),
            "reference partition: expected 4 means, 4 scales and 4 numbers per centroid");
  CheckUser(!null_mode || (UsesModes() && modes >= 2),
            "--null-mode: needs discrete modes (--variant v1, v3 or v5) and --modes of at least 2");
  CheckUser(null_prior == 0 || (null_mode && null_prior > 0 && null_prior < 1),
            "--null-prior: expected a probability in (0, 1), with --null-mode");
  CheckUser(null_prior_weight > 0 && std::isfinite(null_prior_weight), "--null-prior-weight: expected a positive weight");
  CheckUser(social_nce >= 0 && std::isfinite(social_nce), "--social-nce: expected a non-negative weight");
  CheckUser(nce_temperature > 0 && std::isfinite(nce_temperature), "--nce-temperature: expected a positive length (m)");
  CheckUser(nce_horizon >= 1 && nce_horizon <= window.pred_steps,
            "--nce-horizon: expected 1 to " + std::to_string(window.pred_steps) + " predicted steps, got " +
                std::to_string(nce_horizon));
  CheckUser(nce_radius >= 0 && std::isfinite(nce_radius), "--nce-radius: expected a non-negative distance (m)");
  CheckUser(nce_noise >= 0 && std::isfinite(nce_noise), "--nce-noise: expected a non-negative spread (m)");
  window.Check();
}

std::string ModelOptions::ToJson() const {
  nlohmann::json j = {{"variant", Name(variant)},           {"modes", modes},
                      {"mode_dim", mode_dim},         {"hidden", hidden},
                      {"embed", embed},               {"components", components},
                      {"tau", tau},                   {"eps2", eps2},
                      {"lambda", lambda},             {"beta", beta},
                      {"log_sigma_min", log_sigma_min}, {"sample_sigma_scale", sample_sigma_scale},
                      {"neighborhood", neighborhood.ToString()},
                      {"obs_steps", window.obs_steps}, {"pred_steps", window.pred_steps},
                      {"min_agents", window.min_agents}};
  if (!mode_order.empty()) j["mode_order"] = mode_order;
  if (null_mode) j["null_mode"] = true;  // absent without one, so that older checkpoints' digests stay
  if (null_prior > 0) j["null_prior"] = null_prior;
  if (null_prior > 0 && null_prior_weight != 1.0) j["null_prior_weight"] = null_prior_weight;  // absent: 1
  if (UsesSocialNce())
    j["social_nce"] = {{"weight", social_nce}, {"temperature", nce_temperature}, {"horizon", nce_horizon},
                       {"radius", nce_radius}, {"noise", nce_noise}};
  if (offset_base != OffsetBase::kZero) j["offset_base"] = Name(offset_base);
  if (edge_frame != ReferenceFrame::kWorld) j["edge_frame"] = Name(edge_frame);  // absent for the paper's  // absent for the paper's: older digests stay
  if (!PaperSocialTerm()) {  // absent for the paper's term, so that older checkpoints' digests stay as they were
    j["social_feature"] = Name(social_feature);
    j["social_membership"] = Name(social_membership);
    j["social_detach"] = social_detach;
    j["balance"] = balance;
    j["anchor"] = anchor;
    if (!reference.Empty()) {
      j["reference"] = {{"mean", reference.mean}, {"scale", reference.scale}, {"centroids", reference.centroids},
                        {"seed", reference.seed}, {"compactness", reference.compactness}};
      // Absent for the world frame, so that older checkpoints' digests stay as they were.
      if (reference.frame != ReferenceFrame::kWorld) j["reference"]["frame"] = Name(reference.frame);
    }
  }
  return j.dump();
}

ModelOptions ModelOptions::FromJson(const std::string& text, const std::string& source) {
  ModelOptions o;
  try {
    const auto j = nlohmann::json::parse(text);
    o.variant = ParseName<Variant>(kVariantNames, j.at("variant").get<std::string>(), source + ": variant");
    o.modes = j.at("modes");
    o.mode_dim = j.at("mode_dim");
    o.hidden = j.at("hidden");
    o.embed = j.at("embed");
    o.components = j.at("components");
    o.tau = j.at("tau");
    o.eps2 = j.at("eps2");
    o.lambda = j.at("lambda");
    o.beta = j.at("beta");
    o.log_sigma_min = j.at("log_sigma_min");
    o.sample_sigma_scale = j.value("sample_sigma_scale", 1.0);  // absent in checkpoints before it existed
    o.mode_order = j.value("mode_order", std::vector<int>{});  // absent before mode orders existed
    o.offset_base = ParseName<OffsetBase>(kOffsetBaseNames, j.value("offset_base", std::string("zero")),  // absent: the paper's
                                          source + ": offset base");
    o.null_mode = j.value("null_mode", false);                     // absent: none
    o.null_prior = j.value("null_prior", 0.0);
    o.null_prior_weight = j.value("null_prior_weight", 1.0);
    if (j.contains("social_nce")) {                                // absent: no contrastive term
      const auto& n = j.at("social_nce");
      o.social_nce = n.at("weight");
      o.nce_temperature = n.at("temperature");
      o.nce_horizon = n.at("horizon");
      o.nce_radius = n.at("radius");
      o.nce_noise = n.at("noise");
    }
    o.edge_frame = ParseReferenceFrame(j.value("edge_frame", std::string("world")), source + ": edge frame");
    // These four absent: the paper's term.
    o.social_feature = ParseName<SocialFeature>(kSocialFeatureNames, j.value("social_feature", std::string("slice")),
                                                source + ": social feature");
    o.social_membership = ParseName<SocialMembership>(
        kSocialMembershipNames, j.value("social_membership", std::string("sampled")), source + ": social membership");
    o.social_detach = j.value("social_detach", false);
    o.balance = j.value("balance", 0.0);
    o.anchor = j.value("anchor", 0.0);
    if (j.contains("reference")) {
      const auto& r = j.at("reference");
      o.reference.mean = r.at("mean").get<std::vector<double>>();
      o.reference.scale = r.at("scale").get<std::vector<double>>();
      o.reference.centroids = r.at("centroids").get<std::vector<double>>();
      o.reference.seed = r.at("seed").get<uint64_t>();
      o.reference.compactness = r.value("compactness", 0.0);
      o.reference.frame = ParseReferenceFrame(r.value("frame", std::string("world")), source + ": reference frame");
    }
    o.neighborhood = Neighborhood::ParseModelRule(j.at("neighborhood").get<std::string>(), source);
    o.window.obs_steps = j.at("obs_steps");
    o.window.pred_steps = j.at("pred_steps");
    o.window.min_agents = j.at("min_agents");
  } catch (const nlohmann::json::exception& e) {
    throw UserError(source + ": bad model options (" + e.what() + ")");
  }
  o.Check();
  return o;
}

}  // namespace modescope
