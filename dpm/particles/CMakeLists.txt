# sfb::dpm_particles: particle state, soft-sphere contacts, walls, neighbour search (thesis 3.3).
add_library(sfb_dpm_particles
  src/materials.cpp
  src/contact_table.cpp
  src/particle_state.cpp
  src/run_clock.cpp
  src/neighbor_list.cpp
  src/soft_sphere.cpp
  src/contact_batch.cpp
  src/touching_pairs.cpp
  src/verlet_pass.cpp
)
add_library(sfb::dpm_particles ALIAS sfb_dpm_particles)
target_include_directories(sfb_dpm_particles PUBLIC include)
target_link_libraries(sfb_dpm_particles PUBLIC sfb::core)
if(SFB_OPENMP)
  target_link_libraries(sfb_dpm_particles PUBLIC OpenMP::OpenMP_CXX)
endif()
# sqrt without the errno branch; no contraction into fused multiply-adds anywhere, so that the
# kernels built for several instruction sets (contact_batch.hpp, touching_pairs.hpp,
# verlet_pass.hpp) give the same bits as each other and as the scalar code around them, also in
# builds for machines with FMA.
target_compile_options(sfb_dpm_particles PRIVATE -fno-math-errno -ffp-contract=off)
# Without trapping math the selects of soft_contact.hpp may compute both sides. The kernels'
# 4-lane vectors (lanes4.hpp) pass only between inlined helpers, so the ABI note on passing them
# (-Wpsabi) does not apply.
set_source_files_properties(src/contact_batch.cpp src/touching_pairs.cpp src/verlet_pass.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-Wno-psabi")
