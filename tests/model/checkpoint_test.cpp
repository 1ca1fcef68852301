// Damaged checkpoints: a real checkpoint with one byte changed at many places,
// or cut at many lengths, either loads with exactly the same weights, options and
// info, or is refused with one clear line; never a crash, never other numbers.
#include <catch2/catch.hpp>
#include <fstream>
#include <random>
#include <sstream>

#include "base/user_error.h"
#include "model/internal/predictor_impl.h"
#include "model/predictor.h"
#include "tests/test_util.h"

using namespace modescope;

namespace {

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void WriteBytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

bool SameModel(Predictor& a, Predictor& b) {
  if (a.Options().ToJson() != b.Options().ToJson()) return false;
  const CheckpointInfo &x = a.Info(), &y = b.Info();
  if (x.train_set != y.train_set || x.train_checksum != y.train_checksum || x.epoch != y.epoch ||
      x.val_ade != y.val_ade || x.command != y.command)
    return false;
  const auto pa = ImplOf(a).net->named_parameters(true), pb = ImplOf(b).net->named_parameters(true);
  if (pa.size() != pb.size()) return false;
  for (const auto& p : pa) {
    const torch::Tensor* q = pb.find(p.key());
    if (!q || !torch::equal(p.value(), *q)) return false;
  }
  return true;
}

struct Outcome {
  int loaded = 0, refused = 0;
};

// Loads `bytes` from a file; a load must give the reference model or a UserError naming the file.
void Check(const std::string& bytes, const std::string& path, Predictor& reference, Outcome& o, const std::string& what) {
  WriteBytes(path, bytes);
  try {
    Predictor p = Predictor::Load(path);
    INFO(what);
    CHECK(SameModel(p, reference));
    ++o.loaded;
  } catch (const UserError& e) {
    const std::string msg = e.what();
    INFO(what << ": " << msg);
    CHECK(msg.rfind(path + ": ", 0) == 0);
    CHECK(msg.find('\n') == std::string::npos);
    ++o.refused;
  }
}

}  // namespace

TEST_CASE("Checkpoint: the payload digest refuses damaged bytes anywhere", "[model]") {
  test::TempDir dir;
  const std::string good = dir.Path("good.pt"), bad = dir.Path("bad.pt");
  {
    Predictor shipped = Predictor::Load(std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt");
    shipped.Save(good);
  }
  Predictor reference = Predictor::Load(good);
  CHECK(reference.Info().verified);
  const std::string bytes = ReadBytes(good);
  REQUIRE(bytes.size() > 100000);
  // The archive's folder is not named after the temporary file of the save.
  CHECK(bytes.find(".tmp-") == std::string::npos);

  Outcome flips;
  std::mt19937 rng(17);
  std::vector<size_t> positions;
  // Spread over the whole file, plus the first and last kilobyte (local headers, directory, end record).
  for (int i = 0; i < 250; ++i) positions.push_back(rng() % bytes.size());
  for (size_t i = 0; i < 1024; i += 16) positions.push_back(i);
  for (size_t i = 1; i <= 1024; i += 16) positions.push_back(bytes.size() - i);
  for (size_t pos : positions) {
    std::string damaged = bytes;
    damaged[pos] = static_cast<char>(damaged[pos] ^ (1 << (rng() % 8)));
    Check(damaged, bad, reference, flips, "bit flip at byte " + std::to_string(pos));
  }
  // Most flips land in the weights: those must all be refused.
  CHECK(flips.refused > static_cast<int>(positions.size()) / 2);

  Outcome cuts;
  for (int i = 0; i < 60; ++i) {
    const size_t n = (i < 40) ? bytes.size() * i / 40 : bytes.size() - 1 - rng() % 4096;
    Check(bytes.substr(0, n), bad, reference, cuts, "cut at " + std::to_string(n) + " bytes");
  }
  CHECK(cuts.loaded == 0);

  // A fresh save of an altered model carries a fresh digest: it loads, and is not the reference.
  {
    Predictor altered = Predictor::Load(good);
    torch::NoGradGuard no_grad;
    ImplOf(altered).net->named_parameters(true).begin()->value().add_(1e-3);
    altered.Save(dir.Path("altered.pt"));
    Predictor back = Predictor::Load(dir.Path("altered.pt"));
    CHECK(back.Info().verified);
    CHECK_FALSE(SameModel(back, reference));
  }
}
