// pept-process locate: lines of response -> tracer positions by the Birmingham method.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "pept_commands.hpp"
#include "pept_options.hpp"
#include "sfb/core/error.hpp"
#include "sfb/pept/input.hpp"
#include "sfb/pept/pept_output.hpp"
#include "sfb/pept/several_tracers.hpp"
#include "sfb/pept/threads.hpp"
#include "sfb/pept/tracers.hpp"
#include "sfb/schema/output.hpp"
#include "sfb/schema/text_file.hpp"
#include "sfb/schema/write.hpp"

namespace sfb::apps::pept_cli {
namespace {

struct LocateArgs {
  std::string input, output, csv;
  InputCli in;
  LocateCli loc;
  pept::SeveralTracerOptions several;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// PATH with "_K" before its extension: tracer K's CSV of several.
std::string tracer_csv_path(const std::string& path, std::size_t k) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  const std::string stem = has_ext ? path.substr(0, dot) : path;
  return stem + "_" + std::to_string(k) + (has_ext ? path.substr(dot) : "");
}

// t,x,y,z,error rows (SI), error = RMS of the per-axis errors: what `track` reads back.
std::string located_csv(const pept::LocateResult& r) {
  std::string out = "# t [s], x, y, z [m], error [m] (RMS of the per-axis standard errors)\n";
  char line[160];
  for (const pept::Location& l : r.locations) {
    const double e = std::sqrt(pept::dot(l.error, l.error) / 3);
    std::snprintf(line, sizeof line, "%.9g,%.9g,%.9g,%.9g,%.4g\n", l.time, l.position[0],
                  l.position[1], l.position[2], e);
    out += line;
  }
  return out;
}

// --tracers N >= 2: each tracer's located group in /measurements/pept/tracer_K (K = 1..N).
int run_locate_several(const LocateArgs& a, const CommonOptions& common,
                       const std::string& command_line, const pept::LorRecording& rec,
                       const pept::LocateOptions& lo) {
  const std::size_t n = a.several.tracers;
  if (!a.csv.empty())
    for (std::size_t k = 1; k <= n; ++k)
      schema::check_can_write(tracer_csv_path(a.csv, k), common.force);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<pept::LocateResult> tracks = pept::locate_several(rec.lors, lo, a.several);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (std::all_of(tracks.begin(), tracks.end(),
                  [](const pept::LocateResult& r) { return r.locations.empty(); }))
    throw InputError(rec.source, "",
                     "no tracer found: no sample of " + std::to_string(lo.sample_size) +
                         " lines has a cluster of " + std::to_string(a.several.min_cutpoints) +
                         " cutpoints (too few lines per sample, or --cut-distance too small?)");
  schema::OutputFile out(a.output, common.force, {"pept-process", command_line, {}, std::nullopt});
  const schema::Group pept = out.group("measurements/pept");
  schema::write_string(pept, "source", rec.source);
  for (std::size_t k = 0; k < n; ++k) {
    const schema::Group g = pept.create_group("tracer_" + std::to_string(k + 1));
    pept::write_located(g, tracks[k], lo, {rec.source, rec.format, rec.header, rec.lors.size()});
    const schema::Group located = g.group("located");
    schema::write_scalar<std::int64_t>(located, "tracers", static_cast<std::int64_t>(n), "1");
    schema::write_scalar(located, "cut_distance", a.several.cut_distance, "m");
    schema::write_scalar(located, "cluster_radius", a.several.cluster_radius, "m");
  }
  if (!a.csv.empty())
    for (std::size_t k = 0; k < n; ++k)
      schema::write_text_atomically(tracer_csv_path(a.csv, k + 1), located_csv(tracks[k]));
  out.commit();
  std::printf("pept-process locate: %s -> %s:/measurements/pept/tracer_1..%zu/located\n",
              rec.source.c_str(), a.output.c_str(), n);
  std::printf("  lines      %zu (%s); %zu tracers by cutpoint clustering, %zu lines per sample\n",
              rec.lors.size(), rec.format.c_str(), n, lo.sample_size);
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<double> e;
    for (const pept::Location& l : tracks[k].locations)
      e.push_back(std::sqrt(pept::dot(l.error, l.error) / 3));
    std::printf(
        "  tracer %zu   %zu positions, not found in %zu of %zu samples, median error %.3g mm\n",
        k + 1, tracks[k].locations.size(), tracks[k].failed, tracks[k].samples, 1e3 * median(e));
  }
  std::printf("  speed      %.3g lines/s on %d thread(s)\n",
              seconds > 0 ? rec.lors.size() / seconds : 0.0, pept::thread_count());
  return kExitOk;
}

int run_locate(const LocateArgs& a, const CommonOptions& common, const std::string& command_line) {
  const pept::InputOptions in = a.in.resolve();
  schema::check_can_write(a.output, common.force);
  if (!a.csv.empty()) schema::check_can_write(a.csv, common.force);
  const pept::PeptInput input = pept::read_input(a.input, in);
  if (!input.lors)
    throw InputError(
        input.source, "",
        "expected lines of response, found located positions (use pept-process track)");
  pept::LocateOptions lo = a.loc.resolve(input.lors->adac);
  if (a.several.tracers != 1) {
    pept::check_several_options(a.several);  // 0 is refused there too
    // --sample counts the lines of all tracers: by default, the one-tracer sample for each.
    if (!a.loc.sample) lo.sample_size *= a.several.tracers;
    pept::check_locate_options(lo);
    return run_locate_several(a, common, command_line, *input.lors, lo);
  }
  const TimedLocate t = timed_locate(*input.lors, lo);
  const pept::LocateResult& r = t.result;
  schema::OutputFile out(a.output, common.force, {"pept-process", command_line, {}, std::nullopt});
  const schema::Group pept = out.group("measurements/pept");
  schema::write_string(pept, "source", input.source);
  pept::write_located(
      pept, r, lo, {input.source, input.lors->format, input.lors->header, input.lors->lors.size()});
  if (!a.csv.empty()) schema::write_text_atomically(a.csv, located_csv(r));
  out.commit();
  std::printf("pept-process locate: %s -> %s:/measurements/pept/located\n", input.source.c_str(),
              a.output.c_str());
  print_locate_summary(*input.lors, lo, t);
  return kExitOk;
}

}  // namespace

TimedLocate timed_locate(const pept::LorRecording& rec, const pept::LocateOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  TimedLocate t{pept::locate(rec.lors, o), 0};
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (t.result.locations.empty() && rec.lors.size() < o.sample_size)
    throw InputError(rec.source, "",
                     "no location: expected at least " + std::to_string(o.sample_size) +
                         " lines of response (one sample), found " +
                         std::to_string(rec.lors.size()));
  if (t.result.locations.empty())
    throw InputError(rec.source, "",
                     "no location: no sample of " + std::to_string(o.sample_size) +
                         " lines of response (of " + std::to_string(rec.lors.size()) +
                         ") meets in a point (parallel lines, or none left within f_opt?)");
  std::vector<pept::Vec3> positions;
  positions.reserve(t.result.locations.size());
  for (const pept::Location& l : t.result.locations) positions.push_back(l.position);
  warn_if_several_tracers(rec.source, positions);
  return t;
}

void warn_if_several_tracers(const std::string& source, std::span<const pept::Vec3> positions) {
  const pept::JumpStatistics j = pept::jump_statistics(positions);
  if (!j.several_tracers) return;
  std::fprintf(stderr,
               "pept-process: warning: %s: the recording likely holds more than one tracer, "
               "located here as one that jumps between them (--tracers N locates each): %s\n",
               source.c_str(), j.evidence().c_str());
}

void print_locate_summary(const pept::LorRecording& rec, const pept::LocateOptions& o,
                          const TimedLocate& t) {
  const pept::LocateResult& r = t.result;
  const double seconds = t.seconds;
  const double span = rec.lors.time.back() - rec.lors.time.front();
  std::printf("  lines      %zu (%s), %.3f s of recording\n", rec.lors.size(), rec.format.c_str(),
              span);
  std::printf(
      "  method     Birmingham (%s rule): %zu lines per sample, overlap %zu, f_opt %.3g -> %zu "
      "kept\n",
      pept::rule_name(o.rule), o.sample_size, o.overlap, o.f_opt, r.locations.front().lines_used);
  std::printf(
      "  located    %zu positions (%.1f per second of recording), %zu failed, %zu lines "
      "unused\n",
      r.locations.size(), span > 0 ? r.locations.size() / span : 0.0, r.failed, r.lines_unused);
  std::vector<double> ex, ey, ez, spread;
  for (const pept::Location& l : r.locations) {
    ex.push_back(l.error[0]);
    ey.push_back(l.error[1]);
    ez.push_back(l.error[2]);
    spread.push_back(l.spread);
  }
  std::printf(
      "  error      median per-axis error x %.3g mm, y %.3g mm, z %.3g mm; median spread "
      "%.3g mm\n",
      1e3 * median(ex), 1e3 * median(ey), 1e3 * median(ez), 1e3 * median(spread));
  std::printf("  speed      %.3g lines/s on %d thread(s)\n",
              seconds > 0 ? rec.lors.size() / seconds : 0.0, pept::thread_count());
}

Command add_locate(CLI::App& main, const CommonOptions& common, const std::string& command_line) {
  auto a = std::make_shared<LocateArgs>();
  CLI::App* app = main.add_subcommand(
      "locate", "Lines of response -> tracer positions (Birmingham method, Parker et al. 1993)");
  app->add_option("input", a->input,
                  "LoRs: ADAC Forte text, 7-column CSV t,x1,y1,z1,x2,y2,z2, FILE.h5:/measurements/"
                  "pept/lors, or - for stdin")
      ->required();
  app->add_option("-o,--output", a->output, "HDF5 file to write (/measurements/pept/located)")
      ->required();
  app->add_option("--csv", a->csv, "Also write the positions as CSV t,x,y,z,error (SI)");
  add_input_options(app, a->in);
  add_locate_options(app, a->loc);
  a->several.tracers = 1;
  app->add_option("--tracers", a->several.tracers,
                  "Tracers in view, 1-6: with 2 or more, each is located (cutpoint clustering, "
                  "then the Birmingham method on its lines) into /measurements/pept/tracer_K, "
                  "and --csv writes PATH_K.csv")
      ->default_str("1");
  app->add_option("--cut-distance", a->several.cut_distance,
                  "Several tracers: lines closer than this give a cutpoint [m]")
      ->default_str("0.005");
  app->add_option("--cluster-radius", a->several.cluster_radius,
                  "Several tracers: radius of a tracer's cluster of cutpoints [m]; tracers "
                  "closer than about twice it are seen as one")
      ->default_str("0.01");
  return {app, [a, &common, &command_line] { return run_locate(*a, common, command_line); }};
}

}  // namespace sfb::apps::pept_cli
