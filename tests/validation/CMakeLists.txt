# validation tests: the cases file, the measures on records with known answers, the summaries
# and the verdicts.
sfb_gtest(test_validation SOURCES test_validation.cpp LIBS sfb::validation LABEL unit)

# The campaign reproducible: its short cases give the committed summaries (validate tier).
add_test(NAME validation.reproducible_short_cases
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reproducible_short_cases.sh ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(validation.reproducible_short_cases PROPERTIES LABELS validate
                     SKIP_RETURN_CODE 77 TIMEOUT 1800)
