#include "viewer/model_flags.h"

#include <cstdio>

namespace modescope {

void AddModelFlags(cxxopts::Options& opts, const ModelOptions& d) {
  auto s = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  opts.add_options("Model")
      ("variant", "v1 (full), v3 (no social loss), v4 (attention, no modes), v5 (MSE, soft modes), lstm (no social term)",
       cxxopts::value<std::string>()->default_value(Name(d.variant)))
      ("modes", "G, number of interaction modes", cxxopts::value<int>()->default_value(std::to_string(d.modes)))
      ("mode-dim", "R, feature size of each mode", cxxopts::value<int>()->default_value(std::to_string(d.mode_dim)))
      ("hidden", "LSTM hidden size", cxxopts::value<int>()->default_value(std::to_string(d.hidden)))
      ("components", "B, mixture components", cxxopts::value<int>()->default_value(std::to_string(d.components)))
      ("tau", "Gumbel-softmax temperature", cxxopts::value<double>()->default_value(s(d.tau)))
      ("eps2", "coding-rate distortion epsilon^2", cxxopts::value<double>()->default_value(s(d.eps2)))
      ("lambda", "weight inside L_social", cxxopts::value<double>()->default_value(s(d.lambda)))
      ("beta", "weight of L_social in L_all", cxxopts::value<double>()->default_value(s(d.beta)))
      ("social-feature", "Z of L_social: slice (the chosen mode's, the paper's) or shared (the mean of the G slices)",
       cxxopts::value<std::string>()->default_value(Name(d.social_feature)))
      ("social-membership", "Pi of L_social: sampled (straight-through Gumbel, the paper's), soft (p) or hard (argmax, "
       "straight-through gradient of p)", cxxopts::value<std::string>()->default_value(Name(d.social_membership)))
      ("social-detach", "stop L_social's gradient at Z, so that only the memberships learn from it")
      ("balance", "weight of KL(a step's mean membership || uniform) in L_social, against collapse",
       cxxopts::value<double>()->default_value(s(d.balance)))
      ("offset-base", "what the mixture is over: zero (the next offset, the paper's) or cv (its deviation from the "
       "agent's last observed offset: an unsure model forecasts constant velocity)",
       cxxopts::value<std::string>()->default_value(Name(d.offset_base)))
      ("edge-frame", "the network's edge features: world ([p_i - p_j, v_i - v_j], the paper's) or agent (the same "
       "in agent i's frame: its heading along x; docs/MODEL.md)", cxxopts::value<std::string>()->default_value(Name(d.edge_frame)))
      ("log-sigma-min", "floor of log sigma", cxxopts::value<double>()->default_value(s(d.log_sigma_min)))
      ("neighborhood", "radius:METRES or all", cxxopts::value<std::string>()->default_value(d.neighborhood.ToString()));
}

void ApplyModelFlags(const cxxopts::ParseResult& a, ModelOptions& o) {
  o.variant = ParseName<Variant>(kVariantNames, a["variant"].as<std::string>(), "--variant");
  o.modes = a["modes"].as<int>();
  o.mode_dim = a["mode-dim"].as<int>();
  o.embed = o.mode_dim;
  o.hidden = a["hidden"].as<int>();
  o.components = a["components"].as<int>();
  o.tau = a["tau"].as<double>();
  o.eps2 = a["eps2"].as<double>();
  o.lambda = a["lambda"].as<double>();
  o.beta = a["beta"].as<double>();
  o.log_sigma_min = a["log-sigma-min"].as<double>();
  o.offset_base = ParseName<OffsetBase>(kOffsetBaseNames, a["offset-base"].as<std::string>(), "--offset-base");
  o.edge_frame = ParseReferenceFrame(a["edge-frame"].as<std::string>(), "--edge-frame");
  o.social_feature =
      ParseName<SocialFeature>(kSocialFeatureNames, a["social-feature"].as<std::string>(), "--social-feature");
  o.social_membership = ParseName<SocialMembership>(kSocialMembershipNames, a["social-membership"].as<std::string>(),
                                                   "--social-membership");
  o.social_detach = a.count("social-detach") > 0;
  o.balance = a["balance"].as<double>();
  o.neighborhood = Neighborhood::ParseModelRule(a["neighborhood"].as<std::string>());
  if (o.variant == Variant::kV3 || o.variant == Variant::kV5) o.beta = 0;  // ablations without the social loss
  o.Check();
}

void AddSingleForecastFlag(cxxopts::Options& opts) {
  opts.add_options()("single",
                     "how the one forecast (K = 1) is made: mode (the most probable component's mean, fed back; the "
                     "paper's V2), mixture-mean (the mixture's mean, fed back; best on val), mean (of the K samples), likely (the sample the "
                     "model finds most probable), medoid (the sample closest to the others); docs/MODEL.md. eval also "
                     "takes all: every one from the same draws",
                     cxxopts::value<std::string>()->default_value(Name(kDefaultSingleForecast)));
}

SingleForecast SingleForecastOf(const cxxopts::ParseResult& args) {
  return ParseSingleForecast(args["single"].as<std::string>());
}

void AddSampleSpreadFlag(cxxopts::Options& opts) {
  opts.add_options()("sample-sigma-scale",
                     "multiply each drawn offset's sigma by this (default: the checkpoint's, 1 as trained)",
                     cxxopts::value<double>());
}

void ApplySampleSpreadFlag(const cxxopts::ParseResult& args, Predictor& model) {
  if (args.count("sample-sigma-scale")) model.SetSampleSigmaScale(args["sample-sigma-scale"].as<double>());
}

std::string FormatDuration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ldh %02ldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%ldm %02lds", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

}  // namespace modescope
