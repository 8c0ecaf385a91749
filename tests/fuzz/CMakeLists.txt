# fuzz tests: one target per input reader.
#
#   fuzz_config      the scene/config parser and reader (core/config)
#   fuzz_text_table  lab text tables (core/text_table)
#   fuzz_pept        PEPT recordings as text: ADAC Forte, lines-of-response CSV, positions
#   fuzz_pept_text   the PEPT text reader's fast paths against its general splitter
#   fuzz_image       camera image files through imaging::FrameSource (piv, particle-detect)
#   fuzz_hdf5        HDF5 files through sfb-inspect's reader (schema::check_file)
#
# Each target defines LLVMFuzzerTestOneInput. By default it is linked with replay_driver.cpp
# (its own main), which replays the seed corpus tests/fuzz/corpus/<target> plus a fixed number
# of seeded random mutations and fails if anything but sfb::InputError escapes: deterministic,
# seconds, CTest name = the target's, label "fuzz". Inputs that once crashed a reader stay in
# the corpus as seeds.
#
# -DSFB_LIBFUZZER=ON (clang only, see the top-level CMakeLists.txt) builds real libFuzzer
# binaries with ASan and UBSan instead, in a build directory of their own, e.g.
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -DSFB_LIBFUZZER=ON -DSFB_BENCHMARKS=OFF
#   cmake --build build-fuzz --target fuzz_pept
#   mkdir -p build-fuzz/corpus/pept && build-fuzz/tests/fuzz/fuzz_pept -runs=10000000 \
#       build-fuzz/corpus/pept tests/fuzz/corpus/pept
# (libFuzzer writes new inputs to the first directory, so keep the seeds second.)

# sfb_fuzz_target(NAME SOURCE LIBS... MUTATIONS n)
function(sfb_fuzz_target name)
  cmake_parse_arguments(ARG "" "SOURCE;MUTATIONS" "LIBS" ${ARGN})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(SFB_LIBFUZZER)
    add_executable(${name} ${ARG_SOURCE} fuzz_support.cpp)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${name} PRIVATE SFB_LIBFUZZER)
    # In CTest, only replay the seeds (libFuzzer runs each file argument once).
    file(GLOB seeds ${corpus}/*)
    add_test(NAME ${name} COMMAND ${name} ${seeds})
  else()
    add_executable(${name} ${ARG_SOURCE} fuzz_support.cpp replay_driver.cpp)
    target_compile_definitions(${name} PRIVATE SFB_FUZZ_NAME="${name}"
                                               SFB_FUZZ_CORPUS="${corpus}")
    add_test(NAME ${name} COMMAND ${name} ${corpus} ${ARG_MUTATIONS})
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

# Mutations per CTest run: a few seconds each (an HDF5 open or an image decode costs more
# than a text parse).
sfb_fuzz_target(fuzz_config SOURCE fuzz_config.cpp LIBS sfb::core MUTATIONS 20000)
sfb_fuzz_target(fuzz_text_table SOURCE fuzz_text_table.cpp LIBS sfb::core MUTATIONS 20000)
sfb_fuzz_target(fuzz_pept SOURCE fuzz_pept.cpp LIBS sfb::pept MUTATIONS 10000)
sfb_fuzz_target(fuzz_pept_text SOURCE fuzz_pept_text.cpp LIBS sfb::pept MUTATIONS 10000)
sfb_fuzz_target(fuzz_image SOURCE fuzz_image.cpp LIBS sfb::imaging MUTATIONS 5000)
sfb_fuzz_target(fuzz_hdf5 SOURCE fuzz_hdf5.cpp LIBS sfb::schema MUTATIONS 500)
