// Runs that are killed and disks that fill: killed trainings resume from their last
// complete epoch with loadable checkpoints and an untorn log; a full disk or Ctrl-C
// gives one clear line and leaves no partial file under the final name.
#include <sys/mount.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "tests/cli/run_modescope.h"
#include "tests/test_util.h"

using namespace modescope;

namespace {

const char* kTiny = "train --set zara1 --epochs 5 --max-windows 16 --val-k 2";
using test::ZaraTest;

std::vector<std::string> LogLines(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::vector<std::string> lines;
  std::string line;
  std::stringstream ls(text);
  while (std::getline(ls, line))
    if (line.rfind("#", 0) != 0) lines.push_back(line);  // not the provenance lines: what made it, not what it is
  if (!text.empty()) CHECK(text.back() == '\n');  // no torn last line
  return lines;
}

// The log without its seconds column (timings differ between runs).
std::vector<std::string> LogWithoutTimes(const std::string& path) {
  std::vector<std::string> out;
  for (const std::string& line : LogLines(path)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    REQUIRE(f.size() == 10);  // the eight first columns and the single forecast's two
    f[6] = "";
    std::string joined;
    for (const auto& x : f) joined += x + ",";
    out.push_back(joined);
  }
  return out;
}

// A checkpoint loads (and samples): `sample` exits 0.
bool Loads(const std::string& ckpt, const test::TempDir& dir) {
  return Modescope("sample --model " + ckpt + " --data " + ZaraTest() + " --frame 800 --k 2", dir).code == 0;
}

std::string Sample(const std::string& ckpt, const test::TempDir& dir) {
  return Modescope("sample --model " + ckpt + " --data " + ZaraTest() + " --frame 800 --k 3", dir).out;
}

void CheckRunFolder(const std::string& run, const test::TempDir& dir) {
  if (std::filesystem::exists(run + "/last.pt")) CHECK(Loads(run + "/last.pt", dir));
  if (std::filesystem::exists(run + "/best.pt")) CHECK(Loads(run + "/best.pt", dir));
  if (std::filesystem::exists(run + "/train.log")) LogWithoutTimes(run + "/train.log");
}

}  // namespace

TEST_CASE("Reliability: a training killed at each checkpoint write resumes to the same result", "[reliability]") {
  test::TempDir dir;
  const std::string ref = dir.Path("ref");
  REQUIRE(Modescope(std::string(kTiny) + " --out " + ref, dir).code == 0);
  const auto ref_log = LogWithoutTimes(ref + "/train.log");
  REQUIRE(ref_log.size() == 6);
  const std::string ref_sample = Sample(ref + "/last.pt", dir);
  // Killed just before the rename of last.pt (epoch 3), of best.pt (its first write), of the
  // log (epoch 2) and of the optimizer's state (epoch 4): the temporary is whole, the rename never came.
  for (const char* at : {"last.pt:3", "best.pt:1", "train.log:2", "optimizer-4.pt:1"}) {
    INFO("killed before the commit " << at);
    const std::string run = dir.Path(std::string("run-") + at);
    const Run killed = Shell("MODESCOPE_TEST_KILL_BEFORE_COMMIT=" + std::string(at) + " " + MODESCOPE_BINARY + " " +
                                 kTiny + " --out '" + run + "'",
                             dir);
    CHECK(killed.code == 137);  // 128 + SIGKILL, as the shell reports it
    CheckRunFolder(run, dir);
    const Run resumed = Modescope(std::string(kTiny) + " --resume --out '" + run + "'", dir);
    REQUIRE(resumed.code == 0);
    CHECK(LogWithoutTimes(run + "/train.log") == ref_log);
    CHECK(Sample(run + "/last.pt", dir) == ref_sample);
    CHECK(Sample(run + "/best.pt", dir) == Sample(ref + "/best.pt", dir));
    for (const auto& e : std::filesystem::directory_iterator(run))
      CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
  }
}

TEST_CASE("Reliability: kills at random moments always leave loadable files", "[reliability]") {
  test::TempDir dir;
  const std::string ref = dir.Path("ref"), run = dir.Path("run");
  REQUIRE(Modescope(std::string(kTiny) + " --out " + ref, dir).code == 0);
  std::mt19937 rng(23);
  for (int trial = 0; trial < 4; ++trial) {
    const std::string pid = dir.Path("pid");
    std::system((std::string(MODESCOPE_BINARY) + " " + kTiny + (trial ? " --resume" : "") + " --out " + run +
                 " >/dev/null 2>&1 & echo $! > " + pid)
                    .c_str());
    std::this_thread::sleep_for(std::chrono::milliseconds(300 + rng() % 1500));
    std::ifstream p(pid);
    int id = 0;
    p >> id;
    REQUIRE(id > 0);
    std::system(("kill -9 " + std::to_string(id) + " 2>/dev/null; while kill -0 " + std::to_string(id) +
                 " 2>/dev/null; do sleep 0.05; done")
                    .c_str());
    CheckRunFolder(run, dir);
  }
  REQUIRE(Modescope(std::string(kTiny) + " --resume --out " + run, dir).code == 0);
  CHECK(LogWithoutTimes(run + "/train.log") == LogWithoutTimes(ref + "/train.log"));
  CHECK(Sample(run + "/last.pt", dir) == Sample(ref + "/last.pt", dir));
}

TEST_CASE("Reliability: a full disk gives one line and no file under the final name", "[reliability]") {
  test::TempDir dir;
  const std::string small = dir.Path("small");
  std::filesystem::create_directories(small);
  // A 64 KiB tmpfs where we may mount one (root); otherwise this case cannot run here.
  if (::mount("tmpfs", small.c_str(), "tmpfs", 0, "size=64k") != 0) {
    WARN("cannot mount a tmpfs here (not root?): disk-full cases skipped");
    return;
  }
  const std::string model = std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt";
  const std::string z = ZaraTest();
  struct Case {
    std::string args, output;
  };
  const std::vector<Case> cases = {
      {"render --data " + z + " --model " + model + " --frame 800 --out " + small + "/fig.png", small + "/fig.png"},
      {"video --data " + z + " --model " + model + " --from 0 --to 400 --out " + small + "/v.mp4", small + "/v.mp4"},
      {"modes --data " + z + " --model " + model + " --out " + small + "/modes.csv", small + "/modes.csv"},
      {std::string(kTiny) + " --out " + small + "/run", small + "/run/last.pt"},
      {"order-modes --model " + model + " --out " + small + "/m.pt", small + "/m.pt"},
      {"report --model " + model + " --set zara1 --out " + small + "/report", small + "/report"},
      // Several files: the folder appears whole or not at all.
      {"stats --data " + z + " --model " + model + " --out " + small + "/stats", small + "/stats"},
      {"gallery --data " + z + " --model " + model + " --out " + small + "/gallery", small + "/gallery"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const Run r = Modescope(c.args, dir);
    CHECK(r.code != 0);
    CHECK(std::filesystem::exists(c.output) == false);
    // The last line of stderr is the error; progress lines may come before it.
    const std::string err = r.err.substr(r.err.rfind('\n', r.err.size() - 2) + 1);
    CHECK(err.find("error:") != std::string::npos);
    CHECK((err.find("disk full") != std::string::npos || err.find("write failed") != std::string::npos ||
           err.find("cannot write") != std::string::npos));
    CHECK(r.err.find("libpng") == std::string::npos);
  }
  ::umount(small.c_str());
}

TEST_CASE("Reliability: a disk that fills at any write of an epoch gives one line, whole files, and resumes", "[reliability]") {
  test::TempDir dir;
  const std::string disk = dir.Path("disk");
  std::filesystem::create_directories(disk);
  if (::mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=16m") != 0) {
    WARN("cannot mount a tmpfs here (not root?): disk-full cases skipped");
    return;
  }
  const std::string ref = dir.Path("ref");
  REQUIRE(Modescope(std::string(kTiny) + " --out " + ref, dir).code == 0);
  // The disk is filled (base/atomic_file.h, MODESCOPE_TEST_FILL_DISK_BEFORE) just before each write of
  // epoch 1 and of epoch 3: best.pt, the optimizer's state, the log, last.pt (the epoch's commit point).
  for (const char* at : {"best.pt:1", "optimizer-1.pt:1", "train.log:1", "last.pt:1", "optimizer-3.pt:1", "train.log:3",
                         "last.pt:3"}) {
    INFO("disk full before the write of " << at);
    const std::string run = disk + "/run-" + std::string(at).substr(0, std::string(at).find('.')) + "-" +
                            std::string(at).substr(std::string(at).find(':') + 1);
    const Run full = Shell("MODESCOPE_TEST_FILL_DISK_BEFORE=" + std::string(at) + " " + MODESCOPE_BINARY + " " + kTiny +
                               " --out '" + run + "'",
                           dir);
    CHECK(full.code == 1);
    const std::string err = full.err.substr(full.err.rfind('\n', full.err.size() - 2) + 1);
    CHECK(err.find("error:") != std::string::npos);
    CHECK((err.find("disk full") != std::string::npos || err.find("No space left") != std::string::npos));
    CHECK(full.err.find("terminate") == std::string::npos);  // no exception escaped a destructor
    CHECK(full.err.find("c10::Error") == std::string::npos);
    const std::string name = std::string(at).substr(0, std::string(at).find(':'));
    for (const auto& e : std::filesystem::directory_iterator(run)) {
      const std::string f = e.path().filename().string();
      CHECK(f.find(".tmp-") == std::string::npos);
    }
    CheckRunFolder(run, dir);
    // Space freed, the run resumes to the uninterrupted result.
    std::filesystem::remove(run + "/disk-filler.test");
    REQUIRE(Modescope(std::string(kTiny) + " --resume --out '" + run + "'", dir).code == 0);
    CHECK(LogWithoutTimes(run + "/train.log") == LogWithoutTimes(ref + "/train.log"));
    CHECK(Sample(run + "/last.pt", dir) == Sample(ref + "/last.pt", dir));
    std::filesystem::remove_all(run);
  }
  ::umount(disk.c_str());
}

TEST_CASE("Reliability: Ctrl-C during video and train leaves only complete files", "[reliability]") {
  test::TempDir dir;
  const std::string model = std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt";
  // Ctrl-C once the work has begun (the sink's temporary file exists, or the first epoch is logged), not after a
  // fixed delay: on a loaded machine a process may still be starting when the delay ends.
  auto interrupt_when = [&](const std::string& command, const std::string& ready_test) {
    const std::string err = dir.Path("interrupted.err");
    Run run = Shell(command + " 2>" + err + " & pid=$!; for i in $(seq 1200); do " + ready_test +
                        " && break; sleep 0.05; done; kill -INT $pid; wait $pid; echo $?",
                    dir);
    std::ifstream in(err);
    std::stringstream ss;
    ss << in.rdbuf();
    run.err = ss.str();
    run.code = std::atoi(run.out.c_str());
    return run;
  };
  Run r = interrupt_when(std::string(MODESCOPE_BINARY) + " video --data " + ZaraTest() + " --model " + model + " --out " +
                             dir.Path("v.mp4"),
                         "ls " + dir.Path() + " | grep -q 'v.tmp-'");
  CHECK(r.code == 1);
  CHECK(r.err.find("interrupted") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.Path("v.mp4")));
  // Train: interrupted during epoch 3 of a longer run, the folder holds epoch 2 complete.
  const std::string run = dir.Path("run");
  REQUIRE(Modescope("train --set zara1 --epochs 2 --max-windows 64 --val-k 2 --out " + run, dir).code == 0);
  // Interrupted during epoch 4 or later: its third epoch logged.
  r = interrupt_when(std::string(MODESCOPE_BINARY) + " train --set zara1 --epochs 400 --max-windows 64 --val-k 2 --resume --out " + run,
                     "grep -q '^epoch    3' " + dir.Path("interrupted.err"));
  CHECK(r.code == 1);
  CHECK(r.err.find("interrupted") != std::string::npos);
  CHECK(Loads(run + "/last.pt", dir));
  CHECK(LogWithoutTimes(run + "/train.log").size() >= 3);
  for (const std::string& folder : {dir.Path(), run}) {
    for (const auto& e : std::filesystem::directory_iterator(folder))
      CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
  }
}
