// sfb-validate: the sfb side of the validation campaign (docs/validation.md); Snakemake runs the
// cases (validation/Snakefile). `plan` checks the cases file and every case's scene, `case`
// writes one case's summary from its
// run, `report` renders the summaries into validation/results.csv and docs/validation.md.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "common/cli.hpp"
#include "sfb/core/error.hpp"
#include "sfb/schema/output.hpp"
#include "sfb/schema/text_file.hpp"
#include "sfb/sweep/point_summary.hpp"
#include "sfb/validation/case_summary.hpp"
#include "sfb/validation/cases.hpp"
#include "sfb/validation/measures.hpp"
#include "sfb/validation/report.hpp"

namespace {

using namespace sfb;
using namespace sfb::validation;
namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot read the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::string& path, const std::string& text, bool force) {
  schema::check_can_write(path, force);
  schema::write_text_atomically(path, text);
}

// The case's scene hash as it stands: its scene file and --set values.
std::string current_hash(const Case& c) {
  return sweep::scene_hash(read_text(c.scene), c.set);
}

struct Options {
  std::string cases, name, run, spectrum, measurements, output, json, summaries, csv, doc, cost_doc;
  int threads = 2;
};

int run_plan(const Options& o, const apps::CommonOptions& common) {
  const Campaign c = read_campaign(o.cases);
  if (o.json == "-") {
    std::cout << campaign_json(c);
  } else if (!o.json.empty()) {
    write_text(o.json, campaign_json(c), common.force);
  }
  if (!common.quiet && o.json != "-")
    std::printf("sfb-validate: %zu cases, %zu quantities; every scene reads\n", c.cases.size(),
                c.quantities.size());
  return kExitOk;
}

int run_case(const Options& o, const apps::CommonOptions& common) {
  const Campaign c = read_campaign(o.cases);
  const Case& k = c.find(o.name);
  schema::check_can_write(o.output, common.force);
  const CaseSummary s = measure_case(c, k, o.run, o.spectrum, o.threads, o.measurements);
  write_text(o.output, to_text(s), common.force);
  if (!common.quiet) {
    std::printf("sfb-validate: %s %s -> %s\n", k.name.c_str(), s.status.c_str(), o.output.c_str());
    for (const MeasuredValue& v : s.values)
      std::printf("  %-20s %s %s\n", v.name.c_str(),
                  v.label.empty() ? (number_text(v.value, 5) + " ± " +
                                     number_text(v.uncertainty, 2) + " " + v.unit)
                                        .c_str()
                                  : v.label.c_str(),
                  v.note.c_str());
  }
  return kExitOk;
}

int run_report(const Options& o, const apps::CommonOptions& common) {
  const Campaign c = read_campaign(o.cases);
  std::vector<CaseSummary> summaries;
  std::vector<std::string> hashes;
  for (const Case& k : c.cases) {
    hashes.push_back(current_hash(k));
    const fs::path p = fs::path(o.summaries) / (k.name + ".toml");
    if (fs::exists(p)) {
      summaries.push_back(read_case_summary(p.string()));
      if (summaries.back().case_name != k.name)
        throw InputError(p.string(), "case", "expected the summary of case " + k.name);
    }
  }
  const std::vector<ResultRow> rows = result_rows(c, summaries, hashes);
  // Every file is composed before any is written: a doc without its markers changes nothing.
  std::string doc_text, cost_text;
  if (!o.doc.empty())
    doc_text = splice_results(read_text(o.doc), results_markdown(c, summaries, rows), o.doc);
  if (!o.cost_doc.empty())
    cost_text = splice_results(read_text(o.cost_doc), cost_markdown(c, summaries, rows), o.cost_doc,
                               kCostBeginMarker, kCostEndMarker);
  if (!o.csv.empty()) write_text(o.csv, results_csv(rows), true);
  if (!o.doc.empty()) write_text(o.doc, doc_text, true);
  if (!o.cost_doc.empty()) write_text(o.cost_doc, cost_text, true);
  int pass = 0, miss = 0, not_run = 0;
  for (const ResultRow& r : rows) {
    pass += r.verdict == "pass";
    miss += r.verdict == "miss";
    not_run += r.verdict == "not-run";
  }
  if (!common.quiet)
    std::printf("sfb-validate: %d pass, %d miss, %d not run (%zu of %zu cases summarized)\n", pass,
                miss, not_run, summaries.size(), c.cases.size());
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "The validation campaign against the thesis (docs/validation.md); run by "
      "validation/Snakefile",
      "sfb-validate"};
  apps::CommonOptions common;
  apps::add_common_options(app, common);
  app.require_subcommand(1);
  app.fallthrough();
  Options o;

  CLI::App* plan = app.add_subcommand("plan", "Check the cases file and every case's scene");
  plan->add_option("cases", o.cases, "Cases file (validation/cases.toml)")->required();
  plan->add_option("--json", o.json, "Write the cases as JSON to this file (- for stdout)");

  CLI::App* one = app.add_subcommand("case", "Write one case's summary from its run");
  one->add_option("cases", o.cases, "Cases file")->required();
  one->add_option("case", o.name, "The case's name")->required();
  one->add_option("--run", o.run, "dpm-run's result file")->required();
  one->add_option("--spectrum", o.spectrum, "sapdf --regime's output (for a regime label)");
  one->add_option("--threads", o.threads, "Threads the run used")->check(CLI::PositiveNumber);
  one->add_option("--measurements", o.measurements,
                  "Folder of the measurement chain's files (validation/scripts/measure_case.sh)");
  one->add_option("-o,--output", o.output, "Summary file to write")->required();

  CLI::App* report = app.add_subcommand("report", "Render the summaries as the results");
  report->add_option("cases", o.cases, "Cases file")->required();
  report->add_option("--summaries", o.summaries, "Folder of case summaries (CASE.toml)")
      ->required();
  report->add_option("--csv", o.csv, "results.csv to write");
  report->add_option("--doc", o.doc, "Markdown file whose results section is rewritten");
  report->add_option("--cost-doc", o.cost_doc,
                     "Markdown file whose accuracy-vs-cost table is rewritten");

  return apps::run_tool(app, argc, argv, [&] {
    if (plan->parsed()) return run_plan(o, common);
    if (one->parsed()) return run_case(o, common);
    return run_report(o, common);
  });
}
