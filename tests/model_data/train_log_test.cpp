// The training log read by column name (model/data/train_log.h).
#include <catch2/catch.hpp>
#include <fstream>

#include "base/user_error.h"
#include "model/data/train_log.h"
#include "tests/test_util.h"

using namespace modescope;

TEST_CASE("train log: columns by name, provenance and resumption lines skipped", "[data]") {
  CHECK(TrainLogHeader() == "epoch,mdn,social,grad_norm,val_ade,val_fde,seconds,best,val_single_ade,val_single_fde\n");
  test::TempDir dir;
  const std::string path = dir.Path("train.log");
  std::ofstream(path) << "# provenance: {}\n" << TrainLogHeader() << "1,-1.5,-5,20,0.35,0.59,35.1,1,0.49,1.07\n"
                      << "# resumed after epoch 1: {}\n"
                      << "2,-1.8,-6,19,0.33,0.63,36.8,1,0.48,1.05\n";
  const TrainLog log = ReadTrainLog(path);
  REQUIRE(log.rows.size() == 2);
  CHECK(log.rows[1][log.Column("val_ade")] == 0.33);
  CHECK(log.rows[0][log.Column("seconds")] == 35.1);
  CHECK(log.rows[1][log.Column("val_single_fde")] == 1.05);
  CHECK_THROWS_WITH(log.Column("val_ade_k1"), Catch::Contains("has no column val_ade_k1"));
  // An older log, eight columns: read by name all the same.
  std::ofstream(path) << "epoch,mdn,social,grad_norm,val_ade,val_fde,seconds,best\n1,-1,-2,3,0.4,0.8,30,1\n";
  CHECK(ReadTrainLog(path).rows[0][ReadTrainLog(path).Column("val_fde")] == 0.8);
  // Damage: one line naming the file and line.
  std::ofstream(path) << TrainLogHeader() << "1,-1.5,x,20,0.35,0.59,35.1,1,0.49,1.07\n";
  CHECK_THROWS_WITH(ReadTrainLog(path), Catch::Contains("train.log:2: column social: expected a number, found \"x\""));
  std::ofstream(path) << TrainLogHeader() << "1,-1.5\n";
  CHECK_THROWS_WITH(ReadTrainLog(path), Catch::Contains("train.log:2: expected 10 cells, found 2"));
  std::ofstream(path) << "mdn,social\n";
  CHECK_THROWS_WITH(ReadTrainLog(path), Catch::Contains("expected the header"));
  CHECK_THROWS_AS(ReadTrainLog(dir.Path("none.log")), UserError);
}
