#include "analysis/html.h"

#include <sstream>

namespace modescope {

std::string EscapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string MarkdownToHtml(const std::string& md) {
  std::ostringstream h;
  std::stringstream lines(md);
  bool in_table = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("|", 0) == 0) {
      if (line.find("---") != std::string::npos) continue;
      if (!in_table) h << "<table>\n";
      in_table = true;
      h << "<tr>";
      std::stringstream cells(line.substr(1));
      for (std::string cell; std::getline(cells, cell, '|');) h << "<td>" << EscapeHtml(cell) << "</td>";
      h << "</tr>\n";
      continue;
    }
    if (in_table) h << "</table>\n";
    in_table = false;
    if (line.rfind("## ", 0) == 0) h << "<h3>" << EscapeHtml(line.substr(3)) << "</h3>\n";
    else if (line.rfind("# ", 0) == 0) continue;
    else if (!line.empty()) h << "<p>" << EscapeHtml(line) << "</p>\n";
  }
  if (in_table) h << "</table>\n";
  return h.str();
}

}  // namespace modescope
