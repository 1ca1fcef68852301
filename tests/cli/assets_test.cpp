// The shipped data is the data README says it is: all 82 files, checksums intact.
#include <catch2/catch.hpp>
#include <filesystem>

#include "model/scene.h"
#include "tests/test_util.h"

using namespace modescope;

TEST_CASE("Assets: the ETH/UCY copy has 82 files and every SHA256 checks", "[assets]") {
  CHECK(ListSceneFiles(test::EthUcyDir()).size() == 82);
  // sha256sum is coreutils; --quiet prints only failures, --strict rejects malformed lines.
  const std::string cmd = "cd " + test::EthUcyDir() + " && sha256sum --quiet --strict -c SHA256SUMS";
  CHECK(std::system(cmd.c_str()) == 0);
  CHECK(std::filesystem::exists(test::EthUcyDir() + "/README.md"));
}
