# sfb::pept: PEPT from lines of response to velocity maps and circulation times (thesis 2.5,
# 2.5.1, 6.4.2, 6.6), and a synthetic PEPT model for like-for-like comparisons. Reads what the
# schema holds; never depends on dpm.
add_library(sfb_pept
  src/camera.cpp
  src/pept_text.cpp
  src/lor_input.cpp
  src/input.cpp
  src/birmingham.cpp
  src/track_input.cpp
  src/field_of_view.cpp
  src/smoothing_spline.cpp
  src/velocity.cpp
  src/velocity_map.cpp
  src/particle_map.cpp
  src/map_comparison.cpp
  src/circulation.cpp
  src/pipeline.cpp
  src/pept_output.cpp
  src/pept_read.cpp
  src/tracer_path.cpp
  src/synthetic.cpp
  src/compare.cpp
  src/synthetic_output.cpp
  src/threads.cpp
  src/tracers.cpp
  src/several_tracers.cpp
  src/big_buffer.cpp
)
add_library(sfb::pept ALIAS sfb_pept)
target_include_directories(sfb_pept PUBLIC include)
target_link_libraries(sfb_pept PUBLIC sfb::core sfb::schema)
if(SFB_OPENMP)
  target_link_libraries(sfb_pept PRIVATE OpenMP::OpenMP_CXX)
endif()
