// Any predictor's forecasts: sample --format csv, eval --predictions, and clear refusals.
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "renderer/image_sink.h"
#include "tests/cli/run_modescope.h"
#include "tests/test_util.h"

using namespace modescope;

namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// `content` written to `bad` and scored on `data`: refused in one line naming the file and `expect`.
void CheckRefused(const test::TempDir& dir, const std::string& data, const std::string& bad, const std::string& content,
                  const std::string& expect) {
  test::WriteText(bad, content);
  const Run b = Modescope("eval --predictions " + bad + " --test " + data + " --partial", dir);
  INFO(expect << " <- " << b.err);
  CHECK(b.code != 0);
  CHECK(b.err.find(bad) != std::string::npos);
  CHECK(b.err.find(expect) != std::string::npos);
  CHECK(Lines(b.err) == 1);
}

}  // namespace

TEST_CASE("CLI: a model's samples written as predictions score as the model does; bad files are refused", "[predictions]") {
  test::TempDir dir;
  const std::string model = std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt", data = test::ZaraTest();
  const std::string csv = dir.Path("pred.csv");
  REQUIRE(Modescope("sample --model " + model + " --data " + data + " --format csv --k 5 --out " + csv, dir).code == 0);
  Run r = Modescope("eval --predictions " + csv + " --test " + data + " --k 5 --json", dir);
  REQUIRE(r.code == 0);
  const auto p = nlohmann::json::parse(r.out)["sets"][0];
  r = Modescope("eval --model " + model + " --test " + data + " --k 5 --json", dir);
  REQUIRE(r.code == 0);
  const auto m = nlohmann::json::parse(r.out)["sets"][0];
  // Best of K in both conventions: the same numbers to the last bit (the file keeps every float).
  for (const char* key : {"windows", "agents", "ade_per_pedestrian", "fde_per_pedestrian", "ade_joint", "fde_joint"})
    CHECK(p[key] == m[key]);
  CHECK(p["left_out_windows"] == 0);

  // One window only: the rest are missing, an error naming one, unless --partial.
  const std::string one = dir.Path("one.csv");
  REQUIRE(Modescope("sample --model " + model + " --data " + data + " --frame 800 --format csv --k 3 --out " + one, dir).code == 0);
  r = Modescope("eval --predictions " + one + " --test " + data, dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("no predictions for the window of crowds_zara01.txt") != std::string::npos);
  r = Modescope("eval --predictions " + one + " --test " + data + " --partial --json", dir);
  REQUIRE(r.code == 0);
  const auto part = nlohmann::json::parse(r.out)["sets"][0];
  CHECK(part["windows"] == 1);
  CHECK(part["left_out_windows"] == 601);

  // Bad rows: one line naming the file and the row.
  const std::string text = ReadAll(one);
  const size_t second = text.find('\n') + 1, third = text.find('\n', second) + 1;
  const std::string header = text.substr(0, second), row = text.substr(second, third - second), rest = text.substr(second);
  auto refused = [&](const std::string& content, const std::string& expect) {
    CheckRefused(dir, data, dir.Path("bad.csv"), content, expect);
  };
  refused(header + row + rest, "duplicate row");
  const size_t x_at = [&] {
    size_t at = 0;
    for (int c = 0; c < 5; ++c) at = row.find(',', at) + 1;
    return at;
  }();
  const std::string nan_row = row.substr(0, x_at) + "nan" + row.substr(row.find(',', x_at));
  refused(header + nan_row + rest.substr(row.size()), "x");
  refused("scene,obs_frame,agent,frame,x,y\n" + rest, "expected the header");
  refused(header + rest.substr(0, rest.rfind('\n', rest.size() - 2) + 1), "rows, expected");  // one position short
  refused(header + Replace(rest, "crowds_zara01.txt,800,", "crowds_zara01.txt,805,"), "no window of the data");
}

TEST_CASE("CLI: TrajNet++ ndjson predictions score exactly as the CSV's; bad records are refused", "[predictions]") {
  test::TempDir dir;
  // The first 1500 frames of zara1 test: a few dozen windows, so that each eval below takes a moment.
  const std::string model = std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt";
  const std::string data = test::ZaraTestSlice(dir.Path("slice"));
  // Named after the data file, as TrajNet++ names a predictions file.
  const std::string nd = dir.Path("crowds_zara01.ndjson"), csv = dir.Path("pred.csv");
  REQUIRE(Modescope("sample --model " + model + " --data " + data + " --format ndjson --k 3 --out " + nd, dir).code == 0);
  REQUIRE(Modescope("sample --model " + model + " --data " + data + " --format csv --k 3 --out " + csv, dir).code == 0);
  const std::string text = ReadAll(nd);
  CHECK(text.rfind("{\"scene\":{", 0) == 0);
  CHECK(text.find("\"prediction_number\":2") != std::string::npos);
  Run r = Modescope("eval --predictions " + nd + " --test " + data + " --json", dir);
  REQUIRE(r.code == 0);
  const auto n = nlohmann::json::parse(r.out)["sets"][0];
  r = Modescope("eval --predictions " + csv + " --test " + data + " --json", dir);
  REQUIRE(r.code == 0);
  const auto c = nlohmann::json::parse(r.out)["sets"][0];
  for (const char* key : {"windows", "agents", "k", "ade_per_pedestrian", "fde_per_pedestrian", "ade_joint", "fde_joint",
                          "ade_k1", "fde_k1"})
    CHECK(n[key] == c[key]);
  // Observation records (no prediction_number) are skipped, as TrajNet++'s tools write them too.
  const std::string with_obs = dir.Path("obs/crowds_zara01.ndjson");
  test::WriteText(with_obs, "{\"track\":{\"f\":0,\"p\":1,\"x\":13.4,\"y\":3.9}}\n" + text);
  r = Modescope("eval --predictions " + with_obs + " --test " + data + " --json", dir);
  REQUIRE(r.code == 0);
  CHECK(nlohmann::json::parse(r.out)["sets"][0]["ade_per_pedestrian"] == c["ade_per_pedestrian"]);
  // A file named after another data file predicts none of these windows.
  const std::string other = dir.Path("crowds_zara02.ndjson");
  test::WriteText(other, text);
  r = Modescope("eval --predictions " + other + " --test " + data, dir);
  CHECK(r.code != 0);
  CHECK(r.err.find(other + ": its scene column names crowds_zara02, none of the data's scenes (crowds_zara01)") !=
        std::string::npos);
  // One line naming file and line.
  auto refused = [&](const std::string& content, const std::string& expect) {
    CheckRefused(dir, data, dir.Path("bad/crowds_zara01.ndjson"), content, expect);
  };
  const size_t first_track = text.find("{\"track\"");
  const std::string track = text.substr(first_track, text.find('\n', first_track) + 1 - first_track);
  refused(text + track, "duplicate row");
  refused(text + "not json\n", "expected one JSON object per line");
  refused(Replace(text, "\"prediction_number\":1,", "\"prediction_number\":7,"), "missing sample 1; sample 7 beyond them");
  refused(Replace(text, "\"x\":", "\"x\":null,\"z\":"), "track \"x\": expected a number");
}

TEST_CASE("CLI: a folder's ndjson predictions are a folder of one file per data file; eval reads it whole", "[predictions]") {
  test::TempDir dir;
  const std::string model = std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt";
  // Two data files in one folder, as univ's test split has: zara1's first 1500 frames under two names.
  const std::string slice = test::ZaraTestSlice(dir.Path("slice"));
  const std::string data = dir.Path("two");
  test::WriteText(data + "/first.txt", ReadAll(slice));
  test::WriteText(data + "/second.txt", ReadAll(slice));
  const std::string preds = dir.Path("preds");
  Run r = Modescope("sample --model " + model + " --data " + data + " --format ndjson --k 3 --out " + preds, dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(ReadAll(preds + "/first.ndjson").rfind("{\"scene\":{", 0) == 0);
  // The same windows (eval's draws differ: each window has its own place in the split's draws).
  CHECK(Lines(ReadAll(preds + "/second.ndjson")) == Lines(ReadAll(preds + "/first.ndjson")));
  // The round trip: the folder scores as the model's own draws (eval --model), in both conventions.
  r = Modescope("eval --predictions " + preds + " --test " + data + " --json", dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto got = nlohmann::json::parse(r.out)["sets"][0];
  r = Modescope("eval --model " + model + " --test " + data + " --k 3 --json", dir);
  REQUIRE(r.code == 0);
  const auto own = nlohmann::json::parse(r.out)["sets"][0];
  for (const char* key : {"windows", "agents", "ade_per_pedestrian", "fde_per_pedestrian", "ade_joint", "fde_joint"})
    CHECK(got[key] == own[key]);
  // Without one file, that file's windows have none: named, or left out with --partial.
  std::filesystem::remove(preds + "/second.ndjson");
  r = Modescope("eval --predictions " + preds + " --test " + data, dir);
  CHECK(r.code != 0);
  CHECK(r.err.find(preds + ": no predictions for the window of second.txt") != std::string::npos);
  // A file with another K is named.
  REQUIRE(Modescope("sample --model " + model + " --data " + data + "/second.txt --format ndjson --k 2 --out " + preds +
                        "/second.ndjson",
                    dir).code == 0);
  r = Modescope("eval --predictions " + preds + " --test " + data, dir);
  CHECK(r.code != 0);
  CHECK(r.err.find(preds + "/second.ndjson: 2 samples per agent, but " + preds + "/first.ndjson has 3") != std::string::npos);
  CHECK(Lines(r.err) == 1);
  // A folder without ndjson files, and a folder's ndjson without --out.
  std::filesystem::create_directories(dir.Path("none"));
  r = Modescope("eval --predictions " + dir.Path("none") + " --test " + data, dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("holds TrajNet++ .ndjson files (one per data file); none here") != std::string::npos);
  r = Modescope("sample --model " + model + " --data " + data + " --format ndjson --k 2", dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("--format ndjson of a folder: --out FOLDER is required") != std::string::npos);
}

TEST_CASE("CLI: render --predictions draws the file's fan; the model's own fan is its samples", "[predictions]") {
  test::TempDir dir;
  const std::string model = std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt", data = test::ZaraTest();
  const std::string csv = dir.Path("pred.csv");
  // The model's own K = 6 draws of the window ending at frame 800, written as predictions: the file's fan
  // is then the model's fan pixel for pixel (but for the legend, which names the file: the right half).
  REQUIRE(Modescope("sample --model " + model + " --data " + data + " --frame 800 --format csv --k 6 --seed 4 --out " + csv,
                    dir).code == 0);
  const std::string view = "render --data " + data + " --model " + model + " --frame 800 --view fan --size 480x300 ";
  // K = 1: the samples' mean both ways (a file's K = 1 is otherwise its sample 0).
  REQUIRE(Modescope(view + "--predictions " + csv + " --single mean --out " + dir.Path("file.png"), dir).code == 0);
  REQUIRE(Modescope(view + "--k 6 --seed 4 --single mean --out " + dir.Path("own.png"), dir).code == 0);
  const Image file = ReadImage(dir.Path("file.png")), own = ReadImage(dir.Path("own.png"));
  REQUIRE(file.width == own.width);
  long differ_left = 0, differ = 0;
  for (int y = 0; y < file.height; ++y)
    for (int x = 0; x < file.width; ++x) {
      const bool d = std::memcmp(file.Pixel(x, y), own.Pixel(x, y), 4) != 0;
      differ += d;
      if (x < file.width / 2) differ_left += d;
    }
  CHECK(differ > 0);  // the legends differ
  INFO("pixels that differ in the left half: " << differ_left);
  CHECK(differ_left == 0);
  Run r = Modescope(view + "--predictions " + csv + " --k 3 --out " + dir.Path("x.png"), dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("--predictions: the fan is the file's samples; --k and --seed are the model's") != std::string::npos);
  r = Modescope("render --data " + data + " --model " + model + " --frame 810 --view fan --predictions " + csv + " --out " +
                    dir.Path("y.png"),
                dir);
  CHECK(r.code != 0);
  CHECK(r.err.find(csv + ": no predictions for the window of crowds_zara01.txt ending its observation at frame 810") !=
        std::string::npos);
}

TEST_CASE("CLI: render --predictions without a model draws the same fan as with one; edges need a model", "[predictions]") {
  test::TempDir dir;
  const std::string model = std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt", data = test::ZaraTest();
  const std::string nd = dir.Path("crowds_zara01.ndjson");
  REQUIRE(Modescope("sample --model " + model + " --data " + data + " --frame 800 --format ndjson --k 5 --seed 2 --out " + nd,
                    dir).code == 0);
  // A fan view of a file draws no edges, so the model changes nothing in it: the same pixels, legend too.
  const std::string view = "render --data " + data + " --frame 800 --size 400x260 --predictions " + nd + " ";
  REQUIRE(Modescope(view + "--model " + model + " --view fan --out " + dir.Path("with.png"), dir).code == 0);
  const Run alone = Modescope(view + "--out " + dir.Path("alone.png"), dir);
  INFO(alone.err);
  REQUIRE(alone.code == 0);
  const Image with = ReadImage(dir.Path("with.png")), without = ReadImage(dir.Path("alone.png"));
  REQUIRE(with.width == without.width);
  REQUIRE(with.height == without.height);
  CHECK(with.rgba == without.rgba);
  long blue = 0;  // the fan's ink is there at all (kFan, 40,90,200)
  for (int y = 0; y < without.height; ++y)
    for (int x = 0; x < without.width; ++x) blue += without.Pixel(x, y)[2] > 150 && without.Pixel(x, y)[0] < 120;
  CHECK(blue > 50);
  Run r = Modescope(view + "--view modes --out " + dir.Path("m.png"), dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("--view modes: the edges' modes are a model's; give --model") != std::string::npos);
  CHECK(Lines(r.err) == 1);
  r = Modescope("render --data " + data + " --frame 800 --out " + dir.Path("n.png"), dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("--model CKPT is required (or, for a fan of another predictor's forecasts alone, --predictions FILE)") !=
        std::string::npos);
  // video and sheet take the same path.
  REQUIRE(Modescope("sheet --data " + data + " --frames 800,810 --cols 2 --size 200x130 --predictions " + nd + " --out " +
                        dir.Path("s.png"),
                    dir).code != 0);  // frame 810's window has no predictions: named, as with a model
  REQUIRE(Modescope("sheet --data " + data + " --frames 800 --cols 1 --size 400x260 --predictions " + nd + " --out " +
                        dir.Path("s.png"),
                    dir).code == 0);
  CHECK(ReadImage(dir.Path("s.png")).rgba == without.rgba);
}

TEST_CASE("CLI: convert --help documents the predictions formats with an example row that reads", "[predictions]") {
  test::TempDir dir;
  const Run h = Modescope("convert --help", dir);
  REQUIRE(h.code == 0);
  CHECK(h.out.find("scene,obs_frame,agent,sample,frame,x,y") != std::string::npos);
  CHECK(h.out.find("prediction_number") != std::string::npos);
  // The help's example row, under the header, is a predictions file the reader takes.
  const size_t at = h.out.find("crowds_zara01.txt,800,");
  REQUIRE(at != std::string::npos);
  const std::string row = h.out.substr(at, h.out.find('\n', at) - at);
  const std::string csv = dir.Path("one.csv");
  test::WriteText(csv, "scene,obs_frame,agent,sample,frame,x,y\n" + row + "\n");
  const Run r = Modescope("eval --predictions " + csv + " --test " + test::ZaraTest() + " --partial", dir);
  INFO(r.err);
  // One agent's one position is not a whole window's: the reader took the row, the matcher names its window.
  CHECK(r.code != 0);
  CHECK(r.err.find("the window of crowds_zara01.txt ending at frame 800 has no predictions for pedestrian") !=
        std::string::npos);
}

TEST_CASE("CLI: eval --predictions counts planted collisions as Col-I, and none against truths far away", "[predictions]") {
  test::TempDir dir;
  // Three walkers 3 m apart in y, one window of 20 steps (its observation ends at frame 70).
  std::string scene, preds = "scene,obs_frame,agent,sample,frame,x,y\n";
  for (int t = 0; t < 20; ++t)
    for (int a = 1; a <= 3; ++a)
      scene += std::to_string(10 * t) + " " + std::to_string(a) + " " + std::to_string(0.4 * t) + " " +
               std::to_string(3.0 * (a - 1)) + "\n";
  // Sample 0: agents 1 and 2 on one path at y = 20 (a collision), agent 3 at y = 30; sample 1: all apart.
  const double y[2][3] = {{20, 20, 30}, {20, 25, 30}};
  for (int s = 0; s < 2; ++s)
    for (int a = 1; a <= 3; ++a)
      for (int t = 8; t < 20; ++t)
        preds += "walk.txt,70," + std::to_string(a) + "," + std::to_string(s) + "," + std::to_string(10 * t) + "," +
                 std::to_string(0.4 * t) + "," + std::to_string(y[s][a - 1]) + "\n";
  test::WriteText(dir.Path("walk.txt"), scene);
  test::WriteText(dir.Path("p.csv"), preds);
  const Run r = Modescope("eval --predictions " + dir.Path("p.csv") + " --test " + dir.Path("walk.txt") + " --json", dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto doc = nlohmann::json::parse(r.out);
  // No model and no sampling seed of ours scored these: the JSON names the file instead.
  CHECK(!doc.contains("model"));
  CHECK(!doc.contains("seed"));
  CHECK(doc["predictions"] == dir.Path("p.csv"));
  const auto row = doc["sets"][0];
  CHECK(row["agents"] == 3);
  CHECK(row["col1"].get<double>() == Approx(2.0 / 3));    // K = 1 is sample 0: agents 1 and 2
  CHECK(row["col1_k"].get<double>() == Approx(1.0 / 3));  // each of them in one sample of two
  CHECK(row["col2"].get<double>() == 0);                   // no forecast near another's truth
  CHECK(row["col2_k"].get<double>() == 0);
  CHECK(row["col_truth"].get<double>() == 0);              // the truths are 3 m apart
}

TEST_CASE("CLI: what another predictor's author trips on is named plainly (issue 46)", "[predictions]") {
  test::TempDir dir;
  const std::string model = std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt", data = test::ZaraTest();
  const std::string one = dir.Path("one.csv");
  REQUIRE(Modescope("sample --model " + model + " --data " + data + " --frame 800 --format csv --k 3 --out " + one, dir).code == 0);
  const std::string text = ReadAll(one), header = text.substr(0, text.find('\n') + 1);
  std::vector<std::string> rows;
  for (size_t at = header.size(); at < text.size();) {
    const size_t end = text.find('\n', at);
    rows.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  auto fields = [](const std::string& row) {
    std::vector<std::string> f;
    std::stringstream ss(row);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    return f;
  };
  auto eval = [&](const std::string& content) {
    test::WriteText(dir.Path("t.csv"), content);
    return Modescope("eval --predictions " + dir.Path("t.csv") + " --test " + data + " --partial", dir);
  };
  // The scene named by its stem: both names given, not "no predictions for the window".
  Run r = eval(header + Replace(text.substr(header.size()), "crowds_zara01.txt,", "crowds_zara01,"));
  CHECK(r.code == 1);
  CHECK(r.err.find("its scene column names crowds_zara01, none of the data's scenes (crowds_zara01.txt)") !=
        std::string::npos);
  CHECK(Lines(r.err) == 1);
  // The first agent without its last sample: it is the one named, with its count and what is missing.
  const std::string first_agent = fields(rows[0])[2];
  std::string short_one = header;
  for (const std::string& row : rows)
    if (!(fields(row)[2] == first_agent && fields(row)[3] == "2")) short_one += row + "\n";
  r = eval(short_one);
  CHECK(r.code == 1);
  CHECK(r.err.find("agent " + first_agent + ": has 2 samples, but most agents of the file have 3 samples (0..2): "
                   "missing sample 2") != std::string::npos);
  CHECK(r.err.find("mixed K") == std::string::npos);
  // obs_frame one step early: the frames the file has, the frames the window predicts, what obs_frame is.
  r = eval(header + Replace(text.substr(header.size()), "crowds_zara01.txt,800,", "crowds_zara01.txt,790,"));
  CHECK(r.code == 1);
  CHECK(r.err.find("has frames 810..920, but the data's window ending its observation at obs_frame 790 predicts frames "
                   "800..910 (obs_frame is the last observed frame") != std::string::npos);
  // x and y swapped: scored, with a warning that names the rule.
  std::string swapped = header;
  for (const std::string& row : rows) {
    auto f = fields(row);
    std::swap(f[5], f[6]);
    swapped += f[0] + "," + f[1] + "," + f[2] + "," + f[3] + "," + f[4] + "," + f[5] + "," + f[6] + "\n";
  }
  r = eval(swapped);
  CHECK(r.code == 0);
  CHECK(r.err.find("start more than 2 m from the pedestrian's last observed position") != std::string::npos);
  CHECK(r.err.find("Swapped x and y") != std::string::npos);
  // As written, no warning.
  r = eval(text);
  CHECK(r.code == 0);
  CHECK(r.err.find("warning") == std::string::npos);
}
