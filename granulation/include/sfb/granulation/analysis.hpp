#pragma once
// The growth analytics of thesis 7.4 (docs/granulate.md), from a dpm-run result file with
// droplets: /particles/all/{position,radius} frames (particle i of one frame is particle i of
// the next) and /observables/droplets. Written to /measurements/granulation.
//
// Definitions (the thesis's where it gives one):
// - growth of a particle over an analysis period P (0.004 s = 1/250 Hz, 7.4.2): the volume
//   change dV = 4/3 pi (r_end^3 - r_start^3); its growth rate dV / P (Figs. 7.10-7.11). A
//   period "grows" when dV > 0.
// - the period's position: the midpoint of the start and end positions ("the interpolated
//   position", 7.4.2), its diameter: that at the start of the period.
// - constant vs peak growth (7.4.3): on the fraction-of-growth histogram over logarithmic
//   growth-rate bins, the peak is the bin of most growth; the plateau level is the median of
//   the non-empty bins below it; peak growth starts at the lowest bin from which every bin up
//   to the peak holds more than 1.5 x the plateau level. Growth at lower rates is constant
//   growth. `peak_rate` overrides the split.
// - categories (7.4.5): small d < mu - sigma/2 <= medium < mu + sigma/2 <= large, with mu, sigma
//   of the first frame and each particle's first-frame diameter.
// - spatial maps (7.4.2) on cells of cell_x x (whole depth) x cell_z from the box's lower
//   corner: growth per cell, the cumulative fraction of growth (cells sorted by growth, most
//   first; a cell shows the fraction of all growth in it and in the cells before it), the
//   time-mean solids fraction (volume of the particles whose centre is in the cell / cell
//   volume, Fig. 7.6), and that solids fraction in the spout channel vs height (Fig. 7.8).
// - droplets remaining vs height (Fig. 7.7): net upward crossings of each height edge /
//   droplets injected, from /observables/droplets (exact).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sfb/schema/h5.hpp"

namespace sfb::granulation {

struct AnalysisOptions {
  double period = 0.004;                             // s, a multiple of the frame interval
  std::vector<double> compare_periods{0.008, 0.02};  // s, extra periods for Figs. 7.10-7.11
  bool skip_unfit_compare_periods = false;       // drop those that do not fit instead of refusing
  std::vector<std::int64_t> track;               // particle indices for histories (Fig. 7.9)
  std::size_t track_default = 5;                 // if none given: the particles that grew most
  double cell_x = 5e-3, cell_z = 5e-3;           // m, analysis cells (7.4.2)
  std::optional<std::array<double, 2>> spout_x;  // m; default: the droplets' injection range
  double peak_rate = 0;                          // m3 s-1; 0 = the split from the data
  int psd_bins = 30;
  int bins_per_decade = 10;
  int diameter_bins = 20;
};

struct LogBins {  // [B+1] edges, logarithmic
  std::vector<double> edges;
  static LogBins make(double lo, double hi, int per_decade);
  std::size_t bin(double v) const;  // clamped into the first/last bin
  std::size_t size() const { return edges.size() - 1; }
};

struct PeriodStats {  // one analysis period length (Figs. 7.10-7.11)
  double period = 0;
  std::int64_t periods = 0, samples = 0, growing = 0;  // samples = periods x particles
  std::vector<double> frequency;                       // [B] growing samples per bin / samples
  std::vector<double> growth_fraction;                 // [B] growth in the bin / all growth
  double total_growth = 0;                             // m3
};

struct GrowthAnalysis {
  std::string source;
  std::size_t particles = 0, frames = 0;
  double frame_interval = 0, start_time = 0, end_time = 0;  // s
  std::array<double, 3> box_offset{}, box_edges{};          // m

  // PSD (Table 7.5, Fig. 7.3): number fractions per diameter bin, mean and sample sd.
  std::vector<double> psd_edges, psd_before, psd_after;
  double mean_before = 0, sd_before = 0, mean_after = 0, sd_after = 0;  // m

  std::vector<double> diameter_initial, diameter_final, mean_growth_rate;  // [N]; m3 s-1 (Fig. 7.4)

  // Histories (Fig. 7.9): [T][K] row-major.
  std::vector<std::int64_t> track_index, track_id;
  std::vector<double> history_time, history_radius, history_z;

  LogBins rate_bins;                 // m3 s-1
  std::vector<PeriodStats> periods;  // [0] is the main period
  double split_rate = 0, constant_fraction = 0, peak_fraction = 0;
  bool split_given = false;

  // Figs. 7.12-7.14: over (particle, main period) samples binned by diameter.
  std::vector<double> diameter_edges;
  std::vector<std::int64_t> diameter_samples;
  std::vector<double> per_area, per_diameter, per_volume;  // m s-1, m2 s-1, s-1

  // 7.4.5 categories: small, medium, large.
  std::array<double, 2> category_limits{};  // m
  std::array<std::int64_t, 3> category_particles{};
  std::array<double, 3> category_growth{};  // fraction of all growth
  LogBins area_rate_bins;                   // m s-1
  std::vector<double> category_fraction;    // [3][Ba] growth per bin / the category's growth

  // Spatial (Figs. 7.5, 7.6, 7.8): [nz][nx].
  std::size_t nx = 0, nz = 0;
  std::vector<double> x_edges, z_edges;
  std::vector<double> cell_growth, cumulative_fraction, solids_fraction;
  std::array<double, 2> spout_x{};
  std::vector<double> spout_solids_fraction;  // [nz]

  // Droplets (Fig. 7.7 and the exact deposition map, from /observables/droplets, last frame).
  std::int64_t injected = 0, absorbed = 0, pending = 0, removed = 0, in_flight = 0;
  double droplet_mass = 0;  // kg
  std::vector<double> height_edges, fraction_remaining, height_count_mean;
  std::size_t gnx = 0, gnz = 0;
  std::vector<double> gx_edges, gz_edges, deposited_mass, deposited_cumulative;  // [gnz][gnx]
};

// Reads `file` (InputError naming file and HDF5 path for anything missing or malformed,
// including a run without /observables/droplets) and computes everything above.
GrowthAnalysis analyse_growth(const std::string& file, const AnalysisOptions& options);

// Writes /measurements/granulation under `measurements` (docs/schema.md).
void write_growth(const schema::Group& measurements, const GrowthAnalysis& a,
                  const AnalysisOptions& options);

// ---- building blocks (tested on their own) ----

// Number fractions per bin of `edges` (values outside go to the end bins).
std::vector<double> histogram_fractions(const std::vector<double>& v,
                                        const std::vector<double>& edges);
void mean_and_sd(const std::vector<double>& v, double& mean, double& sd);  // sample sd (N - 1)
// Each cell's cumulative fraction of the total, cells taken in order of decreasing value.
std::vector<double> cumulative_fraction_map(const std::vector<double>& values);
// The constant/peak split rate from a fraction-of-growth histogram (see the header comment);
// returns the lower edge of the first peak bin.
double peak_split_rate(const LogBins& bins, const std::vector<double>& growth_fraction);

}  // namespace sfb::granulation
