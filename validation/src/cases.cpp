#include "sfb/validation/cases.hpp"

#include <cctype>
#include <filesystem>

#include "sfb/core/config.hpp"
#include "sfb/core/error.hpp"
#include "sfb/dpm/scene.hpp"
#include "sfb/sweep/quoted.hpp"

namespace sfb::validation {
namespace {

using config::Range;
using config::Reader;
using sweep::quoted;
using sweep::quoted_list;

bool is_case_name(const std::string& s) {
  if (s.empty() || !std::isalnum(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      return false;
  return true;
}

// "10 %" (of the thesis's value), "0.5 Hz" (in the quantity's unit, written out), "exact".
Tolerance read_tolerance(const Reader& r, const Quantity& q) {
  Tolerance t;
  t.text = r.string("tolerance");
  if (t.text == "exact") {
    t.exact = true;
    return t;
  }
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(t.text, &used);
  } catch (const std::exception&) {
    r.fail("tolerance", "expected \"N %\", \"N " + q.unit + "\" or \"exact\"");
  }
  std::string unit = t.text.substr(used);
  while (!unit.empty() && unit.front() == ' ') unit.erase(0, 1);
  if (!(v >= 0)) r.fail("tolerance", "expected a tolerance >= 0");
  if (unit == "%") {
    t.relative = true;
    t.value = v / 100;
  } else if (unit == q.unit || (unit.empty() && q.unit == "1")) {
    t.value = v;
  } else {
    r.fail("tolerance", "expected \"N %\" or \"N " + q.unit + "\" (the quantity's unit)");
  }
  return t;
}

void read_thesis(const Reader& r, Quantity& q) {
  const config::Value* v = r.value("thesis");
  if (v == nullptr) return;
  if (q.measure == Measure::kRegime) {
    q.thesis_label = r.string("thesis");
    if (q.thesis_label.empty()) r.fail("thesis", "expected a regime label");
  } else if (v->kind() == config::Kind::kArray) {
    const std::vector<double> range = r.numbers("thesis", 2);
    if (!(range[0] <= range[1])) r.fail("thesis", "expected a range [low, high] with low <= high");
    q.thesis_low = range[0];
    q.thesis_high = range[1];
  } else {
    q.thesis_low = q.thesis_high = r.number("thesis");
  }
  if (!r.has("tolerance")) r.fail("thesis", "expected a `tolerance` beside the thesis's value");
  q.tolerance = read_tolerance(r, q);
  if (q.tolerance.exact != (q.measure == Measure::kRegime))
    r.fail("tolerance", q.tolerance.exact ? "expected a number: only a regime label is \"exact\""
                                          : "expected \"exact\" for a label");
  if (r.has("thesis_uncertainty"))
    q.thesis_uncertainty = r.number("thesis_uncertainty", Range::non_negative());
  if (r.has("thesis_dpm")) q.thesis_dpm = r.number("thesis_dpm");
}

}  // namespace

const NamedChoice<Measure>& measures() {
  static const NamedChoice<Measure> m{
      "validation quantity",
      {
          {"u_mf", Measure::kMinimumFluidization,
           "first gas velocity of a ramp at which the pressure drop reaches its fluidized plateau"},
          {"dominant_frequency", Measure::kDominantFrequency,
           "frequency of the largest power of the pressure-drop spectrum (eq. 2.28)"},
          {"peak_width", Measure::kPeakWidth, "full width at half height of that peak"},
          {"rms_dp", Measure::kRmsPressureDrop, "RMS of the pressure-drop fluctuations"},
          {"mean_dp", Measure::kMeanPressureDrop, "mean pressure drop"},
          {"regime", Measure::kRegime, "sapdf --regime's label"},
          {"re_p_200_10000", Measure::kReynoldsFraction,
           "fraction of particle-steps with 200 <= Re_p <= 10,000 (eq. 3.9, Fig. 5.16)"},
          {"re_p_frames_200_10000", Measure::kReynoldsNearest,
           "the same share from the particle frames, each particle in its nearest gas cell (the "
           "frames at field times)"},
          {"re_p_no_eps_200_10000", Measure::kReynoldsNoPorosity,
           "the same from the frames with rho_f |u_f - v_p| d_p / mu_f (eq. 3.9 without eps_f)"},
          {"near_lid_fraction", Measure::kNearLidFraction,
           "fraction of bead positions within 0.05 m of the lid"},
          {"mean_diameter_end", Measure::kMeanDiameterEnd,
           "mean particle diameter in the run's last frame (Table 7.5)"},
          {"sigma_diameter_end", Measure::kSigmaDiameterEnd,
           "standard deviation of the particle diameters in the run's last frame (Table 7.5)"},
          {"no_growth_fraction", Measure::kNoGrowthFraction,
           "share of the particles that did not grow between the first and the last frame "
           "(section 7.4.1)"},
          {"mean_diameter_growth", Measure::kMeanDiameterGrowth,
           "the mean diameter's change from the first frame to the last, over the particles in "
           "both (Table 7.5: 2.9493 -> 3.0209 mm)"},
          {"sigma_diameter_change", Measure::kSigmaDiameterChange,
           "the standard deviation's change of the diameters over the same particles (Table "
           "7.5)"},
          {"growth_share_first_3cm", Measure::kDepositionBelow3cm,
           "share of the absorbed droplet mass absorbed within 0.03 m above the spout mouth "
           "(Fig. 7.5)"},
          {"flux_peak_13cm", Measure::kFluxPeak,
           "the largest vertical time-mean solids flux across the width at 0.13 m (Fig. 5.20)"},
          {"flux_up_width_13cm", Measure::kFluxUpwardWidth,
           "the width of the upward stretch around it (Fig. 5.20: the peak's breadth)"},
          {"detection_eps_2d_rms", Measure::kDetectionEps2d,
           "particle-detect's eps_s,2D against the camera truth's near-wall area fraction, RMS "
           "over areas and frames (eqs. 2.11-2.12)"},
          {"detection_eps_3d_bias", Measure::kDetectionEps3dBias,
           "particle-detect's eps_s,3D against the truth's solids volume fraction over the "
           "depth, mean error (eq. 2.14)"},
          {"detection_eps_3d_rms", Measure::kDetectionEps3d, "the same, RMS"},
          {"piv_v_x_rms", Measure::kPivVxRms,
           "piv's accepted vectors against the near-wall particles' mean velocity, RMS of v_x"},
          {"piv_v_z_bias", Measure::kPivVzBias, "the same, mean error of v_z"},
          {"piv_v_z_rms", Measure::kPivVzRms, "the same, RMS of v_z"},
          {"eps_s_vs_field_bias", Measure::kSolidsVsFieldBias,
           "detection's time-mean eps_s,3D per gas cell against the run's 1 - porosity, mean "
           "error over the bed's cells"},
          {"eps_s_vs_field_rms", Measure::kSolidsVsFieldRms, "the same, RMS"},
          {"flux_vs_field_bias", Measure::kFluxVsFieldBias,
           "piv --flux's time-mean vertical particle flux (5.2) per gas cell against the run's "
           "solids flux, mean error over the bed's cells"},
          {"flux_vs_field_rms", Measure::kFluxVsFieldRms, "the same, RMS"},
          {"wall_eps_s_vs_field_rms", Measure::kWallSolidsVsField,
           "the camera truth's time-mean volume fraction per gas cell against the run's "
           "1 - porosity, RMS: the wall view a perfect detection would report"},
          {"wall_flux_vs_field_rms", Measure::kWallFluxVsField,
           "the truth's eps_s,3D rho_s v_z of the near-wall beads against the run's solids flux, "
           "RMS: the wall view a perfect PIV would report"},
          {"pept_map_v_z_rms", Measure::kPeptMap,
           "synthetic PEPT tracers' v_z maps (eq. 6.1) against their true paths' maps, RMS "
           "over cells"},
          {"pept_window_v_z_rms", Measure::kPeptAveraging,
           "the same for the true velocities averaged over the track's window: the averaging's "
           "part"},
      }};
  return m;
}

const char* measure_unit(Measure m) {
  switch (m) {
    case Measure::kMinimumFluidization:
      return "m/s";
    case Measure::kDominantFrequency:
    case Measure::kPeakWidth:
      return "Hz";
    case Measure::kRmsPressureDrop:
    case Measure::kMeanPressureDrop:
      return "Pa";
    case Measure::kRegime:
      return "";
    case Measure::kReynoldsFraction:
    case Measure::kReynoldsNearest:
    case Measure::kReynoldsNoPorosity:
    case Measure::kNearLidFraction:
      return "1";
    case Measure::kMeanDiameterEnd:
    case Measure::kSigmaDiameterEnd:
    case Measure::kMeanDiameterGrowth:
    case Measure::kSigmaDiameterChange:
      return "mm";
    case Measure::kNoGrowthFraction:
    case Measure::kDepositionBelow3cm:
      return "1";
    case Measure::kDetectionEps2d:
    case Measure::kDetectionEps3dBias:
    case Measure::kDetectionEps3d:
    case Measure::kSolidsVsFieldBias:
    case Measure::kSolidsVsFieldRms:
    case Measure::kWallSolidsVsField:
      return "1";
    case Measure::kPivVxRms:
    case Measure::kPivVzBias:
    case Measure::kPivVzRms:
    case Measure::kPeptMap:
    case Measure::kPeptAveraging:
      return "m/s";
    case Measure::kFluxVsFieldBias:
    case Measure::kFluxVsFieldRms:
    case Measure::kWallFluxVsField:
    case Measure::kFluxPeak:
      return "kg/m2 s";
    case Measure::kFluxUpwardWidth:
      return "m";
  }
  return "";
}

const Case& Campaign::find(const std::string& name) const {
  for (const Case& c : cases)
    if (c.name == name) return c;
  std::vector<std::string> names;
  for (const Case& c : cases) names.push_back(c.name);
  throw_unknown_choice("validation case", file, name, names);
}

Campaign read_campaign(const std::string& path) {
  const Reader top = Reader::from_file(path);
  Campaign c;
  c.file = path;
  const std::string format = top.string("format");
  if (format != kCasesFormat)
    top.fail("format", "expected \"" + std::string(kCasesFormat) + "\", found \"" + format + "\"");
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  for (const Reader& r : top.tables("case")) {
    Case k;
    k.place = r.place_of("name");
    k.name = r.string("name");
    if (!is_case_name(k.name))
      r.fail("name", "expected a name of letters, digits, '-', '_' and '.' (a folder name)");
    for (const Case& other : c.cases)
      if (other.name == k.name) r.fail("name", "expected a name no other case has");
    k.scene = r.string("scene");
    if (!k.scene.empty() && k.scene.front() != '/') k.scene = (base / k.scene).lexically_normal();
    k.set = r.strings("set");
    for (const std::string& s : k.set)
      if (s.find('=') == std::string::npos) r.fail("set", "expected KEY=VALUE entries");
    k.skip = r.quantity("skip", config::Dimension::kTime, 0.0, Range::non_negative());
    k.u_mf = r.quantity("u_mf", config::Dimension::kVelocity, 0.0, Range::non_negative());
    k.sapdf = r.strings("sapdf");
    k.threads = static_cast<int>(r.integer("threads", 2, Range::closed(1, 1024)));
    k.description = r.string("description", "");
    k.source = r.string("source", "");
    k.baseline = r.string("baseline", "");
    if (!k.baseline.empty()) {
      bool known = false;
      for (const Case& other : c.cases) known = known || other.name == k.baseline;
      if (!known) r.fail("baseline", "expected the name of a [[case]] above");
    }
    k.expected_minutes_per_s = r.number("expected_minutes_per_s", 0.0, Range::non_negative());
    k.expected_source = r.string("expected_source", "");
    k.measurements = r.boolean("measurements", false);
    if (k.expected_minutes_per_s > 0 && k.expected_source.empty())
      r.fail("expected_source", "expected the source of expected_minutes_per_s (a bench)");
    try {
      const dpm::Scene scene = dpm::load_scene(k.scene, k.set);
      if (!(k.skip < scene.duration)) r.fail("skip", "expected a skip shorter than the run");
      k.simulated = scene.duration;
      if (k.measurements) {
        if (scene.species.size() != 1 || scene.species[0].diameter_sigma > 0)
          r.fail("measurements",
                 "expected a scene of one species of one size (the techniques' "
                 "calibration)");
        k.bed.particles = scene.species[0].count;
        k.bed.diameter = scene.species[0].diameter;
        k.bed.density = scene.species[0].density;
        const double size[3] = {scene.size.x, scene.size.y, scene.size.z};
        for (int a = 0; a < 3; ++a) k.bed.size[a] = size[a], k.bed.cells[a] = scene.cells[a];
      }
    } catch (const InputError& e) {
      throw InputError(path, r.place_of("scene"), "case " + k.name + ": " + e.what());
    }
    c.cases.push_back(std::move(k));
  }
  if (c.cases.empty()) top.fail("case", "expected at least one [[case]] table");
  for (const Reader& r : top.tables("quantity")) {
    Quantity q;
    q.place = r.place_of("name");
    q.case_name = r.string("case");
    bool known = false;
    for (const Case& k : c.cases) known = known || k.name == q.case_name;
    if (!known) r.fail("case", "expected the name of a [[case]] above");
    q.measure = measures().parse(r.string("name"), r.name() + " name, " + r.place_of("name"));
    q.name = measures().name_of(q.measure);
    for (const Quantity& other : c.quantities)
      if (other.case_name == q.case_name && other.name == q.name)
        r.fail("name", "expected each quantity once per case");
    q.unit = measure_unit(q.measure);
    q.source = r.string("source", "");
    read_thesis(r, q);
    c.quantities.push_back(std::move(q));
  }
  top.finish();
  return c;
}

namespace {

// The bed as the measurement chain's words: particles diameter density width depth height nx ny nz.
std::string bed_json(const Case::Bed& b) {
  std::string t = std::to_string(b.particles);
  for (double v : {b.diameter, b.density, b.size[0], b.size[1], b.size[2]})
    t.append(" ").append(number_text(v, 12));
  for (int n : b.cells) t.append(" ").append(std::to_string(n));
  return sweep::quoted(t);
}

}  // namespace

std::string campaign_json(const Campaign& c) {
  std::string out = "{\n  \"file\": " + quoted(c.file) + ",\n  \"cases\": [";
  for (std::size_t i = 0; i < c.cases.size(); ++i) {
    const Case& k = c.cases[i];
    out += std::string(i ? "," : "") + "\n    {\"name\": " + quoted(k.name) +
           ", \"scene\": " + quoted(k.scene) + ", \"set\": " + quoted_list(k.set) +
           ", \"skip\": " + number_text(k.skip, 17) + ", \"u_mf\": " + number_text(k.u_mf, 17) +
           ", \"sapdf\": " + quoted_list(k.sapdf) + ", \"threads\": " + std::to_string(k.threads) +
           ", \"measurements\": " + (k.measurements ? bed_json(k.bed) : "null") + "}";
  }
  return out + "\n  ]\n}\n";
}

}  // namespace sfb::validation
