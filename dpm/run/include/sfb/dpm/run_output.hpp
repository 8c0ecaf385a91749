#pragma once
// dpm-run's result file (docs/schema.md): particle snapshots at their rate, energies and
// contact counts; with gas, the pressure-drop signal at its own rate, the fields (porosity, gas
// velocity, pressure, gas density, solids mass flux) and the particle-Reynolds-number
// histogram at the field rate, their time averages and RMS after the start-up period; the stage
// timings and the full scene in /parameters; an .xdmf2 sidecar after.
#include <map>
#include <memory>
#include <string>

#include "sfb/dpm/droplets/droplet_writer.hpp"
#include "sfb/dpm/simulation.hpp"
#include "sfb/schema/fields.hpp"
#include "sfb/schema/output.hpp"
#include "sfb/schema/particles.hpp"

namespace sfb::dpm {

// The fields of one frame, by name (cells x components, x fastest).
using FieldFrame = std::map<std::string, std::vector<double>>;

class RunOutput {
 public:
  RunOutput(const Simulation& sim, const std::string& command_line, bool force);
  // Writes what is due at the simulation's current step (call after every flow step and once
  // before the first).
  void record(Simulation& sim);
  // Copies the frames of an earlier, interrupted run up to `last_step` (restarts).
  void copy_frames(Simulation& sim, const std::string& previous, std::int64_t last_step);
  // Finishes: averages, stage timings, status; renames the file into place; writes the sidecar.
  void commit(const Simulation& sim, const std::string& status);
  const std::string& path() const { return out_.path(); }
  const std::string& partial_path() const { return out_.partial_path(); }
  void flush() const { out_.flush(); }

 private:
  void write_particles(std::int64_t step, double time, const Simulation& sim);
  void write_fields(std::int64_t step, double time, const FieldFrame& frame,
                    const std::vector<std::int64_t>& reynolds_counts);
  void write_averages();

  schema::OutputFile out_;
  double average_after_ = 0, particles_after_ = 0;
  std::unique_ptr<schema::ParticleWriter> particles_;
  std::unique_ptr<schema::TimeSeries> energy_, contacts_;
  std::unique_ptr<PressureProbeWriter> pressure_;
  std::unique_ptr<schema::FieldWriter> fields_;
  std::unique_ptr<schema::TimeSeries> reynolds_;
  std::unique_ptr<DropletWriter> droplets_;
  schema::Grid grid_;
  std::vector<schema::FieldSpec> field_specs_;  // the fields of each frame
  int small_species_ = -1;  // of two species with species fields: the smaller beads' index
  std::int64_t particle_every_ = 0, field_every_ = 0;  // flow steps between frames; 0 = none
  // Sums over the field frames after the start-up period, for the means and RMS.
  std::int64_t averaged_frames_ = 0, last_averaged_step_ = 0;
  double last_averaged_time_ = 0;
  FieldFrame sum_, sum_squares_;
  std::vector<std::int64_t> reynolds_sum_;
};

// Steps between outputs at `rate` Hz with flow steps of dt; 0 when the rate is 0.
std::int64_t steps_between(double rate, double dt);

// The bin edges of the particle-Reynolds-number histogram: 0, then 1e-2 ... 1e5 in fifths of
// a decade (a particle with Re_p < 1e-2 counts in the first bin).
const std::vector<double>& reynolds_bin_edges();

}  // namespace sfb::dpm
