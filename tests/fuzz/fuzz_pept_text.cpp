// Fuzz target for the PEPT text reader's fast paths (sfb::pept::read_pept_text): for any bytes,
// reading the common row in one pass and in stretches on two threads gives what the general
// splitter gives, row for row and bit for bit, or the same InputError message.
#include <cstring>
#include <iostream>
#include <sstream>

#include "fuzz_target.hpp"
#include "sfb/core/error.hpp"
#include "sfb/pept/pept_text.hpp"
#include "sfb/pept/threads.hpp"

namespace {

using sfb::pept::PeptText;
using sfb::pept::TextReadOptions;

struct Outcome {
  PeptText text;
  std::string error;  // the InputError's message, "" if none
};

// read_pept_text("-") reads standard input, so the bytes are handed to it as std::cin.
Outcome read(const std::string& bytes, const TextReadOptions& o, int threads) {
  std::istringstream in(bytes);
  std::streambuf* const saved = std::cin.rdbuf(in.rdbuf());
  std::cin.clear();
  sfb::pept::set_thread_count(threads);
  Outcome r;
  try {
    r.text = sfb::pept::read_pept_text("-", o);
  } catch (const sfb::InputError& e) {
    r.error = e.what();
  } catch (...) {
    std::cin.rdbuf(saved);
    throw;
  }
  std::cin.rdbuf(saved);
  return r;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

bool same(const Outcome& a, const Outcome& b) {
  if (a.error != b.error) return false;
  const auto& ta = a.text.table;
  const auto& tb = b.text.table;
  if (a.text.preamble != b.text.preamble || a.text.truncated_line != b.text.truncated_line ||
      ta.line_of_row != tb.line_of_row || ta.columns.size() != tb.columns.size())
    return false;
  for (std::size_t c = 0; c < ta.columns.size(); ++c)
    if (!same_bits(ta.columns[c], tb.columns[c])) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  for (bool strict : {false, true}) {
    TextReadOptions general;
    general.strict = strict;
    general.general_rows = true;
    TextReadOptions fast;
    fast.strict = strict;
    TextReadOptions stretches = fast;
    stretches.min_stretch_bytes = 16;
    const Outcome reference = read(bytes, general, 1);
    if (!same(reference, read(bytes, fast, 1))) __builtin_trap();
    if (!same(reference, read(bytes, stretches, 2))) __builtin_trap();
  }
  return 0;
}

const std::vector<std::string>& sfb::fuzz::tokens() {
  static const std::vector<std::string> kTokens = {",",
                                                   ";",
                                                   "\t",
                                                   " ",
                                                   "  ",
                                                   "\n",
                                                   "\r\n",
                                                   "\r",
                                                   "#",
                                                   "# c\n",
                                                   "1",
                                                   "-0",
                                                   "0.5",
                                                   "1e-3",
                                                   "1e999",
                                                   "nan",
                                                   "inf",
                                                   "1e",
                                                   "+1",
                                                   ".5",
                                                   "x",
                                                   "1 2 3 4 5\n",
                                                   "1,2,3,4,5\n",
                                                   "1\t2\t3\t4\t5\n",
                                                   "1 , 2 ,3,4 , 5\r\n",
                                                   "Separation= 600\n",
                                                   std::string(1, '\0')};
  return kTokens;
}
