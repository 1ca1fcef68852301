// TrajNet++'s .ndjson, as its tools write it: one JSON object per line, either
// {"scene": {"id", "p", "s", "e", "fps", "tag"}} or {"track": {"f", "p", "x", "y"}}.
// Scene records are kept verbatim for round trips; a null position is unknown.
#include <nlohmann/json.hpp>

#include "base/user_error.h"
#include "model/data/formats/fields.h"

namespace modescope::formats {

nlohmann::json ParseNdjsonLine(std::string_view line, const std::string& where) {
  try {
    return nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception&) {
    throw UserError(where + "expected one JSON object per line (TrajNet++ ndjson)");
  }
}

TrajectoryFile ReadNdjson(const std::string& text, const std::string& path, double max_abs) {
  TrajectoryFile file;
  ForEachLine(text, [&](int line, std::string_view s) {
    const std::string where = Where(path, line);
    if (s.find_first_not_of(" \t") == std::string_view::npos) return;
    const nlohmann::json j = ParseNdjsonLine(s, where);
    if (!j.is_object()) throw UserError(where + "expected a JSON object with a \"scene\" or \"track\" record");
    if (j.contains("scene")) {
      file.scenes.push_back({file.rows.size(), std::string(s)});
      return;
    }
    if (!j.contains("track") || !j["track"].is_object()) {
      throw UserError(where + "expected a \"scene\" or \"track\" record");
    }
    const auto& t = j["track"];
    auto number = [&](const char* key) -> const nlohmann::json& {
      if (!t.contains(key)) throw UserError(where + "track record lacks \"" + key + "\"");
      return t[key];
    };
    auto id = [&](const char* key, const char* what) {
      const auto& v = number(key);
      if (!v.is_number()) throw UserError(where + "track \"" + key + "\": expected a number");
      return ParseId(Number(v.get<double>()), key, what, where);
    };
    TrajectoryRow r;
    r.line = line;
    r.frame = id("f", "frame id");
    r.ped = static_cast<int>(id("p", "pedestrian id"));
    const auto& x = number("x");
    const auto& y = number("y");
    if (x.is_null() != y.is_null()) throw UserError(where + "expected both x and y, or neither");
    r.known = !x.is_null();
    if (r.known) {
      if (!x.is_number() || !y.is_number()) throw UserError(where + "track x and y: expected numbers or null");
      r.x = x.get<double>();
      r.y = y.get<double>();
    }
    CheckCoordinates(r, max_abs, "x", "y", where);
    file.rows.push_back(r);
  });
  if (file.rows.empty()) throw UserError(path + ":1: no track records, expected TrajNet++ ndjson");
  return file;
}

std::string WriteNdjson(const TrajectoryFile& f) {
  std::string out;
  size_t next_scene = 0;
  auto scenes_before = [&](size_t row) {
    while (next_scene < f.scenes.size() && f.scenes[next_scene].before_row <= row) out += f.scenes[next_scene++].json + "\n";
  };
  for (size_t i = 0; i < f.rows.size(); ++i) {
    scenes_before(i);
    const TrajectoryRow& r = f.rows[i];
    nlohmann::json t = {{"f", r.frame}, {"p", r.ped}};
    t["x"] = r.known ? nlohmann::json(r.x) : nlohmann::json(nullptr);
    t["y"] = r.known ? nlohmann::json(r.y) : nlohmann::json(nullptr);
    out += nlohmann::json{{"track", t}}.dump() + "\n";
  }
  scenes_before(f.rows.size());
  return out;
}

}  // namespace modescope::formats
