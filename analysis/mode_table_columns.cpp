// The modes table's one list of columns, and the reader made from it.
#include <cmath>

#include "analysis/interaction_types.h"
#include "analysis/mode_table.h"
#include "base/read_file.h"
#include "base/user_error.h"
#include "model/data/formats/fields.h"

namespace modescope {
namespace {

using ModeColumn = Column<ModeRow>;

constexpr std::array<const char*, 2> kApproachNames = {"receding", "approaching"};

ModeColumn ModeIntColumn(const char* name, int ModeRow::*field) {
  return {name, CellKind::kInt, 0, [field](const ModeRow& r, Cell& c) { c.integer = r.*field; },
          [field, name](std::string_view t, const std::string& where, ModeRow& r) {
            const long long v = ParseIntCell(t, name, where);
            CheckUser(v >= -2147483647LL && v <= 2147483647LL, where + ": " + name + " out of range");
            r.*field = static_cast<int>(v);
          }};
}

// A 1-based mode number in the file, 0-based in the row.
ModeColumn ModeNumberColumn(const char* name, int ModeRow::*field, int modes) {
  return {name, CellKind::kInt, 0, [field](const ModeRow& r, Cell& c) { c.integer = r.*field + 1; },
          [field, name, modes](std::string_view t, const std::string& where, ModeRow& r) {
            const long long v = ParseIntCell(t, name, where);
            CheckUser(v >= 1 && v <= modes, where + ": " + name + " out of range");
            r.*field = static_cast<int>(v - 1);
          }};
}

ModeColumn ModeRealColumn(const char* name, int decimals, double ModeRow::*field) {
  return {name, CellKind::kReal, decimals, [field](const ModeRow& r, Cell& c) { c.real = r.*field; },
          [field, name](std::string_view t, const std::string& where, ModeRow& r) { r.*field = ParseRealCell(t, name, where); }};
}

ModeColumn RelationRealColumn(const char* name, double Relation::*field) {
  return {name, CellKind::kReal, 4, [field](const ModeRow& r, Cell& c) { c.real = r.rel.*field; },
          [field, name](std::string_view t, const std::string& where, ModeRow& r) { r.rel.*field = ParseRealCell(t, name, where); }};
}

// A column of names from an enum's name table.
template <typename Enum, typename Names>
ModeColumn RelationNameColumn(const char* name, Enum Relation::*field, const Names& names) {
  return {name, CellKind::kText, 0, [field, &names](const ModeRow& r, Cell& c) { c.text = names[static_cast<int>(r.rel.*field)]; },
          [field, name, &names](std::string_view t, const std::string& where, ModeRow& r) {
            r.rel.*field = static_cast<Enum>(ParseNameCell(t, names, name, where));
          }};
}

}  // namespace

ColumnTable<ModeRow> ModeTableColumns(int modes, bool consensus) {
  ColumnTable<ModeRow> t;
  t.push_back({"scene", CellKind::kText, 0, [](const ModeRow& r, Cell& c) { c.text = r.scene; },
               [](std::string_view v, const std::string&, ModeRow& r) { r.scene = std::string(v); }});
  t.push_back(ModeIntColumn("step", &ModeRow::step));
  t.push_back(ModeIntColumn("frame", &ModeRow::frame));
  t.push_back(ModeIntColumn("agent", &ModeRow::agent));
  t.push_back(ModeIntColumn("neighbor", &ModeRow::neighbor));
  for (int g = 0; g < modes; ++g) {
    const std::string name = "p" + std::to_string(g + 1);
    t.push_back({name, CellKind::kFloat, 5, [g](const ModeRow& r, Cell& c) { c.real = r.probs[g]; },
                 [g, name](std::string_view v, const std::string& where, ModeRow& r) {
                   if (static_cast<int>(r.probs.size()) <= g) r.probs.resize(g + 1);
                   r.probs[g] = static_cast<float>(ParseRealCell(v, name, where));
                 },
                 "probs"});
  }
  t.push_back(ModeNumberColumn("mode", &ModeRow::mode, modes));
  t.push_back(RelationRealColumn("distance_m", &Relation::distance_m));
  t.push_back(RelationRealColumn("rel_speed_mps", &Relation::rel_speed_mps));
  t.push_back(RelationNameColumn("direction", &Relation::direction, kDirectionNames));
  t.push_back(RelationNameColumn("position", &Relation::position, kPositionNames));
  t.push_back({"approach", CellKind::kText, 0, [](const ModeRow& r, Cell& c) { c.text = kApproachNames[r.rel.approaching]; },
               [](std::string_view v, const std::string& where, ModeRow& r) {
                 r.rel.approaching = ParseNameCell(v, kApproachNames, "approach", where) == 1;
               }});
  t.push_back(RelationNameColumn("scenario", &Relation::scenario, kScenarioNames));
  t.push_back({"interaction", CellKind::kText, 0,
               [](const ModeRow& r, Cell& c) {
                 c.text = r.interaction >= 0 ? Name(static_cast<InteractionType>(r.interaction)) : "-";
               },
               [](std::string_view v, const std::string& where, ModeRow& r) {
                 r.interaction = v == "-" ? -1 : ParseNameCell(v, kInteractionTypeNames, "interaction", where);
               }});
  t.push_back({"effect_m", CellKind::kReal, 5, [](const ModeRow& r, Cell& c) { c.real = r.effect_m; },
               [](std::string_view v, const std::string& where, ModeRow& r) {
                 if (v.empty()) return;  // no effect: NaN
                 const std::string s(v);
                 char* end = nullptr;
                 const double e = std::strtod(s.c_str(), &end);
                 CheckUser(end == s.c_str() + s.size() && e >= 0 && std::isfinite(e),
                           where + ": expected a distance in metres or a blank in the effect_m column");
                 r.effect_m = e;
               }});
  if (consensus) {
    t.push_back(ModeNumberColumn("consensus_mode", &ModeRow::consensus, modes));
    t.push_back(ModeRealColumn("agreement", 4, &ModeRow::agreement));
    t.back().set = [](std::string_view v, const std::string& where, ModeRow& r) {
      r.agreement = ParseRealCell(v, "agreement", where);
      CheckUser(r.agreement > 0 && r.agreement <= 1, where + ": agreement out of (0, 1]");
    };
  }
  return t;
}

ModeRow ParseModeCsv(const std::string& line, int modes, const std::string& where, bool consensus) {
  const ColumnTable<ModeRow> table = ModeTableColumns(modes, consensus);
  ModeRow r;
  r.probs.assign(modes, 0.0f);
  ParseCsvLine(AllColumns(table), line, where, r);
  return r;
}

void ReadModeCsv(const std::string& path, const std::function<void(int modes)>& on_modes,
                 const std::function<void(const ModeRow&)>& row) {
  const std::string text = ReadTextFile(path, "the modes table");
  const size_t eol = text.find('\n');
  std::string header = text.substr(0, eol);
  if (!header.empty() && header.back() == '\r') header.pop_back();
  CheckUser(header.rfind("scene,step,frame,agent,neighbor,p1", 0) == 0,
            path + ":1: expected the header of a `modescope modes` CSV");
  int modes = 0;
  for (std::string_view name : SplitCsvCells(header))
    if (name == "p" + std::to_string(modes + 1)) ++modes;
  const bool consensus = header.find(",consensus_mode,") != std::string::npos;
  const ColumnTable<ModeRow> table = ModeTableColumns(modes, consensus);
  const std::vector<const Column<ModeRow>*> columns = ColumnsOfHeader(table, header, path + ":1");
  on_modes(modes);
  formats::ForEachLine(text, [&](int lineno, std::string_view line) {
    if (lineno == 1 || line.empty()) return;
    ModeRow r;
    r.probs.assign(modes, 0.0f);
    ParseCsvLine(columns, line, path + ":" + std::to_string(lineno), r);
    row(r);
  });
}

}  // namespace modescope
