#pragma once
// Pressure probes (DESIGN.md §3 "Gas"; thesis 4.4, 5.6): p at a point minus the outlet
// pressure on the top plane, sampled every 1/rate seconds into a series that the run loop
// writes to /observables/<probe name> (the thesis's pressure drop: a probe 0.01 m above the
// distributor, named "pressure_drop", at 1000 Hz).
#include <cstdint>
#include <string>
#include <vector>

#include "sfb/dpm/gas/solver.hpp"
#include "sfb/schema/h5.hpp"
#include "sfb/schema/timeseries.hpp"

namespace sfb::dpm {

struct PressureProbe {
  std::string name = "pressure_drop";
  Point3 position{};  // m
};

class PressureProbes {
 public:
  // InputError unless the names are distinct and non-empty, every position lies in the
  // domain, and 1 / sample_rate is a whole number (>= 1) of time steps (uniform samples).
  PressureProbes(std::vector<PressureProbe> probes, double sample_rate, const GasSolver& gas);

  // Records every probe when the solver's step count is a multiple of the sampling stride;
  // returns whether it did. Call after each step (and once before the first for t = 0).
  bool sample(const GasSolver& gas);

  // Replaces the samples taken so far (a restart continues the record of the run it resumes).
  void restore(std::vector<std::int64_t> steps, std::vector<double> times,
               std::vector<std::vector<double>> values);

  const std::vector<PressureProbe>& probes() const { return probes_; }
  double sample_rate() const { return rate_; }
  std::int64_t stride() const { return stride_; }  // time steps per sample
  const std::vector<std::int64_t>& steps() const { return steps_; }
  const std::vector<double>& times() const { return times_; }
  const std::vector<double>& values(std::size_t probe) const { return values_[probe]; }

 private:
  std::vector<PressureProbe> probes_;
  double rate_;
  std::int64_t stride_;
  std::vector<std::int64_t> steps_;
  std::vector<double> times_;
  std::vector<std::vector<double>> values_;
};

// /observables/<name>/{step,time,value} (value in Pa, scalar frames) for every probe, on one
// clock; write_pending appends the samples taken since the last call and flushes nothing
// itself (the run loop flushes the file per frame).
class PressureProbeWriter {
 public:
  PressureProbeWriter(const schema::Group& observables, const PressureProbes& probes);
  void write_pending(const PressureProbes& probes);
  std::size_t written() const { return written_; }

 private:
  std::vector<schema::TimeSeries> series_;
  std::size_t written_ = 0;
};

}  // namespace sfb::dpm
