#pragma once
// One output file's columns, written down once: its CSV header and rows, its JSON lines, its
// parser and the Python module's columns are all made from one list of columns (name, kind,
// accessor), so a column added or renamed changes every one of them together.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "base/user_error.h"

namespace modescope {

// What a column holds. A real that is NaN is a blank CSV cell and a JSON null; kFloat is a real
// handed to Python as float32 (the mode probabilities).
enum class CellKind { kInt, kReal, kFloat, kText };

struct Cell {
  long long integer = 0;
  double real = 0;
  std::string text;
};

template <typename Row>
struct Column {
  std::string name;
  CellKind kind = CellKind::kText;
  int decimals = 5;  // a real's digits after the point in CSV (JSON writes six significant ones)
  std::function<void(const Row&, Cell&)> get;
  // Sets the row's field from a CSV cell; `where` is "FILE:LINE" for the error, which names the column.
  std::function<void(std::string_view text, const std::string& where, Row&)> set;
  // Columns with the same non-empty group are one JSON array under that name (p1..pG: "probs").
  std::string json_array;
};

template <typename Row>
using ColumnTable = std::vector<Column<Row>>;

// The formatting every table shares (base/column_table.cpp).
void AppendCsvCell(std::string& out, CellKind kind, int decimals, const Cell& cell);
void AppendJsonCell(std::string& out, CellKind kind, const Cell& cell);
// The cells of a line (no newline) as they stand, empty ones too: an empty line is one empty cell.
std::vector<std::string_view> SplitCsvCells(std::string_view line);
// Cell parsers for `set`: each throws UserError "WHERE: expected ... in the NAME column".
long long ParseIntCell(std::string_view text, const std::string& column, const std::string& where);
double ParseRealCell(std::string_view text, const std::string& column, const std::string& where);
// A name from `names` (an enum's name table): its index.
int ParseNameCell(std::string_view text, const char* const* names, size_t count, const std::string& column,
                  const std::string& where);
template <typename Names>
int ParseNameCell(std::string_view text, const Names& names, const std::string& column, const std::string& where) {
  return ParseNameCell(text, names.data(), names.size(), column, where);
}
[[noreturn]] void ThrowColumnCount(const std::string& where, size_t expected, size_t found);

template <typename Row>
std::string CsvHeader(const ColumnTable<Row>& table) {
  std::string h;
  for (const Column<Row>& c : table) h += (h.empty() ? "" : ",") + c.name;
  return h + "\n";
}

template <typename Row>
std::string CsvLine(const ColumnTable<Row>& table, const Row& row) {
  std::string s;
  Cell cell;
  for (size_t k = 0; k < table.size(); ++k) {
    if (k) s += ',';
    table[k].get(row, cell);
    AppendCsvCell(s, table[k].kind, table[k].decimals, cell);
  }
  return s + "\n";
}

template <typename Row>
std::string JsonLine(const ColumnTable<Row>& table, const Row& row) {
  std::string s = "{";
  Cell cell;
  for (size_t k = 0; k < table.size(); ++k) {
    const Column<Row>& c = table[k];
    const bool array = !c.json_array.empty();
    const bool opens = array && (k == 0 || table[k - 1].json_array != c.json_array);
    const bool closes = array && (k + 1 == table.size() || table[k + 1].json_array != c.json_array);
    if (array && !opens) {
      s += ',';  // the next element of the open array
    } else {
      if (k) s += ',';
      s += "\"" + (array ? c.json_array : c.name) + "\":" + (array ? "[" : "");
    }
    c.get(row, cell);
    AppendJsonCell(s, c.kind, cell);
    if (closes) s += ']';
  }
  return s + "}\n";
}

// The columns of a file's header, in its order, from those the table knows; throws UserError naming
// `where` for an unknown one. A table's older files lack some columns: their fields keep the defaults.
template <typename Row>
std::vector<const Column<Row>*> ColumnsOfHeader(const ColumnTable<Row>& table, std::string_view header,
                                               const std::string& where) {
  std::vector<const Column<Row>*> out;
  for (std::string_view name : SplitCsvCells(header)) {
    const Column<Row>* found = nullptr;
    for (const Column<Row>& c : table)
      if (c.name == name) found = &c;
    CheckUser(found != nullptr, where + ": unknown column \"" + std::string(name) + "\"");
    out.push_back(found);
  }
  return out;
}

// One CSV line (no newline) under `columns` into `row`.
template <typename Row>
void ParseCsvLine(const std::vector<const Column<Row>*>& columns, std::string_view line, const std::string& where,
                  Row& row) {
  const std::vector<std::string_view> cells = SplitCsvCells(line);
  if (cells.size() != columns.size()) ThrowColumnCount(where, columns.size(), cells.size());
  for (size_t k = 0; k < cells.size(); ++k)
    if (columns[k]->set) columns[k]->set(cells[k], where, row);
}

template <typename Row>
std::vector<const Column<Row>*> AllColumns(const ColumnTable<Row>& table) {
  std::vector<const Column<Row>*> out;
  for (const Column<Row>& c : table) out.push_back(&c);
  return out;
}

}  // namespace modescope
