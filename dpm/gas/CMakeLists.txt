# sfb::dpm_gas: volume-averaged Navier-Stokes on a staggered grid (thesis 3.2, docs/gas.md).
add_library(sfb_dpm_gas
  src/grid.cpp
  src/boundaries.cpp
  src/sources.cpp
  src/convection.cpp
  src/momentum.cpp
  src/momentum_assembly.cpp
  src/gauss_seidel.cpp
  src/pressure.cpp
  src/pressure_solvers.cpp
  src/multigrid.cpp
  src/band_cholesky.cpp
  src/band_factor.cpp
  src/solver.cpp
  src/probes.cpp
  src/field_output.cpp
)
add_library(sfb::dpm_gas ALIAS sfb_dpm_gas)
target_include_directories(sfb_dpm_gas PUBLIC include)
target_link_libraries(sfb_dpm_gas PUBLIC sfb::core sfb::schema PRIVATE Eigen3::Eigen)
# The band factor's kernels are cloned for AVX-512, AVX2 and plain x86-64: no fused
# multiply-adds in some clones only, so every machine computes the same bits.
target_compile_options(sfb_dpm_gas PRIVATE -fno-math-errno -ffp-contract=off)
# Our own OpenMP loops decide where threads pay; Eigen must not start its own.
target_compile_definitions(sfb_dpm_gas PRIVATE EIGEN_DONT_PARALLELIZE)
if(SFB_OPENMP)
  target_link_libraries(sfb_dpm_gas PRIVATE OpenMP::OpenMP_CXX)
endif()
