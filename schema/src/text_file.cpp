#include "sfb/schema/text_file.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "sfb/core/error.hpp"
#include "sfb/core/input_files.hpp"

namespace sfb::schema {

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      std::remove(partial.c_str());
      throw RuntimeError(partial + ": cannot write the file");
    }
  }
  if (is_input_file(path)) {  // read after check_can_write looked
    std::remove(partial.c_str());
    throw InputError(path, "", "is an input of this run; write the output to another file");
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    std::remove(partial.c_str());
    throw RuntimeError(partial + ": cannot rename to " + path + ": " + ec.message());
  }
}

std::string exact_number(double value) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace sfb::schema
