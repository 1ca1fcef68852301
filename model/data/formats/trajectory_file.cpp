#include "model/data/formats/trajectory_file.h"

#include <filesystem>

#include "base/user_error.h"
#include "model/data/formats/fields.h"

namespace modescope {

const char* Name(TrajectoryFormat f) {
  switch (f) {
    case TrajectoryFormat::kObsmat: return "obsmat";
    case TrajectoryFormat::kCsv: return "csv";
    case TrajectoryFormat::kNdjson: return "ndjson";
    default: return "text";
  }
}

TrajectoryFormat FormatOf(const std::string& path, const std::string& forced, const std::string& option) {
  if (!forced.empty()) {
    for (TrajectoryFormat f : {TrajectoryFormat::kText, TrajectoryFormat::kObsmat, TrajectoryFormat::kCsv, TrajectoryFormat::kNdjson}) {
      if (forced == Name(f)) return f;
    }
    throw UserError(option + ": expected text, obsmat, csv or ndjson, got \"" + forced + "\"");
  }
  const std::filesystem::path p(path);
  const std::string ext = p.extension().string(), name = p.filename().string();
  if (ext == ".ndjson") return TrajectoryFormat::kNdjson;
  if (ext == ".csv") return TrajectoryFormat::kCsv;
  if (name.rfind("obsmat", 0) == 0) return TrajectoryFormat::kObsmat;
  return TrajectoryFormat::kText;
}

TrajectoryFile ReadTrajectory(const std::string& text, const std::string& path, TrajectoryFormat format,
                              double max_abs_coord_m) {
  switch (format) {
    case TrajectoryFormat::kObsmat: return formats::ReadObsmat(text, path, max_abs_coord_m);
    case TrajectoryFormat::kCsv: return formats::ReadCsv(text, path, max_abs_coord_m);
    case TrajectoryFormat::kNdjson: return formats::ReadNdjson(text, path, max_abs_coord_m);
    default: return formats::ReadText(text, path, max_abs_coord_m);
  }
}

std::string WriteTrajectory(const TrajectoryFile& file, TrajectoryFormat format) {
  switch (format) {
    case TrajectoryFormat::kObsmat: return formats::WriteObsmat(file);
    case TrajectoryFormat::kCsv: return formats::WriteCsv(file);
    case TrajectoryFormat::kNdjson: return formats::WriteNdjson(file);
    default: return formats::WriteText(file);
  }
}

}  // namespace modescope
