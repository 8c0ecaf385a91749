#include "sfb/validation/report.hpp"

#include <algorithm>
#include <cmath>

#include "sfb/core/error.hpp"

namespace sfb::validation {
namespace {

std::string num(double v) {
  return std::isnan(v) ? "" : number_text(v, 4);
}

// The thesis's value: a label, a number or a range "low-high", with its own ± if asked.
std::string thesis_text(const Quantity& q, bool with_uncertainty) {
  if (!q.thesis_label.empty()) return q.thesis_label;
  if (!q.thesis_low) return "";
  std::string t = num(*q.thesis_low);
  if (*q.thesis_high != *q.thesis_low) t += "-" + num(*q.thesis_high);
  if (with_uncertainty && q.thesis_uncertainty) t += " ± " + num(*q.thesis_uncertainty);
  return t;
}

const CaseSummary* summary_of(const std::vector<CaseSummary>& all, const std::string& name) {
  for (const CaseSummary& s : all)
    if (s.case_name == name) return &s;
  return nullptr;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string cell(const std::string& s) {  // a Markdown table cell: no bar, no line break
  std::string out;
  for (char c : s)
    out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

}  // namespace

std::string verdict(const Quantity& q, const MeasuredValue& v) {
  if (!q.thesis_label.empty())
    return v.label.empty() ? "not-run" : v.label == q.thesis_label ? "pass" : "miss";
  if (std::isnan(v.value)) return "not-run";
  const double lo = *q.thesis_low, hi = *q.thesis_high;
  const double tol =
      q.tolerance.relative ? q.tolerance.value * std::abs(lo + hi) / 2 : q.tolerance.value;
  const double distance = v.value < lo ? lo - v.value : v.value > hi ? v.value - hi : 0.0;
  return distance <= tol * (1 + 1e-12) ? "pass" : "miss";
}

std::vector<ResultRow> result_rows(const Campaign& campaign,
                                   const std::vector<CaseSummary>& summaries,
                                   const std::vector<std::string>& current_hashes) {
  std::vector<ResultRow> rows;
  for (const Quantity& q : campaign.quantities) {
    ResultRow r;
    r.case_name = q.case_name;
    r.quantity = q.name;
    r.unit = q.unit;
    r.thesis = thesis_text(q, true);
    r.thesis_value = thesis_text(q, false);
    r.thesis_dpm = q.thesis_dpm ? num(*q.thesis_dpm) : "";
    r.tolerance = q.compared() ? q.tolerance.text : "";
    r.source = q.source;
    const CaseSummary* s = summary_of(summaries, q.case_name);
    std::size_t index = 0;
    while (campaign.cases[index].name != q.case_name) ++index;
    const MeasuredValue* v = s ? s->find(q.name) : nullptr;
    if (s == nullptr) {
      r.verdict = "not-run";
      r.note = "not run yet";
    } else if (s->scene_hash != current_hashes[index]) {
      r.verdict = "not-run";
      r.note = "stale: the summary (" + s->git_revision.substr(0, 10) +
               ") is of another scene or --set values than the case has now";
    } else if (s->status != "complete") {
      r.verdict = "not-run";
      r.note = "the run failed: " + s->message;
    } else if (v == nullptr) {
      r.verdict = "not-run";
      r.note = "the summary predates this quantity";
    } else {
      r.sfb = v->label.empty() ? num(v->value) : v->label;
      r.uncertainty = v->label.empty() ? num(v->uncertainty) : "";
      r.verdict = q.compared() ? verdict(q, *v) : "reported";
      r.note = v->note;
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string results_csv(const std::vector<ResultRow>& rows) {
  std::string out = std::string(kCsvHeader) + "\n";
  for (const ResultRow& r : rows) {
    if (r.verdict == "reported" || r.tolerance.empty()) continue;
    for (const std::string* f : {&r.case_name, &r.quantity, &r.unit, &r.thesis_value, &r.sfb,
                                 &r.uncertainty, &r.tolerance})
      out += csv_field(*f) + ",";
    out += r.verdict + "\n";
  }
  return out;
}

// The --set values of a case that choose the effects simulated (effects.collisions=hard, say):
// runs that differ in them cost differently.
namespace {
std::vector<std::string> effect_settings(const Case& c) {
  std::vector<std::string> e;
  for (const std::string& s : c.set)
    if (s.rfind("effects.", 0) == 0) e.push_back(s);
  std::sort(e.begin(), e.end());
  return e;
}
}  // namespace

// The cases without a complete summary, each with its expected wall time on its threads: from
// the complete runs of the same scene with the same effects on as many threads (their mean wall
// minutes per simulated second), else from the case's expected_minutes_per_s (a bench's
// figure), else none. Cases of
// one thread run two at a time on the two cores (validation/Snakefile, --cores 2): together
// they take half their sum, or the longest of them if that is more.
std::string not_run_markdown(const Campaign& campaign, const std::vector<CaseSummary>& summaries) {
  std::string rows;
  double total_hours = 0, one_thread_hours = 0, longest_one_thread = 0;
  for (const Case& c : campaign.cases) {
    const CaseSummary* s = summary_of(summaries, c.name);
    if (s != nullptr && s->status == "complete") continue;
    double sum = 0;
    int runs = 0;
    for (const Case& other : campaign.cases) {
      const CaseSummary* o = summary_of(summaries, other.name);
      if (other.scene != c.scene || o == nullptr || o->status != "complete" ||
          o->threads != c.threads || effect_settings(other) != effect_settings(c))
        continue;
      const double rate = o->minutes_per_simulated_second();
      if (std::isnan(rate)) continue;
      sum += rate;
      ++runs;
    }
    double rate = NAN;
    std::string basis = "no estimate";
    if (runs > 0) {
      rate = sum / runs;
      basis = "the mean of this scene's " + std::to_string(runs) + " complete run" +
              (runs > 1 ? "s" : "");
    } else if (c.expected_minutes_per_s > 0) {
      rate = c.expected_minutes_per_s;
      basis = c.expected_source;
    }
    const std::string state = s == nullptr ? "no summary" : s->status;
    std::string wall;
    if (!std::isnan(rate)) {
      const double hours = rate * c.simulated / 60;
      total_hours += hours;
      if (c.threads == 1)
        one_thread_hours += hours, longest_one_thread = std::max(longest_one_thread, hours);
      wall = num(hours) + " h (" + num(rate) + " min per simulated s)";
    }
    rows += "| " + cell(c.name) + " | " + cell(c.description) + " | " + num(c.simulated) + " s | " +
            std::to_string(c.threads) + " | " + wall + " | " + cell(basis) + " | " + state + " |\n";
  }
  if (rows.empty()) return "";
  return "\nNot run yet, with the wall time each is expected to take on this machine on its "
         "threads (in all " +
         num(total_hours) + " h for those with an estimate; " + num(one_thread_hours) +
         " h of it in cases of one thread, which run two at a time, so about " +
         num(total_hours - one_thread_hours + std::max(one_thread_hours / 2, longest_one_thread)) +
         " h of the machine):\n\n| case | what | simulated | threads | expected wall time | "
         "basis | state |\n|---|---|---|---|---|---|---|\n" +
         rows;
}

std::string results_markdown(const Campaign& campaign, const std::vector<CaseSummary>& summaries,
                             const std::vector<ResultRow>& rows) {
  int pass = 0, miss = 0, not_run = 0;
  for (const ResultRow& r : rows) {
    pass += r.verdict == "pass";
    miss += r.verdict == "miss";
    not_run += r.verdict == "not-run";
  }
  std::string out = "Thesis comparisons: " + std::to_string(pass) + " pass, " +
                    std::to_string(miss) + " miss, " + std::to_string(not_run) + " not run.\n\n";
  out +=
      "| case | quantity | unit | thesis | thesis's DPM beside it | sfb | ± | tolerance | "
      "verdict | source; note |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ResultRow& r : rows)
    out += "| " + cell(r.case_name) + " | " + cell(r.quantity) + " | " + cell(r.unit) + " | " +
           cell(r.thesis) + " | " + cell(r.thesis_dpm) + " | " + cell(r.sfb) + " | " +
           cell(r.uncertainty) + " | " + cell(r.tolerance) + " | " + r.verdict + " | " +
           cell(r.source + (r.source.empty() || r.note.empty() ? "" : "; ") + r.note) + " |\n";
  out += "\nThe runs (wall time per simulated second on this project's 2-core machine):\n\n";
  out +=
      "| case | what | record | min per simulated s | threads | git | scene hash |\n"
      "|---|---|---|---|---|---|---|\n";
  std::string commands;
  for (const Case& c : campaign.cases) {
    const CaseSummary* s = summary_of(summaries, c.name);
    if (s == nullptr || s->status != "complete") continue;
    out += "| " + cell(c.name) + " | " + cell(c.description) + " | " + num(s->record) +
           " s after " + num(s->skip) + " s | " + num(s->minutes_per_simulated_second()) + " | " +
           std::to_string(s->threads) + " | " + cell(s->git_revision.substr(0, 12)) + " | " +
           s->scene_hash + " |\n";
    commands += "- " + c.name + ": `" + s->command + "`\n";
  }
  if (!commands.empty()) out += "\nThe commands as run:\n\n" + commands;
  out += not_run_markdown(campaign, summaries);
  return out;
}

std::string cost_markdown(const Campaign& campaign, const std::vector<CaseSummary>& summaries,
                          const std::vector<ResultRow>& rows) {
  auto value = [&](const std::string& c, const std::string& quantity) -> std::string {
    for (const ResultRow& r : rows)
      if (r.case_name == c && r.quantity == quantity) {
        if (r.verdict == "not-run") return "not run";
        std::string t = r.sfb + (r.uncertainty.empty() ? "" : " ± " + r.uncertainty);
        return r.verdict == "reported" ? t : t + " (" + r.verdict + ")";
      }
    return "";
  };
  // Fig. 5.20's profile: "not run" once, else the peak and the width side by side.
  auto flux = [&](const std::string& c) -> std::string {
    const std::string peak = value(c, "flux_peak_13cm"), width = value(c, "flux_up_width_13cm");
    if (peak == "not run" && width == "not run") return peak;
    return peak.empty() && width.empty() ? "" : peak + "; " + width;
  };
  auto cost = [&](const std::string& c) {
    const CaseSummary* s = summary_of(summaries, c);
    return s && s->status == "complete" ? s->minutes_per_simulated_second() : NAN;
  };
  std::string out;
  for (const Case& base : campaign.cases) {
    bool has_variants = false;
    for (const Case& v : campaign.cases) has_variants = has_variants || v.baseline == base.name;
    if (!has_variants) continue;
    const double base_cost = cost(base.name);
    out += "Baseline " + base.name + ": " + base.description + ". Thesis: dominant frequency " +
           "5-6 Hz, spout-fluidization (Table 5.2); at 0.13 m a relatively narrow peak of the "
           "vertical "
           "particle flux with Koch & Hill and the minimum closure, a broader one with the "
           "conventional (Fig. 5.20, text).\n\n";
    out +=
        "| variant | dominant frequency (Hz) | regime | RMS Δp (Pa) | Φ_z at 0.13 m: peak "
        "(kg/m² s); upward width (m) | min per simulated s | cost vs baseline | --set "
        "|\n|---|---|---|---|---|---|---|---|\n";
    for (const Case& v : campaign.cases) {
      if (v.name != base.name && v.baseline != base.name) continue;
      const double c = cost(v.name);
      const std::string ratio =
          std::isnan(c) || std::isnan(base_cost) ? "" : number_text(c / base_cost, 3) + "×";
      std::string extra;
      for (std::size_t i = base.set.size(); i < v.set.size(); ++i)
        extra += (extra.empty() ? "`" : ", `") + v.set[i] + "`";
      out += "| " + cell(v.name == base.name ? "baseline" : v.description) + " | " +
             cell(value(v.name, "dominant_frequency")) + " | " + cell(value(v.name, "regime")) +
             " | " + cell(value(v.name, "rms_dp")) + " | " + cell(flux(v.name)) + " | " + num(c) +
             " | " + ratio + " | " + cell(extra) + " |\n";
    }
    out += "\n";
  }
  return out;
}

std::string splice_results(const std::string& doc, const std::string& results,
                           const std::string& file, const char* begin, const char* end) {
  const std::size_t a = doc.find(begin), b = doc.find(end);
  if (a == std::string::npos || b == std::string::npos || b < a)
    throw InputError(
        file, "",
        std::string("expected the lines ") + begin + " and " + end + " around the results");
  const std::size_t from = a + std::string(begin).size();
  return doc.substr(0, from) + "\n" + results + doc.substr(b);
}

}  // namespace sfb::validation
