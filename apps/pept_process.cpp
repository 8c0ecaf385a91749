// pept-process: PEPT from lines of response to velocity maps and circulation times (thesis 2.5,
// 2.5.1, 6.4.2, 6.6), and a synthetic PEPT model for like-for-like comparisons with the
// simulator. Subcommands locate | track | synth | compare | map |
// compare-maps (docs/pept-process.md).
#include <malloc.h>
#include "common/cli.hpp"
#include "pept_commands.hpp"
#include "sfb/core/error.hpp"

int main(int argc, char** argv) {
  // The stages free and allocate large arrays in turn (text columns, lines, samples). Kept in
  // the heap instead of returned to the system, freed memory serves the next stage without the
  // page faults of fresh memory (costly on a virtual machine: 5 % of `locate` end to end).
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  using namespace sfb::apps;
  CLI::App app{
      "PEPT processing (thesis 2.5, 6.4.2, 6.6): locate tracer positions from lines of "
      "response, smooth the track, map time-averaged velocities, find circulation cycles; "
      "and synthetic PEPT from a simulated tracer.",
      "pept-process"};
  CommonOptions common;
  add_common_options(app, common);
  app.require_subcommand(1);
  app.fallthrough();  // --quiet/--force may follow the subcommand
  const std::string cmd = command_line(argc, argv);
  const pept_cli::Command commands[] = {
      pept_cli::add_locate(app, common, cmd), pept_cli::add_track(app, common, cmd),
      pept_cli::add_synth(app, common, cmd),  pept_cli::add_compare(app, common, cmd),
      pept_cli::add_map(app, common, cmd),    pept_cli::add_compare_maps(app, common, cmd)};
  for (const pept_cli::Command& c : commands)
    c.app->footer(
        "Also, before or after the subcommand: -q,--quiet (no progress display), -f,--force "
        "(replace existing output files), --version.");
  return run_tool(app, argc, argv, [&] {
    for (const pept_cli::Command& c : commands)
      if (c.app->parsed()) return c.run();
    return static_cast<int>(sfb::kExitBadInput);
  });
}
