#include "sfb/dpm/run_output.hpp"

#include "elutriation_rows.hpp"

#include <algorithm>
#include <cmath>

#include "sfb/core/config.hpp"
#include "sfb/core/error.hpp"
#include "sfb/dpm/gas/field_output.hpp"
#include "sfb/dpm/species_fields.hpp"
#include "sfb/schema/write.hpp"
#include "sfb/schema/xdmf.hpp"

namespace sfb::dpm {
namespace {

const std::vector<schema::FieldSpec> kFields = {{"gas_velocity", 3, "m s-1"},
                                                {"pressure", 1, "Pa"},
                                                {"gas_density", 1, "kg m-3"},
                                                {"porosity", 1, "1"},
                                                {"solids_flux", 3, "kg m-2 s-1"}};

// The gas fields at the cell centres and the solids mass flux sum m_i v_i / V_cell of the
// particles whose centre lies in the cell (the flux PIV measures, eps_s rho_s v_s).
FieldFrame gas_fields(const Simulation& sim) {
  const GasSolver& gas = sim.gas()->solver();
  const GasState& s = gas.state();
  const StaggeredGrid& g = gas.grid();
  FieldFrame f;
  f["gas_velocity"] = gas.cell_velocity();
  f["pressure"] = s.pressure;
  f["gas_density"] = s.density;
  f["porosity"] = s.porosity;
  std::vector<double>& flux = f["solids_flux"];
  flux.assign(3 * g.cells(), 0.0);
  const ParticleState& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    Int3 c;
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(static_cast<int>(std::floor(p.position[i][a] / g.h(a))), 0, g.n(a) - 1);
    const std::size_t k = g.cell(c);
    for (int a = 0; a < 3; ++a) flux[3 * k + a] += p.mass[i] * p.velocity[i][a] / g.cell_volume();
  }
  if (sim.scene().output.species_fields) {  // declared: (6.2), (6.4) per species
    const int n = static_cast<int>(sim.scene().species.size());
    SpeciesFields sf = species_fields(p, sim.gas()->mapping(), n);
    for (int k = 0; k < n; ++k) {
      f[species_fraction_name(k)] = std::move(sf.fraction[static_cast<std::size_t>(k)]);
      f[species_flux_name(k)] = std::move(sf.flux[static_cast<std::size_t>(k)]);
    }
  }
  return f;
}

std::vector<std::int64_t> reynolds_counts(const std::vector<double>& re) {
  const std::vector<double>& edges = reynolds_bin_edges();
  std::vector<std::int64_t> counts(edges.size() - 1, 0);
  for (double r : re) {
    const auto it = std::upper_bound(edges.begin() + 1, edges.end() - 1, r);
    ++counts[static_cast<std::size_t>(it - edges.begin() - 1)];
  }
  return counts;
}

// The --set values (one per line) and the named choices the run was built with, defaults
// included (the scene text in /parameters/input/scene shows only what it writes).
void write_choices(const schema::Group& params, const Scene& s) {
  if (!s.overrides.empty())
    schema::write_string(params, "overrides", config::overrides_text(s.overrides));
  const schema::Group c = params.create_group("choices");
  schema::write_string(c, "collisions", collisions_name(s.collisions));
  if (!s.gas_spec) return;
  const GasSpec& g = *s.gas_spec;
  for (auto [key, name] :
       {std::pair{"drag", &g.drag}, std::pair{"kernel", &g.kernel},
        std::pair{"pressure_solver", &g.pressure_solver}, std::pair{"convection", &g.convection}})
    schema::write_string(c, key, *name);
}

// How much of the run the drag closure saw outside its fitted range (FittedRange).
void write_closure_validity(const schema::Group& obs, const GasPhase& gas) {
  const schema::Group g = obs.create_group("closure_validity");
  const ClosureValidity& v = gas.closure_validity();
  const FittedRange& r = gas.closure().fitted;
  schema::write_string(g, "closure", gas.closure_name());
  schema::write_string(g, "fitted_source", r.source);
  schema::write_vector(g, "fitted_solids_fraction", std::vector<double>{r.eps_p_min, r.eps_p_max},
                       "1");
  schema::write_scalar(g, "fitted_reynolds_max", r.re_max, "1");
  schema::write_scalar<std::int64_t>(g, "particle_steps", v.particle_steps, "1");
  schema::write_scalar<std::int64_t>(g, "outside", v.outside, "1");
  schema::write_scalar<std::int64_t>(g, "outside_solids_fraction", v.outside_eps_p, "1");
  schema::write_scalar<std::int64_t>(g, "outside_reynolds", v.outside_re, "1");
  schema::write_scalar(g, "fraction_outside", v.fraction(), "1");
}

}  // namespace

std::int64_t steps_between(double rate, double dt) {
  if (!(rate > 0)) return 0;
  return std::max<std::int64_t>(1, std::llround(1.0 / (rate * dt)));
}

const std::vector<double>& reynolds_bin_edges() {
  static const std::vector<double> edges = [] {
    std::vector<double> e{0};
    for (int k = -10; k <= 25; ++k) e.push_back(std::pow(10.0, k / 5.0));
    return e;
  }();
  return edges;
}

RunOutput::RunOutput(const Simulation& sim, const std::string& command_line, bool force)
    : out_(sim.scene().output.file, force,
           {"dpm-run", command_line, {{"scene", sim.scene().text}}, sim.scene().seed}) {
  const Scene& s = sim.scene();
  write_choices(out_.group("parameters"), s);
  average_after_ = s.output.average_after;
  particles_after_ = s.output.particles_after;
  if (s.output.species_fields && s.species.size() == 2)  // the smaller mean diameter is "small"
    small_species_ = s.species[0].diameter <= s.species[1].diameter ? 0 : 1;
  particle_every_ = steps_between(s.output.particle_rate, s.flow_dt);
  const schema::Group obs = out_.group("observables");
  if (particle_every_ > 0) {
    particles_ = std::make_unique<schema::ParticleWriter>(
        out_.group("particles"), "all", sim.initial_particles(), std::array<double, 3>{0, 0, 0},
        std::array<double, 3>{s.size.x, s.size.y, s.size.z}, schema::ParticleElements::all());
    energy_ = std::make_unique<schema::TimeSeries>(
        schema::TimeSeries::create<double>(obs, "kinetic_energy", {}, "J"));
    contacts_ = std::make_unique<schema::TimeSeries>(
        schema::TimeSeries::create<std::int64_t>(obs, "contacts", {}, "1", energy_->clock()));
  }
  if (const DropletPhase* d = sim.droplets(); d && particle_every_ > 0)
    droplets_ = std::make_unique<DropletWriter>(obs, *d);
  if (const GasPhase* gas = sim.gas()) {
    pressure_ = std::make_unique<PressureProbeWriter>(obs, gas->probes());
    field_every_ = steps_between(s.output.field_rate, s.flow_dt);
    if (field_every_ > 0) {
      grid_ = schema_grid(gas->solver().grid());
      field_specs_ = kFields;
      if (s.output.species_fields)
        for (const schema::FieldSpec& f : species_field_specs(static_cast<int>(s.species.size())))
          field_specs_.push_back(f);
      fields_ = std::make_unique<schema::FieldWriter>(out_.group("fields"), grid_, field_specs_);
      const std::vector<double>& edges = reynolds_bin_edges();
      reynolds_ = std::make_unique<schema::TimeSeries>(schema::TimeSeries::create<std::int64_t>(
          obs, "particle_reynolds", {edges.size() - 1}, "1", nullptr, 4));
      schema::write_vector(reynolds_->group(), "bin_edges", edges, "1");
    }
  }
}

void RunOutput::write_particles(std::int64_t step, double time, const Simulation& sim) {
  // Slots are re-sorted by cell; the file keeps particles in id order, one column per particle
  // the run began with. A particle that left through an open face keeps its column with id -1
  // (H5MD's mark of an absent particle), radius 0, zero velocity and its exit position.
  const ParticleState& p = sim.particles();
  const std::size_t n = particles_->count();
  constexpr std::size_t kAbsent = static_cast<std::size_t>(-1);
  std::vector<std::size_t> slot(n, kAbsent);
  for (std::size_t i = 0; i < p.size(); ++i) slot[static_cast<std::size_t>(p.id[i])] = i;
  std::vector<Vec3> exit(n);
  for (const Elutriated& e : sim.elutriated()) exit[static_cast<std::size_t>(e.id)] = e.position;
  auto gather3 = [&](const std::vector<Vec3>& v, bool keep_exit) {
    std::vector<double> out(3 * n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3 x = slot[k] != kAbsent ? v[slot[k]] : keep_exit ? exit[k] : Vec3{0, 0, 0};
      out[3 * k] = x.x, out[3 * k + 1] = x.y, out[3 * k + 2] = x.z;
    }
    return out;
  };
  const std::vector<double> x = gather3(p.position, true), v = gather3(p.velocity, false),
                            w = gather3(p.omega, false);
  std::vector<double> r(n, 0.0);
  std::vector<std::int32_t> sp(n, -1);
  std::vector<std::int64_t> id(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    if (slot[k] == kAbsent) continue;
    r[k] = p.radius[slot[k]];
    sp[k] = p.species[slot[k]];
    id[k] = static_cast<std::int64_t>(k);
  }
  particles_->write(step, time, {x, v, w, r, sp, id});
}

namespace {

// The particles that left through open faces: one row per particle, and totals per species.
void write_elutriation(const schema::Group& obs, const Simulation& sim) {
  const std::vector<Elutriated>& e = sim.elutriated();
  const schema::Group g = obs.create_group("elutriation");
  write_elutriation_rows(g, e);
  const std::size_t species = sim.scene().species.size();
  std::vector<std::int64_t> count(species, 0);
  std::vector<double> mass(species, 0.0);
  for (const Elutriated& a : e) {
    if (a.species < 0 || static_cast<std::size_t>(a.species) >= species) continue;
    ++count[static_cast<std::size_t>(a.species)];
    mass[static_cast<std::size_t>(a.species)] += a.mass;
  }
  schema::write_vector(g, "count_by_species", count, "1");
  schema::write_vector(g, "mass_by_species", mass, "kg");
  g.set_attr("meaning", std::string("particles that left through an open face (walls = none), "
                                    "removed at the end of the flow step in which they crossed"));
}

}  // namespace

void RunOutput::write_fields(std::int64_t step, double time, const FieldFrame& frame,
                             const std::vector<std::int64_t>& counts) {
  std::map<std::string, const double*> values;
  for (const auto& [name, v] : frame) values[name] = v.data();
  fields_->write(step, time, values);
  reynolds_->append(step, time, counts.data());
  if (time < average_after_ - 1e-12) return;
  for (const auto& [name, v] : frame) {
    std::vector<double>& s = sum_[name];
    std::vector<double>& q = sum_squares_[name];
    s.resize(v.size(), 0.0);
    q.resize(v.size(), 0.0);
    for (std::size_t k = 0; k < v.size(); ++k) s[k] += v[k], q[k] += v[k] * v[k];
  }
  reynolds_sum_.resize(counts.size(), 0);
  for (std::size_t k = 0; k < counts.size(); ++k) reynolds_sum_[k] += counts[k];
  ++averaged_frames_;
  last_averaged_step_ = step;
  last_averaged_time_ = time;
}

void RunOutput::record(Simulation& sim) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::int64_t step = sim.steps();
  if (particle_every_ > 0 && step % particle_every_ == 0 &&
      sim.time() >= particles_after_ - 1e-12) {
    write_particles(step, sim.time(), sim);
    const double e = sim.kinetic_energy();
    const std::int64_t c = sim.contacts();
    energy_->clock()->tick(step, sim.time());
    energy_->write_current(&e);
    contacts_->write_current(&c);
    if (droplets_) droplets_->write(step, sim.time(), *sim.droplets());
  }
  if (pressure_) pressure_->write_pending(sim.gas()->probes());
  if (field_every_ > 0 && step % field_every_ == 0)
    write_fields(step, sim.time(), gas_fields(sim), reynolds_counts(sim.gas()->reynolds()));
  out_.flush();
  auto& st = sim.stages().output;
  st.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++st.calls;
}

void RunOutput::copy_frames(Simulation& sim, const std::string& previous, std::int64_t last_step) {
  const schema::File f = schema::File::open_read(previous);
  const schema::Group root = f.root();
  if (particle_every_ > 0) {
    const schema::SeriesView pos = schema::open_series(root.group("particles/all/position"));
    const auto n = static_cast<std::size_t>(pos.frame[0]);
    auto frame = [&](const char* name, std::size_t i) {
      return schema::open_series(root.group(std::string("particles/all/") + name))
          .read_frame<double>(i);
    };
    const schema::SeriesView energy = schema::open_series(root.group("observables/kinetic_energy"));
    const schema::SeriesView contacts = schema::open_series(root.group("observables/contacts"));
    for (std::size_t i = 0; i < pos.frames() && pos.step[i] <= last_step; ++i) {
      const std::vector<double> x = pos.read_frame<double>(i), v = frame("velocity", i),
                                w = frame("angular_velocity", i), r = frame("radius", i);
      const std::vector<std::int32_t> sp =
          schema::open_series(root.group("particles/all/species")).read_frame<std::int32_t>(i);
      const std::vector<std::int64_t> id =
          schema::open_series(root.group("particles/all/id")).read_frame<std::int64_t>(i);
      if (x.size() != 3 * n) throw InputError(previous, "/particles/all", "frame size mismatch");
      particles_->write(pos.step[i], pos.time[i], {x, v, w, r, sp, id});
      const double e = energy.read_frame<double>(i).at(0);
      const std::int64_t c = contacts.read_frame<std::int64_t>(i).at(0);
      energy_->clock()->tick(energy.step[i], energy.time[i]);
      energy_->write_current(&e);
      contacts_->write_current(&c);
    }
    if (droplets_) droplets_->copy_frames(root.group("observables/droplets"), last_step);
  }
  if (pressure_) {  // the samples so far, so the signal continues without a gap
    PressureProbes& probes = sim.gas()->probes();
    std::vector<std::int64_t> steps;
    std::vector<double> times;
    std::vector<std::vector<double>> values(probes.probes().size());
    for (std::size_t k = 0; k < probes.probes().size(); ++k) {
      const schema::SeriesView s =
          schema::open_series(root.group("observables/" + probes.probes()[k].name));
      for (std::size_t i = 0; i < s.frames() && s.step[i] <= last_step; ++i) {
        if (k == 0) steps.push_back(s.step[i]), times.push_back(s.time[i]);
        values[k].push_back(s.read_frame<double>(i).at(0));
      }
    }
    probes.restore(std::move(steps), std::move(times), std::move(values));
  }
  if (field_every_ > 0) {
    std::map<std::string, schema::SeriesView> series;
    for (const schema::FieldSpec& spec : field_specs_)
      series.emplace(spec.name, schema::open_series(root.group("fields/" + spec.name)));
    const schema::SeriesView re = schema::open_series(root.group("observables/particle_reynolds"));
    const schema::SeriesView& first = series.begin()->second;
    for (std::size_t i = 0; i < first.frames() && first.step[i] <= last_step; ++i) {
      FieldFrame frame;
      for (const auto& [name, s] : series) frame[name] = s.read_frame<double>(i);
      write_fields(first.step[i], first.time[i], frame, re.read_frame<std::int64_t>(i));
    }
  }
  out_.flush();
}

void RunOutput::write_averages() {
  if (averaged_frames_ == 0 || !fields_) return;
  std::vector<schema::FieldSpec> specs;
  FieldFrame stats;
  const double n = static_cast<double>(averaged_frames_);
  for (const schema::FieldSpec& spec : field_specs_) {
    specs.push_back({spec.name + "_mean", spec.components, spec.unit});
    specs.push_back({spec.name + "_rms", spec.components, spec.unit});
    const std::vector<double>& s = sum_[spec.name];
    const std::vector<double>& q = sum_squares_[spec.name];
    std::vector<double>& mean = stats[spec.name + "_mean"];
    std::vector<double>& rms = stats[spec.name + "_rms"];
    mean.resize(s.size());
    rms.resize(s.size());
    for (std::size_t k = 0; k < s.size(); ++k) {
      mean[k] = s[k] / n;
      rms[k] = std::sqrt(std::max(0.0, q[k] / n - mean[k] * mean[k]));  // about the mean
    }
  }
  if (small_species_ >= 0) {  // two species: (6.3) and (6.5) from the means
    const std::string s = std::to_string(small_species_), l = std::to_string(1 - small_species_);
    specs.push_back({"small_concentration", 1, "1"});
    specs.push_back({"relative_flux_difference", 3, "1"});
    stats["small_concentration"] = small_concentration(stats["solids_fraction_s" + s + "_mean"],
                                                       stats["solids_fraction_s" + l + "_mean"]);
    stats["relative_flux_difference"] = relative_flux_difference(
        stats["solids_flux_s" + s + "_mean"], stats["solids_flux_s" + l + "_mean"]);
  }
  schema::FieldWriter averages(out_.group("fields"), grid_, specs);
  std::map<std::string, const double*> values;
  for (const auto& [name, v] : stats) values[name] = v.data();
  averages.write(last_averaged_step_, last_averaged_time_, values);

  const schema::Group re = out_.group("observables").create_group("particle_reynolds_distribution");
  schema::write_vector(re, "bin_edges", reynolds_bin_edges(), "1");
  double total = 0;
  for (std::int64_t c : reynolds_sum_) total += static_cast<double>(c);
  std::vector<double> fraction(reynolds_sum_.size());
  for (std::size_t k = 0; k < fraction.size(); ++k)
    fraction[k] = total > 0 ? static_cast<double>(reynolds_sum_[k]) / total : 0.0;
  schema::write_vector(re, "fraction", fraction, "1");
  schema::write_scalar<std::int64_t>(re, "frames", averaged_frames_, "1");
}

void RunOutput::commit(const Simulation& sim, const std::string& status) {
  write_averages();
  const schema::Group st = out_.group("observables/stage_times");
  const StageTimes& t = sim.stages();
  for (auto [name, stage] : {std::pair{"particles", t.particles}, std::pair{"gas", t.gas},
                             std::pair{"mapping", t.mapping}, std::pair{"droplets", t.droplets},
                             std::pair{"output", t.output}}) {
    schema::write_scalar(st, std::string(name) + "_seconds", stage.seconds, "s");
    schema::write_scalar<std::int64_t>(st, std::string(name) + "_calls",
                                       static_cast<std::int64_t>(stage.calls), "1");
  }
  if (const GasPhase* gas = sim.gas()) write_closure_validity(out_.group("observables"), *gas);
  if (sim.box_open()) write_elutriation(out_.group("observables"), sim);
  const schema::Group params = out_.group("parameters");
  schema::write_string(params, "status", status);
  particles_.reset();
  energy_.reset();
  contacts_.reset();
  pressure_.reset();
  fields_.reset();
  reynolds_.reset();
  droplets_.reset();
  out_.commit();
  // ParaView's sidecar describes particle and field frames: a run that writes neither (a sweep
  // point's pressure drop alone) has none.
  if (particle_every_ > 0 || field_every_ > 0) schema::write_xdmf_sidecar(out_.path(), true);
}

}  // namespace sfb::dpm
