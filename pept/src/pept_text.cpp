#include "sfb/pept/pept_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iterator>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <fstream>
#include <iostream>

#include "sfb/core/error.hpp"
#include "sfb/core/input_files.hpp"
#include "sfb/core/units.hpp"
#include "sfb/pept/big_buffer.hpp"
#include "sfb/pept/threads.hpp"

namespace sfb::pept {
namespace {

// True if the line holds one or more numbers and nothing else (the first data row).
bool numeric_row(const std::string& line) {
  std::size_t i = 0, numbers = 0;
  const std::string seps = " \t\r,;";
  while (i < line.size()) {
    if (seps.find(line[i]) != std::string::npos) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < line.size() && seps.find(line[j]) == std::string::npos) ++j;
    double v;
    const auto [ptr, ec] = std::from_chars(line.data() + i, line.data() + j, v);
    if (ec != std::errc() || ptr != line.data() + j) return false;
    ++numbers;
    i = j;
  }
  return numbers > 0;
}

// The number after `key` in `text` (e.g. "Separation=   600"), if any.
std::optional<double> number_after(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  if (at == std::string::npos) return std::nullopt;
  std::size_t i = at + key.size();
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '=' || text[i] == ':'))
    ++i;
  double v;
  const auto [ptr, ec] = std::from_chars(text.data() + i, text.data() + text.size(), v);
  if (ec != std::errc() || ptr == text.data() + i) return std::nullopt;
  return v;
}

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

// One cell, trimmed of blanks, as a finite number; false if it is not one.
bool parse_cell(const char* b, const char* e, double& v) {
  while (b < e && is_blank(*b)) ++b;
  while (e > b && is_blank(e[-1])) --e;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  return ec == std::errc() && ptr == e && b < e;
}

bool blank(const char* b, const char* e) {
  for (; b < e; ++b)
    if (!is_blank(*b)) return false;
  return true;
}

std::string trimmed(const char* b, const char* e) {
  while (b < e && is_blank(*b)) ++b;
  while (e > b && is_blank(e[-1])) --e;
  return std::string(b, e);
}

// Splits a line into cells as sfb::read_text_table does: at ',', ';' or tab if the line has
// any (empty cells kept), else at spaces (empty cells dropped). Cells are [begin, end) pairs.
void split(const char* b, const char* e, std::vector<std::pair<const char*, const char*>>& cells) {
  cells.clear();
  bool delimited = false;
  for (const char* q = b; q < e; ++q)
    if (*q == ',' || *q == ';' || *q == '\t') {
      delimited = true;
      break;
    }
  const char* cell = b;
  for (const char* q = b;; ++q) {
    const bool at_end = q == e;
    if (at_end || (delimited ? (*q == ',' || *q == ';' || *q == '\t') : *q == ' ')) {
      if (delimited || !blank(cell, q)) cells.emplace_back(cell, q);
      if (at_end) break;
      cell = q + 1;
    }
  }
}

// The common row, read in one pass: exactly `width` finite numbers separated either all by
// spaces or all by one ',', ';' or tab each (with spaces around). Any other line returns false
// and goes through split(), whose rules are the definition and whose messages name the fault.
bool clean_row(const char* q, const char* e, std::size_t width, double* row) {
  const auto skip_spaces = [&] {
    while (q < e && *q == ' ') ++q;
  };
  int delimited = -1;  // unknown until the first gap between two numbers
  for (std::size_t c = 0; c < width; ++c) {
    skip_spaces();
    const auto [ptr, ec] = std::from_chars(q, e, row[c]);
    if (ec != std::errc() || !std::isfinite(row[c])) return false;
    q = ptr;
    const char* const gap = q;
    skip_spaces();
    if (c + 1 == width) break;
    if (q == e) return false;
    const bool delimiter = *q == ',' || *q == ';' || *q == '\t';
    if (!delimiter && q == gap) return false;  // "1x": no separator after the number
    if (delimited != -1 && delimited != static_cast<int>(delimiter)) return false;
    delimited = delimiter;
    if (delimiter) ++q;
  }
  for (; q < e; ++q)  // nothing after the last number but spaces and a CRLF's '\r'
    if (*q != ' ' && *q != '\r') return false;
  return true;
}

// The cells of the first row (the width every row must have), or 0 if there is no row.
std::size_t first_row_width(const char* p, const char* end) {
  std::vector<std::pair<const char*, const char*>> cells;
  while (p < end) {
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', end - p));
    if (!eol) eol = end;
    const char* first = p;
    while (first < eol && is_blank(*first)) ++first;
    if (first != eol && *first != '#') {
      split(p, eol, cells);
      return cells.size();
    }
    p = eol < end ? eol + 1 : end;
  }
  return 0;
}

// What one stretch of whole lines gave: its rows, and its first bad row. A bad row that is the
// file's last line (no line end after it: a stopped acquisition) is kept apart, because whether
// it is dropped with a warning depends on the rows before it, in any stretch.
struct Stretch {
  TextTable table;
  std::exception_ptr error;  // the first bad row, not the file's last line
  std::exception_ptr last_line_error;
  std::string last_line_problem;  // e.g. "3 of 5 columns"
  int last_line_no = 0;
};

// The rows of [p, end), whose first line is line `line_no` + 1: parsed in place (std::from_chars,
// no copies per line), with sfb::read_text_table's messages.
void parse_stretch(const char* p, const char* end, const char* file_end, int line_no,
                   std::size_t width, std::size_t reserve_bytes, bool general_rows,
                   const std::string& file, Stretch& s) {
  TextTable& table = s.table;
  table.columns.assign(width, {});
  const std::size_t estimate = reserve_bytes / (4 * width + 1) + 16;
  for (auto& c : table.columns) reserve_large(c, estimate);
  reserve_large(table.line_of_row, estimate);
  std::vector<std::pair<const char*, const char*>> cells;
  std::vector<double> row(width);
  while (p < end) {
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', end - p));
    if (!eol) eol = end;
    const char* const next = eol < end ? eol + 1 : end;
    ++line_no;
    const char* first = p;
    while (first < eol && is_blank(*first)) ++first;
    if (first == eol || *first == '#') {
      p = next;
      continue;
    }
    if (!general_rows && clean_row(p, eol, width, row.data())) {
      for (std::size_t c = 0; c < width; ++c) table.columns[c].push_back(row[c]);
      table.line_of_row.push_back(line_no);
      p = next;
      continue;
    }
    split(p, eol, cells);
    const auto place = [&] { return "line " + std::to_string(line_no); };
    const bool last_line = eol == file_end;
    const auto bad = [&](const std::string& where, const std::string& what,
                         const std::string& problem, bool cut_short) {
      const auto e = std::make_exception_ptr(InputError(file, where, what));
      if (last_line && cut_short) {
        s.last_line_error = e;
        s.last_line_problem = problem;
        s.last_line_no = line_no;
      } else {
        s.error = e;
      }
    };
    if (cells.size() != width) {
      bad(place(),
          "expected " + std::to_string(width) + " columns, found " + std::to_string(cells.size()),
          std::to_string(cells.size()) + " of " + std::to_string(width) + " columns",
          cells.size() < width);
      return;
    }
    for (std::size_t c = 0; c < width; ++c) {
      if (!parse_cell(cells[c].first, cells[c].second, row[c])) {
        const std::string cell = trimmed(cells[c].first, cells[c].second);
        bad(place() + ", column " + std::to_string(c + 1),
            "expected a number, found '" + cell + "'",
            "column " + std::to_string(c + 1) + " '" + cell + "'", true);
        return;
      }
      if (!std::isfinite(row[c])) {
        bad(place() + ", column " + std::to_string(c + 1),
            "expected a finite number, found '" + trimmed(cells[c].first, cells[c].second) + "'",
            "", false);
        return;
      }
    }
    for (std::size_t c = 0; c < width; ++c) table.columns[c].push_back(row[c]);
    table.line_of_row.push_back(line_no);
    p = next;
  }
}

// The rows after the preamble. Stretches of at least options.min_stretch_bytes are parsed on
// the pept threads, each from a line start; the result, and the first error in file order, are
// those of one pass. A last row cut short by the end of the file (too few cells, or a cell that
// is no number) is dropped with a warning unless options.strict.
void parse_rows(const char* p, const char* const end, int line_no, PeptText& out,
                const TextReadOptions& options) {
  const std::size_t width = first_row_width(p, end);
  if (width == 0) throw InputError(out.file, "", "expected a table of numbers, found no rows");
  const std::size_t bytes = static_cast<std::size_t>(end - p);
  const std::size_t n = std::clamp<std::size_t>(
      bytes / std::max<std::size_t>(options.min_stretch_bytes, 1), 1, thread_count());
  std::vector<const char*> from(n + 1, end);
  from[0] = p;
  for (std::size_t k = 1; k < n; ++k) {
    const char* guess = std::max(from[k - 1], p + k * (bytes / n));
    const char* eol = static_cast<const char*>(std::memchr(guess, '\n', end - guess));
    from[k] = eol ? eol + 1 : end;
  }
  std::vector<Stretch> stretches(n);
#pragma omp parallel for schedule(static, 1) if (n > 1)
  for (std::size_t k = 0; k < n; ++k) {
    // Line numbers: this stretch starts after the line ends of the stretches before it.
    int before = line_no;
    for (std::size_t j = 0; j < k; ++j)
      before += static_cast<int>(std::count(from[j], from[j + 1], '\n'));
    parse_stretch(from[k], from[k + 1], end, before, width,
                  k == 0 ? bytes : static_cast<std::size_t>(from[k + 1] - from[k]),
                  options.general_rows, out.file, stretches[k]);
  }
  // The first stretch's columns, reserved for the whole file, become the table's; the others
  // are appended.
  TextTable& table = out.table;
  for (std::size_t k = 0; k < n; ++k) {
    Stretch& s = stretches[k];
    if (s.error) std::rethrow_exception(s.error);
    if (s.last_line_error) {
      if (options.strict || table.rows() + s.table.rows() == 0)
        std::rethrow_exception(s.last_line_error);
      std::fprintf(stderr,
                   "warning: %s: line %d: the last line is incomplete (%s: a stopped "
                   "acquisition?); ignored (--strict refuses it)\n",
                   out.file.c_str(), s.last_line_no, s.last_line_problem.c_str());
      out.truncated_line = s.last_line_no;
    }
    if (k == 0) {
      table = std::move(s.table);
      continue;
    }
    for (std::size_t c = 0; c < width; ++c)
      table.columns[c].insert(table.columns[c].end(), s.table.columns[c].begin(),
                              s.table.columns[c].end());
    table.line_of_row.insert(table.line_of_row.end(), s.table.line_of_row.begin(),
                             s.table.line_of_row.end());
    s.table = {};
  }
  if (table.rows() == 0)
    throw InputError(out.file, "", "expected a table of numbers, found no rows");
}

}  // namespace

// The bytes of a file, mapped (no copy) when it is a regular file, read otherwise (stdin, pipes).
class FileBytes {
 public:
  explicit FileBytes(const std::string& path) {
    if (path == "-") {
      copy_.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
      if (std::cin.bad()) throw InputError("<stdin>", "", "cannot read the input");
      return;
    }
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) throw InputError(path, "", "cannot open the file for reading");
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
      size_ = static_cast<std::size_t>(st.st_size);
      void* m = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (m != MAP_FAILED) map_ = static_cast<const char*>(m);
    }
    if (!map_) {  // a pipe, a device, an empty file or no mapping: read it
      std::ifstream in(path, std::ios::binary);
      copy_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      if (in.bad()) {
        ::close(fd);
        throw InputError(path, "", "cannot read the file");
      }
    }
    ::close(fd);
  }
  ~FileBytes() {
    if (map_) ::munmap(const_cast<char*>(map_), size_);
  }
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  const char* begin() const { return map_ ? map_ : copy_.data(); }
  const char* end() const { return begin() + (map_ ? size_ : copy_.size()); }

 private:
  const char* map_ = nullptr;
  std::size_t size_ = 0;
  std::string copy_;
};

PeptText read_pept_text(const std::string& path, const TextReadOptions& options) {
  if (path != "-") record_input_file(path);
  const FileBytes data(path);
  PeptText out;
  out.file = path == "-" ? "<stdin>" : path;
  const char* p = data.begin();
  const char* const end = data.end();
  int line_no = 0;
  // The preamble: every line before the first row of numbers.
  while (p < end) {
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', end - p));
    if (!eol) eol = end;
    const std::string line(p, eol);
    if (numeric_row(line)) break;
    ++line_no;
    out.preamble += line + "\n";
    p = eol < end ? eol + 1 : end;
  }
  parse_rows(p, end, line_no, out, options);
  return out;
}

AdacHeader parse_adac_header(const std::string& preamble) {
  AdacHeader h;
  h.separation_mm = number_after(preamble, "Separation");
  h.f_opt = number_after(preamble, "f(opt)");
  // A count past 1e15 is no real header's, and converting it (or inf) to size_t is undefined.
  if (const auto slices = number_after(preamble, "Fixed slices");
      slices && *slices >= 1 && *slices <= 1e15)
    h.events_per_slice = static_cast<std::size_t>(*slices);
  h.present = preamble.find("Separation") != std::string::npos ||
              preamble.find("f(opt)") != std::string::npos ||
              preamble.find("events/slice") != std::string::npos;
  return h;
}

double time_unit_factor(const std::string& unit, const std::string& option) {
  return config::unit_factor(unit, config::Dimension::kTime, option);
}

double length_unit_factor(const std::string& unit, const std::string& option) {
  return config::unit_factor(unit, config::Dimension::kLength, option);
}

}  // namespace sfb::pept
