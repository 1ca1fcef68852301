#include "model/data/train_log.h"

#include <fstream>
#include <sstream>

#include "base/user_error.h"

namespace modescope {

namespace {

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  return cells;
}

}  // namespace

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
  std::ifstream in(path);
  CheckUser(static_cast<bool>(in), path + ": cannot open the training log");
  TrainLog log;
  log.path = path;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    if (line.empty() || line.rfind("#", 0) == 0) continue;  // provenance, "resumed after"
    if (log.columns.empty()) {
      log.columns = Cells(line);
      CheckUser(!log.columns.empty() && log.columns[0] == "epoch", path + ":" + std::to_string(lineno) +
                                                                      ": expected the header (epoch,mdn,...)");
      continue;
    }
    const std::vector<std::string> cells = Cells(line);
    CheckUser(cells.size() == log.columns.size(), path + ":" + std::to_string(lineno) + ": expected " +
                                                      std::to_string(log.columns.size()) + " cells, found " +
                                                      std::to_string(cells.size()));
    std::vector<double> row;
    for (const std::string& c : cells) {
      size_t used = 0;
      double v = 0;
      try {
        v = std::stod(c, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      CheckUser(used == c.size() && !c.empty(), path + ":" + std::to_string(lineno) + ": expected a number, found \"" + c + "\"");
      row.push_back(v);
    }
    log.rows.push_back(std::move(row));
  }
  CheckUser(!log.columns.empty(), path + ": no header: not a training log");
  return log;
}

}  // namespace modescope
