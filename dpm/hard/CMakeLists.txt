# sfb::dpm_hard: event-driven hard-sphere collisions (thesis 3.3.1, 3.5.1)
add_library(sfb_dpm_hard
  src/event_queue.cpp
  src/hard_cells.cpp
  src/hard_sphere.cpp
  src/hard_diagnostics.cpp
  src/earliest_partner_collision.cpp
)
add_library(sfb::dpm_hard ALIAS sfb_dpm_hard)
target_include_directories(sfb_dpm_hard PUBLIC include)
target_link_libraries(sfb_dpm_hard PUBLIC sfb::dpm_particles)
# sqrt without the errno branch; no contraction into fused multiply-adds, so that the pair
# kernel built for several instruction sets (hard_flight.hpp) gives the same bits on each.
target_compile_options(sfb_dpm_hard PRIVATE -fno-math-errno -ffp-contract=off)
# Its 4-lane vectors (lanes4.hpp) pass only between inlined helpers, so the ABI note on passing
# them (-Wpsabi) does not apply.
set_source_files_properties(src/earliest_partner_collision.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi")
