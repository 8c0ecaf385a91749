# validation tests: the cases file, the measures on records with known answers, the summaries
# and the verdicts.
sfb_gtest(test_validation SOURCES test_validation.cpp test_flux_profile.cpp LIBS sfb::validation LABEL unit)

# The campaign reproducible: its short cases give the committed summaries (validate tier).
add_test(NAME validation.reproducible_short_cases
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reproducible_short_cases.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(validation.reproducible_short_cases PROPERTIES LABELS validate
                     SKIP_RETURN_CODE 77 TIMEOUT 1800)

# The like-for-like loop: a case with measurements, end to end on the small spout bed.
add_test(NAME validation.measurement_loop
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/measurement_loop.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(validation.measurement_loop PROPERTIES LABELS regression
                     SKIP_RETURN_CODE 77 TIMEOUT 600)

# The granulation quantities equal granulate's on the small granulator.
add_test(NAME validation.granulation_quantities
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/granulation_quantities.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(validation.granulation_quantities PROPERTIES LABELS regression TIMEOUT 300)
