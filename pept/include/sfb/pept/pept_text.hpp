#pragma once
// PEPT text files: a free-text preamble (the ADAC Forte header, or a line of column names)
// followed by rows of numbers. Every error names the file, line and column; "-" reads standard
// input.
#include <optional>
#include <string>

#include "sfb/core/text_table.hpp"

namespace sfb::pept {

struct PeptText {
  std::string file;      // as named in messages
  std::string preamble;  // every line before the first row of numbers
  TextTable table;
  int truncated_line = 0;  // the incomplete last line dropped (0: none)
  std::size_t columns() const { return table.columns.size(); }
};

struct TextReadOptions {
  bool strict = false;  // refuse an incomplete last line instead of dropping it with a warning
  // Rows are parsed in stretches of at least this many bytes, one per pept thread.
  std::size_t min_stretch_bytes = std::size_t{1} << 20;
  // Every row through the general splitter, the definition that the one-pass reading of the
  // common row is tested against (tests/fuzz/fuzz_pept_text.cpp).
  bool general_rows = false;
};

// Reads the whole file at once and parses it in place (std::from_chars), on the pept threads;
// the same rules and messages as sfb::read_text_table, the same result for any thread count.
PeptText read_pept_text(const std::string& path, const TextReadOptions& options = {});

// The ADAC Forte header (see ../shared/data/pept-fluidised-bed): "Separation= 600" (mm),
// "f(opt) : 0.050", "Fixed slices: 250 events/slice".
struct AdacHeader {
  bool present = false;  // the preamble has any of the three markers
  std::optional<double> separation_mm;
  std::optional<double> f_opt;
  std::optional<std::size_t> events_per_slice;
};
AdacHeader parse_adac_header(const std::string& preamble);

// Time and length units of text input: "s" | "ms"; "m" | "cm" | "mm". Returns the factor to
// seconds or metres; InputError naming `option` otherwise.
double time_unit_factor(const std::string& unit, const std::string& option);
double length_unit_factor(const std::string& unit, const std::string& option);

}  // namespace sfb::pept
