// Golden numbers: a short training on a fixed slice of each set's training windows, and the
// shipped zara1 model's samples and modes on one window, against the values committed in
// tests/golden/golden.json. Any change to the numbers fails here; a change meant to move them
// re-blesses the file with scripts/bless_goldens.sh in the same commit, saying why.
// Runs on the portable numerical path only (golden_main.cpp puts it there, model/numerics.h),
// where the values are the same on every x86-64 CPU with AVX2.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/reference_partition.h"
#include "base/atomic_file.h"
#include "base/digest.h"
#include "model/internal/predictor_impl.h"
#include "model/internal/train_step.h"
#include "model/numerics.h"
#include "model/predictor.h"
#include "model/data/scene.h"

namespace modescope {
namespace {

const std::string kGoldenPath = MODESCOPE_GOLDEN_FILE;
const std::string kData = std::string(MODESCOPE_ASSETS_DIR) + "/data/eth_ucy";
constexpr int kWindows = 32, kBatch = 8, kSteps = 24;

// A double exactly, as C's hexadecimal float: equal strings mean equal bits.
std::string Exact(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

// One training case: a set's first kWindows training windows, kSteps RMSprop steps of kBatch
// consecutive windows (the slice cycled), the draws fixed by the step number.
struct TrainCase {
  const char* name;
  const char* set;
  void (*options)(ModelOptions&);
  bool rotate = false;
  bool free_run = false;
  double rollout = 0;  // the rollout term's weight
};

const TrainCase kCases[] = {
    {"eth-paper-rotate", "eth", [](ModelOptions&) {}, true, false},
    {"hotel-shared-soft-detach-balance", "hotel",
     [](ModelOptions& o) {
       o.social_feature = SocialFeature::kShared;
       o.social_membership = SocialMembership::kSoft;
       o.social_detach = true;
       o.balance = 1;
     },
     true, false},
    {"univ-hard", "univ", [](ModelOptions& o) { o.social_membership = SocialMembership::kHard; }, false, false},
    {"zara1-anchor", "zara1",
     [](ModelOptions& o) {
       o.social_feature = SocialFeature::kShared;
       o.social_membership = SocialMembership::kSoft;
       o.anchor = 1;
     },
     false, false},
    {"zara2-free-run-rotate", "zara2", [](ModelOptions&) {}, true, true},
    {"hotel-cv-rollout-rotate", "hotel", [](ModelOptions& o) { o.offset_base = OffsetBase::kCv; }, true, false, 1.0},
};

struct TrainRecord {
  std::vector<std::array<double, 3>> steps;  // mdn, social, |grad|
  std::string weights;
};

// `nudge`: the first initial weight moved by one ulp (the goldens must see it).
TrainRecord RunCase(const TrainCase& c, bool nudge = false) {
  ModelOptions o;
  c.options(o);
  const std::string train_dir = kData + "/" + c.set + "/train";
  if (o.anchor > 0) o.reference = FitReferencePartition(EdgeDescriptors(LoadScenes(train_dir), o.neighborhood), o.modes, 1);
  std::vector<Window> windows = BuildFolderWindows(train_dir, o.window);
  REQUIRE(windows.size() >= static_cast<size_t>(kWindows));
  windows.resize(kWindows);
  Predictor model(o, 1);
  auto& net = ImplOf(model).net;
  if (nudge) {
    torch::NoGradGuard no_grad;
    auto p = net->parameters().front();
    float* w = p.data_ptr<float>();
    w[0] = std::nextafter(w[0], w[0] > 0 ? 2 * w[0] + 1 : 2 * w[0] - 1);
  }
  net->train();
  torch::optim::RMSprop optimizer(net->parameters(), torch::optim::RMSpropOptions(1e-3));
  TrainRecord r;
  for (int step = 0; step < kSteps; ++step) {
    std::vector<const Window*> chunk;
    internal::BatchDraws draws;
    for (int j = 0; j < kBatch; ++j) {
      chunk.push_back(&windows[(step * kBatch + j) % kWindows]);
      draws.noise_seed.push_back(1000u * step + j);
      if (c.rotate) draws.radians.push_back(0.7 * step + 0.3 * j);
    }
    draws.free_run = c.free_run && step % 2 == 1;
    const internal::StepResult s = internal::TrainStep(net, optimizer, chunk, draws, {o.beta, o.anchor, c.rollout}, 10.0, nullptr,
                                                       false);
    r.steps.push_back({s.mdn, s.social, s.grad_norm});
  }
  r.weights = model.WeightsDigest();
  return r;
}

nlohmann::ordered_json ToJson(const TrainRecord& r) {
  nlohmann::ordered_json j;
  j["steps"] = nlohmann::ordered_json::array();
  for (const auto& s : r.steps) j["steps"].push_back({Exact(s[0]), Exact(s[1]), Exact(s[2])});
  j["weights_sha256"] = r.weights;
  return j;
}

// The shipped zara1 model on the first window of zara1's test split: 20 samples with seed 7 and
// the single forecast; every edge's mode distribution at the window's last observed step.
nlohmann::ordered_json SampleAndModes() {
  const Predictor model = Predictor::Load(std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt");
  const std::vector<Window> windows = BuildFolderWindows(kData + "/zara1/test", model.Options().window);
  REQUIRE(!windows.empty());
  const Window& w = windows.front();
  const Futures f = model.Sample({&w}, 20, 7).front();
  Sha256 samples, single;
  samples.Update(f.pos_m.data(), f.pos_m.size() * sizeof(float));
  single.Update(f.most_likely_m.data(), f.most_likely_m.size() * sizeof(float));
  nlohmann::ordered_json j;
  j["sample"] = {{"first_position", {Exact(f.At(0, 0, 0, 0)), Exact(f.At(0, 0, 0, 1))}},
                 {"samples_sha256", samples.HexDigest()},
                 {"single_sha256", single.HexDigest()}};
  const int last = model.Options().window.obs_steps - 1;
  std::vector<Eigen::Vector2d> pos, off;
  for (int a = 0; a < w.NumAgents(); ++a) {
    pos.emplace_back(w.Pos(a, last, 0), w.Pos(a, last, 1));
    off.emplace_back(w.Offset(a, last, 0), w.Offset(a, last, 1));
  }
  Sha256 probs;
  nlohmann::ordered_json modes = nlohmann::ordered_json::array();
  for (const EdgeMode& e : model.EdgeModes(pos, off)) {
    probs.Update(e.probs.data(), e.probs.size() * sizeof(float));
    modes.push_back(e.mode);
  }
  j["modes"] = {{"edge_modes", modes}, {"probs_sha256", probs.HexDigest()}};
  return j;
}

nlohmann::ordered_json Everything() {
  nlohmann::ordered_json j;
  j["about"] = "golden numbers of the portable path; re-bless with scripts/bless_goldens.sh (tests/golden/golden_test.cpp)";
  for (const TrainCase& c : kCases) j["train"][c.name] = ToJson(RunCase(c));
  const auto sm = SampleAndModes();
  j["sample"] = sm["sample"];
  j["modes"] = sm["modes"];
  return j;
}

bool Blessing() {
  const char* v = std::getenv("MODESCOPE_BLESS_GOLDEN");
  return v && std::string(v) == "1";
}

nlohmann::ordered_json Committed() {
  std::ifstream in(kGoldenPath);
  REQUIRE(in);
  return nlohmann::ordered_json::parse(in);
}

}  // namespace

TEST_CASE("the golden numbers run on the portable path", "[golden]") {
  const auto missing = MissingEnvironment(NumericPath::kPortable);
  std::string names;
  for (const auto& [name, value] : missing) names += " " + name + "=" + value;
  INFO("set by golden_main.cpp; missing:" << names);
  REQUIRE(missing.empty());
}

TEST_CASE("training, sampling and modes give the committed golden numbers", "[golden]") {
  REQUIRE(MissingEnvironment(NumericPath::kPortable).empty());
  const auto now = Everything();
  if (Blessing()) {
    WriteFileAtomically(kGoldenPath, now.dump(1) + "\n");
    WARN("blessed " << kGoldenPath);
    return;
  }
  const auto golden = Committed();
  for (const TrainCase& c : kCases) {
    INFO("training case " << c.name);
    CHECK(now["train"][c.name].dump() == golden["train"][c.name].dump());
  }
  CHECK(now["sample"].dump() == golden["sample"].dump());
  CHECK(now["modes"].dump() == golden["modes"].dump());
}

TEST_CASE("a one-ulp change to one initial weight fails the golden training", "[golden]") {
  REQUIRE(MissingEnvironment(NumericPath::kPortable).empty());
  if (Blessing()) return;
  const auto golden = Committed();
  const TrainCase& c = kCases[0];
  const auto nudged = ToJson(RunCase(c, /*nudge=*/true));
  CHECK(nudged["weights_sha256"] != golden["train"][c.name]["weights_sha256"]);
}

}  // namespace modescope
