#include "model/data/train_log.h"

#include "base/read_file.h"
#include "base/user_error.h"
#include "model/data/formats/fields.h"  // the line splitting and number parsing every file format shares

namespace modescope {

std::string TrainLogHeader() {
  std::string header;
  for (const char* c : kTrainLogColumns) header += (header.empty() ? "" : ",") + std::string(c);
  return header + "\n";
}

size_t TrainLog::Column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw UserError(path + ": the training log has no column " + name);
}

TrainLog ReadTrainLog(const std::string& path) {
  TrainLog log;
  log.path = path;
  const std::string text = ReadTextFile(path, "the training log");
  formats::ForEachLine(text, [&](int lineno, std::string_view line) {
    if (line.empty() || line.front() == '#') return;  // provenance, "resumed after"
    const std::vector<std::string_view> cells = SplitCsvCells(line);
    const std::string where = formats::Where(path, lineno);
    if (log.columns.empty()) {
      CheckUser(cells[0] == "epoch", where + "expected the header (epoch,mdn,...)");
      log.columns.assign(cells.begin(), cells.end());
      return;
    }
    CheckUser(cells.size() == log.columns.size(), where + "expected " + std::to_string(log.columns.size()) +
                                                      " cells, found " + std::to_string(cells.size()));
    std::vector<double> row;
    for (size_t c = 0; c < cells.size(); ++c) row.push_back(formats::ParseNumber(cells[c], log.columns[c], where));
    log.rows.push_back(std::move(row));
  });
  CheckUser(!log.columns.empty(), path + ": no header: not a training log");
  return log;
}

}  // namespace modescope
