#include "sfb/dpm/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sfb/core/config.hpp"
#include "sfb/core/error.hpp"
#include "sfb/core/input_files.hpp"
#include "sfb/dpm/drag.hpp"
#include "sfb/dpm/gas/solver.hpp"
#include "sfb/dpm/mapping.hpp"

namespace sfb::dpm {
namespace {

using config::Range;
using config::Reader;
using D = config::Dimension;

constexpr double kMaxParticles = 2147483647;  // particle indices are 32-bit

Vec3 vec3(const Reader& r, std::string_view key, D dim) {
  const std::vector<double> v = r.quantities(key, dim, 3);
  return {v[0], v[1], v[2]};
}

void read_species(const Reader& top, Scene& s) {
  const std::vector<Reader> list = top.tables("species");
  if (list.empty()) top.fail("species", "expected at least one [[species]] table");
  for (const Reader& r : list) {
    SpeciesSpec sp;
    sp.name = r.string("name");
    sp.material = r.string("material", "glass");
    sp.diameter = r.quantity("diameter", D::kLength, Range::positive());
    sp.density = r.quantity("density", D::kDensity, Range::positive());
    sp.diameter_sigma = r.quantity("diameter_sigma", D::kLength, 0.0, Range::non_negative());
    if (r.has("count") == r.has("mass"))
      r.fail("count", "expected exactly one of `count` or `mass` (the bed mass)");
    const char* amount = r.has("count") ? "count" : "mass";
    double count = 0;
    if (r.has("count")) {
      count = static_cast<double>(r.integer("count", Range::positive()));
    } else {
      const double mass = r.quantity("mass", D::kMass, Range::positive());
      count = std::round(mass / (sp.density * M_PI / 6 * std::pow(sp.diameter, 3)));
    }
    if (sp.diameter_sigma >= sp.diameter / 3)
      r.fail("diameter_sigma", "expected sigma < diameter / 3 (no negative sizes)");
    // Refused before any sphere is drawn (an absurd count would only exhaust the memory): even
    // at their smallest size the spheres must fit the domain at the densest packing, pi/sqrt(18).
    const double d_min = sp.diameter - 3 * sp.diameter_sigma;
    const double room = kDensestPacking * s.size.x * s.size.y * s.size.z;
    const double fit = std::min(kMaxParticles, std::floor(room / (M_PI / 6 * std::pow(d_min, 3))));
    if (count > fit) {
      char message[160];
      std::snprintf(message, sizeof message,
                    "expected at most %.6g particles (no more fit the domain, even at the "
                    "densest packing), got %.6g",
                    fit, count);
      r.fail(amount, message);
    }
    sp.count = static_cast<std::int64_t>(count);
    s.species.push_back(sp);
  }
}

void read_placement(const Reader& top, Scene& s) {
  PlacementSpec& p = s.placement;
  p.lower = {0, 0, 0};
  p.upper = s.size;
  if (!top.has("placement")) return;
  const Reader r = top.table("placement");
  const std::string method = r.choice("method", {"lattice", "random", "file"}, "lattice");
  p.method = method == "lattice"  ? PlacementSpec::Method::kLattice
             : method == "random" ? PlacementSpec::Method::kRandom
                                  : PlacementSpec::Method::kFile;
  if (r.has("lower")) p.lower = vec3(r, "lower", D::kLength);
  if (r.has("upper")) p.upper = vec3(r, "upper", D::kLength);
  p.spacing = r.quantity("spacing", D::kLength, 0.0, Range::non_negative());
  p.region_at = r.place_of("upper");
  p.spacing_at = r.place_of("spacing");
  if (p.method == PlacementSpec::Method::kFile) {
    p.file = r.string("file");
    const std::filesystem::path base = std::filesystem::path(s.file).parent_path();
    if (!p.file.empty() && p.file.front() != '/') p.file = (base / p.file).string();
  }
  for (int a = 0; a < 3; ++a) {
    if (!(p.lower[a] >= 0 && p.upper[a] <= s.size[a] + 1e-12 && p.lower[a] < p.upper[a]))
      r.fail("upper", "expected 0 <= lower < upper <= the domain size on every axis");
  }
}

void read_gas(const Reader& top, Scene& s) {
  const Reader r = top.table("gas");
  GasSpec g;
  g.temperature = r.quantity("temperature", D::kTemperature, g.temperature, Range::positive());
  g.pressure = r.quantity("pressure", D::kPressure, g.pressure, Range::positive());
  g.viscosity = r.quantity("viscosity", D::kViscosity, g.viscosity, Range::positive());
  g.molar_mass = r.number("molar_mass", g.molar_mass, Range::positive());  // kg/mol
  g.correctors = static_cast<int>(r.integer("correctors", g.correctors, Range::closed(1, 10)));
  g.pressure_tolerance =
      r.number("pressure_tolerance", g.pressure_tolerance, Range::closed(1e-14, 1e-3));
  g.pressure_solver = r.choice("pressure_solver", pressure_solvers().names(), g.pressure_solver);
  g.convection = r.choice("convection", convection_schemes().names(), g.convection);
  g.preconditioner_reuse = static_cast<int>(
      r.integer("preconditioner_reuse", g.preconditioner_reuse, Range::closed(1, 1000)));
  g.probe = {s.size.x / 2, s.size.y / 2, 0.01};
  if (r.has("probe")) g.probe = vec3(r, "probe", D::kLength);
  for (int a = 0; a < 3; ++a)
    if (!(g.probe[a] >= 0 && g.probe[a] <= s.size[a]))
      r.fail("probe", "expected a point inside the domain (m)");
  if (const config::Value* v = r.value("free_slip")) {
    if (v->kind() != config::Kind::kArray) r.fail("free_slip", "expected an array of wall names");
    for (const config::Value& w : v->as_array()) {
      const auto* k = w.kind() == config::Kind::kString
                          ? std::find(std::begin(kWallKeys), std::end(kWallKeys), w.as_string())
                          : std::end(kWallKeys);
      if (k == std::end(kWallKeys))
        r.fail("free_slip", "expected wall names among x_min, x_max, y_min, y_max, z_min, z_max");
      g.free_slip[static_cast<std::size_t>(k - std::begin(kWallKeys))] = true;
    }
  }
  for (const Reader& in : r.tables("inflow")) {
    InflowSpec f;
    f.name = in.string("name", "inflow " + std::to_string(g.inflow.size() + 1));
    for (const InflowSpec& e : g.inflow)
      if (e.name == f.name) in.fail("name", "expected a name no other inflow section has");
    const std::vector<double> x = in.quantities("x", D::kLength, 2);
    f.x_min = x[0];
    f.x_max = x[1];
    if (!(0 <= f.x_min && f.x_min < f.x_max && f.x_max <= s.size.x + 1e-12))
      in.fail("x", "expected 0 <= x_min < x_max <= the domain width");
    f.y_max = s.size.y;
    if (in.has("y")) {
      const std::vector<double> y = in.quantities("y", D::kLength, 2);
      f.y_min = y[0];
      f.y_max = y[1];
      if (!(0 <= f.y_min && f.y_min < f.y_max && f.y_max <= s.size.y + 1e-12))
        in.fail("y", "expected 0 <= y_min < y_max <= the domain depth");
    }
    f.velocity = in.quantity("velocity", D::kVelocity, Range::non_negative());
    f.ramp = in.quantity("ramp", D::kTime, 0.0, Range::non_negative());
    for (std::size_t k = 0; k < g.inflow.size(); ++k) {  // each bottom face has one section
      const InflowSpec& e = g.inflow[k];
      constexpr double kSliver = 1e-9;  // m: round-off of the units, not overlap
      if (std::min(f.x_max, e.x_max) - std::max(f.x_min, e.x_min) > kSliver &&
          std::min(f.y_max, e.y_max) - std::max(f.y_min, e.y_min) > kSliver) {
        char what[160];
        std::snprintf(what, sizeof what,
                      "expected sections that do not overlap; it overlaps inflow section '%s' "
                      "(x from %g to %g m)",
                      e.name.c_str(), e.x_min, e.x_max);
        in.fail("x", what);
      }
    }
    g.inflow.push_back(f);
  }
  if (g.inflow.empty()) r.fail("inflow", "expected at least one [[gas.inflow]] section");
  // The gas step is implicit, but a Courant number above 1 at the inflow smears the jet over
  // cells within one step: refuse it (u_in dt / h <= 1 on the vertical axis).
  double fastest = 0;
  for (const InflowSpec& f : g.inflow) fastest = std::max(fastest, f.velocity);
  const double h_z = s.size.z / s.cells[2], courant = fastest * s.flow_dt / h_z;
  if (courant > 1) {
    char what[240];
    std::snprintf(what, sizeof what,
                  "expected a Courant number u dt / h_z <= 1 at the inflow; %.6g m/s with dt = "
                  "%.6g s and h_z = %.6g m gives %.6g: shorten [run] flow_time_step to %.6g s or "
                  "less",
                  fastest, s.flow_dt, h_z, courant, h_z / fastest);
    r.fail("inflow", what);
  }
  if (top.has("coupling")) {
    const Reader c = top.table("coupling");
    g.drag = c.choice("drag", drag_laws().names(), g.drag);
    g.kernel = c.choice("kernel", kernel_shapes().names(), g.kernel);
    g.cube_ratio = c.number("cube_ratio", g.cube_ratio, Range::closed(1, 20));
  }
  s.gas_spec = g;
}

void read_output(const Reader& top, Scene& s) {
  OutputSpec& o = s.output;
  const std::filesystem::path scene(s.file);
  o.file = (scene.parent_path() / scene.stem()).string() + ".h5";
  if (!top.has("output")) return;
  const Reader r = top.table("output");
  o.file = r.string("file", o.file);
  o.particle_rate = r.quantity("particles", D::kFrequency, o.particle_rate, Range::non_negative());
  o.pressure_rate = r.quantity("pressure", D::kFrequency, o.pressure_rate, Range::non_negative());
  o.field_rate = r.quantity("fields", D::kFrequency, o.field_rate, Range::non_negative());
  o.average_after = r.quantity("average_after", D::kTime, 0.0, Range::non_negative());
  o.particles_after = r.quantity("particles_after", D::kTime, 0.0, Range::non_negative());
  o.checkpoint_every = r.quantity("checkpoint_every", D::kTime, 0.0, Range::non_negative());
  o.species_fields = r.boolean("species_fields", false);
}

}  // namespace

const char* collisions_name(Collisions c) {
  return c == Collisions::kSoft ? "soft" : c == Collisions::kHard ? "hard" : "none";
}

Scene parse_scene(const std::string& text, const std::string& file,
                  const std::vector<std::string>& overrides) {
  config::Document doc = config::parse(text, file);
  for (const std::string& o : overrides) {
    try {
      config::apply_override(doc, o);
    } catch (const InputError& e) {
      throw InputError(file, e.place(), e.detail());
    }
  }
  Scene s;
  s.overrides = overrides;
  s.places = ScenePlaces(doc);
  const Reader top(std::move(doc));
  s.file = file;
  s.text = text;
  const std::string format = top.string("format");
  if (format != kSceneFormat)
    top.fail("format", "expected \"" + std::string(kSceneFormat) + "\", found \"" + format + "\"");
  s.title = top.string("title", "");
  s.seed = static_cast<std::uint64_t>(top.integer("seed", 1, Range::non_negative()));
  // Geometry the thesis leaves out (its figures are missing) is stated by the scene in words.
  if (const config::Value* a = top.value("assumptions")) {
    if (a->kind() != config::Kind::kArray) top.fail("assumptions", "expected an array of strings");
    for (const config::Value& v : a->as_array())
      if (v.kind() != config::Kind::kString)
        top.fail("assumptions", "expected an array of strings");
  }

  const Reader run = top.table("run");
  s.duration = run.quantity("duration", D::kTime, Range::positive());
  s.flow_dt = run.quantity("flow_time_step", D::kTime, s.flow_dt, Range::open_closed(0, 1e-2));

  const Reader fx = top.table("effects");
  s.gas = fx.boolean("gas");
  s.gravity = fx.boolean("gravity", true);
  s.droplets = fx.boolean("droplets", false);
  const std::string c = fx.choice("collisions", {"soft", "hard", "none"});
  s.collisions = c == "soft"   ? Collisions::kSoft
                 : c == "hard" ? Collisions::kHard
                               : Collisions::kNone;

  const Reader dom = top.table("domain");
  s.size = vec3(dom, "size", D::kLength);
  for (int a = 0; a < 3; ++a)
    if (!(s.size[a] > 0)) dom.fail("size", "expected three positive lengths");
  if (dom.has("cells")) {
    const std::vector<double> n = dom.numbers("cells", 3);
    for (int a = 0; a < 3; ++a) {
      if (!(n[static_cast<std::size_t>(a)] >= 1 &&
            n[static_cast<std::size_t>(a)] == std::floor(n[static_cast<std::size_t>(a)])))
        dom.fail("cells", "expected three whole numbers >= 1");
      s.cells[static_cast<std::size_t>(a)] = static_cast<int>(n[static_cast<std::size_t>(a)]);
    }
  } else if (s.gas) {
    dom.fail("cells", "the gas needs a grid: expected cells = [nx, ny, nz]");
  }

  for (std::string& w : s.walls) w = "none";  // no [walls] table: every side open
  if (top.has("walls")) {
    const Reader walls = top.table("walls");
    for (int w = 0; w < 6; ++w)
      s.walls[static_cast<std::size_t>(w)] = walls.string(kWallKeys[w], "none");
  }

  if (top.has("contact")) {
    const Reader k = top.table("contact");
    s.k_n = k.quantity("k_n", D::kStiffness, s.k_n, Range::positive());
    s.steps_per_contact =
        static_cast<int>(k.integer("steps_per_contact", 20, Range::closed(10, 1e6)));
    s.skin = k.quantity("skin", D::kLength, s.skin, Range::positive());
    s.max_overlap = k.number("max_overlap", s.max_overlap, Range::open_closed(0, 1));
  }
  read_species(top, s);
  read_placement(top, s);
  // A scene with gas = false may keep its [gas] and [coupling] tables: checked, not built.
  if (s.gas || top.has("gas")) read_gas(top, s);
  if (s.droplets || top.has("droplets")) {
    if (s.droplets && !s.gas)
      fx.fail("droplets", "droplets ride on the gas: expected gas = true with droplets = true");
    double r_min = 1e300;
    for (const SpeciesSpec& sp : s.species)
      r_min = std::min(r_min, (sp.diameter - 3 * sp.diameter_sigma) / 2);
    s.droplet_spec =
        read_droplet_spec(top.table("droplets"), r_min, {s.size.x, s.size.y, s.size.z});
  }
  read_output(top, s);
  top.finish();  // unknown keys, with suggestions

  return s;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  record_input_file(path);
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the scene file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path, overrides);
}

}  // namespace sfb::dpm
