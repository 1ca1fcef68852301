#pragma once
// Helpers shared by the tests: a fresh temporary folder per test, small files.
#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "model/data/window.h"

namespace modescope::test {

// A new empty folder under the system temp dir, removed when it goes out of scope.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("modescope-test-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string Path(const std::string& name = "") const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// A whole file's bytes ("" when it cannot be read).
inline std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The first `lines` lines of a file.
inline std::string Head(const std::string& path, int lines) {
  std::ifstream in(path);
  std::string s, line;
  for (int i = 0; i < lines && std::getline(in, line); ++i) s += line + "\n";
  return s;
}

inline std::string WriteText(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// A window built in code: agent a starts at start[a] and walks with velocity vel[a] (m/step).
inline Window MakeWalkWindow(const std::vector<Eigen::Vector2f>& start, const std::vector<Eigen::Vector2f>& vel, int steps = 20) {
  Window w;
  w.scene = "synthetic";
  w.num_steps = steps;
  for (size_t a = 0; a < start.size(); ++a) {
    w.ped_ids.push_back(static_cast<int>(a) + 1);
    for (int t = 0; t < steps; ++t) {
      const Eigen::Vector2f p = start[a] + vel[a] * t;
      // A little curvature so the network sees non-trivial offsets.
      w.pos_m.push_back(p.x());
      w.pos_m.push_back(p.y() + 0.02f * std::sin(0.7f * t + a));
    }
  }
  w.offset_m.resize(w.pos_m.size());
  for (size_t a = 0; a < start.size(); ++a) {
    for (int t = 0; t < steps; ++t) {
      for (int xy = 0; xy < 2; ++xy) {
        const size_t i = (a * steps + t) * 2 + xy;
        w.offset_m[i] = t == 0 ? 0.0f : w.pos_m[i] - w.pos_m[i - 2];
      }
    }
  }
  return w;
}

inline std::string EthUcyDir() { return std::string(MODESCOPE_ASSETS_DIR) + "/data/eth_ucy"; }
// The zara1 test scene, the file most end-to-end tests run on.
inline std::string ZaraTest() { return EthUcyDir() + "/zara1/test/crowds_zara01.txt"; }

// The rows of zara1's test file before `frames` (a few dozen windows: quick to score or draw twice),
// written as DIR/crowds_zara01.txt under its own name; returns the path.
inline std::string ZaraTestSlice(const std::string& dir, double frames = 1500) {
  std::ifstream in(ZaraTest());
  std::string text, line;
  while (std::getline(in, line))
    if (std::stod(line) < frames) text += line + "\n";
  return WriteText(dir + "/crowds_zara01.txt", text);
}

}  // namespace modescope::test
