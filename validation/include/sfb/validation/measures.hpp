#pragma once
// The quantities of a validation case measured on its run (docs/validation.md "Quantities"),
// each with a statistical uncertainty: the record after the skip is cut into kSegments equal
// segments and the standard error of the segments' values is taken (for a frequency, combined
// with half the spectrum's bin width).
#include <span>
#include <string>
#include <vector>

#include "sfb/validation/case_summary.hpp"
#include "sfb/validation/cases.hpp"

namespace sfb::validation {

inline constexpr int kSegments = 4;
inline constexpr double kBinWidth = 0.25;  // Hz, the spectra's bins (record-length rescaling)
inline constexpr double kLowestFrequency = 0.5, kHighestFrequency = 20;  // Hz, peak search
inline constexpr double kLidBand = 0.05;                                 // m, "near the lid"

struct ValueAndError {
  double value = 0, uncertainty = 0;
};

// std / sqrt(n) of the values (n - 1 in the variance); 0 for fewer than two.
double standard_error(std::span<const double> values);

// Peak frequency and width of a pressure record (kBinWidth bins, kLowestFrequency to
// kHighestFrequency), with the spread over kSegments segments.
ValueAndError dominant_frequency(std::span<const double> dp, double rate);
ValueAndError peak_width(std::span<const double> dp, double rate);
ValueAndError rms(std::span<const double> dp);
ValueAndError mean(std::span<const double> dp);

// u_mf from a ramp u(t) = top * min(t / ramp, 1): Ergun's form dp = a u + b u^2 fitted to the
// packed-bed branch (pressure drops between 0.1 and 0.9 of the plateau, before the first reach
// of 0.9) meets the plateau (the mean over t >= 0.8 ramp). Uncertainty: half the difference of
// the fits to the branch's lower and upper halves, with the plateau's standard error over the
// branch's slope at u_mf, in quadrature.
ValueAndError minimum_fluidization(std::span<const double> time, std::span<const double> dp,
                                   double top, double ramp);

// The fraction of counts between `low` and `high` of a histogram with `edges` (a bin cut by a
// bound counted in proportion to its logarithmic width).
double fraction_between(std::span<const double> edges, std::span<const double> counts, double low,
                        double high);

// Everything the case's quantities ask for, from the run (and sapdf --regime's output for a
// label; the measurement chain's files in `measurements` for the techniques' quantities). A run
// that did not complete gives a failed summary with its status.
CaseSummary measure_case(const Campaign& campaign, const Case& c, const std::string& run,
                         const std::string& spectrum, int threads,
                         const std::string& measurements = "");

}  // namespace sfb::validation
