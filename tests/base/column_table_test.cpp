// The column tables every output file is made from (base/column_table.h) and the name tables of
// enum options (base/name_table.h), on a made-up row whose every cell is written out by hand.
#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <limits>

#include "base/column_table.h"
#include "base/name_table.h"

using namespace modescope;

namespace {

struct Row {
  std::string name;
  long long count = 0;
  double a = 0, b = 0;
  float p = 0;
};

ColumnTable<Row> Table() {
  ColumnTable<Row> t;
  t.push_back({"name", CellKind::kText, 0, [](const Row& r, Cell& c) { c.text = r.name; },
               [](std::string_view v, const std::string&, Row& r) { r.name = std::string(v); }});
  t.push_back({"count", CellKind::kInt, 0, [](const Row& r, Cell& c) { c.integer = r.count; },
               [](std::string_view v, const std::string& w, Row& r) { r.count = ParseIntCell(v, "count", w); }});
  t.push_back({"a", CellKind::kReal, 3, [](const Row& r, Cell& c) { c.real = r.a; },
               [](std::string_view v, const std::string& w, Row& r) { r.a = ParseRealCell(v, "a", w); }, "ab"});
  t.push_back({"b", CellKind::kReal, 2, [](const Row& r, Cell& c) { c.real = r.b; },
               [](std::string_view v, const std::string& w, Row& r) { r.b = ParseRealCell(v, "b", w); }, "ab"});
  t.push_back({"p", CellKind::kFloat, 1, [](const Row& r, Cell& c) { c.real = r.p; }, nullptr});
  return t;
}

}  // namespace

TEST_CASE("Column table: header, CSV and JSON lines from one list, NaN blank and null, arrays grouped", "[base]") {
  const ColumnTable<Row> t = Table();
  CHECK(CsvHeader(t) == "name,count,a,b,p\n");
  Row r{"x \"q\"\\", -3, 1.0 / 3, std::numeric_limits<double>::quiet_NaN(), 0.25f};
  CHECK(CsvLine(t, r) == "x \"q\"\\,-3,0.333,,0.2\n");  // %.1f of 0.25 rounds to even
  CHECK(JsonLine(t, r) == "{\"name\":\"x \\\"q\\\"\\\\\",\"count\":-3,\"ab\":[0.333333,null],\"p\":0.25}\n");
  // An array that ends the line closes before the brace.
  ColumnTable<Row> tail(t.begin(), t.begin() + 4);
  r.b = 2;
  CHECK(JsonLine(tail, r) == "{\"name\":\"x \\\"q\\\"\\\\\",\"count\":-3,\"ab\":[0.333333,2]}\n");
}

TEST_CASE("Column table: the parser goes by the header's names and names the column at fault", "[base]") {
  const ColumnTable<Row> t = Table();
  CHECK(SplitCsvCells("a,,b,") == std::vector<std::string_view>{"a", "", "b", ""});
  CHECK(SplitCsvCells("") == std::vector<std::string_view>{""});
  // A file with the columns in another order, one of them absent.
  const auto columns = ColumnsOfHeader(t, "b,name,count", "f.csv:1");
  Row r;
  ParseCsvLine(columns, "2.5,walker,7", "f.csv:2", r);
  CHECK(r.b == 2.5);
  CHECK(r.name == "walker");
  CHECK(r.count == 7);
  CHECK(r.a == 0);
  CHECK_THROWS_WITH(ParseCsvLine(columns, "2.5,walker", "f.csv:3", r), "f.csv:3: expected 3 columns, found 2");
  CHECK_THROWS_WITH(ParseCsvLine(columns, "2.5,walker,7.0", "f.csv:4", r),
                    "f.csv:4: expected an integer in the count column, found \"7.0\"");
  CHECK_THROWS_WITH(ParseCsvLine(columns, "2.5x,walker,7", "f.csv:5", r),
                    "f.csv:5: expected a number in the b column, found \"2.5x\"");
  CHECK_THROWS_WITH(ParseCsvLine(columns, "nan,walker,7", "f.csv:6", r), Catch::Contains("in the b column"));
  CHECK_THROWS_WITH(ColumnsOfHeader(t, "name,colour", "g.csv:1"), "g.csv:1: unknown column \"colour\"");
  // A damaged cell is quoted short and printable.
  const std::string junk(300, '\x01');
  CHECK_THROWS_WITH(ParseCsvLine(columns, "1," + std::string("w") + "," + junk, "f.csv:7", r),
                    Catch::Contains("found \"" + std::string(40, '?') + "...\""));
}

TEST_CASE("Name table: the enum's names both ways, anything else one line naming the option", "[base]") {
  enum class Colour { kRed, kGreen, kBlue };
  constexpr std::array<const char*, 3> kNames = {"red", "green", "blue"};
  CHECK(ParseName<Colour>(kNames, "blue", "--colour") == Colour::kBlue);
  CHECK(ParseName<Colour>(kNames, "red", "--colour") == Colour::kRed);
  CHECK_THROWS_WITH(ParseName<Colour>(kNames, "Red", "--colour"), "--colour: expected red, green or blue, got \"Red\"");
  CHECK(ListOfNames(kNames.data(), 1) == "red");
  CHECK(ListOfNames(kNames.data(), 2) == "red or green");
}
