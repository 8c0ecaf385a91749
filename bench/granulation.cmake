# Droplet cost per droplet per flow step in a G2-like granulator (issue 10).
if(TARGET sfb_granulation)
  add_executable(bench_granulation bench_granulation.cpp)
  target_link_libraries(bench_granulation PRIVATE sfb::granulation)
  set_target_properties(bench_granulation PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endif()
