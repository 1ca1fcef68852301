// The shipped data is the data README says it is: all 82 files, checksums intact.
#include <catch2/catch.hpp>
#include <filesystem>

#include "model/data/scene.h"
#include "tests/test_util.h"

using namespace modescope;

TEST_CASE("Assets: the ETH/UCY copy has 82 files and every SHA256 checks", "[assets]") {
  CHECK(ListSceneFiles(test::EthUcyDir()).size() == 82);
  // sha256sum is coreutils; --quiet prints only failures, --strict rejects malformed lines.
  const std::string cmd = "cd " + test::EthUcyDir() + " && sha256sum --quiet --strict -c SHA256SUMS";
  CHECK(std::system(cmd.c_str()) == 0);
  CHECK(std::filesystem::exists(test::EthUcyDir() + "/README.md"));
}

#include "model/evaluate.h"
#include "model/predictor.h"

TEST_CASE("Assets: every shipped checkpoint loads and predicts its own test split", "[assets]") {
  const std::string models = std::string(MODESCOPE_ASSETS_DIR) + "/models";
  int found = 0;
  for (const char* set : {"eth", "hotel", "univ", "zara1", "zara2"}) {
    const std::string path = models + "/" + set + "-v1.pt";
    if (!std::filesystem::exists(path)) continue;
    ++found;
    INFO(path);
    const Predictor model = Predictor::Load(path);
    CHECK(model.Info().train_set == set);
    CHECK(model.Options().variant == Variant::kV1);
    // Shipped with the spread `calibrate` chose on val from its grid (docs/RESULTS.md).
    CHECK(model.Options().sample_sigma_scale > 0.1);
    CHECK(model.Options().sample_sigma_scale <= 1.0);
    std::vector<Window> windows = BuildFolderWindows(test::EthUcyDir() + "/" + set + "/test", model.Options().window);
    windows.resize(std::min<size_t>(windows.size(), 16));
    const Metrics m = Evaluate(model, windows, 20, 1);
    // A trained model beats standing still by far: best-of-20 ADE well under 1 m on these sets.
    CHECK(m.ade_ped > 0.0);
    CHECK(m.ade_ped < 1.0);
    CHECK(m.fde_ped >= m.ade_ped * 0.5);
  }
  CHECK(found == 5);  // one model per leave-one-out set
}
