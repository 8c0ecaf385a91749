#pragma once
// A result file of the sfb schema being written: the /h5md header and /parameters provenance
// go in first; the file lives under "<path>.partial" until commit() renames it into place, so
// a failed run leaves no half-written result and a killed one leaves a readable .partial.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sfb/schema/h5.hpp"

namespace sfb::schema {

inline constexpr const char* kSchemaVersion = "1.0";

// What is needed to re-run a result: DESIGN.md §2 /parameters.
struct Provenance {
  std::string tool;                                         // e.g. "sapdf"
  std::string command_line;                                 // as typed, quoted
  std::vector<std::pair<std::string, std::string>> inputs;  // name -> full text (scene files)
  std::optional<std::uint64_t> seed;
};

class OutputFile {
 public:
  // Refuses (InputError, exit 2) to replace an existing `path` unless `force`.
  OutputFile(const std::string& path, bool force, const Provenance& provenance);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  // not committed: the partial file is removed

  Group root() const { return file_.root(); }
  // A group under root, created with its parents if missing.
  Group group(const std::string& path) const { return root().require_group(path); }
  void flush() const { file_.flush(); }
  void commit();
  const std::string& path() const { return path_; }
  const std::string& partial_path() const { return partial_; }

 private:
  std::string path_, partial_;
  File file_;
  bool committed_ = false;
};

// Throws InputError if `path` is one of the run's inputs or not a regular file (even with
// `force`), or exists and `force` is not given, or its folder does not exist.
void check_can_write(const std::string& path, bool force);

}  // namespace sfb::schema
