# Thin mains and the CLI code they share (apps/common).
add_library(sfb_cli common/cli.cpp)
target_include_directories(sfb_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sfb_cli PUBLIC sfb::core CLI11::CLI11)

# sfb_tool(NAME SOURCES... LIBS...): one installed command-line tool.
function(sfb_tool name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE sfb_cli ${ARG_LIBS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

sfb_tool(sfb-inspect SOURCES sfb_inspect.cpp LIBS sfb::schema)

add_library(sfb_plot common/plot.cpp common/map_plot.cpp common/png_file.cpp)
target_include_directories(sfb_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sfb_plot PUBLIC sfb::core PRIVATE opencv_core opencv_imgproc ZLIB::ZLIB)
target_include_directories(sfb_plot SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

sfb_tool(sapdf SOURCES sapdf.cpp LIBS sfb::spectra sfb::schema sfb_plot)
sfb_tool(sfb-synth-signal SOURCES sfb_synth_signal.cpp LIBS sfb::schema sfb::spectra)
sfb_tool(sfb-export SOURCES sfb_export.cpp LIBS sfb::schema sfb_schema_vtk sfb_schema_render)

# Each module's tools (owned by that module's authors).
include(${CMAKE_CURRENT_SOURCE_DIR}/imaging.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/pept.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/dpm_gas.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/dpm_particles.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/granulation.cmake OPTIONAL)
sfb_tool(dpm-run SOURCES dpm_run.cpp LIBS sfb::dpm_run)
sfb_tool(sfb-sweep SOURCES sfb_sweep.cpp LIBS sfb::sweep sfb::schema sfb_plot)
sfb_tool(sfb-validate SOURCES sfb_validate.cpp LIBS sfb::validation sfb::schema)
