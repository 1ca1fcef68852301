// Data-parallel training (`train --nproc`, `--world-size/--rank/--master`): two ranks on
// half-batches take the steps one process takes on whole batches, the same seed gives
// the same run, and every way of starting a run wrongly gives one clear line.
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

// LibTorch first: its glog CHECK would otherwise replace Catch's.
#include "model/internal/predictor_impl.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <thread>

#include "tests/cli/run_modescope.h"
#include "tests/test_util.h"

using namespace modescope;

namespace {

// 17 windows in batches of 8: steps of 8, 8 and 1 windows; in the last, rank 0's share is empty.
const std::string kThreeSteps = "train --set zara1 --epochs 1 --max-windows 17 --val-k 2 --rotate --seed 4";

std::vector<torch::Tensor> Weights(const std::string& ckpt) {
  Predictor p = Predictor::Load(ckpt);
  std::vector<torch::Tensor> out;
  for (const auto& w : ImplOf(p).net->parameters()) out.push_back(w.detach().clone());
  return out;
}

// The largest difference of any weight between two checkpoints.
double MaxDifference(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b) {
  REQUIRE(a.size() == b.size());
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, (a[i] - b[i]).abs().max().item<double>());
  return m;
}

// How far run b's weights are from run a's, and how far a's moved from the untrained start w0:
// norms of the differences, and the weights of b more than 1e-5 from a's.
struct Apart {
  double apart = 0, moved = 0;
  int64_t off = 0, total = 0;
};
Apart Compare(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b,
              const std::vector<torch::Tensor>& w0) {
  REQUIRE(a.size() == b.size());
  double apart2 = 0, moved2 = 0;
  Apart r;
  for (size_t i = 0; i < a.size(); ++i) {
    apart2 += (a[i] - b[i]).pow(2).sum().item<double>();
    moved2 += (a[i] - w0[i]).pow(2).sum().item<double>();
    r.off += ((a[i] - b[i]).abs() > 1e-5).sum().item<int64_t>();
    r.total += a[i].numel();
  }
  r.apart = std::sqrt(apart2);
  r.moved = std::sqrt(moved2);
  return r;
}

// A port nobody listens on now (the kernel's pick), for a run's store.
int FreePort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
  socklen_t len = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  close(fd);
  return ntohs(a.sin_port);
}

}  // namespace

TEST_CASE("two local ranks on half-batches train as one process on whole batches", "[distributed]") {
  test::TempDir dir;
  const std::string one = dir.Path("one"), two = dir.Path("two"), again = dir.Path("again"), zero = dir.Path("zero");
  REQUIRE(Modescope(kThreeSteps + " --epochs 1 --out " + one, dir).code == 0);
  const Run r = Modescope(kThreeSteps + " --nproc 2 --out " + two, dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  REQUIRE(Modescope(kThreeSteps + " --nproc 2 --out " + again, dir).code == 0);
  // The untrained weights of the same seed: how far three steps moved them.
  REQUIRE(Modescope("train --set zara1 --epochs 1 --max-windows 1 --val-k 2 --seed 4 --lr 1e-30 --out " + zero, dir).code == 0);

  const auto w1 = Weights(one + "/last.pt"), w2 = Weights(two + "/last.pt"), w0 = Weights(zero + "/last.pt");
  const Apart d = Compare(w1, w2, w0);
  INFO("three steps moved the weights by " << d.moved << " (norm); one process and two ranks differ by " << d.apart
                                           << ", " << d.off << " of " << d.total << " weights by more than 1e-5");
  CHECK(d.moved > 1.0);
  // The ranks sum the same terms in another order. RMSprop's first steps move a weight by about
  // lr / sqrt(1 - alpha) = 0.01 however small its gradient, so a gradient that is rounding noise
  // (a weight the batch barely touches) can move differently; all the others agree to float rounding.
  CHECK(d.apart < 1e-3 * d.moved);
  CHECK(d.off <= d.total / 10000);
  // The same seed and world size: the same run, bit for bit.
  CHECK(MaxDifference(w2, Weights(again + "/last.pt")) == 0.0);
  // These windows' steps have fewer than 2d edges, so their rows were gathered on every rank; by
  // the Gram sums instead (the way of a crowded step), the run is one process's all the same.
  const std::string sums = dir.Path("sums");
  const Run s = Shell("MODESCOPE_TEST_SUMS_FOR_EVERY_STEP=1 " + std::string(MODESCOPE_BINARY) + " " + kThreeSteps +
                          " --nproc 2 --out " + sums,
                      dir);
  INFO(s.err);
  REQUIRE(s.code == 0);
  const auto ws = Weights(sums + "/last.pt");
  CHECK(Compare(w1, ws, w0).apart < 1e-3 * d.moved);
  CHECK(MaxDifference(w2, ws) > 0.0);  // it did take the other way
  // Rank 0 alone wrote the run folder, with the user's command.
  CHECK(Predictor::Load(two + "/last.pt").Info().command.find("--store-file") == std::string::npos);
  CHECK(Predictor::Load(two + "/last.pt").Info().command.find("--nproc 2") != std::string::npos);
  CHECK(Lines(LogTable(two + "/train.log")) == 2);
}

TEST_CASE("three and four local ranks train as one process", "[distributed]") {
  // 17 windows in batches of 8 over 3 or 4 ranks: each rank has 2 or 3 windows of a full step, and in
  // the last step (1 window) every rank but one has none.
  test::TempDir dir;
  const std::string one = dir.Path("one"), zero = dir.Path("zero");
  REQUIRE(Modescope(kThreeSteps + " --out " + one, dir).code == 0);
  REQUIRE(Modescope("train --set zara1 --epochs 1 --max-windows 1 --val-k 2 --seed 4 --lr 1e-30 --out " + zero, dir).code == 0);
  const auto w1 = Weights(one + "/last.pt"), w0 = Weights(zero + "/last.pt");
  for (const bool by_sums : {false, true})
  for (int n : {3, 4}) {
    // Both ways a step's coding rates can go over ranks: rows gathered, and Gram sums (the test hook).
    const std::string many = dir.Path("ranks" + std::to_string(n) + (by_sums ? "-sums" : ""));
    const Run r = Shell(std::string(by_sums ? "MODESCOPE_TEST_SUMS_FOR_EVERY_STEP=1 " : "") + MODESCOPE_BINARY + " " +
                            kThreeSteps + " --nproc " + std::to_string(n) + " --out " + many,
                        dir);
    INFO(n << " ranks" << (by_sums ? ", Gram sums: " : ": ") << r.err);
    REQUIRE(r.code == 0);
    const Apart d = Compare(w1, Weights(many + "/last.pt"), w0);
    INFO("moved " << d.moved << ", apart " << d.apart << ", " << d.off << " weights off by > 1e-5");
    CHECK(d.apart < 1e-3 * d.moved);
    CHECK(d.off <= d.total / 10000);
    // The shared validation pass is the one process's, up to the order of its sums.
    CHECK(Predictor::Load(many + "/last.pt").Info().val_ade ==
          Approx(Predictor::Load(one + "/last.pt").Info().val_ade).epsilon(1e-4));
    CHECK(Predictor::Load(many + "/last.pt").Info().world_size == n);
  }
}

TEST_CASE("a run resumed on another rank count is refused with one line", "[distributed]") {
  // Another rank count sums each step in another order, so the resumed run could not be the run it
  // would have been; it is refused, naming the count that trained it.
  test::TempDir dir;
  const std::string tiny = "train --set zara1 --max-windows 17 --val-k 2 --rotate --seed 5 --out ";
  REQUIRE(Modescope(tiny + dir.Path("four") + " --epochs 1 --nproc 4", dir).code == 0);
  const Run r = Modescope(tiny + dir.Path("four") + " --epochs 2 --nproc 2 --resume", dir);
  CHECK(r.code == 1);
  CHECK(r.err.find("four/last.pt: trained by 4 ranks, resumed with 2 ranks; resume with the same rank count (--nproc 4)") !=
        std::string::npos);
  CHECK(r.err.find("Exception") == std::string::npos);
  CHECK(Predictor::Load(dir.Path("four/last.pt")).Info().epoch == 1);  // untouched
  REQUIRE(Modescope(tiny + dir.Path("two") + " --epochs 1 --nproc 2", dir).code == 0);
  const Run up = Modescope(tiny + dir.Path("two") + " --epochs 2 --nproc 4 --resume", dir);
  CHECK(up.code == 1);
  CHECK(up.err.find("trained by 2 ranks, resumed with 4 ranks") != std::string::npos);
  const Run alone = Modescope(tiny + dir.Path("two") + " --epochs 2 --resume", dir);
  CHECK(alone.code == 1);
  CHECK(Lines(alone.err) == 1);
  CHECK(alone.err.find("trained by 2 ranks, resumed with one process") != std::string::npos);
  // The same count resumes as before.
  CHECK(Modescope(tiny + dir.Path("four") + " --epochs 2 --nproc 4 --resume", dir).code == 0);
}

TEST_CASE("the social-term options train alike on one process and two ranks", "[distributed]") {
  // The shared Z with soft memberships, the balance term and the anchor to the reference
  // partition: the coding rates and the balance are the step owner's, the anchor each rank's share.
  test::TempDir dir;
  const std::string flags = " --social-feature shared --social-membership soft --balance 0.5 --anchor 1";
  const std::string one = dir.Path("one"), two = dir.Path("two"), zero = dir.Path("zero");
  const Run r1 = Modescope(kThreeSteps + flags + " --out " + one, dir);
  INFO(r1.err);
  REQUIRE(r1.code == 0);
  const Run r2 = Modescope(kThreeSteps + flags + " --nproc 2 --out " + two, dir);
  INFO(r2.err);
  REQUIRE(r2.code == 0);
  REQUIRE(Modescope("train --set zara1 --epochs 1 --max-windows 1 --val-k 2 --seed 4 --lr 1e-30 --out " + zero, dir).code == 0);
  const Apart d = Compare(Weights(one + "/last.pt"), Weights(two + "/last.pt"), Weights(zero + "/last.pt"));
  INFO("moved " << d.moved << ", apart " << d.apart);
  CHECK(d.moved > 1.0);
  CHECK(d.apart < 1e-3 * d.moved);
  // The checkpoint says how it was trained, reference partition included.
  const ModelOptions o = Predictor::Load(two + "/last.pt").Options();
  CHECK(o.social_feature == SocialFeature::kShared);
  CHECK(o.social_membership == SocialMembership::kSoft);
  CHECK(o.balance == 0.5);
  CHECK(o.reference.Modes() == 3);
}

TEST_CASE("a run across machines, here two ranks on one, equals the local run", "[distributed]") {
  test::TempDir dir;
  const std::string port = std::to_string(FreePort());
  const std::string common = kThreeSteps + " --world-size 2 --master 127.0.0.1:" + port + " --bind 127.0.0.1 --out ";
  const Run r = Shell(std::string(MODESCOPE_BINARY) + " " + common + dir.Path("tcp") + " --rank 1 & " +
                          MODESCOPE_BINARY + " " + common + dir.Path("tcp") + " --rank 0; s=$?; wait $! || exit 9; exit $s",
                      dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  REQUIRE(Modescope(kThreeSteps + " --nproc 2 --out " + dir.Path("local"), dir).code == 0);
  CHECK(MaxDifference(Weights(dir.Path("tcp/last.pt")), Weights(dir.Path("local/last.pt"))) == 0.0);
}

TEST_CASE("starting a run wrongly gives one line on every rank", "[distributed]") {
  test::TempDir dir;
  SECTION("a rank out of range") {
    const Run r = Modescope(kThreeSteps + " --world-size 2 --rank 2 --master 127.0.0.1:29999 --out " + dir.Path("x"), dir);
    CHECK(r.code == 1);
    CHECK(r.err == "modescope train: error: --rank: expected 0 to 1 for --world-size 2, got 2\n");
  }
  SECTION("no master for a run across machines, or a bad one") {
    CHECK(Modescope(kThreeSteps + " --world-size 2 --out " + dir.Path("x"), dir).err ==
          "modescope train: error: --world-size: a run across machines needs --master HOST:PORT\n");
    CHECK(Modescope(kThreeSteps + " --world-size 2 --master here --out " + dir.Path("x"), dir).err ==
          "modescope train: error: --master: expected HOST:PORT, got 'here'\n");
    CHECK(Modescope(kThreeSteps + " --nproc 2 --world-size 2 --out " + dir.Path("x"), dir).code == 1);
  }
  SECTION("the store's port in use") {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    REQUIRE(bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    REQUIRE(listen(fd, 1) == 0);
    socklen_t len = sizeof a;
    getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    const std::string port = std::to_string(ntohs(a.sin_port));
    const Run r = Modescope(kThreeSteps + " --world-size 2 --rank 0 --master 127.0.0.1:" + port + " --out " + dir.Path("x"), dir);
    close(fd);
    CHECK(r.code == 1);
    CHECK(Lines(r.err) == 1);
    CHECK(r.err == "modescope train: error: rank 0: cannot open the store on port " + port + ": the port is in use\n");
  }
  SECTION("ranks with different options") {
    const std::string port = std::to_string(FreePort());
    const std::string common = kThreeSteps + " --world-size 2 --master 127.0.0.1:" + port + " --bind 127.0.0.1 --out ";
    const Run r = Shell(std::string(MODESCOPE_BINARY) + " " + common + dir.Path("y") + " --rank 1 --batch 4 2> " +
                            dir.Path("rank1.txt") + " & " + MODESCOPE_BINARY + " " + common + dir.Path("y") +
                            " --rank 0; s=$?; wait $!; echo $? > " + dir.Path("rank1.code") + "; exit $s",
                        dir);
    CHECK(r.code == 1);
    CHECK(Lines(r.err) == 1);
    CHECK(r.err.find("rank 0 has --batch=8 but rank 1 has --batch=4") != std::string::npos);
    const std::string rank1 = test::Head(dir.Path("rank1.txt"), 5);
    INFO(rank1);
    CHECK(Lines(rank1) == 1);
    CHECK(rank1.find("rank 1 has --batch=4 but rank 0 has --batch=8") != std::string::npos);
    CHECK(test::Head(dir.Path("rank1.code"), 1) == "1\n");
  }
}

TEST_CASE("a rank that dies ends the run on every rank with a clear line, not a hang", "[distributed]") {
  test::TempDir dir;
  const std::string run = dir.Path("run");
  // Rank 1 is killed once the first epoch's checkpoint is there; the run must end well before 40 epochs would.
  const Run r = Shell(std::string(MODESCOPE_BINARY) +
                          " train --set zara1 --epochs 40 --max-windows 40 --val-k 2 --nproc 2 --out " + run +
                          " & launcher=$!; while [ ! -f " + run + "/last.pt ]; do sleep 0.05; done; "
                          "pkill -KILL -f -- '[-]-rank 1 --store-file'; wait $launcher",  // [-]: not this shell's own line
                      dir);
  INFO(r.err);
  CHECK(r.code == 1);
  CHECK(r.err.find("rank 0: lost contact with the other ranks") != std::string::npos);
  CHECK(r.err.find("--nproc 2: rank 1 was killed by signal Killed; the run stopped") != std::string::npos);
  // What rank 0 wrote is whole: the last complete epoch loads; and the run stopped, not carried on
  // alone to epoch 40 (a hang would meet CTest's timeout instead of a timed assertion here).
  const int epoch = Predictor::Load(run + "/last.pt").Info().epoch;
  CHECK(epoch >= 1);
  CHECK(epoch < 40);
}

TEST_CASE("a run of two ranks resumes to the run it would have been, and Ctrl-C stops both", "[distributed]") {
  test::TempDir dir;
  const std::string tiny = "train --set zara1 --max-windows 17 --val-k 2 --rotate --seed 5 --nproc 2 --out ";
  REQUIRE(Modescope(tiny + dir.Path("whole") + " --epochs 2", dir).code == 0);
  REQUIRE(Modescope(tiny + dir.Path("parts") + " --epochs 1", dir).code == 0);
  const Run r = Modescope(tiny + dir.Path("parts") + " --epochs 2 --resume", dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(MaxDifference(Weights(dir.Path("whole/last.pt")), Weights(dir.Path("parts/last.pt"))) == 0.0);

  // Ctrl-C sent to the launcher alone is passed on; both ranks stop at the same step.
  const std::string run = dir.Path("stopped");
  const Run c = Shell(std::string(MODESCOPE_BINARY) + " train --set zara1 --epochs 40 --max-windows 40 --val-k 2 --nproc 2 --out " +
                          run + " & launcher=$!; while [ ! -f " + run + "/last.pt ]; do sleep 0.05; done; kill -INT $launcher; wait $launcher",
                      dir);
  INFO(c.err);
  CHECK(c.code == 1);
  CHECK(c.err.find("train: interrupted in epoch") != std::string::npos);
  CHECK(c.err.find("lost contact") == std::string::npos);  // they stopped together, not one after the other
  CHECK(Predictor::Load(run + "/last.pt").Info().epoch >= 1);
}
