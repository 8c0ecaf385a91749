# hard-sphere tests (event-driven collisions, issue 5)
sfb_gtest(test_hard_collisions SOURCES test_hard_collisions.cpp LIBS sfb::dpm_hard
          LABEL verification PREFIX hard)
sfb_gtest(test_hard_conservation SOURCES test_hard_conservation.cpp LIBS sfb::dpm_hard
          LABEL verification PREFIX hard)
sfb_gtest(test_hard_kinetics SOURCES test_hard_kinetics.cpp LIBS sfb::dpm_hard
          LABEL verification PREFIX hard)
sfb_gtest(test_hard_resting_bed SOURCES test_hard_resting_bed.cpp LIBS sfb::dpm_hard
          LABEL verification PREFIX hard)
sfb_gtest(test_hard_flight SOURCES test_hard_flight.cpp LIBS sfb::dpm_hard
          LABEL verification PREFIX hard)
# Long versions (label validate): 10x the kinetics records, the 1000-sphere bed.
add_test(NAME hard.validate.kinetics COMMAND test_hard_kinetics)
set_tests_properties(hard.validate.kinetics PROPERTIES LABELS validate
                     ENVIRONMENT SFB_LONG_KINETICS=1 TIMEOUT 1200)
add_test(NAME hard.validate.resting_bed COMMAND test_hard_resting_bed)
set_tests_properties(hard.validate.resting_bed PROPERTIES LABELS validate
                     ENVIRONMENT SFB_LONG_BED=1 TIMEOUT 1200)
sfb_gtest(test_event_queue SOURCES test_event_queue.cpp LIBS sfb::dpm_hard
          LABEL verification PREFIX hard)
sfb_gtest(test_pair_kernels SOURCES test_pair_kernels.cpp LIBS sfb::dpm_hard
          LABEL verification PREFIX hard)
sfb_gtest(test_hard_cells SOURCES test_hard_cells.cpp LIBS sfb::dpm_hard
          LABEL verification PREFIX hard)
