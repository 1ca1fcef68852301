#pragma once
// Trajectory files in the formats users have, read into one list of rows:
// our four columns (`frame ped x y`, `?` for an unknown position, as TrajNet's
// test files mark the rows to predict), ETH's obsmat.txt (8 columns, metres),
// CSV with a header naming its columns, and TrajNet++ .ndjson (scene and track
// records). One file per format beside this one; `modescope convert` writes any
// of them from any other.
#include <string>
#include <vector>

namespace modescope {

struct TrajectoryRow {
  long frame = 0;
  int ped = 0;
  double x = 0, y = 0;  // metres
  bool known = true;    // false: the position is to be predicted (`?`, empty or null)
  int line = 0;         // 1-based line in the file, for messages
};

// A TrajNet++ scene record, kept verbatim so that .ndjson round trips are lossless.
struct SceneRecord {
  size_t before_row = 0;  // the record came before this row (rows.size(): after all)
  std::string json;
};

struct TrajectoryFile {
  std::vector<TrajectoryRow> rows;   // in file order
  std::vector<SceneRecord> scenes;   // .ndjson only; other formats have no place for them
};

enum class TrajectoryFormat { kText, kObsmat, kCsv, kNdjson };
const char* Name(TrajectoryFormat f);  // text, obsmat, csv, ndjson

// `forced` (text, obsmat, csv or ndjson; empty: by name) or the file name:
// .ndjson, .csv, a name starting with "obsmat", anything else our text format.
// Throws UserError naming `option` for an unknown format name.
TrajectoryFormat FormatOf(const std::string& path, const std::string& forced = "", const std::string& option = "--format");

// Parses a whole file; throws UserError naming the file and line at fault.
// Coordinates beyond max_abs_coord_m are refused (a unit or column mix-up).
TrajectoryFile ReadTrajectory(const std::string& text, const std::string& path, TrajectoryFormat format,
                              double max_abs_coord_m = 1.0e4);

// Writes the rows (and, for .ndjson, the scene records) so that reading them
// back gives the same frames, ids, positions and unknowns. obsmat's z and
// velocity columns are written as 0: modescope reads none of them.
std::string WriteTrajectory(const TrajectoryFile& file, TrajectoryFormat format);

}  // namespace modescope
