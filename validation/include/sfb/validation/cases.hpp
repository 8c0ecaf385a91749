#pragma once
// The validation campaign (docs/validation.md): the thesis's cases, each a scene with --set
// values and a start-up skip, and the quantities compared with the thesis's numbers. Read from
// validation/cases.toml (`sfb-validation 1`); every refusal names its line and key, and every
// case's scene is read with its --set values before anything runs.
#include <optional>
#include <string>
#include <vector>

#include "sfb/core/named_choice.hpp"

namespace sfb::validation {

inline constexpr const char* kCasesFormat = "sfb-validation 1";

// What a quantity is measured from (measures.hpp); the quantity's name selects it.
enum class Measure {
  kMinimumFluidization,  // u_mf: the pressure drop of a gas ramp meets its plateau
  kDominantFrequency,    // dominant_frequency: the peak of the pressure-drop spectrum
  kPeakWidth,            // peak_width: its full width at half height
  kRmsPressureDrop,      // rms_dp
  kMeanPressureDrop,     // mean_dp
  kRegime,               // regime: sapdf --regime's label
  kReynoldsFraction,     // re_p_200_10000: particle-steps with 200 <= Re_p <= 10,000
  kReynoldsNearest,      // re_p_frames_200_10000: the same from the frames, nearest gas cell
  kReynoldsNoPorosity,   // re_p_no_eps_200_10000: the same without eq. 3.9's factor eps_f
  kNearLidFraction,      // near_lid_fraction: bead positions within 0.05 m of the lid
  kMeanDiameterEnd,      // mean_diameter_end: the particles' mean diameter in the last frame
};

struct Tolerance {
  double value = 0;       // in the quantity's unit, or a fraction of the thesis's value
  bool relative = false;  // "10 %"
  bool exact = false;     // a label: equal or not
  std::string text;       // as written
};

struct Quantity {
  std::string case_name, name, unit;
  Measure measure{};
  // The thesis's experiment: one number, a range [lo, hi], or a label; absent: sfb's value is
  // reported beside the others without a verdict.
  std::optional<double> thesis_low, thesis_high;
  std::string thesis_label;
  std::optional<double> thesis_uncertainty;  // the thesis's own ±, where it gives one
  std::optional<double> thesis_dpm;          // the thesis's own DPM, where it gives a number
  Tolerance tolerance;
  std::string source;  // "Table 4.1", "section 5.6"
  std::string place;   // where it stands in the cases file
  bool compared() const { return thesis_low.has_value() || !thesis_label.empty(); }
};

struct Case {
  std::string name;                // "pseudo2d-A": a folder name
  std::string scene;               // resolved against the cases file's folder
  std::vector<std::string> set;    // dpm-run --set values
  double skip = 0;                 // s, start-up left out of every record
  double u_mf = 0;                 // m/s, sapdf --regime's prior (0: none)
  std::vector<std::string> sapdf;  // further sapdf options
  int threads = 2;
  std::string description, source;
  std::string baseline;  // the case this one varies in one choice (the accuracy-vs-cost table)
  double simulated = 0;  // s, the scene's duration with the --set values
  // Wall minutes per simulated second expected before the case has run (0: none), and where the
  // figure comes from (a bench).
  double expected_minutes_per_s = 0;
  std::string expected_source;
  std::string place;
};

struct Campaign {
  std::string file;
  std::vector<Case> cases;
  std::vector<Quantity> quantities;                 // in file order
  const Case& find(const std::string& name) const;  // InputError if unknown
};

// Reads the cases file and every case's scene (with its --set values).
Campaign read_campaign(const std::string& path);

// The quantity names and what each measures (docs/validation.md "Quantities").
const NamedChoice<Measure>& measures();
const char* measure_unit(Measure m);  // the unit its values are in: "m/s", "Hz", "Pa", "1", "mm"

// The case list for the workflow, as JSON.
std::string campaign_json(const Campaign& c);

}  // namespace sfb::validation
