#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "base/user_error.h"
#include "model/internal/mdn.h"
#include "model/internal/mode_choice.h"
#include "model/internal/predictor_impl.h"
#include "model/predictor.h"
#include "model/trainer.h"
#include "tests/test_util.h"

using namespace modescope;
using namespace modescope::internal;
using modescope::test::MakeWalkWindow;

namespace {

Window ThreeWalkers() {
  return MakeWalkWindow({{0, 0}, {1.5f, 0.5f}, {3, -1}}, {{0.4f, 0}, {-0.3f, 0.1f}, {0.1f, 0.35f}});
}

}  // namespace

TEST_CASE("MDN: negative log-likelihood equals a hand-computed mixture", "[model]") {
  // B = 2: alpha = (0.25, 0.75), mu = (0,0), (1,-1), sigma = (1, 2), (0.5, 0.5); y = (0.5, -0.5).
  auto raw = torch::tensor({std::log(0.25), std::log(0.75), 0.0, 0.0, 1.0, -1.0, 0.0, std::log(2.0), std::log(0.5),
                            std::log(0.5)},
                           torch::kDouble);
  Mixture m = SplitMixture(raw, 2, /*log_sigma_min=*/-30.0);
  auto y = torch::tensor({0.5, -0.5}, torch::kDouble);
  auto gauss = [](double x, double mu, double s) { return std::exp(-0.5 * std::pow((x - mu) / s, 2)) / (std::sqrt(2 * M_PI) * s); };
  const double p = 0.25 * gauss(0.5, 0, 1) * gauss(-0.5, 0, 2) + 0.75 * gauss(0.5, 1, 0.5) * gauss(-0.5, -1, 0.5);
  CHECK(MixtureNll(m, y).item<double>() == Approx(-std::log(p)).epsilon(1e-9));
  // The most likely component's mean and the mixture mean.
  CHECK(MostLikelyMean(m)[0].item<double>() == Approx(1.0));
  CHECK(MixtureMean(m)[1].item<double>() == Approx(-0.75));
  // The sigma floor: a very negative raw log sigma stays above the floor.
  auto tiny = raw.clone();
  tiny[6] = -50.0;
  CHECK(SplitMixture(tiny, 2, -4.0).log_sigma[0][0].item<double>() >= -4.0);
}

TEST_CASE("Gumbel straight-through: one-hot forward, gradient flows, frequencies follow p", "[model]") {
  auto gen = MakeGenerator(11);
  const std::vector<double> p = {0.2, 0.5, 0.3};
  auto logits = torch::log(torch::tensor(p)).repeat({20000, 1}).requires_grad_(true);
  auto y = GumbelStraightThrough(logits, /*tau=*/0.5, gen);
  CHECK((y.detach().sum(1) - 1).abs().max().item<double>() < 1e-6);
  CHECK(((y.detach() == 0) | (y.detach() - 1).abs().lt(1e-6)).all().item<bool>());
  (y * torch::arange(3, torch::kFloat)).sum().backward();
  CHECK(logits.grad().abs().sum().item<double>() > 0);
  auto freq = y.detach().mean(0);
  for (int g = 0; g < 3; ++g) CHECK(freq[g].item<double>() == Approx(p[g]).margin(0.015));
}

TEST_CASE("Gumbel straight-through: the fused log-softmax and draw equal the two calls, value and gradient", "[model]") {
  torch::manual_seed(4);
  auto scores0 = torch::randn({50, 3}, torch::kDouble);
  // Weights on both outputs, so the gradient through log p and through the straight-through path both count.
  auto w_chosen = torch::randn({50, 3}, torch::kDouble), w_log_p = torch::randn({50, 3}, torch::kDouble);
  auto run = [&](bool fused) {
    auto gen = MakeGenerator(21);
    auto scores = scores0.clone().requires_grad_(true);
    torch::Tensor log_p, chosen;
    if (fused) {
      std::tie(log_p, chosen) = LogSoftmaxAndGumbelStraightThrough(scores, 0.5, gen);
    } else {
      log_p = torch::log_softmax(scores, -1);
      chosen = GumbelStraightThrough(log_p, 0.5, gen);
    }
    ((chosen * w_chosen).sum() + (log_p * w_log_p).sum()).backward();
    return std::vector<torch::Tensor>{log_p.detach(), chosen.detach(), scores.grad()};
  };
  const auto fused = run(true), plain = run(false);
  for (size_t i = 0; i < fused.size(); ++i) {
    INFO("output " << i << " (log p, chosen, d scores)");
    CHECK(torch::allclose(fused[i], plain[i], 1e-12, 1e-12));
  }
  CHECK(fused[2].abs().sum().item<double>() > 0);
}

TEST_CASE("Edges: the radius rule and presence over steps give the hand-listed edges, in order", "[model]") {
  // Three agents over three steps (x, y in metres); agent 2 is absent at step 1.
  auto pos = torch::tensor({0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f,     // agent 0 stays at the origin
                            3.0f, 0.0f, 5.0f, 0.0f, 2.0f, 2.0f,     // agent 1: 3 m, 5 m, sqrt(8) m away
                            0.0f, 3.9f, 0.0f, 1.0f, 0.0f, 4.0f})    // agent 2: 3.9 m, (absent), exactly 4 m
                 .view({3, 3, 2});
  auto present = torch::ones({3, 3}, torch::kBool);
  present[2][1] = false;
  auto pair_i = torch::tensor(std::vector<int64_t>{0, 1, 0, 2, 1, 2});
  auto pair_j = torch::tensor(std::vector<int64_t>{1, 0, 2, 0, 2, 1});
  const Edges e = EdgesOverSteps(pos, pair_i, pair_j, present, Neighborhood{});  // radius 4 m, strict
  // Step 0: 0-1 (3 m), 0-2 (3.9 m), 1-2 (5 m, no). Step 1: 0-1 is 5 m; agent 2 absent. Step 2: 0-1 (2.83 m),
  // 0-2 at exactly 4 m is out, 1-2 (sqrt(8) m) in.
  const std::vector<int64_t> agent = {0, 1, 0, 2, 0, 1, 1, 2}, neighbor = {1, 0, 2, 0, 1, 0, 2, 1},
                             step = {0, 0, 0, 0, 2, 2, 2, 2};
  auto list = [](const torch::Tensor& t) { return std::vector<int64_t>(t.data_ptr<int64_t>(), t.data_ptr<int64_t>() + t.numel()); };
  CHECK(list(e.agent) == agent);
  CHECK(list(e.neighbor) == neighbor);
  CHECK(list(e.step) == step);
  // One step as [N, 2]: step index 0; the "all" rule keeps every present pair.
  Neighborhood all;
  all.kind = NeighborhoodKind::kAll;
  CHECK(EdgesOverSteps(pos.select(1, 1), pair_i, pair_j, torch::Tensor(), all).agent.size(0) == 6);
  CHECK(list(EdgesOverSteps(pos.select(1, 2), pair_i, pair_j, torch::Tensor(), Neighborhood{}).agent) ==
        std::vector<int64_t>{0, 1, 1, 2});
}

TEST_CASE("Edges: agent-frame features are [d, w] in the agent's heading frame, hand-computed", "[model]") {
  // Agent 0 at the origin walking north; agent 1 at (1, 2) walking east; agent 2 standing at (3, 0).
  auto pos = torch::tensor({0.0f, 0.0f, 1.0f, 2.0f, 3.0f, 0.0f}).view({3, 2});
  auto off = torch::tensor({0.0f, 0.5f, 0.3f, 0.0f, 0.01f, 0.0f}).view({3, 2});
  Edges e;
  e.agent = torch::tensor(std::vector<int64_t>{0, 2});
  e.neighbor = torch::tensor(std::vector<int64_t>{1, 0});
  e.step = torch::zeros({2}, torch::kLong);
  auto row = [](const torch::Tensor& f, int i) { return std::vector<float>(f[i].data_ptr<float>(), f[i].data_ptr<float>() + 4); };
  // World (the paper's): d = p_i - p_j, w = v_i - v_j.
  const auto world = EdgeFeatures(e, pos, off, ReferenceFrame::kWorld);
  CHECK(row(world, 0) == std::vector<float>{-1, -2, -0.3f, 0.5f});
  // 0 -> 1: heading (0, 1), its left (-1, 0): d = (-1, -2) is 2 m behind and 1 m to the right's
  // opposite (left coordinate +1); w = (-0.3, 0.5) is 0.5 along, 0.3 left.
  const auto agent = EdgeFeatures(e, pos, off, ReferenceFrame::kAgent);
  const std::vector<float> r0 = row(agent, 0), r2 = row(agent, 1);
  const std::vector<float> want0 = {-2, 1, 0.5f, 0.3f};
  for (int k = 0; k < 4; ++k) CHECK(r0[k] == Approx(want0[k]).margin(1e-6));
  // 2 -> 0: agent 2 stands (0.01 m per step), so its x points at its neighbour, (-1, 0): d = (3, 0)
  // is -3 along and 0 left; w = (0.01, -0.5) is -0.01 along and 0.5 left.
  const std::vector<float> want2 = {-3, 0, -0.01f, 0.5f};
  for (int k = 0; k < 4; ++k) CHECK(r2[k] == Approx(want2[k]).margin(1e-6));
}

TEST_CASE("Edges: agent-frame features do not turn with the scene; their gradient matches finite differences", "[model]") {
  torch::manual_seed(3);
  auto pos = (torch::rand({4, 3, 2}, torch::kDouble) * 4).requires_grad_(true);
  auto off = (torch::rand({4, 3, 2}, torch::kDouble) - 0.5).requires_grad_(true);
  auto pair_i = torch::tensor(std::vector<int64_t>{0, 1, 2, 3, 0, 2});
  auto pair_j = torch::tensor(std::vector<int64_t>{1, 0, 3, 2, 2, 0});
  Neighborhood all;
  all.kind = NeighborhoodKind::kAll;
  const Edges e = EdgesOverSteps(pos.detach(), pair_i, pair_j, torch::Tensor(), all);
  REQUIRE(e.agent.size(0) == 18);
  // Turned by 37 degrees about the origin: the agent frame's features stay, the world's turn.
  const double a = 37 * M_PI / 180;
  auto rot = torch::tensor({std::cos(a), std::sin(a), -std::sin(a), std::cos(a)}, torch::kDouble).view({2, 2});  // x R^T
  auto turned = [&](const torch::Tensor& x) { return x.detach().matmul(rot); };
  const auto f = EdgeFeatures(e, pos.detach(), off.detach(), ReferenceFrame::kAgent);
  const auto g = EdgeFeatures(e, turned(pos), turned(off), ReferenceFrame::kAgent);
  CHECK((f - g).abs().max().item<double>() < 1e-12);
  const auto fw = EdgeFeatures(e, pos.detach(), off.detach(), ReferenceFrame::kWorld);
  const auto gw = EdgeFeatures(e, turned(pos), turned(off), ReferenceFrame::kWorld);
  CHECK((fw - gw).abs().max().item<double>() > 0.1);
  // d(sum(weights * features)) against central differences, in pos and in off.
  auto weights = torch::rand({18, 4}, torch::kDouble);
  auto loss = [&](const torch::Tensor& p, const torch::Tensor& o) {
    return (EdgeFeatures(e, p, o, ReferenceFrame::kAgent) * weights).sum();
  };
  loss(pos, off).backward();
  const double h = 1e-6;
  for (torch::Tensor* x : {&pos, &off}) {
    auto flat = x->detach().reshape({-1});
    auto grad = x->grad().reshape({-1});
    for (int64_t k = 0; k < flat.numel(); ++k) {
      auto up = flat.clone(), down = flat.clone();
      up[k] += h;
      down[k] -= h;
      const bool is_pos = x == &pos;
      const double lu = is_pos ? loss(up.view({4, 3, 2}), off.detach()).item<double>() : loss(pos.detach(), up.view({4, 3, 2})).item<double>();
      const double ld = is_pos ? loss(down.view({4, 3, 2}), off.detach()).item<double>() : loss(pos.detach(), down.view({4, 3, 2})).item<double>();
      INFO((is_pos ? "pos " : "offset ") << k);
      CHECK(grad[k].item<double>() == Approx((lu - ld) / (2 * h)).margin(1e-6));
    }
  }
}

TEST_CASE("Network: --edge-frame agent trains, is stored in the checkpoint and changes the modes", "[model]") {
  ModelOptions o;
  o.edge_frame = ReferenceFrame::kAgent;
  CHECK(ModelOptions::FromJson(o.ToJson(), "test").edge_frame == ReferenceFrame::kAgent);
  CHECK(ModelOptions{}.ToJson().find("edge_frame") == std::string::npos);  // the paper's: older digests stay
  std::string bad = o.ToJson();
  bad.replace(bad.find("\"agent\""), 7, "\"north\"");
  CHECK_THROWS_WITH(ModelOptions::FromJson(bad, "x.pt"), Catch::Contains("x.pt: edge frame"));
  // The same weights read the same scene two ways: the modes differ (the features do).
  Predictor agent(o, 4), world(ModelOptions{}, 4);
  std::vector<Eigen::Vector2d> pos = {{0, 0}, {1, 2}, {3, 0}}, off = {{0, 0.5}, {0.3, 0}, {-0.2, 0.1}};
  const auto ma = agent.EdgeModes(pos, off), mw = world.EdgeModes(pos, off);
  REQUIRE(ma.size() == mw.size());
  double differ = 0;
  for (size_t k = 0; k < ma.size(); ++k)
    for (size_t g = 0; g < ma[k].probs.size(); ++g) differ = std::max(differ, double(std::abs(ma[k].probs[g] - mw[k].probs[g])));
  CHECK(differ > 1e-4);
  // A training pass is finite and reaches the edge layers.
  const Window w1 = ThreeWalkers();
  Batch b = MakeBatch({&w1});
  auto& net = ImplOf(agent).net;
  net->train();
  auto gen = MakeGenerator(2);
  auto out = net->ForwardTeacher(b, gen, false);
  (out.mdn + o.beta * out.social).backward();
  CHECK(std::isfinite(out.mdn.item<double>()));
  for (const auto& p : net->named_parameters())
    if (p.key().rfind("edge_embed", 0) == 0 && p.key().find("bias") == std::string::npos)
      CHECK(p.value().grad().abs().sum().item<double>() > 0);
}

TEST_CASE("Network: a pedestrian outside the radius changes nothing for the agent", "[model]") {
  Predictor model(ModelOptions{}, 5);
  const Window near = ThreeWalkers();
  // The same three plus one walking in parallel 40 m away (never within 4 m).
  Window far = MakeWalkWindow({{0, 0}, {1.5f, 0.5f}, {3, -1}, {0, 40}}, {{0.4f, 0}, {-0.3f, 0.1f}, {0.1f, 0.35f}, {0.4f, 0}});
  const Futures a = model.Sample({&near}, 4, 9)[0];
  const Futures b = model.Sample({&far}, 4, 9)[0];
  for (int agent = 0; agent < 3; ++agent) {
    for (int t = 0; t < a.pred_steps; ++t) {
      for (int xy = 0; xy < 2; ++xy) CHECK(a.MostLikely(agent, t, xy) == Approx(b.MostLikely(agent, t, xy)).margin(1e-5));
    }
  }
  // The far pedestrian has no edge at all.
  std::vector<Eigen::Vector2d> pos = {{0, 0}, {1, 1}, {0, 40}}, off = {{0.4, 0}, {-0.3, 0}, {0.4, 0}};
  for (const EdgeMode& e : model.EdgeModes(pos, off)) {
    CHECK(e.agent != 2);
    CHECK(e.neighbor != 2);
  }
  CHECK(model.EdgeModes(pos, off).size() == 2);
}

TEST_CASE("Network: permuting agents permutes outputs", "[model]") {
  Predictor model(ModelOptions{}, 6);
  const Window w = ThreeWalkers();
  const Window p = MakeWalkWindow({{3, -1}, {0, 0}, {1.5f, 0.5f}}, {{0.1f, 0.35f}, {0.4f, 0}, {-0.3f, 0.1f}});
  // The curvature term depends on the agent index; rebuild it so the permuted agents move identically.
  Window q = p;
  const int perm[3] = {2, 0, 1};  // q's agent k is w's agent perm[k]
  for (int k = 0; k < 3; ++k) {
    for (int t = 0; t < 20; ++t) {
      for (int xy = 0; xy < 2; ++xy) {
        q.pos_m[(k * 20 + t) * 2 + xy] = w.Pos(perm[k], t, xy);
        q.offset_m[(k * 20 + t) * 2 + xy] = w.Offset(perm[k], t, xy);
      }
    }
  }
  const Futures a = model.Sample({&w}, 1, 3)[0];
  const Futures b = model.Sample({&q}, 1, 3)[0];
  for (int k = 0; k < 3; ++k) {
    for (int t = 0; t < a.pred_steps; ++t) {
      for (int xy = 0; xy < 2; ++xy) CHECK(b.MostLikely(k, t, xy) == Approx(a.MostLikely(perm[k], t, xy)).margin(1e-5));
    }
  }
}

TEST_CASE("Network: the loss of a few windows falls far in a few seconds of training", "[model]") {
  ModelOptions o;
  Predictor model(o, 2);
  auto& net = ImplOf(model).net;
  net->train();
  const Window w1 = ThreeWalkers();
  const Window w2 = MakeWalkWindow({{5, 5}, {6, 5.5f}}, {{0.2f, -0.2f}, {0.25f, -0.2f}});
  Batch b = MakeBatch({&w1, &w2});
  torch::optim::RMSprop opt(net->parameters(), torch::optim::RMSpropOptions(1e-3));
  auto gen = MakeGenerator(1);
  double first = 0, last = 0;
  for (int it = 0; it < 150; ++it) {
    auto out = net->ForwardTeacher(b, gen);
    auto loss = out.mdn + o.beta * out.social;
    if (it == 0) first = out.mdn.item<double>();
    last = out.mdn.item<double>();
    opt.zero_grad();
    loss.backward();
    torch::nn::utils::clip_grad_norm_(net->parameters(), 10.0);
    opt.step();
  }
  INFO("first NLL " << first << ", last " << last);
  CHECK(last < first - 3.0);  // nats per predicted offset
}

TEST_CASE("Network: every variant's training pass is finite and reaches the weights it uses", "[model]") {
  const Window w1 = ThreeWalkers();
  Batch b = MakeBatch({&w1});
  for (const Variant variant : {Variant::kV1, Variant::kV3, Variant::kV4, Variant::kV5, Variant::kLstm}) {
    INFO("variant " << Name(variant));
    ModelOptions o;
    o.variant = variant;
    Predictor model(o, 3);
    auto& net = ImplOf(model).net;
    net->train();
    auto gen = MakeGenerator(2);
    for (const bool free_run : {false, true}) {
      net->zero_grad();
      auto out = net->ForwardTeacher(b, gen, free_run);
      (out.mdn + o.beta * out.social).backward();
      CHECK(std::isfinite(out.mdn.item<double>()));
      CHECK(std::isfinite(out.social.item<double>()));
      CHECK((out.social.item<double>() != 0) == (variant == Variant::kV1));
      for (const auto& p : net->named_parameters()) {
        // Three walkers within 4 m: every edge-side weight of the variant takes part; the
        // no-social LSTM keeps the edge layers unused.
        INFO(p.key() << (free_run ? " (free run)" : ""));
        const bool edge_layer = p.key().rfind("edge_embed", 0) == 0 || p.key().rfind("mode_score", 0) == 0 ||
                                p.key().rfind("pattern_embed", 0) == 0;
        if (variant == Variant::kLstm && edge_layer) {
          CHECK(!p.value().grad().defined());
          continue;
        }
        REQUIRE(p.value().grad().defined());
        CHECK(torch::isfinite(p.value().grad()).all().item<bool>());
        if (p.key().find("bias") == std::string::npos) CHECK(p.value().grad().abs().sum().item<double>() > 0);
      }
    }
  }
}

TEST_CASE("Network: the blocked inference path gives the same eta as the social layer", "[model]") {
  Predictor model(ModelOptions{}, 4);
  auto& net = ImplOf(model).net;
  torch::NoGradGuard no_grad;
  auto gen = MakeGenerator(3);
  // More edges than one block (4096), rows hit many times and some never.
  const int64_t edges = 9001, rows = 60;
  auto features = torch::randn({edges, 4}, gen) * 2.0;
  auto rows_of = torch::randint(0, rows - 5, {edges}, gen, torch::kInt64);
  auto reference = net->Social(features, rows_of, rows, /*training=*/false, ModePick::kArgmax, gen).eta;
  auto fast = net->Eta(features, rows_of, rows, ModePick::kArgmax, gen);
  REQUIRE(fast.sizes() == reference.sizes());
  CHECK(torch::allclose(fast, reference, 1e-4, 1e-5));
  CHECK(reference.abs().sum().item<double>() > 0);
  CHECK(fast.narrow(0, rows - 5, 5).abs().sum().item<double>() == 0);
}

TEST_CASE("Network: an edge rule replaces the model's neighbourhood in the rollout", "[model]") {
  Predictor model(ModelOptions{}, 12);
  const Window w = ThreeWalkers();
  // The model's own radius rule written as an edge rule gives the same futures.
  EdgeRule radius = [](const std::vector<Eigen::Vector2d>& pos) {
    std::vector<std::pair<int, int>> pairs;
    for (int i = 0; i < static_cast<int>(pos.size()); ++i)
      for (int j = 0; j < static_cast<int>(pos.size()); ++j)
        if (i != j && (pos[i] - pos[j]).squaredNorm() < 16.0) pairs.emplace_back(i, j);
    return pairs;
  };
  const Futures own = model.Sample({&w}, 3, 5)[0];
  const Futures ruled = model.Sample({&w}, 3, 5, radius)[0];
  REQUIRE(own.pos_m.size() == ruled.pos_m.size());
  for (size_t i = 0; i < own.pos_m.size(); ++i) CHECK(ruled.pos_m[i] == Approx(own.pos_m[i]).margin(1e-5));
  // A rule with no edges makes each agent walk as if alone in its window.
  EdgeRule none = [](const std::vector<Eigen::Vector2d>&) { return std::vector<std::pair<int, int>>{}; };
  const Futures lonely = model.Sample({&w}, 1, 5, none)[0];
  for (int a = 0; a < 3; ++a) {
    Window alone = w;
    alone.ped_ids = {w.ped_ids[a]};
    alone.pos_m.assign(w.pos_m.begin() + a * 40, w.pos_m.begin() + (a + 1) * 40);
    alone.offset_m.assign(w.offset_m.begin() + a * 40, w.offset_m.begin() + (a + 1) * 40);
    const Futures solo = model.Sample({&alone}, 1, 5)[0];
    for (int t = 0; t < solo.pred_steps; ++t) {
      for (int xy = 0; xy < 2; ++xy) CHECK(lonely.MostLikely(a, t, xy) == Approx(solo.MostLikely(0, t, xy)).margin(1e-5));
    }
    CHECK(std::abs(lonely.MostLikely(a, 11, 0) - own.MostLikely(a, 11, 0)) +
              std::abs(lonely.MostLikely(a, 11, 1) - own.MostLikely(a, 11, 1)) > 1e-4);
  }
}

TEST_CASE("Network: the same seed gives the same samples, another seed others", "[model]") {
  Predictor model(ModelOptions{}, 8);
  const Window w = ThreeWalkers();
  const Futures a = model.Sample({&w}, 5, 42)[0];
  const Futures b = model.Sample({&w}, 5, 42)[0];
  const Futures c = model.Sample({&w}, 5, 43)[0];
  CHECK(a.pos_m == b.pos_m);
  CHECK(a.pos_m != c.pos_m);
  CHECK(a.most_likely_m == c.most_likely_m);  // K = 1 rollout is deterministic
}

TEST_CASE("Checkpoint: save and load give identical outputs; bad files give clear errors", "[model]") {
  test::TempDir dir;
  ModelOptions o;
  o.components = 4;  // a non-default option must survive the round trip
  Predictor model(o, 4);
  CheckpointInfo info;
  info.train_set = "zara1";
  info.train_checksum = "0123456789abcdef";
  info.epoch = 7;
  info.val_ade = 0.5;
  model.SetInfo(info);
  const std::string path = dir.Path("m.pt");
  model.Save(path);
  const Predictor loaded = Predictor::Load(path);
  CHECK(loaded.Options().ToJson() == o.ToJson());
  CHECK(loaded.Info().train_set == "zara1");
  CHECK(loaded.Info().epoch == 7);
  const Window w = ThreeWalkers();
  CHECK(model.Sample({&w}, 3, 1)[0].pos_m == loaded.Sample({&w}, 3, 1)[0].pos_m);
  std::vector<Eigen::Vector2d> pos = {{0, 0}, {1, 1}}, off = {{0.4, 0}, {-0.3, 0}};
  CHECK(model.EdgeModes(pos, off)[0].probs == loaded.EdgeModes(pos, off)[0].probs);

  CHECK_THROWS_WITH(Predictor::Load(dir.Path("none.pt")), dir.Path("none.pt") + ": no such checkpoint file");
  // Truncated: the first half of a real checkpoint.
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  test::WriteText(dir.Path("half.pt"), bytes.substr(0, bytes.size() / 2));
  CHECK_THROWS_WITH(Predictor::Load(dir.Path("half.pt")), Catch::Contains("truncated or corrupt"));
  test::WriteText(dir.Path("text.pt"), "0 1 2 3\n");
  CHECK_THROWS_WITH(Predictor::Load(dir.Path("text.pt")), Catch::Contains("not a zip archive"));
  // Foreign: a valid LibTorch archive that is not ours.
  torch::serialize::OutputArchive foreign;
  foreign.write("something", torch::ones({2}));
  foreign.save_to(dir.Path("foreign.pt"));
  CHECK_THROWS_WITH(Predictor::Load(dir.Path("foreign.pt")), Catch::Contains("no format version"));
  // Wrong version.
  torch::serialize::OutputArchive future;
  future.write("modescope_format", c10::IValue(static_cast<int64_t>(99)));
  future.save_to(dir.Path("v99.pt"));
  CHECK_THROWS_WITH(Predictor::Load(dir.Path("v99.pt")), Catch::Contains("format version 99"));
}

TEST_CASE("Batch: RotateWindows turns each window's positions and offsets by its own angle", "[model]") {
  const Window a = MakeWalkWindow({{1, 0}, {0, 2}}, {{0.5f, 0}, {0, -0.25f}});
  const Window b = MakeWalkWindow({{3, 1}, {-1, 1}}, {{0.1f, 0.2f}, {0.3f, 0}});
  Batch batch = MakeBatch({&a, &b});
  const auto pos = batch.pos.clone(), off = batch.offset.clone();
  RotateWindows(batch, {M_PI / 2, 0.0});
  // A quarter turn sends (x, y) to (-y, x); the second window keeps its coordinates.
  const int64_t na = a.NumAgents();
  auto expect_pos = torch::stack({-pos.narrow(0, 0, na).select(2, 1), pos.narrow(0, 0, na).select(2, 0)}, 2);
  auto expect_off = torch::stack({-off.narrow(0, 0, na).select(2, 1), off.narrow(0, 0, na).select(2, 0)}, 2);
  CHECK(torch::allclose(batch.pos.narrow(0, 0, na), expect_pos, 1e-5, 1e-5));
  CHECK(torch::allclose(batch.offset.narrow(0, 0, na), expect_off, 1e-5, 1e-5));
  CHECK(torch::equal(batch.pos.narrow(0, na, b.NumAgents()), pos.narrow(0, na, b.NumAgents())));
  // Distances between agents, hence the radius rule's edges, do not change.
  auto gap = [](const torch::Tensor& p) { return (p[0] - p[1]).norm(2, -1); };
  CHECK(torch::allclose(gap(batch.pos), gap(pos), 1e-5, 1e-5));
}

TEST_CASE("Trainer: the cosine schedule starts at lr, halves at mid-run and falls towards 0", "[model]") {
  TrainOptions o;
  o.lr = 2e-3;
  o.epochs = 20;
  CHECK(LearningRateAt(o, 1) == o.lr);
  CHECK(LearningRateAt(o, 17) == o.lr);  // constant by default
  o.lr_schedule = TrainOptions::LrSchedule::kCosine;
  CHECK(LearningRateAt(o, 1) == Approx(2e-3));
  CHECK(LearningRateAt(o, 11) == Approx(1e-3));  // (11 - 1) / 20 of the way: cos(pi / 2) = 0
  // Last epoch: 1e-3 * (1 + cos(19 pi / 20)), small but still training.
  CHECK(LearningRateAt(o, 20) == Approx(1e-3 * (1.0 - 0.98768834)));
  for (int e = 2; e <= 20; ++e) CHECK(LearningRateAt(o, e) < LearningRateAt(o, e - 1));
}

TEST_CASE("Sampling: the sigma scale stretches each drawn offset's noise about its component mean", "[model]") {
  Predictor model(ModelOptions{}, 3);
  const Window w = ThreeWalkers();
  auto first_step = [&](double scale) {
    model.SetSampleSigmaScale(scale);
    return model.Sample({&w}, 6, 11)[0];
  };
  // Step 1 is mu_k + scale * sigma_k * noise with the same component and noise at every
  // scale (the draws do not depend on it), so the differences between scales are linear.
  const Futures a = first_step(1.0), b = first_step(0.5), c = first_step(0.25);
  double largest = 0;
  for (int s = 0; s < a.k; ++s)
    for (int i = 0; i < a.agents; ++i)
      for (int xy = 0; xy < 2; ++xy) {
        const double d1 = a.At(s, i, 0, xy) - b.At(s, i, 0, xy), d2 = b.At(s, i, 0, xy) - c.At(s, i, 0, xy);
        CHECK(d1 == Approx(2 * d2).margin(1e-5));
        largest = std::max(largest, std::abs(d1));
      }
  CHECK(largest > 1e-3);  // the noise is really there
  // The K = 1 rollout draws nothing and does not move.
  for (size_t j = 0; j < a.most_likely_m.size(); ++j) CHECK(a.most_likely_m[j] == c.most_likely_m[j]);
  CHECK_THROWS_AS(model.SetSampleSigmaScale(0.0), UserError);
  CHECK(model.Options().sample_sigma_scale == 0.25);  // a rejected scale changes nothing

  // The scale travels in the checkpoint.
  test::TempDir dir;
  model.SetSampleSigmaScale(0.35);
  model.Save(dir.Path("m.pt"));
  CHECK(Predictor::Load(dir.Path("m.pt")).Options().sample_sigma_scale == 0.35);
}
