#include "model/scene.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "model/user_error.h"

namespace modescope {
namespace {

namespace fs = std::filesystem;

struct Row {
  long frame;
  int ped;
  double x, y;
  int line;
};

std::string Where(const std::string& path, int line) {
  return path + ":" + std::to_string(line) + ": ";
}

std::string Shorten(std::string_view token) {
  std::string s(token.substr(0, 24));
  if (token.size() > 24) s += "...";
  return s;
}

// Parses one whitespace-free token as a finite double; the column names it.
double ParseNumber(std::string_view token, int column, const std::string& where) {
  double value = 0.0;
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (!token.empty() && *begin == '+') ++begin;  // from_chars rejects a leading '+'
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) {
    throw UserError(where + "column " + std::to_string(column) + ": value out of range, found \"" +
                    Shorten(token) + "\"");
  }
  if (ec != std::errc() || ptr != end) {
    throw UserError(where + "column " + std::to_string(column) + ": expected a number, found \"" +
                    Shorten(token) + "\"");
  }
  if (!std::isfinite(value)) {
    throw UserError(where + "column " + std::to_string(column) + ": expected a finite number, found \"" +
                    Shorten(token) + "\"");
  }
  return value;
}

// A frame or pedestrian id: a non-negative integer, possibly written "780.0".
long ParseId(std::string_view token, int column, const char* what, const std::string& where) {
  double v = ParseNumber(token, column, where);
  if (v != std::floor(v)) {
    throw UserError(where + "column " + std::to_string(column) + ": expected an integer " + what +
                    ", found \"" + Shorten(token) + "\"");
  }
  if (v < 0 || v > 2.0e9) {
    throw UserError(where + "column " + std::to_string(column) + ": " + what +
                    " out of range [0, 2e9], found \"" + Shorten(token) + "\"");
  }
  return static_cast<long>(v);
}

std::vector<Row> ParseRows(const std::string& text, const std::string& path, const SceneOptions& options) {
  std::vector<Row> rows;
  rows.reserve(text.size() / 30);
  int line = 0;
  size_t pos = 0;
  std::string_view tokens[5];
  while (pos < text.size()) {
    ++line;
    size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    std::string_view s(text.data() + pos, eol - pos);
    pos = eol + 1;
    if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
    // Control bytes anywhere, or non-ASCII outside a comment, mean this is not a text trajectory file.
    const size_t first = s.find_first_not_of(" \t");
    const bool comment = first != std::string_view::npos && s[first] == '#';
    for (unsigned char c : s) {
      if (c == 0 || (c < 0x20 && c != '\t') || c == 0x7f || (c >= 0x80 && !comment)) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", c);
        throw UserError(Where(path, line) + "binary data (byte " + hex + "), expected text rows `frame ped x y`");
      }
    }
    int n = 0;
    size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
      if (i >= s.size()) break;
      size_t j = i;
      while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
      if (n < 5) tokens[n] = s.substr(i, j - i);
      ++n;
      i = j;
    }
    if (n == 0 || tokens[0][0] == '#') continue;  // blank line or comment
    if (n != 4) {
      throw UserError(Where(path, line) + "expected 4 columns (frame ped x y), found " + std::to_string(n));
    }
    const std::string where = Where(path, line);
    Row r;
    r.frame = ParseId(tokens[0], 1, "frame id", where);
    r.ped = static_cast<int>(ParseId(tokens[1], 2, "pedestrian id", where));
    r.x = ParseNumber(tokens[2], 3, where);
    r.y = ParseNumber(tokens[3], 4, where);
    for (int c = 0; c < 2; ++c) {
      double v = c == 0 ? r.x : r.y;
      if (std::abs(v) > options.max_abs_coord_m) {
        std::ostringstream m;
        m << where << "column " << (3 + c) << ": coordinate out of range (|v| <= " << options.max_abs_coord_m
          << " m), found " << v;
        throw UserError(m.str());
      }
    }
    r.line = line;
    rows.push_back(r);
  }
  if (rows.empty()) throw UserError(path + ":1: empty file, expected rows `frame ped x y`");
  return rows;
}

}  // namespace

void SceneOptions::Check() const {
  CheckUser(frame_step >= 0, "--frame-step: expected a positive integer (or 0: found from the data), got " +
                                 std::to_string(frame_step));
  CheckUser(step_s > 0 && std::isfinite(step_s), "--step-s: expected a positive number of seconds");
  CheckUser(max_abs_coord_m > 0, "--max-coord: expected a positive number of metres");
}

Scene ParseScene(const std::string& text, const std::string& path, const SceneOptions& options) {
  options.Check();
  std::vector<Row> rows = ParseRows(text, path, options);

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
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path + ": cannot open for reading");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw UserError(path + ": read error");
  return ParseScene(text, path, options);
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
    if (it->is_regular_file() && it->path().extension() == ".txt") files.push_back(it->path().string());
  }
  if (ec) throw UserError(path + ": cannot list folder: " + ec.message());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw UserError(path + ": folder holds no .txt trajectory file");
  return files;
}

std::vector<Scene> LoadScenes(const std::string& path, const SceneOptions& options) {
  std::vector<Scene> scenes;
  for (const std::string& f : ListSceneFiles(path)) scenes.push_back(LoadScene(f, options));
  return scenes;
}

}  // namespace modescope
