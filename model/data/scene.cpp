#include "model/data/scene.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "base/read_file.h"
#include "base/user_error.h"
#include "model/data/formats/trajectory_file.h"

namespace modescope {
namespace {

namespace fs = std::filesystem;

using Row = TrajectoryRow;

std::string Where(const std::string& path, int line) { return path + ":" + std::to_string(line) + ": "; }

}  // namespace

void SceneOptions::Check() const {
  CheckUser(frame_step >= 0, "--frame-step: expected a positive integer (or 0: found from the data), got " +
                                 std::to_string(frame_step));
  CheckUser(step_s > 0 && std::isfinite(step_s), "--step-s: expected a positive number of seconds");
  CheckUser(max_abs_coord_m > 0, "--max-coord: expected a positive number of metres");
}

Scene ParseScene(const std::string& text, const std::string& path, const SceneOptions& options) {
  options.Check();
  const TrajectoryFile file = ReadTrajectory(text, path, FormatOf(path, options.format), options.max_abs_coord_m);
  // Rows to be predicted (unknown positions) are not part of the scene.
  std::vector<Row> rows;
  rows.reserve(file.rows.size());
  for (const Row& r : file.rows) {
    if (r.known) rows.push_back(r);
  }
  CheckUser(!rows.empty(), path + ":1: every position is unknown (\"?\"): nothing to read");

  Scene scene;
  scene.path = path;
  scene.name = fs::path(path).filename().string();
  scene.options = options;
  scene.rows = static_cast<long>(rows.size());

  long first_frame = rows[0].frame;
  for (const Row& r : rows) first_frame = std::min(first_frame, r.frame);
  scene.first_frame = static_cast<int>(first_frame);
  if (options.frame_step == 0) {
    long step = 0;
    for (const Row& r : rows) step = std::gcd(step, r.frame - first_frame);
    scene.options.frame_step = step > 0 && step <= std::numeric_limits<int>::max() ? static_cast<int>(step) : 10;  // one frame only: ETH/UCY's
  }
  const SceneOptions& grid = scene.options;
  for (const Row& r : rows) {
    if ((r.frame - first_frame) % grid.frame_step != 0) {
      throw UserError(Where(path, r.line) + "frame id " + std::to_string(r.frame) + " is off the " +
                      std::to_string(grid.frame_step) + "-frame step grid (first frame " +
                      std::to_string(first_frame) + ")");
    }
  }

  // Sort by (ped, frame), keeping file order for equal keys so duplicates name the later line.
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return a.ped != b.ped ? a.ped < b.ped : a.frame < b.frame;
  });
  long last_step = 0;
  for (size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    const long step_long = (r.frame - first_frame) / grid.frame_step;
    CheckUser(step_long < 10000000, Where(path, r.line) + "frame id " + std::to_string(r.frame) +
                                        " is more than 10 million steps after the first frame");
    const int step = static_cast<int>(step_long);
    last_step = std::max<long>(last_step, step);
    if (scene.tracks.empty() || scene.tracks.back().ped_id != r.ped) {
      scene.tracks.push_back(Track{});
      scene.tracks.back().ped_id = r.ped;
    }
    Track& t = scene.tracks.back();
    if (!t.steps.empty() && t.steps.back() == step) {
      const Row& prev = rows[k - 1];
      const Row& later = prev.line > r.line ? prev : r;
      const Row& earlier = prev.line > r.line ? r : prev;
      throw UserError(Where(path, later.line) + "duplicate (frame " + std::to_string(r.frame) + ", pedestrian " +
                      std::to_string(r.ped) + "), first at line " + std::to_string(earlier.line));
    }
    const Eigen::Vector2d p(r.x, r.y);
    const bool continues = !t.steps.empty() && t.steps.back() == step - 1;
    t.offset_m.push_back(continues ? Eigen::Vector2d(p - t.pos_m.back()) : Eigen::Vector2d::Zero());
    t.steps.push_back(step);
    t.pos_m.push_back(p);
  }
  scene.num_steps = static_cast<int>(last_step + 1);
  scene.present.assign(scene.num_steps, {});
  for (int ti = 0; ti < static_cast<int>(scene.tracks.size()); ++ti) {
    const Track& t = scene.tracks[ti];
    for (int k = 0; k < static_cast<int>(t.steps.size()); ++k) scene.present[t.steps[k]].push_back({ti, k});
  }
  return scene;
}

Scene LoadScene(const std::string& path, const SceneOptions& options) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw UserError(path + ": no such file");
  if (fs::is_directory(path, ec)) throw UserError(path + ": is a folder, expected a trajectory file");
  return ParseScene(ReadTextFile(path, "the trajectory file"), path, options);
}

std::vector<std::string> ListSceneFiles(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw UserError(path + ": no such file or folder");
  if (!fs::is_directory(path, ec)) return {path};
  std::vector<std::string> files;
  for (auto it = fs::recursive_directory_iterator(path, ec); it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (ec) throw UserError(path + ": cannot list folder: " + ec.message());
    const std::string name = it->path().filename().string();
    if (!name.empty() && name[0] == '.') {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    const std::string ext = it->path().extension().string();
    if (it->is_regular_file() && (ext == ".txt" || ext == ".ndjson" || ext == ".csv")) files.push_back(it->path().string());
  }
  if (ec) throw UserError(path + ": cannot list folder: " + ec.message());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw UserError(path + ": folder holds no trajectory file (.txt, .ndjson or .csv)");
  return files;
}

std::vector<Scene> LoadScenes(const std::string& path, const SceneOptions& options) {
  std::vector<Scene> scenes;
  for (const std::string& f : ListSceneFiles(path)) scenes.push_back(LoadScene(f, options));
  return scenes;
}

}  // namespace modescope
