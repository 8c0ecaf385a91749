# Test tiers (labels): unit, verification, regression, fuzz, cli; validate = long, not default.
find_package(GTest REQUIRED)
include(GoogleTest)

# sfb_gtest(NAME SOURCES... LIBS... [LABEL label] [PREFIX p]): one GoogleTest executable whose
# tests are discovered as "<p>.<Suite>.<Test>" (PREFIX defaults to the test folder's name, so
# `ctest -R export` selects the export tests).
function(sfb_gtest name)
  cmake_parse_arguments(ARG "" "LABEL;PREFIX" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_PREFIX)
    get_filename_component(ARG_PREFIX ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SFB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SFB_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "${ARG_PREFIX}." PROPERTIES LABELS ${ARG_LABEL}
                       DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(support)
add_subdirectory(unit)
add_subdirectory(schema)
add_subdirectory(export)
add_subdirectory(spectra)
add_subdirectory(imaging)
add_subdirectory(pept)
add_subdirectory(dpm)
add_subdirectory(granulation)
add_subdirectory(verification)
add_subdirectory(fuzz)
add_subdirectory(cli)
