// End-to-end runs of train, eval, sample, render and video on tiny inputs.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "model/predictor.h"
#include "renderer/image_sink.h"
#include "tests/cli/run_modescope.h"
#include "tests/test_util.h"

using namespace modescope;

namespace {

using test::ZaraTest;

}  // namespace

TEST_CASE("CLI: train, resume, eval, sample, render and video on a tiny run", "[cli]") {
  test::TempDir dir;
  const std::string run = dir.Path("run");
  // Two epochs on 16 windows, then resume to a third.
  Run r = Modescope("train --set zara1 --epochs 2 --max-windows 16 --val-k 2 --out " + run, dir);
  REQUIRE(r.code == 0);
  CHECK(r.err.find("epoch    2") != std::string::npos);
  CHECK(std::filesystem::exists(run + "/best.pt"));
  r = Modescope("train --set zara1 --epochs 3 --max-windows 16 --val-k 2 --resume --out " + run, dir);
  REQUIRE(r.code == 0);
  CHECK(r.err.find("epoch    3") != std::string::npos);
  CHECK(r.err.find("epoch    1") == std::string::npos);  // resumed, not restarted
  CHECK(Lines(LogTable(run + "/train.log")) == 4);  // header + three epochs
  // What made it: the first process's provenance, then the resumption's.
  const std::string head = test::Head(run + "/train.log", 2);
  CHECK(head.rfind("# provenance: {", 0) == 0);
  CHECK(head.find("\n# resumed after epoch 2: {") != std::string::npos);

  const std::string model = run + "/last.pt";
  r = Modescope("eval --model " + model + " --set zara1 --k 3 --json", dir);
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["sets"][0]["windows"] == 602);
  CHECK(j["sets"][0]["agents"] == 2253);
  CHECK(j["sets"][0]["ade_per_pedestrian"].get<double>() <= j["sets"][0]["ade_joint"].get<double>() + 1e-9);

  r = Modescope("sample --model " + model + " --data " + ZaraTest() + " --frame 800 --k 4", dir);
  REQUIRE(r.code == 0);
  const auto s = nlohmann::json::parse(r.out);
  REQUIRE(s["agents"].size() == 5);  // pedestrians 8, 16, 17, 18, 19 are present 730..920
  CHECK(s["agents"][0]["samples"].size() == 4);
  CHECK(s["agents"][0]["samples"][0].size() == 12);
  CHECK(s["agents"][0]["past"].size() == 8);
  CHECK(Modescope("sample --model " + model + " --data " + ZaraTest() + " --frame 800 --k 4", dir).out == r.out);

  const std::string png = dir.Path("fig.png");
  r = Modescope("render --data " + ZaraTest() + " --model " + model + " --frame 800 --agent 17 --view both --size 640x360 --out " + png, dir);
  REQUIRE(r.code == 0);
  const Image img = ReadImage(png);
  CHECK(img.width == 640);
  CHECK(img.height == 360);

  // Per-edge modes, their statistics and charts, the neighbourhood comparison, the report.
  const std::string csv = dir.Path("modes.csv");
  REQUIRE(Modescope("modes --data " + ZaraTest() + " --model " + model + " --out " + csv, dir).code == 0);
  std::ifstream modes_in(csv);
  std::string header;
  std::getline(modes_in, header);
  CHECK(header == "scene,step,frame,agent,neighbor,p1,p2,p3,mode,distance_m,rel_speed_mps,direction,position,approach,scenario,interaction,effect_m");
  REQUIRE(Modescope("stats --modes " + csv + " --out " + dir.Path("stats"), dir).code == 0);
  for (const char* f : {"stats.md", "scenario_modes.csv", "transitions.csv", "shifts.csv", "timeline.csv",
                        "scenario_modes.png", "timeline.png"}) {
    CHECK(std::filesystem::exists(dir.Path("stats/") + f));
  }
  // The same statistics straight from the data: the table carries everything they need.
  REQUIRE(Modescope("stats --data " + ZaraTest() + " --model " + model + " --out " + dir.Path("direct"), dir).code == 0);
  auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  CHECK(slurp(dir.Path("direct/transitions.csv")) == slurp(dir.Path("stats/transitions.csv")));
  CHECK(slurp(dir.Path("direct/transitions.csv")).size() > 20);
  r = Modescope("neighborhoods --data " + ZaraTest() + " --rules radius:4,voronoi", dir);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("| voronoi |") != std::string::npos);
  // Two copies of one run for the consensus section: they agree on every edge.
  // And the model's own draws as another predictor's file: its row is the model's best-of-K.
  const std::string own = dir.Path("own-draws.csv");
  REQUIRE(Modescope("sample --model " + model + " --data " + ZaraTest() + " --format csv --k 2 --out " + own, dir).code == 0);
  r = Modescope("report --model " + model + " --set zara1 --k 2 --views 2 --consensus-model " + model +
                    " --consensus-model " + model + " --predictions " + own + " --out " + dir.Path("report"),
                dir);
  REQUIRE(r.code == 0);
  std::ifstream html_in(dir.Path("report/index.html"));
  const std::string html((std::istreambuf_iterator<char>(html_in)), std::istreambuf_iterator<char>());
  {
    const size_t model_row = html.find("<tr><td>model</td><td>"), file_row = html.find("<tr><td>own-draws.csv (predictions, K = 2)</td><td>");
    REQUIRE(model_row != std::string::npos);
    REQUIRE(file_row != std::string::npos);
    CHECK(html.find("<th>K = 1 (the model's: mixture-mean)</th>") != std::string::npos);  // which single forecast
    const auto cells = [&](size_t at, int n) {  // the first n cells after the row's name
      size_t p = html.find("</td>", at);
      std::string out;
      for (int c = 0; c < n; ++c) {
        const size_t open = html.find("<td>", p) + 4, close = html.find("</td>", open);
        out += html.substr(open, close - open) + "|";
        p = close;
      }
      return out;
    };
    CHECK(cells(model_row, 2) == cells(file_row, 2));  // best-of-2, both conventions
  }
  CHECK(html.find("<h2>What the seeds agree on</h2>") != std::string::npos);
  CHECK(html.find(" test edges (100.0 %)") != std::string::npos);
  // What the modes do and what made the model (the tiny run records its provenance).
  CHECK(html.find("<h2>What each mode does to the forecast</h2>") != std::string::npos);
  // All of effects.md after its introduction: how many edges matter, the modes as modelled, then the held view.
  const size_t matter_at = html.find("How many edges matter"), modelled_at = html.find("as it has them"),
               held_at = html.find("Every edge held in each mode");
  CHECK(matter_at != std::string::npos);
  CHECK(modelled_at != std::string::npos);
  CHECK(held_at != std::string::npos);
  CHECK(matter_at < modelled_at);
  CHECK(modelled_at < held_at);
  CHECK(html.find("What follows each mode in the data") != std::string::npos);
  CHECK(html.find("What made the model") != std::string::npos);
  CHECK(html.find("numerics: portable") != std::string::npos);
  CHECK(Modescope("report --model " + model + " --consensus-model " + model + " --out " + dir.Path("r1"), dir).code == 1);
  // Every image the page names exists beside it.
  int images = 0;
  for (size_t p = html.find("<img src=\""); p != std::string::npos; p = html.find("<img src=\"", p + 1)) {
    const size_t q = html.find('"', p + 10);
    const std::string src = html.substr(p + 10, q - p - 10);
    INFO(src);
    CHECK(std::filesystem::exists(dir.Path("report/") + src));
    ++images;
  }
  CHECK(images >= 4);

  const std::string mp4 = dir.Path("clip.mp4");
  r = Modescope("video --data " + ZaraTest() + " --model " + model + " --from 800 --to 1000 --size 320x240 --out " + mp4, dir);
  REQUIRE(r.code == 0);
  cv::VideoCapture cap(mp4);
  REQUIRE(cap.isOpened());
  CHECK(cap.get(cv::CAP_PROP_FRAME_COUNT) == 21);
}

TEST_CASE("CLI: model and view mistakes give one line and write nothing", "[cli]") {
  test::TempDir dir;
  const std::string out = dir.Path("x.png");
  test::WriteText(dir.Path("bogus.pt"), "not a model");
  const std::vector<std::string> bad = {
      "eval --model " + dir.Path("missing.pt") + " --set zara1",
      "eval --model " + dir.Path("bogus.pt") + " --set zara1",
      "eval --baseline cv --set atlantis",
      "eval --baseline magic --set zara1",
      "train --set zara1 --variant v9 --out " + dir.Path("run"),
      "train --set atlantis --out " + dir.Path("run"),
      "train --set zara1 --lr-schedule step --out " + dir.Path("run"),
      "train --set zara1 --variant v3 --late-beta 10 --late-beta-from 2 --out " + dir.Path("run"),
      "train --set zara1 --late-beta -1 --late-beta-from 2 --out " + dir.Path("run"),
      "train --set zara1 --late-beta 10 --out " + dir.Path("run"),
      "calibrate --model " + dir.Path("bogus.pt") + " --set zara1 --scales 1,abc",
      "calibrate --model " + dir.Path("bogus.pt") + " --set zara1 --scales 1,-0.5",
      "render --data " + ZaraTest() + " --model " + dir.Path("bogus.pt") + " --frame 800 --out " + out,
      "sample --model " + dir.Path("missing.pt") + " --data " + ZaraTest() + " --frame 800",
  };
  for (const std::string& args : bad) {
    INFO(args);
    Run r = Modescope(args, dir);
    CHECK(r.code != 0);
    CHECK(Lines(r.err) == 1);
    CHECK(!std::filesystem::exists(out));
  }
  CHECK(!std::filesystem::exists(dir.Path("run/last.pt")));
}

TEST_CASE("CLI: a late social weight changes training from its epoch on, and only then", "[cli]") {
  test::TempDir dir;
  // The train.log rows without their timing column: epoch, losses, gradient norm, val ADE/FDE.
  auto epochs = [&](const std::string& flags) {
    const std::string run = dir.Path("run" + std::to_string(std::hash<std::string>()(flags)));
    REQUIRE(Modescope("train --set zara1 --epochs 2 --max-windows 16 --val-k 2 --beta 0.1 " + flags + " --out " + run, dir).code == 0);
    std::stringstream log(LogTable(run + "/train.log"));
    std::vector<std::string> rows;
    std::string line;
    std::getline(log, line);  // header
    while (std::getline(log, line)) {
      size_t cut = 0;
      for (int column = 0; column < 6; ++column) cut = line.find(',', cut) + 1;  // up to `seconds`
      rows.push_back(line.substr(0, cut));
    }
    return rows;
  };
  const auto plain = epochs("");
  const auto late = epochs("--late-beta 10 --late-beta-from 2");
  const auto same = epochs("--late-beta 0.1 --late-beta-from 2");
  REQUIRE(plain.size() == 2);
  REQUIRE(late.size() == 2);
  CHECK(late[0] == plain[0]);  // epoch 1 trains with --beta
  CHECK(late[1] != plain[1]);  // epoch 2 with a hundred times the social weight
  CHECK(same == plain);        // a schedule to the same weight is no schedule
}

TEST_CASE("CLI: calibrate keeps the sigma scale with the best val ADE, and the checkpoint carries it", "[cli]") {
  test::TempDir dir;
  const std::string model = std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt", out = dir.Path("cal.pt");
  Run r = Modescope("calibrate --model " + model + " --set zara1 --max-windows 12 --k 4 --scales 1,0.5,0.3 --json --out " + out, dir);
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["split"] == "val");
  CHECK(j["windows"] == 12);
  REQUIRE(j["trials"].size() == 3);
  double best_ade = 1e9, best_scale = 0;
  for (const auto& t : j["trials"]) {
    if (t["ade_per_pedestrian"].get<double>() < best_ade) {
      best_ade = t["ade_per_pedestrian"];
      best_scale = t["sigma_scale"];
    }
  }
  CHECK(j["chosen_sigma_scale"].get<double>() == best_scale);
  // The written checkpoint samples as the original does with that scale given by hand.
  const std::string common = " --data " + ZaraTest() + " --frame 800 --k 4";
  const Run a = Modescope("sample --model " + out + common, dir);
  const Run b = Modescope("sample --model " + model + common + " --sample-sigma-scale " + std::to_string(best_scale), dir);
  REQUIRE(a.code == 0);
  CHECK(nlohmann::json::parse(a.out)["agents"] == nlohmann::json::parse(b.out)["agents"]);
  if (best_scale != 1.0) CHECK(nlohmann::json::parse(Modescope("sample --model " + model + common, dir).out)["agents"] !=
                               nlohmann::json::parse(a.out)["agents"]);
}

TEST_CASE("CLI: train, eval and calibrate on a split layout of one's own", "[cli]") {
  test::TempDir dir;
  // A layout that is not SET/{train,val,test}: scenes in folders named by the user.
  const std::string mine = dir.Path("mine");
  std::filesystem::create_directories(mine + "/fit");
  std::filesystem::create_directories(mine + "/select");
  std::filesystem::copy_file(test::EthUcyDir() + "/zara1/val/crowds_zara02_val.txt", mine + "/fit/a.txt");
  std::filesystem::copy_file(test::EthUcyDir() + "/zara2/val/crowds_zara01_val.txt", mine + "/select/b.txt");
  const std::string run = dir.Path("run");
  Run r = Modescope("train --train " + mine + "/fit --val " + mine + "/select --epochs 1 --max-windows 24 --val-k 2 --out " + run, dir);
  REQUIRE(r.code == 0);
  // The checkpoint records the data it was trained on.
  CHECK(Predictor::Load(run + "/best.pt").Info().train_set == mine + "/fit");
  nlohmann::json info = nlohmann::json::parse(Modescope("eval --model " + run + "/best.pt --test " + mine + "/select --k 2 --json", dir).out);
  CHECK(info["sets"][0]["split"] == mine + "/select");
  CHECK(info["sets"][0]["windows"].get<long>() > 0);
  r = Modescope("calibrate --model " + run + "/best.pt --val " + mine + "/select --scales 1,0.5 --k 2 --max-windows 8", dir);
  CHECK(r.code == 0);
  CHECK(r.out.find("*chosen") != std::string::npos);
  // Bad combinations: one line each, nothing trained.
  r = Modescope("train --train " + mine + "/fit --epochs 1 --out " + dir.Path("run2"), dir);
  CHECK(r.code == 1);
  CHECK(r.err.find("--train: needs --val DIR") != std::string::npos);
  r = Modescope("train --set zara1 --train " + mine + "/fit --val " + mine + "/select --out " + dir.Path("run2"), dir);
  CHECK(r.err.find("--set and --train: give one") != std::string::npos);
  r = Modescope("train --train " + mine + "/none --val " + mine + "/select --out " + dir.Path("run2"), dir);
  CHECK(r.err.find("--train: no such folder or file " + mine + "/none") != std::string::npos);
  CHECK(!std::filesystem::exists(dir.Path("run2")));
  r = Modescope("eval --model " + run + "/best.pt --test " + mine + "/select --split val", dir);
  CHECK(r.err.find("--test: give it alone") != std::string::npos);
  // Resuming a run on other data is refused.
  r = Modescope("train --train " + mine + "/select --val " + mine + "/fit --epochs 2 --max-windows 24 --val-k 2 --resume --out " + run, dir);
  CHECK(r.code == 1);
  CHECK(r.err.find("trained on " + mine + "/fit") != std::string::npos);
}

TEST_CASE("CLI: --select-by single keeps the epoch with the best single-forecast ADE on val", "[cli]") {
  test::TempDir dir;
  const std::string run = dir.Path("run");
  Run r = Modescope("train --set hotel --epochs 3 --max-windows 24 --val-k 2 --offset-base cv --rollout 1 "
                    "--select-by single --out " + run, dir);
  REQUIRE(r.code == 0);
  CHECK(r.err.find("rollout ") != std::string::npos);
  // The log's single-forecast columns (9 and 10) and its best flags follow them, not the best-of-K ADE.
  std::istringstream log(LogTable(run + "/train.log"));
  std::string line;
  std::getline(log, line);
  CHECK(line == "epoch,mdn,social,grad_norm,val_ade,val_fde,seconds,best,val_single_ade,val_single_fde");
  double best = 1e300;
  int best_epoch = 0;
  while (std::getline(log, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    REQUIRE(f.size() == 10);
    const double single = std::stod(f[8]);
    CHECK((f[7] == "1") == (single < best));
    if (single < best) best = single, best_epoch = std::stoi(f[0]);
  }
  const Predictor kept = Predictor::Load(run + "/best.pt");
  CHECK(kept.Info().epoch == best_epoch);
  CHECK(kept.Info().val_ade == Approx(best).epsilon(1e-5));
  CHECK(kept.Options().offset_base == OffsetBase::kCv);
  r = Modescope("train --set hotel --epochs 1 --max-windows 24 --select-by fde --out " + dir.Path("bad"), dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("--select-by") != std::string::npos);
}

TEST_CASE("CLI: train --edge-frame agent stores the frame in the checkpoint; info says it; a bad frame is named", "[cli]") {
  test::TempDir dir;
  const std::string run = dir.Path("run");
  Run r = Modescope("train --set hotel --epochs 1 --max-windows 24 --val-k 2 --edge-frame agent --out " + run, dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(Predictor::Load(run + "/best.pt").Options().edge_frame == ReferenceFrame::kAgent);
  r = Modescope("info " + run + "/best.pt", dir);
  CHECK(r.out.find("edge_frame") != std::string::npos);
  r = Modescope("train --set hotel --epochs 1 --max-windows 24 --edge-frame north --out " + dir.Path("bad"), dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("--edge-frame") != std::string::npos);
  CHECK(Lines(r.err) == 1);
}

TEST_CASE("CLI: train --null-mode --social-nce, info names the null mode, order-modes keeps it first", "[cli]") {
  test::TempDir dir;
  const std::string run = dir.Path("run");
  Run r = Modescope("train --set hotel --epochs 1 --max-windows 16 --val-k 2 --offset-base cv --rollout 1 --null-mode "
                    "--social-nce 1 --out " + run, dir);
  REQUIRE(r.code == 0);
  CHECK(r.err.find("  nce ") != std::string::npos);
  const Predictor trained = Predictor::Load(run + "/best.pt");
  CHECK(trained.Options().null_mode);
  CHECK(trained.Options().social_nce == 1.0);
  CHECK(trained.Options().nce_horizon == 4);  // the paper's defaults
  CHECK(trained.Options().nce_temperature == 0.1);
  r = Modescope("info " + run + "/best.pt", dir);
  CHECK(r.out.find("3 modes, mode 1 the null mode") != std::string::npos);
  r = Modescope("order-modes --model " + run + "/best.pt --data " + ZaraTest() + " --stride 20 --json --out " +
                    dir.Path("ordered.pt"), dir);
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["rule"] == "null mode first, the others by mean effect");
  CHECK(j["new_mode_is_old_mode"][0] == 1);
  CHECK(j["stored_network_order"][0] == 0);
  // The other two in order of their mean effect, smallest first.
  const auto effect = j["mean_effect_m_before"];
  const int second = j["new_mode_is_old_mode"][1].get<int>() - 1, third = j["new_mode_is_old_mode"][2].get<int>() - 1;
  CHECK(effect[second].get<double>() <= effect[third].get<double>());
  // Bad values: one line naming the option, nothing written.
  const std::pair<std::string, std::string> bad[] = {
      {"--null-mode --variant v4", "--null-mode: needs discrete modes"},
      {"--null-mode --modes 1", "--null-mode: needs discrete modes"},
      {"--null-prior 0.9", "--null-prior: expected a probability in (0, 1), with --null-mode"},
      {"--null-mode --null-prior 1", "--null-prior: expected a probability in (0, 1), with --null-mode"},
      {"--null-mode --null-prior-weight 0.1", "--null-prior-weight: needs --null-prior P"},
      {"--nce-radius 1", "--nce-radius: needs --social-nce WEIGHT"},
      {"--social-nce 1 --nce-horizon 13", "--nce-horizon: expected 1 to 12"},
      {"--social-nce -1", "--social-nce: expected a non-negative weight"},
      {"--social-nce 1 --nce-temperature 0", "--nce-temperature: expected a positive length"}};
  for (const auto& [flags, message] : bad) {
    r = Modescope("train --set hotel --epochs 1 --max-windows 4 " + flags + " --out " + dir.Path("bad"), dir);
    INFO(flags << ": " << r.err);
    CHECK(r.code == 1);
    CHECK(r.err.find(message) != std::string::npos);
    CHECK(!std::filesystem::exists(dir.Path("bad")));
  }
}
