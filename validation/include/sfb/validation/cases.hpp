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
  kSigmaDiameterEnd,     // sigma_diameter_end: their standard deviation
  kNoGrowthFraction,     // no_growth_fraction: particles that did not grow over the run
  kMeanDiameterGrowth,   // mean_diameter_growth: the mean diameter's change over the run
  kSigmaDiameterChange,  // sigma_diameter_change: the standard deviation's change over it
  kDepositionBelow3cm,   // growth_share_first_3cm: droplet mass absorbed below 0.03 m
  kFluxPeak,             // flux_peak_13cm: the vertical time-mean solids flux's peak at 0.13 m
  kFluxUpwardWidth,      // flux_up_width_13cm: the width of its upward part there
  // The measurement techniques on the simulated flow (technique_errors.hpp):
  kDetectionEps2d,      // detection_eps_2d_rms: eps_s,2D against the near-wall fraction
  kDetectionEps3dBias,  // detection_eps_3d_bias: eps_s,3D against the volume fraction
  kDetectionEps3d,      // detection_eps_3d_rms
  kPivVxRms,            // piv_v_x_rms: PIV vectors against the near-wall particles
  kPivVzBias,           // piv_v_z_bias
  kPivVzRms,            // piv_v_z_rms
  kSolidsVsFieldBias,   // eps_s_vs_field_bias: detection's mean eps_s,3D against the run's field
  kSolidsVsFieldRms,    // eps_s_vs_field_rms
  kFluxVsFieldBias,     // flux_vs_field_bias: PIV's mean particle flux against the run's field
  kFluxVsFieldRms,      // flux_vs_field_rms
  kWallSolidsVsField,   // wall_eps_s_vs_field_rms: the camera truth's volume fraction, the same
  kWallFluxVsField,     // wall_flux_vs_field_rms: the near-wall beads' flux, the same
  kPeptMap,             // pept_map_v_z_rms: PEPT velocity maps against the tracers' truth
  kPeptAveraging,       // pept_window_v_z_rms: the part of it the averaging window makes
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
  // The lab's techniques run on the stretch after the skip (validation/scripts/measure_case.sh),
  // with the scene's bed for their settings: one species, the box and the gas grid.
  bool measurements = false;
  struct Bed {
    std::int64_t particles = 0;
    double diameter = 0, density = 0;  // m, kg m-3
    double size[3] = {0, 0, 0};        // m
    int cells[3] = {0, 0, 0};
  } bed;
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
