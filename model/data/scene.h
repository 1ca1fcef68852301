#pragma once
// A scene is one trajectory file (ETH/UCY text format: `frame ped x y` per
// row) read onto the step grid: tracks per pedestrian, positions in metres.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace modescope {

// How to read a scene file; the defaults are the ETH/UCY convention.
struct SceneOptions {
  // Frame ids per step; 0: found from the data, the common step (greatest common
  // divisor) of the file's frame ids from its first (ETH/UCY 10, TrajNet's Stanford 12, PETS 2).
  int frame_step = 0;
  double step_s = 0.4;             // seconds per step
  double max_abs_coord_m = 1.0e4;  // |x| or |y| beyond this is "out of range"
  std::string format;              // text, obsmat, csv or ndjson; empty: by file name (model/data/formats/)
  void Check() const;
};

// One pedestrian's track: steps ascending; consecutive entries may skip steps
// (a gap) in files other than ETH/UCY.
struct Track {
  int ped_id = 0;
  std::vector<int> steps;               // step index = (frame - first_frame) / frame_step
  std::vector<Eigen::Vector2d> pos_m;   // world position at each step
  std::vector<Eigen::Vector2d> offset_m;  // displacement since the previous step (0 at a run's first step)
};

// Where a pedestrian is at a step: index of its track and of the entry in it.
struct Presence {
  int track = 0;
  int index = 0;
};

struct Scene {
  std::string path;    // as given to LoadScene
  std::string name;    // file name without folder
  SceneOptions options;
  long rows = 0;
  int first_frame = 0;
  int num_steps = 0;   // last step index + 1
  std::vector<Track> tracks;                    // sorted by ped_id
  std::vector<std::vector<Presence>> present;   // per step, sorted by ped_id

  int FrameOfStep(int step) const { return first_frame + step * options.frame_step; }
  double TimeOfStep_s(int step) const { return step * options.step_s; }
};

// Reads and validates one file. Throws UserError naming file and line for:
// a missing or unreadable file, binary data, an empty file, a wrong column
// count, a non-numeric, NaN/Inf or out-of-range value, a duplicate
// (frame, pedestrian), a frame id off the step grid (only with an explicit
// frame_step). The scene's options carry the frame step used.
Scene LoadScene(const std::string& path, const SceneOptions& options = {});

// Parses scene text already in memory; `path` names it in error messages.
Scene ParseScene(const std::string& text, const std::string& path,
                 const SceneOptions& options = {});

// Every trajectory file (.txt, .ndjson, .csv) under `path` (itself if a file),
// sorted, skipping hidden files; throws UserError if `path` does not exist or holds no file.
std::vector<std::string> ListSceneFiles(const std::string& path);

// Loads every file of ListSceneFiles(path).
std::vector<Scene> LoadScenes(const std::string& path, const SceneOptions& options = {});

}  // namespace modescope
