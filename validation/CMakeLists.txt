# sfb::validation: the thesis's cases (validation/cases.toml), what each measures on its run,
# the summaries and the results (docs/validation.md). The runs are scheduled by Snakemake
# (validation/Snakefile).
add_library(sfb_validation
  src/cases.cpp
  src/case_summary.cpp
  src/flux_profile.cpp
  src/measures.cpp
  src/report.cpp
  src/technique_errors.cpp
)
add_library(sfb::validation ALIAS sfb_validation)
target_include_directories(sfb_validation PUBLIC include)
target_link_libraries(sfb_validation PUBLIC sfb::imaging sfb::pept sfb::sweep sfb::spectra sfb::dpm_run sfb::schema sfb::core)
