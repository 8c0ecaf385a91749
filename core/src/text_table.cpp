#include "sfb/core/text_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>

#include "sfb/core/error.hpp"
#include "sfb/core/input_files.hpp"

namespace sfb {
namespace {

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  const bool has_delimiter = line.find_first_of(",;\t") != std::string::npos;
  std::string cell;
  auto flush = [&](bool keep_empty) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    std::string trimmed = b == std::string::npos ? "" : cell.substr(b, e - b + 1);
    if (keep_empty || !trimmed.empty()) cells.push_back(trimmed);
    cell.clear();
  };
  for (char c : line) {
    const bool sep = has_delimiter ? (c == ',' || c == ';' || c == '\t') : (c == ' ');
    if (sep) {
      flush(has_delimiter);
    } else {
      cell += c;
    }
  }
  flush(has_delimiter);
  return cells;
}

bool parse_number(const std::string& s, double& value) {
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, value);
  return ec == std::errc() && ptr == end;
}

}  // namespace

TextTable read_text_table(std::istream& in, const std::string& file) {
  TextTable table;
  std::string line;
  int line_no = 0;
  std::size_t width = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::string> cells = split_cells(line);
    std::vector<double> values(cells.size());
    bool numeric = true;
    for (std::size_t c = 0; c < cells.size() && numeric; ++c) {
      numeric = parse_number(cells[c], values[c]);
    }
    const std::string place = "line " + std::to_string(line_no);
    if (!numeric && width == 0 && table.header.empty()) {
      table.header = cells;  // the first non-comment line may name the columns
      continue;
    }
    if (width == 0) {
      width = cells.size();
      if (!table.header.empty() && table.header.size() != width) {
        throw InputError(file, place,
                         "expected " + std::to_string(table.header.size()) +
                             " columns as in the header, found " + std::to_string(width));
      }
      table.columns.assign(width, {});
    }
    if (cells.size() != width) {
      throw InputError(
          file, place,
          "expected " + std::to_string(width) + " columns, found " + std::to_string(cells.size()));
    }
    for (std::size_t c = 0; c < width; ++c) {
      const std::string where = place + ", column " + std::to_string(c + 1);
      if (!parse_number(cells[c], values[c])) {
        throw InputError(file, where, "expected a number, found '" + cells[c] + "'");
      }
      if (!std::isfinite(values[c])) {
        throw InputError(file, where, "expected a finite number, found '" + cells[c] + "'");
      }
      table.columns[c].push_back(values[c]);
    }
    table.line_of_row.push_back(line_no);
  }
  if (table.rows() == 0) throw InputError(file, "", "expected a table of numbers, found no rows");
  return table;
}

TextTable read_text_table_file(const std::string& path) {
  record_input_file(path);
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the file for reading");
  return read_text_table(in, path);
}

}  // namespace sfb
