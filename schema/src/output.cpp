#include "sfb/schema/output.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "sfb/core/error.hpp"
#include "sfb/core/input_files.hpp"
#include "sfb/schema/write.hpp"
#include "sfb/version.hpp"

namespace sfb::schema {
namespace {

void write_header(const Group& root, const Provenance& p) {
  Group h5md = root.create_group("h5md");
  h5md.set_attr("version", std::vector<std::int64_t>{1, 1});
  const char* user = std::getenv("USER");
  h5md.create_group("author").set_attr("name", std::string(user && *user ? user : "unknown"));
  Group creator = h5md.create_group("creator");
  creator.set_attr("name", p.tool);
  creator.set_attr("version", std::string(kVersion));
  Group module = h5md.create_group("modules/sfb");
  module.set_attr("version", std::string(kSchemaVersion));

  Group params = root.create_group("parameters");
  write_string(params, "tool", p.tool);
  write_string(params, "version", kVersion);
  write_string(params, "git_revision", kGitRevision);
  write_string(params, "command_line", p.command_line);
  if (p.seed) write_scalar<std::uint64_t>(params, "seed", *p.seed, "1");
  if (!p.inputs.empty()) {
    Group inputs = params.create_group("input");
    for (const auto& [name, text] : p.inputs) write_string(inputs, name, text);
  }
}

}  // namespace

void check_can_write(const std::string& path, bool force) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    // Not even with --force: the run would replace what it reads, or a device or folder.
    if (is_input_file(path))
      throw InputError(path, "", "is an input of this run; write the output to another file");
    if (!std::filesystem::is_regular_file(path, ec))
      throw InputError(path, "", "exists and is not a regular file; expected a file to write");
    if (!force) throw InputError(path, "", "exists already; pass --force to replace it");
  }
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw InputError(
        path, "", "expected an existing folder for the output, '" + dir.string() + "' is not one");
}

OutputFile::OutputFile(const std::string& path, bool force, const Provenance& provenance)
    : path_(path),
      partial_(path + ".partial"),
      file_((check_can_write(path, force), File::create(partial_))) {
  try {
    write_header(file_.root(), provenance);
    file_.flush();
  } catch (...) {
    file_.close();
    std::remove(partial_.c_str());
    throw;
  }
}

OutputFile::~OutputFile() {
  if (committed_) return;
  file_.close();
  std::remove(partial_.c_str());
}

void OutputFile::commit() {
  file_.flush();
  file_.close();
  // An input read after the output was opened is checked here, before the rename replaces it.
  if (is_input_file(path_)) {
    std::remove(partial_.c_str());
    committed_ = true;  // nothing left to remove
    throw InputError(path_, "", "is an input of this run; write the output to another file");
  }
  std::error_code ec;
  std::filesystem::rename(partial_, path_, ec);
  if (ec) throw RuntimeError(partial_ + ": cannot rename to " + path_ + ": " + ec.message());
  committed_ = true;
}

}  // namespace sfb::schema
