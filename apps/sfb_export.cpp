// sfb-export FILE.h5 [--xdmf] [--pvd DIR]: makes a schema file viewable in ParaView, as an
// XDMF 2 sidecar next to it (the default; no data copied) and/or a .pvd + .vtp/.vti export.
// Checks every output before writing any, so a refusal (exit 2) leaves nothing behind.
#include <filesystem>
#include <iostream>

#include "common/cli.hpp"
#include "sfb/core/error.hpp"
#include "sfb/schema/output.hpp"
#include "sfb/schema/pvd.hpp"
#include "sfb/schema/xdmf.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Export an sfb HDF5 file for ParaView: an .xdmf2 sidecar and/or .pvd files",
               "sfb-export"};
  sfb::apps::CommonOptions common;
  sfb::apps::add_common_options(app, common);
  std::string file, pvd_dir;
  bool xdmf = false;
  app.add_option("file", file, "sfb HDF5 file with /particles and/or /fields")->required();
  app.add_flag("--xdmf", xdmf, "Write <stem>.xdmf2 next to FILE (the default without --pvd)");
  app.add_option("--pvd", pvd_dir, "Write .pvd + .vtp/.vti files into DIR")->type_name("DIR");
  return sfb::apps::run_tool(app, argc, argv, [&] {
    namespace schema = sfb::schema;
    if (pvd_dir.empty()) xdmf = true;
    std::vector<std::string> pvd_files;
    if (xdmf) schema::check_can_write(schema::xdmf_sidecar_path(file), common.force);
    if (!pvd_dir.empty()) {
      pvd_files = schema::pvd_outputs(file, pvd_dir);
      if (std::filesystem::is_directory(pvd_dir))  // else export_pvd creates it: nothing to lose
        for (const auto& p : pvd_files) schema::check_can_write(p, common.force);
    }
    if (xdmf) {
      const std::string written = schema::write_xdmf_sidecar(file, common.force);
      std::cout << "wrote " << written << "\n";  // only once written: nothing on a failure
    }
    if (!pvd_dir.empty()) {
      sfb::apps::Progress progress("sfb-export", common.quiet);
      const auto pvds =
          schema::export_pvd(file, pvd_dir, common.force, [&](double f) { progress.update(f); });
      for (const auto& p : pvds) std::cout << "wrote " << p << "\n";
      std::cout << "(" << pvd_files.size() - pvds.size() << " frame files in " << pvd_dir << ")\n";
    }
    return int{sfb::kExitOk};
  });
}
