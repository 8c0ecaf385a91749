# unit tests
# TIMEOUT: a parser quadratic in the line length would spend minutes on LongLinesAreFine.
sfb_gtest(test_config SOURCES test_config.cpp LIBS sfb::core GTest::gmock LABEL unit TIMEOUT 60)
sfb_gtest(test_named_choices SOURCES test_named_choices.cpp
          LIBS sfb::core sfb::dpm_coupling sfb::dpm_gas sfb::dpm_droplets sfb::imaging
               sfb::validation LABEL unit)
sfb_gtest(test_png_file SOURCES test_png_file.cpp
          LIBS sfb_plot opencv_core opencv_imgcodecs LABEL unit)
