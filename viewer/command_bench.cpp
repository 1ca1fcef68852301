#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <chrono>
#include <cstdio>
#include <cxxopts.hpp>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "base/atomic_file.h"
#include "base/user_error.h"
#include "model/bench.h"
#include "model/compute_threads.h"
#include "model/data/scene.h"
#include "model/data/train_log.h"
#include "model/distributed/launch.h"
#include "model/predictor.h"
#include "renderer/image_sink.h"
#include "renderer/video_sink.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/inspector.h"
#include "viewer/model_flags.h"
#include "viewer/scene_view.h"

namespace modescope {
namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<Window> FolderWindows(const std::string& folder, const WindowOptions& w, size_t limit) {
  std::vector<Window> out = BuildFolderWindows(folder, w);
  if (limit > 0 && out.size() > limit) {
    // An even spread over the files, not just the first one.
    std::vector<Window> spread;
    for (size_t i = 0; i < limit; ++i) spread.push_back(out[i * out.size() / limit]);
    out.swap(spread);
  }
  return out;
}

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Frames per second of the edges view of the zara1 test scene (4x MSAA), on the
// blank grid at 1280x720 and on the camera image at 900x720: drawing and read-back
// only, with PNG encoding, and into an MP4; then one frame as SVG and as PDF.
int BenchRender(const std::string& model_path, const ModelOptions& options, int repeats) {
  const std::string data = AssetsDir() + "/data/eth_ucy/zara1/test/crowds_zara01.txt";
  const Scene scene = LoadScene(data);
  const Predictor p = model_path.empty() ? Predictor(options, 1) : Predictor::Load(model_path);
  const std::string tmp = std::filesystem::temp_directory_path() / ("modescope-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(tmp);
  std::printf("bench render: edges view of %s, 4x MSAA, %d passes (median)\n", scene.name.c_str(), repeats);
  for (const bool photo : {false, true}) {
    ViewOptions o;
    o.view = View::kEdges;
    if (photo) {
      o.background = "scene";
      o.size_from_image = true;
    }
    SceneViewer viewer(scene, p, o);
    const int w = viewer.options().width, h = viewer.options().height;
    const auto busy = viewer.BusyFrames();
    const int n = std::min<int>(100, static_cast<int>(busy.size()));
    std::vector<double> draw, png, video, svg, pdf;
    for (int r = 0; r < repeats; ++r) {
      auto t0 = Clock::now();
      for (int i = 0; i < n; ++i) viewer.Render(busy[i]);
      draw.push_back(n / Since(t0));
      t0 = Clock::now();
      for (int i = 0; i < n; ++i) WriteImage(tmp + "/f.png", viewer.Render(busy[i]));
      png.push_back(n / Since(t0));
      t0 = Clock::now();
      {
        VideoSink sink(tmp + "/v.mp4", 10, w, h);
        for (int i = 0; i < n; ++i) sink.Write(viewer.Render(busy[i]));
        sink.Close();
      }
      video.push_back(n / Since(t0));
      t0 = Clock::now();
      viewer.Write(busy[n / 2], tmp + "/f.svg");
      svg.push_back(Since(t0));
      t0 = Clock::now();
      viewer.Write(busy[n / 2], tmp + "/f.pdf");
      pdf.push_back(Since(t0));
    }
    std::printf("  %s, %dx%d, %d frames:\n", photo ? "on the camera image (--background scene)" : "blank grid", w, h, n);
    std::printf("    draw + read-back %.1f fps   + PNG %.1f fps   + MP4 (avc1) %.1f fps   one SVG %.0f ms   one PDF %.0f ms\n",
                Median(draw), Median(png), Median(video), 1000 * Median(svg), 1000 * Median(pdf));
    std::printf("    whole scene (%zu frames) as MP4 ~ %.1f s\n", busy.size(), busy.size() / Median(video));
  }
  std::filesystem::remove_all(tmp);
  return 0;
}

// What every bench reads: its options and the windows it times.
struct BenchOptions {
  std::string what;  // train, training, sample, render, inspect or effects
  std::string folder, model_path, trace, rates_out, set, val, keep;
  int repeats = 5, windows = 400, k = 20, nproc = 1, batch = 8, epochs = 40;
  RankOptions ranks;
  ModelOptions model;
  std::vector<Window> ws;
  long agents = 0;
};

// One rank of `bench train --nproc N`: rank 0 writes its passes' windows/s for the launcher, and
// every rank where its time went (RATES.timing.RANK).
int BenchTrainRank(BenchOptions& a) {
  a.ranks.world_size = a.nproc;
  RankTiming t;
  const auto rates = TimeTrainingPasses(a.model, a.ws, a.batch, a.repeats, 1, "", &a.ranks, /*warmup=*/1, &t);
  if (a.ranks.rank == 0) {
    std::string text;
    for (double r : rates) text += std::to_string(r) + "\n";
    WriteFileAtomically(a.rates_out, text);
  }
  char line[256];
  std::snprintf(line, sizeof line, "%.6f %.6f %.6f %ld %.0f %ld\n", t.pass_s, t.wait_s, t.comm_s, t.collectives, t.bytes,
                t.steps);
  WriteFileAtomically(a.rates_out + ".timing." + std::to_string(a.ranks.rank), line);
  return 0;
}

// Per rank and step: compute, waiting for the other ranks, the collectives themselves, bytes sent.
void PrintRankTimings(const std::string& rates_out, int nproc, bool split_wait) {
  std::printf("  per rank and step (ms; %s):\n", split_wait ? "a barrier before each collective splits waiting from "
                                                              "communication, and costs its own time"
                                                            : "waiting is inside the collectives; --split-wait splits it");
  std::printf("    rank  compute   wait  collectives  collectives/step  KB sent/step\n");
  for (int r = 0; r < nproc; ++r) {
    const std::string path = rates_out + ".timing." + std::to_string(r);
    std::ifstream in(path);
    RankTiming t;
    in >> t.pass_s >> t.wait_s >> t.comm_s >> t.collectives >> t.bytes >> t.steps;
    std::filesystem::remove(path);
    if (!in || t.steps == 0) continue;
    const double per = 1000.0 / t.steps;
    std::printf("    %4d  %7.2f  %5.2f  %11.2f  %16.1f  %12.1f\n", r, (t.pass_s - t.wait_s - t.comm_s) * per,
                t.wait_s * per, t.comm_s * per, static_cast<double>(t.collectives) / t.steps, t.bytes / 1024.0 / t.steps);
  }
}

// One process and N ranks on the same windows, each after a warm-up pass, one process
// before and after the ranks so that a drifting machine shows in its spread.
int BenchTrainRanks(BenchOptions& a, int argc, char** argv) {
  const auto before = TimeTrainingPasses(a.model, a.ws, a.batch, a.repeats, 1, "", nullptr, /*warmup=*/1);
  const std::string out = std::filesystem::temp_directory_path() / ("modescope-bench-rates-" + std::to_string(::getpid()));
  std::vector<std::string> rank_args(argv, argv + argc);
  rank_args.insert(rank_args.end(), {"--rates-out", out});
  LaunchLocalRanks(rank_args, a.nproc);
  std::vector<double> multi;
  {
    std::ifstream in(out);
    for (double r; in >> r;) multi.push_back(r);
  }
  std::filesystem::remove(out);
  CheckUser(!multi.empty(), "bench train --nproc: rank 0 reported no passes");
  auto single = TimeTrainingPasses(a.model, a.ws, a.batch, a.repeats, 1, "", nullptr, /*warmup=*/1);
  single.insert(single.end(), before.begin(), before.end());
  std::printf("bench train: %zu windows (%ld agents) of %s, variant %s, batch %d, %d passes each after a warm-up\n",
              a.ws.size(), a.agents, a.folder.c_str(), Name(a.model.variant), a.batch, a.repeats);
  std::printf("  1 process: windows/s median %.1f (min %.1f, max %.1f; passes before and after the ranks)\n",
              Median(single), *std::min_element(single.begin(), single.end()),
              *std::max_element(single.begin(), single.end()));
  std::printf("  %d ranks:   windows/s median %.1f (min %.1f, max %.1f)\n", a.nproc, Median(multi),
              *std::min_element(multi.begin(), multi.end()), *std::max_element(multi.begin(), multi.end()));
  std::printf("  speed-up %.2fx\n", Median(multi) / Median(single));
  PrintRankTimings(out, a.nproc, a.ranks.timed);
  return 0;
}

// The last line of a run's train.log: its epoch count, best val ADE/FDE and seconds per epoch.
std::string RunSummary(const std::string& log_path) {
  const TrainLog log = ReadTrainLog(log_path);
  const size_t ade = log.Column("val_ade"), fde = log.Column("val_fde"), secs = log.Column("seconds");
  double best_ade = 1e300, best_fde = 0, seconds = 0;
  const int epochs = static_cast<int>(log.rows.size());
  for (const std::vector<double>& r : log.rows) {
    seconds += r[secs];
    if (r[ade] < best_ade) best_ade = r[ade], best_fde = r[fde];
  }
  CheckUser(epochs > 0, log_path + ": no epochs logged");
  char out[160];
  std::snprintf(out, sizeof out, "%d epochs, best val ADE/FDE %.3f/%.3f, %.2f s per epoch in the log", epochs, best_ade,
                best_fde, seconds / epochs);
  return out;
}

// A whole `modescope train` run of the shipped recipe (--rotate, validation every epoch), once with one
// process and once with --nproc N, in this order, wall clock each: what a user gains from the ranks.
int BenchTraining(BenchOptions& a) {
  CheckUser(a.nproc >= 2, "bench training: --nproc N (2 or more) names the ranks to compare with one process");
  CheckUser(!a.set.empty() || (!a.folder.empty() && !a.val.empty()),
            "bench training: expected --set SET, or --data TRAIN_FOLDER with --val VAL_FOLDER");
  const std::string dir = !a.keep.empty() ? a.keep
                                          : std::string(std::filesystem::temp_directory_path() /
                                                        ("modescope-bench-training-" + std::to_string(::getpid())));
  std::filesystem::create_directories(dir);
  const std::vector<std::string> data =
      a.set.empty() ? std::vector<std::string>{"--train", a.folder, "--val", a.val} : std::vector<std::string>{"--set", a.set};
  std::printf("bench training: modescope train %s --epochs %d --seed 1 --rotate --batch %d, one process, then --nproc %d\n",
              a.set.empty() ? ("--train " + a.folder + " --val " + a.val).c_str() : ("--set " + a.set).c_str(), a.epochs,
              a.batch, a.nproc);
  std::fflush(stdout);
  double seconds[2] = {0, 0};
  for (int run = 0; run < 2; ++run) {
    const int n = run == 0 ? 1 : a.nproc;
    const std::string out = dir + "/nproc" + std::to_string(n);
    std::filesystem::remove_all(out);
    std::vector<std::string> train{"train"};
    train.insert(train.end(), data.begin(), data.end());
    train.insert(train.end(), {"--epochs", std::to_string(a.epochs), "--seed", "1", "--rotate", "--batch",
                               std::to_string(a.batch), "--nproc", std::to_string(n), "--out", out});
    const auto t0 = Clock::now();
    const int rc = RunSelf(train, dir + "/nproc" + std::to_string(n) + ".out");
    seconds[run] = Since(t0);
    CheckUser(rc == 0, "bench training: the --nproc " + std::to_string(n) + " training failed (see " + dir + "/nproc" +
                           std::to_string(n) + ".out)");
    std::printf("  --nproc %d: %.1f s wall clock (%s)\n", n, seconds[run], RunSummary(out + "/train.log").c_str());
    std::fflush(stdout);
  }
  std::printf("  speed-up %.2fx\n", seconds[0] / seconds[1]);
  if (a.keep.empty()) std::filesystem::remove_all(dir);
  return 0;
}

// Where a child of `--compare-numerics` leaves its passes' windows/s for the parent.
void WriteRates(const std::string& path, const std::vector<double>& rates) {
  std::string text;
  for (double r : rates) text += std::to_string(r) + "\n";
  WriteFileAtomically(path, text);
}

// `bench train|sample --compare-numerics`: the same bench on the portable and the fastest numerical
// path (model/numerics.h), one pass per child process, alternating, so that a drifting machine
// weighs on both alike; medians and their ratio.
int BenchNumericPaths(const std::string& what, const BenchOptions& a, int argc, char** argv) {
  const std::string tmp = std::filesystem::temp_directory_path() / ("modescope-bench-numerics-" + std::to_string(::getpid()));
  std::vector<std::string> rest;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--compare-numerics") continue;
    if (arg == "--repeats") {
      ++i;
      continue;
    }
    if (arg.rfind("--repeats=", 0) == 0) continue;
    rest.push_back(arg);
  }
  std::map<std::string, std::vector<double>> rates;
  for (int r = 0; r < a.repeats; ++r) {
    for (int j = 0; j < 2; ++j) {
      const std::string path = (r + j) % 2 == 0 ? "portable" : "fastest";
      std::vector<std::string> child{"--numerics", path, "bench"};
      child.insert(child.end(), rest.begin(), rest.end());
      child.insert(child.end(), {"--repeats", "1", "--rates-out", tmp});
      CheckUser(RunSelf(child, "/dev/null", /*keep_stderr=*/true) == 0, "bench " + what + " --compare-numerics: the " + path + " run failed");
      std::ifstream in(tmp);
      for (double v; in >> v;) rates[path].push_back(v);
    }
  }
  std::filesystem::remove(tmp);
  CheckUser(!rates["portable"].empty() && !rates["fastest"].empty(), "bench " + what + ": no passes reported");
  std::printf("bench %s --compare-numerics: %zu windows of %s, %d passes per path, alternating, one process per pass\n",
              what.c_str(), a.ws.size(), a.folder.c_str(), a.repeats);
  for (const char* path : {"portable", "fastest"}) {
    const auto& v = rates[path];
    std::printf("  %-8s windows/s median %.1f (min %.1f, max %.1f)\n", path, Median(v), *std::min_element(v.begin(), v.end()),
                *std::max_element(v.begin(), v.end()));
  }
  const double cost = Median(rates["fastest"]) / Median(rates["portable"]) - 1;
  std::printf("  portable takes %.0f %% %s than fastest\n", 100 * std::abs(cost), cost >= 0 ? "longer" : "less time");
  return 0;
}

int BenchTrain(BenchOptions& a) {
  const auto rates = TimeTrainingPasses(a.model, a.ws, a.batch, a.repeats, 1, a.trace);
  if (!a.rates_out.empty()) WriteRates(a.rates_out, rates);
  std::printf("bench train: %zu windows (%ld agents) of %s, variant %s, batch %d, %d passes\n", a.ws.size(), a.agents,
              a.folder.c_str(), Name(a.model.variant), a.batch, a.repeats);
  std::printf("  windows/s median %.1f (min %.1f, max %.1f); eth epoch (2785 windows) ~ %.1f s\n", Median(rates),
              *std::min_element(rates.begin(), rates.end()), *std::max_element(rates.begin(), rates.end()),
              2785.0 / Median(rates));
  return 0;
}

int BenchSample(BenchOptions& a) {
  const Predictor p = a.model_path.empty() ? Predictor(a.model, 1) : Predictor::Load(a.model_path);
  const std::vector<double> rates = TimeSamplingPasses(p, a.ws, a.k, a.repeats);
  if (!a.rates_out.empty()) WriteRates(a.rates_out, rates);
  std::printf("bench sample: %zu windows (%ld agents) of %s, K = %d, batches of 64 windows, %d passes\n", a.ws.size(),
              a.agents, a.folder.c_str(), a.k, a.repeats);
  std::printf("  windows/s median %.1f (K = %d rollouts each: %.0f agent-rollouts/s)\n", Median(rates), a.k,
              Median(rates) * a.k * a.agents / a.ws.size());
  return 0;
}

// The inspector page of a whole test scene: its size, then its first draw and scrubbing in headless
// Chromium (assets/inspector/measure.py, Selenium).
int BenchInspect(BenchOptions& a) {
  InspectorOptions o;
  o.data = a.folder.empty() ? AssetsDir() + "/data/eth_ucy/zara1/test/crowds_zara01.txt" : a.folder;
  o.model_path = a.model_path.empty() ? AssetsDir() + "/models/zara1-v1.pt" : a.model_path;
  o.k = a.k;
  o.page_dir = AssetsDir() + "/inspector";
  const std::string dir = std::filesystem::temp_directory_path() / ("modescope-bench-inspect-" + std::to_string(::getpid()));
  o.out = dir;
  const auto t0 = std::chrono::steady_clock::now();
  const InspectorSummary s = WriteInspector(o);
  const double write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("bench inspect: %s, K = %d: %ld frames, %ld edges, %ld windows; page and data %.2f MB, written in %.1f s\n",
              o.data.c_str(), o.k, s.frames, s.edges, s.windows, s.bytes / 1e6, write_s);
  std::fflush(stdout);
  const int rc = RunProgram("/usr/bin/python3", {o.page_dir + "/measure.py", dir, std::to_string(a.repeats), "300"});
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  CheckUser(rc == 0, "bench inspect: the browser measurement failed (exit " + std::to_string(rc) +
                         "; scripts/setup.sh installs chromium, chromium-driver and python3-selenium)");
  return 0;
}

// The effects of every edge of a split's windows (model/edge_effects.h): G + 2 counterfactual
// rollouts per edge. Medians of `repeats` passes.
int BenchEffects(BenchOptions& a) {
  const std::string path = a.model_path.empty() ? AssetsDir() + "/models/zara1-v1.pt" : a.model_path;
  const Predictor model = Predictor::Load(path);
  const std::string folder = a.folder.empty() ? AssetsDir() + "/data/eth_ucy/zara1/test" : a.folder;
  const std::vector<Window> windows = BuildFolderWindows(folder, model.Options().window);
  CheckUser(!windows.empty(), folder + ": no windows");
  long edges = 0;
  const std::vector<double> seconds = TimeEdgeEffects(model, windows, a.repeats, edges);
  const double median = Median(seconds);
  std::printf("bench effects: %s on %s: %zu windows, %ld edges, %d counterfactuals each: %.2f s (median of %d), "
              "%.0f edges/s\n",
              path.c_str(), folder.c_str(), windows.size(), edges, model.Options().modes + 2, median, a.repeats,
              edges / median);
  return 0;
}

void AddBenchFlags(cxxopts::Options& opts, BenchOptions& a) {
  opts.add_options()
      ("what", "train, training, sample, render, inspect or effects", cxxopts::value(a.what))
      ("data", "split folder", cxxopts::value(a.folder))
      ("model", "checkpoint for bench sample (default: a fresh network)", cxxopts::value(a.model_path))
      ("windows", "windows per pass", cxxopts::value(a.windows)->default_value("400"))
      ("repeats", "passes; the median is reported", cxxopts::value(a.repeats)->default_value("5"))
      ("trace", "bench train: one more pass under the autograd profiler, as a Chrome trace JSON", cxxopts::value(a.trace))
      ("k", "samples per window for bench sample", cxxopts::value(a.k)->default_value("20"))
      ("batch", "bench train: windows per step", cxxopts::value(a.batch)->default_value("8"))
      ("set", "bench training: the shipped set to train on", cxxopts::value(a.set))
      ("val", "bench training: the validation folder with --data TRAIN_FOLDER", cxxopts::value(a.val))
      ("epochs", "bench training: epochs of each run", cxxopts::value(a.epochs)->default_value("40"))
      ("keep", "bench training: keep both run folders in DIR", cxxopts::value(a.keep))
      ("nproc", "bench train: also with N local ranks (train --nproc), against one process in the same run; "
                "bench training: the ranks of the second run",
       cxxopts::value(a.nproc)->default_value("1"))
      ("rank", "set by --nproc for its ranks", cxxopts::value(a.ranks.rank)->default_value("0"))
      ("store-file", "set by --nproc for its ranks", cxxopts::value(a.ranks.store_file))
      ("rates-out", "set by --nproc and --compare-numerics: where the passes' windows/s are written", cxxopts::value(a.rates_out))
      ("compare-numerics", "bench train or sample: the portable against the fastest numerical path, passes alternating "
                           "(docs/RELIABILITY.md)")
      ("split-wait", "bench train --nproc: a barrier before each collective, to tell waiting from communication",
       cxxopts::value(a.ranks.timed))
      ("h,help", "show this help");
  AddModelFlags(opts, a.model);
  opts.parse_positional({"what"});
}

// The bench `a.what` names, after the flags (argv: what a child process of the bench is given again).
int Bench(BenchOptions& a, bool compare_numerics, int argc, char** argv) {
  if (a.what == "render") return BenchRender(a.model_path, a.model, a.repeats);
  if (a.what == "inspect") return BenchInspect(a);
  if (a.what == "training") return BenchTraining(a);
  if (a.what == "effects") return BenchEffects(a);
  if (a.folder.empty()) a.folder = AssetsDir() + "/data/eth_ucy/" + (a.what == "train" ? "eth/train" : "zara1/test");
  a.ws = FolderWindows(a.folder, a.model.window, a.windows);
  CheckUser(!a.ws.empty(), a.folder + ": no windows");
  for (const Window& w : a.ws) a.agents += w.NumAgents();
  if ((a.what == "train" || a.what == "sample") && compare_numerics) return BenchNumericPaths(a.what, a, argc, argv);
  if (a.what == "train" && !a.ranks.store_file.empty()) return BenchTrainRank(a);
  if (a.what == "train" && a.nproc > 1) return BenchTrainRanks(a, argc, argv);
  if (a.what == "train") return BenchTrain(a);
  return BenchSample(a);
}

}  // namespace

int RunBench(int argc, char** argv) {
  cxxopts::Options opts("modescope bench", "Speed of the model: `bench train` (windows/s of forward, backward, step) "
                                           "`bench training` (a whole training, one process against --nproc N), "
                                           "`bench sample` (K-sample rollouts of windows per second), `bench render` (frames per second) or "
                                           "`bench inspect` (the inspector page's size, first draw and scrubbing in headless Chromium) or "
                                           "`bench effects` (every edge's counterfactual forecasts of a split, `effects`).");
  BenchOptions a;
  AddBenchFlags(opts, a);
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope bench train",
                     "modescope bench training --set eth --epochs 40 --nproc 2",
                     "modescope bench sample --k 20",
                     "modescope bench inspect --repeats 5",
                     "modescope bench effects --repeats 5   (the shipped zara1 model on zara1/test)"}))
    return 0;
  const std::string& what = a.what;
  CheckUser(what == "train" || what == "training" || what == "sample" || what == "render" || what == "inspect" ||
                what == "effects",
            "bench: expected `train`, `training`, `sample`, `render`, `inspect` or `effects`, got \"" + what + "\"");
  ApplyModelFlags(args, a.model);
  SetComputeThreads(1);
  return Bench(a, args.count("compare-numerics") > 0, argc, argv);
}

}  // namespace modescope
