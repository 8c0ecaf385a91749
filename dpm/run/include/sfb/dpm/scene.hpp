#pragma once
// A scene: everything dpm-run simulates, read from a scene file (docs/scenes.md) and checked
// before anything runs. What a scene does not declare is not built (DESIGN.md §3).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sfb/dpm/droplets/droplet_spec.hpp"
#include "sfb/dpm/scene_places.hpp"
#include "sfb/dpm/vec3.hpp"

namespace sfb::dpm {

// pi / sqrt(18): no packing of equal spheres is denser (the scene and the placement refuse more
// particles than this fills, before drawing any).
inline constexpr double kDensestPacking = 0.74048;

inline constexpr const char* kSceneFormat = "sfb-scene 1";

// The [walls] keys, in the order of Scene::walls and GasSpec::free_slip.
inline constexpr const char* kWallKeys[6] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};

enum class Collisions { kSoft, kHard, kNone };
const char* collisions_name(Collisions c);

struct SpeciesSpec {
  std::string name, material;
  double diameter = 0, density = 0;  // m, kg m-3 (the mean diameter for a distribution)
  double diameter_sigma = 0;         // m: Gaussian size distribution (thesis 7.7); 0 = mono
  std::int64_t count = 0;            // particles (from `count`, or from `mass`)
};

struct PlacementSpec {
  enum class Method { kLattice, kRandom, kFile } method = Method::kLattice;
  Vec3 lower, upper;   // m, the region particles are placed in
  double spacing = 0;  // m, lattice spacing (default: 1.2 diameters)
  std::string file;    // CSV x,y,z[,species] in m
  // Where the scene sets the region and the spacing ("line 44, column 1"; the [placement]
  // table's line when the key is left out, empty without the table), for the placement's
  // messages.
  std::string region_at, spacing_at;
};

struct InflowSpec {
  std::string name;             // for messages and --set (default "inflow N")
  double x_min = 0, x_max = 0;  // m, the bottom section
  double y_min = 0, y_max = 0;  // m (default: the whole depth)
  double velocity = 0;          // m s-1, superficial
  double ramp = 0;              // s, linear ramp from 0
};

struct GasSpec {
  double temperature = 313.15, pressure = 101325, viscosity = 1.9e-5;  // K, Pa, Pa s
  double molar_mass = 0.02896;                                         // kg/mol (air)
  std::vector<InflowSpec> inflow;
  std::array<bool, 6> free_slip{};  // per wall x-, x+, y-, y+, z- (the distributor), z+
  Vec3 probe;  // m, the pressure probe (default: mid-width, mid-depth, 0.01 m up; thesis 4.2.2)
  std::string drag = "koch-hill", kernel = "cube";
  std::string convection = "van_leer";  // the momentum's TVD limiter, or first-order "upwind"
  double cube_ratio = 5;
  // The flow solver's accuracy-for-time choices (docs/accuracy-vs-cost.md "Gas solver").
  int correctors = 2;
  double pressure_tolerance = 1e-8;
  std::string pressure_solver = "automatic";
  int preconditioner_reuse = 8;  // flow steps (GasSolverOptions::preconditioner_reuse)
};

struct OutputSpec {
  std::string file;  // HDF5 result; default: scene name + .h5
  double particle_rate = 250, pressure_rate = 1000, field_rate = 50;  // Hz
  double average_after = 0;                                           // s
  double particles_after = 0;   // s, the first particle frame (frames before it are not kept)
  double checkpoint_every = 0;  // s, 0 = only on SIGINT/SIGTERM
  bool species_fields = false;  // per-species solids fraction and flux (thesis 6.2-6.5)
};

struct Scene {
  std::string file, text, title;
  std::vector<std::string> overrides;  // --set KEY=VALUE, applied over the file's values
  std::uint64_t seed = 1;
  double duration = 0, flow_dt = 1e-4;  // s
  // Effects (DESIGN.md §3): what is off is not built.
  bool gas = false, gravity = true, droplets = false;
  Collisions collisions = Collisions::kSoft;
  Vec3 size;                          // m, the box from the origin
  std::array<int, 3> cells{1, 1, 1};  // gas grid
  std::array<std::string, 6> walls;   // materials x-, x+, y-, y+, z-, z+; "none" = open
  double k_n = 1e4;                   // N/m
  int steps_per_contact = 20;
  double skin = 0.5e-3, max_overlap = 0.25;
  std::vector<SpeciesSpec> species;
  PlacementSpec placement;
  std::optional<GasSpec> gas_spec;
  std::optional<DropletSpec> droplet_spec;  // [droplets], docs/granulate.md
  OutputSpec output;
  ScenePlaces places;  // the line of every key, for refusals raised after reading
};

// Reads and validates; every error an InputError naming the file, line and key (or the
// --set that gave the value). `overrides` are "KEY=VALUE" (config::apply_override), applied
// in order over the file before anything is read.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
Scene parse_scene(const std::string& text, const std::string& file,
                  const std::vector<std::string>& overrides = {});

}  // namespace sfb::dpm
