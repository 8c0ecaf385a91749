# sfb::granulation: droplets, deposition and growth bookkeeping (thesis 7.1-7.2), the droplet
# observables dpm-run writes, and the growth analytics of `granulate` (7.4).
add_library(sfb_granulation
  src/droplet_spec.cpp
  src/terminal_velocity.cpp
  src/gas_interpolation.cpp
  src/particle_cells.cpp
  src/droplet_phase.cpp
  src/droplet_writer.cpp
  src/analysis_input.cpp
  src/analysis_growth.cpp
  src/analysis_spatial.cpp
  src/analysis_output.cpp
)
add_library(sfb::granulation ALIAS sfb_granulation)
target_include_directories(sfb_granulation PUBLIC include)
target_link_libraries(sfb_granulation PUBLIC sfb::dpm_gas sfb::dpm_particles sfb::schema sfb::core)
