# pept tests: verification against analytic/known answers, unit tests, the tool.
sfb_gtest(test_pept_birmingham SOURCES test_birmingham.cpp LIBS sfb::pept LABEL verification)
sfb_gtest(test_pept_spline SOURCES test_smoothing_spline.cpp LIBS sfb::pept LABEL verification)
sfb_gtest(test_pept_circulation SOURCES test_circulation.cpp LIBS sfb::pept LABEL verification)
sfb_gtest(test_pept_track_steps SOURCES test_track_steps.cpp LIBS sfb::pept LABEL unit)
sfb_gtest(test_pept_input SOURCES test_input.cpp LIBS sfb::pept LABEL unit)
sfb_gtest(test_pept_synthetic SOURCES test_synthetic.cpp LIBS sfb::pept LABEL verification)
sfb_gtest(test_pept_synthetic_output SOURCES test_synthetic_output.cpp LIBS sfb::pept LABEL unit)
sfb_gtest(test_pept_real_recording SOURCES test_real_recording.cpp LIBS sfb::pept LABEL verification)
sfb_gtest(test_pept_tracers SOURCES test_tracers.cpp LIBS sfb::pept LABEL verification)
sfb_gtest(test_pept_tool SOURCES test_pept_tool.cpp LIBS sfb::pept LABEL verification)
target_compile_definitions(test_pept_tool PRIVATE PEPT_PROCESS_BIN="$<TARGET_FILE:pept-process>")
add_dependencies(test_pept_tool pept-process)

# Bad input through the real executable (tests/cli/pept_bad_input.sh).
add_test(NAME cli.pept_bad_input
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/pept_bad_input.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.pept_bad_input PROPERTIES LABELS cli)

# --method pept against an independent implementation of the pept package's rule.
add_test(NAME pept.method_pept_reference
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pept_method_reference.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(pept.method_pept_reference PROPERTIES LABELS verification)
sfb_gtest(test_pept_particle_map SOURCES test_particle_map.cpp LIBS sfb::pept LABEL verification)
sfb_gtest(test_pept_several_tracers SOURCES test_several_tracers.cpp LIBS sfb::pept LABEL verification)
target_compile_definitions(test_pept_several_tracers PRIVATE PEPT_PROCESS_BIN="$<TARGET_FILE:pept-process>")
add_dependencies(test_pept_several_tracers pept-process)
