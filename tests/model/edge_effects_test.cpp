// What one edge does to the agent's forecast (model/edge_effects.h).
#include <catch2/catch.hpp>
#include <cmath>

#include "base/user_error.h"
#include "model/edge_effects.h"
#include "model/evaluate.h"
#include "model/internal/predictor_impl.h"
#include "model/data/scene.h"
#include "tests/test_util.h"

using namespace modescope;
using modescope::test::MakeWalkWindow;

namespace {

// The window with only the listed agents, in that order.
Window Keep(const Window& w, const std::vector<int>& agents) {
  Window out = w;
  out.ped_ids.clear();
  out.pos_m.clear();
  out.offset_m.clear();
  for (int a : agents) {
    out.ped_ids.push_back(w.ped_ids[a]);
    const size_t from = static_cast<size_t>(a) * w.num_steps * 2, to = from + w.num_steps * 2;
    out.pos_m.insert(out.pos_m.end(), w.pos_m.begin() + from, w.pos_m.begin() + to);
    out.offset_m.insert(out.offset_m.end(), w.offset_m.begin() + from, w.offset_m.begin() + to);
  }
  return out;
}

std::vector<float> AgentForecast(const Futures& f, int agent) {
  return std::vector<float>(f.most_likely_m.begin() + agent * f.pred_steps * 2,
                            f.most_likely_m.begin() + (agent + 1) * f.pred_steps * 2);
}

void CheckClose(const std::vector<float>& a, const std::vector<float>& b, double margin) {
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) CHECK(a[i] == Approx(b[i]).margin(margin));
}

// Two walkers meeting head-on: within the 4 m radius from step 4 on.
Window Meeting() { return MakeWalkWindow({{0, 0}, {6, 0.5f}}, {{0.4f, 0}, {-0.4f, 0.05f}}); }

}  // namespace

TEST_CASE("Effects: the edge's counterfactuals are the single-forecast path's own forecasts", "[model]") {
  const Window both = Meeting();
  // The paper's features and the agent-frame ones (--edge-frame agent) take the same paths.
  for (const auto& [base, frame] : std::vector<std::pair<OffsetBase, ReferenceFrame>>{{OffsetBase::kZero, ReferenceFrame::kWorld},
                                                                {OffsetBase::kCv, ReferenceFrame::kWorld},
                                                                {OffsetBase::kZero, ReferenceFrame::kAgent}}) {
    ModelOptions o;
    o.offset_base = base;
    o.edge_frame = frame;
    Predictor model(o, 3);
    const auto effects = EdgeEffects(model, {&both});
    REQUIRE(effects.size() == 1);
    REQUIRE(effects[0].size() == 2);  // 0 -> 1 and 1 -> 0
    for (const EdgeEffect& e : effects[0]) {
      INFO("offset base " << Name(base) << ", edge frame " << Name(frame) << ", agent " << e.agent);
      REQUIRE(e.forecast_m.size() == static_cast<size_t>(o.modes + 2));
      // As the model has it: the joint single forecast of the two.
      CheckClose(e.forecast_m[AsModelledIndex(o.modes)], AgentForecast(model.Sample({&both}, 1, 1)[0], e.agent), 1e-5);
      // The neighbour left out: with two agents, the agent's forecast alone in its window.
      const Window alone = Keep(both, {e.agent});
      CheckClose(e.forecast_m[LeftOutIndex(o.modes)], AgentForecast(model.Sample({&alone}, 1, 1)[0], 0), 1e-5);
      // The neighbour matters: its edge moves the forecast.
      double moved = 0;
      for (size_t i = 0; i < e.forecast_m[0].size(); ++i)
        moved = std::max(moved, std::abs(double(e.forecast_m[AsModelledIndex(o.modes)][i]) - e.forecast_m[LeftOutIndex(o.modes)][i]));
      CHECK(moved > 1e-4);
    }
  }
}

TEST_CASE("Effects: a mode whose pattern row is zero adds nothing: its forecast is the left-out one", "[model]") {
  const Window w = MakeWalkWindow({{0, 0}, {3, 0.5f}, {1, 2}}, {{0.4f, 0}, {-0.4f, 0.05f}, {0.1f, -0.3f}});
  ModelOptions o;
  Predictor model(o, 5);
  const int silent = 1;
  {
    // FC(G -> R) of a one-hot mode g is its weight column plus the bias: zero it for g.
    torch::NoGradGuard no_grad;
    auto params = ImplOf(model).net->named_parameters();
    auto weight = params["pattern_embed.weight"], bias = params["pattern_embed.bias"];
    weight.select(1, silent).copy_(-bias);
  }
  const auto effects = EdgeEffects(model, {&w});
  REQUIRE(!effects[0].empty());
  for (const EdgeEffect& e : effects[0]) {
    // To float precision: the counterfactuals are rows of one product, and a row's last bit may
    // depend on its place among them (OpenBLAS's kernels for the remainder rows).
    CheckClose(e.forecast_m[silent], e.forecast_m[LeftOutIndex(o.modes)], 1e-5);
    double moved = 0;
    for (size_t i = 0; i < e.forecast_m[0].size(); ++i)
      moved = std::max(moved, std::abs(double(e.forecast_m[0][i]) - e.forecast_m[LeftOutIndex(o.modes)][i]));
    CHECK(moved > 1e-4);
  }
}

TEST_CASE("Effects: relabelling the modes permutes the counterfactuals and nothing else", "[model]") {
  const Window w = MakeWalkWindow({{0, 0}, {3, 0.5f}, {1, 2}}, {{0.4f, 0}, {-0.4f, 0.05f}, {0.1f, -0.3f}});
  ModelOptions o;
  Predictor plain(o, 7);
  Predictor relabelled(o, 7);
  const std::vector<int> order = {2, 0, 1};
  relabelled.SetModeOrder(order);
  const auto a = EdgeEffects(plain, {&w})[0], b = EdgeEffects(relabelled, {&w})[0];
  REQUIRE(a.size() == b.size());
  REQUIRE(!a.empty());
  for (size_t k = 0; k < a.size(); ++k) {
    CHECK(a[k].agent == b[k].agent);
    CHECK(a[k].neighbor == b[k].neighbor);
    CHECK(order[b[k].mode] == a[k].mode);  // reported mode m is network mode order[m]
    // To float precision (see above): reported mode m sits in another row than network mode order[m].
    for (int m = 0; m < o.modes; ++m) CheckClose(b[k].forecast_m[m], a[k].forecast_m[order[m]], 1e-5);
    CheckClose(b[k].forecast_m[LeftOutIndex(o.modes)], a[k].forecast_m[LeftOutIndex(o.modes)], 1e-5);
    CheckClose(b[k].forecast_m[AsModelledIndex(o.modes)], a[k].forecast_m[AsModelledIndex(o.modes)], 1e-5);
  }
}

TEST_CASE("Effects: a window with one agent has no edges; far agents none; no modes, a clear error", "[model]") {
  ModelOptions o;
  Predictor model(o, 1);
  const Window one = Keep(Meeting(), {0});
  const Window far = MakeWalkWindow({{0, 0}, {40, 40}}, {{0.4f, 0}, {-0.4f, 0}});
  const auto effects = EdgeEffects(model, {&one, &far});
  REQUIRE(effects.size() == 2);
  CHECK(effects[0].empty());
  CHECK(effects[1].empty());
  ModelOptions attention;
  attention.variant = Variant::kV4;
  CHECK_THROWS_WITH(EdgeEffects(Predictor(attention, 1), {&one}), Catch::Contains("discrete modes"));
}

TEST_CASE("Alone (eval --alone): every neighbour left out is each edge's left-out counterfactual; a model whose "
          "edges add nothing forecasts the same alone", "[model]") {
  const Window w = MakeWalkWindow({{0, 0}, {3, 0.5f}, {1, 2}}, {{0.4f, 0}, {-0.4f, 0.05f}, {0.1f, -0.3f}});
  const Window pair = Meeting();
  ModelOptions o;
  Predictor model(o, 5);
  // Two agents: the agent alone is its one edge's left-out forecast, on the same single-forecast path.
  const auto effects = EdgeEffects(model, {&pair})[0];
  const auto alone = SampleWindows(model, {pair}, 1, 1, 64, kDefaultSingleForecast, NoEdges());
  REQUIRE(effects.size() == 2);
  for (const EdgeEffect& e : effects)
    CheckClose(AgentForecast(alone[0], e.agent), e.forecast_m[LeftOutIndex(o.modes)], 1e-5);
  // The neighbours matter to this model ...
  const auto with = SampleWindows(model, {w}, 4, 3), without = SampleWindows(model, {w}, 4, 3, 64,
                                                                             kDefaultSingleForecast, NoEdges());
  double moved = 0;
  for (size_t i = 0; i < with[0].pos_m.size(); ++i)
    moved = std::max(moved, std::abs(double(with[0].pos_m[i]) - without[0].pos_m[i]));
  CHECK(moved > 1e-4);
  // ... and not at all once every mode's pattern is zero: every sample and the single forecast alone
  // are as modelled (the draws are the same).
  {
    torch::NoGradGuard no_grad;
    auto params = ImplOf(model).net->named_parameters();
    auto weight = params["pattern_embed.weight"], bias = params["pattern_embed.bias"];
    for (int g = 0; g < o.modes; ++g) weight.select(1, g).copy_(-bias);
  }
  const auto silent = SampleWindows(model, {w}, 4, 3), silent_alone = SampleWindows(model, {w}, 4, 3, 64,
                                                                                   kDefaultSingleForecast, NoEdges());
  CheckClose(silent[0].pos_m, silent_alone[0].pos_m, 1e-5);
  CheckClose(silent[0].most_likely_m, silent_alone[0].most_likely_m, 1e-5);
  const auto silent_effects = EdgeEffects(model, {&w});
  REQUIRE(!silent_effects[0].empty());
  for (const EdgeEffect& e : silent_effects[0])
    CheckClose(e.forecast_m[AsModelledIndex(o.modes)], e.forecast_m[LeftOutIndex(o.modes)], 1e-5);
}
