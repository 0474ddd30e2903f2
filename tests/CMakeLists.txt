# One GoogleTest executable per routine family (mf_test.cmake, included by the
# top-level CMakeLists.txt); a missing test source stops the configuration.

# The independent reference solvers Smith's routine is checked against (tests/reference/).
add_library(mf_reference STATIC reference/theodorsen.cpp reference/vortex_lattice.cpp
            reference/doublet_lattice.cpp)
target_include_directories(mf_reference PUBLIC reference)
target_link_libraries(mf_reference PUBLIC mf_smith)
add_executable(test_reference reference/test_reference.cpp)
target_link_libraries(test_reference PRIVATE mf_reference GTest::gtest_main)
mf_register_gtest(test_reference)

mf_test(test_smith mf_smith)
mf_test(test_smith_numerics mf_smith)
mf_test(test_smith_tail mf_smith)
mf_test(test_smith_checks mf_smith mf_reference)
mf_test(test_ring mf_ring mf_flutter)
mf_test(test_flutter mf_flutter mf_ring mf_smith)
mf_test(test_lapack mf_flutter)
mf_test(test_deck mf_deck)
mf_test(test_run mf_run)
add_dependencies(test_run mistflut)  # Driver.* runs the binary
mf_test(test_plots mf_run)
add_dependencies(test_plots mistflut)  # runs the binary on the reference decks
mf_test(test_studies mf_run)
mf_test(test_sweep mf_run)
mf_test(test_forced mf_run)
mf_test(test_arrangement mf_run)
mf_test(test_arrangement_models mf_run)
mf_test(test_vg_plots mf_run)

# Regression: every reference deck against its stored listing (label
# regression). The tolerance is one unit of the reference's last printed digit
# (listcmp --digits 2): a different LAPACK or libm build may round the last
# digit the other way, nothing more is allowed; text must match exactly. The
# banner line with the version is ignored. Card-form twins must give the same
# listing as their NAMELIST deck, byte for byte.
file(GLOB mf_reference_decks ${CMAKE_SOURCE_DIR}/reference_cases/*.nml
                             ${CMAKE_SOURCE_DIR}/reference_cases/*.crd)
foreach(deck ${mf_reference_decks})
  get_filename_component(name ${deck} NAME_WE)
  get_filename_component(ext ${deck} EXT)
  set(expected ${CMAKE_SOURCE_DIR}/reference_cases/expected/${name}.lst)
  if(ext STREQUAL ".nml")
    add_test(NAME regression.${name}
      COMMAND ${CMAKE_COMMAND} -DMISTFLUT=$<TARGET_FILE:mistflut> -DLISTCMP=$<TARGET_FILE:listcmp>
              -DDECK=${deck} -DEXPECTED=${expected} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name}.lst
              "-DLISTCMP_ARGS=--digits 2 --ignore ^.MISTFLUT.[0-9]"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/regression.cmake)
    set_tests_properties(regression.${name} PROPERTIES LABELS regression)
  else()
    add_test(NAME regression.twin.${name}
      COMMAND ${CMAKE_COMMAND} -DMISTFLUT=$<TARGET_FILE:mistflut> -DLISTCMP=$<TARGET_FILE:listcmp>
              -DDECK=${deck} -DTWIN=${CMAKE_SOURCE_DIR}/reference_cases/${name}.nml
              -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${name}.crd.lst
              -P ${CMAKE_CURRENT_SOURCE_DIR}/regression.cmake)
    set_tests_properties(regression.twin.${name} PROPERTIES LABELS regression)
  endif()
endforeach()
mf_test(test_report mf_run)

# Bad input and faults through the real binary (label badinput): every deck of
# bad_decks/EXPECTED must give its exit status and exact message and write
# nothing; run_faults.sh: numerical failures (exit 3), unwritable outputs, bad
# options, a large wheel. Each script's comments say why each expectation holds.
add_test(NAME badinput.catalogue
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_decks/run_catalogue.sh
                 $<TARGET_FILE:mistflut> ${CMAKE_CURRENT_SOURCE_DIR})
# The catalogue is the longest test (about 260 runs of the binary, three to
# five times slower under the sanitizers): a high COST makes ctest start it
# first instead of leaving it as the tail of a parallel run.
set_tests_properties(badinput.catalogue PROPERTIES LABELS badinput TIMEOUT 900 COST 1000)
foreach(scenario numerical_ring_resonance numerical_overflow good_then_bad_decks
                 listing_missing_dir listing_is_dir csv_missing_dir csv_not_a_dir
                 csv_read_only disk_full_device disk_full_file options large_wheel
                 same_file_outputs abbreviations plot_missing_dir dir_cannot_create
                 dir_not_writable progress_terminal)
  add_test(NAME badinput.${scenario}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_decks/run_faults.sh
                   $<TARGET_FILE:mistflut> ${CMAKE_CURRENT_SOURCE_DIR} ${scenario})
  set_tests_properties(badinput.${scenario} PROPERTIES LABELS badinput TIMEOUT 300
                       SKIP_RETURN_CODE 77)
endforeach()
set_tests_properties(badinput.large_wheel PROPERTIES COST 500)

# mf_test on a source that does not exist must stop with its message (the
# configuration of this tree is the proof that existing sources pass).
add_test(NAME cmake.missing_test_source_fails
         COMMAND ${CMAKE_COMMAND} -DMF_TESTS_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_mf_test.cmake)
set_tests_properties(cmake.missing_test_source_fails PROPERTIES
  PASS_REGULAR_EXPRESSION "test source tests/test_no_such_family.cpp is missing")

# The fuzz targets' seed corpora, crash regressions included, replayed through
# their LLVMFuzzerTestOneInput without libFuzzer (label fuzz), so every build
# (gcc, sanitizers) runs them; each target aborts on a broken promise of the
# reader it drives (tests/fuzz/fuzz_*.cpp say which).
foreach(target namelist cards deck)
  add_executable(replay_${target} fuzz/fuzz_${target}.cpp fuzz/replay_main.cpp)
  target_link_libraries(replay_${target} PRIVATE mf_deck)
  add_test(NAME fuzz.replay.${target}
           COMMAND replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus_${target})
  set_tests_properties(fuzz.replay.${target} PROPERTIES LABELS fuzz)
endforeach()

# Typical-section flutter reference (tests/reference/typical_section.*): Theodorsen's
# function and the k- and p-k methods for the isolated plunge-pitch section, written without
# anything from src/ so that it can check the bending-torsion code it is meant for.
add_library(mf_ref_typsec STATIC reference/typical_section.cpp)
target_include_directories(mf_ref_typsec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/reference)
mf_test(test_typical_section mf_ref_typsec)
mf_test(test_blade_models mf_run mf_ref_typsec)
mf_test(test_pk mf_run mf_ref_typsec)
mf_test(test_fixed_point mf_run)
mf_test(test_pk_screen mf_run)
mf_test(test_strips mf_run)
mf_test(test_strip_studies mf_run)
mf_test(test_strips_supplied mf_run)
mf_test(test_forced_strips mf_run)
# The held-speed (IPK = 1) forced response.
mf_test(test_forced_pk mf_run)
mf_test(test_forced_pk_bands mf_run)
mf_test(test_progress mf_run)

# No reference to a missing document (label docs): every .md path
# and every path into the shared directory beside the repository cited by a
# tracked text file must name a file of the repository (tests/doc_refs.sh
# says how it resolves them); the selftest runs the script on a good and a
# bad fixture it builds.
add_test(NAME docs.references COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/doc_refs.sh ${CMAKE_SOURCE_DIR})
add_test(NAME docs.references.selftest COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/doc_refs.sh --selftest)
set_tests_properties(docs.references docs.references.selftest PROPERTIES LABELS docs SKIP_RETURN_CODE 77)

# A run stopped by SIGTERM removes the empty output directories it created
# (src/interrupt.hpp; run_faults.sh says why each expectation holds).
add_test(NAME badinput.stopped_by_sigterm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_decks/run_faults.sh
                 $<TARGET_FILE:mistflut> ${CMAKE_CURRENT_SOURCE_DIR} stopped_by_sigterm)
set_tests_properties(badinput.stopped_by_sigterm PROPERTIES LABELS badinput TIMEOUT 300)

# Test files split along their test groups (each under the 600 lines of style.code_size).
mf_test(test_plots_drawn mf_run)
mf_test(test_deck_catalogue mf_deck)
mf_test(test_flutter_mode mf_flutter)
mf_test(test_smith_resonance mf_smith mf_reference)

# Routines a person can hold in their head (label style): no tracked source
# under src/ namelist/ compare/ tests/ bench/ over 600 lines, no function body
# over 80 (tests/code_size.sh states the rule and holds the two limits); the
# selftest runs the script on a good and a bad fixture it builds.
add_test(NAME style.code_size COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/code_size.sh ${CMAKE_SOURCE_DIR})
add_test(NAME style.code_size.selftest COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/code_size.sh --selftest)
set_tests_properties(style.code_size style.code_size.selftest PROPERTIES LABELS style SKIP_RETURN_CODE 77)

# The MPI build (label mpi; README "Running on a cluster"): each deck of
# tests/mpi run by one process (--threads 1 and 2) and by mpirun with 1, 2, 3
# ranks gives the same exit status, the same messages and byte-identical
# listing and CSV files (tests/mpi_compare.cmake): a multi-case deck with a
# sweep with a boundary and a Monte Carlo, arrangement searches (exhaustive
# and annealed), a forced-response Monte Carlo, a deck of plain cases (the
# items of the loop over the cases) with a strip case (its strips spread),
# a numerical failure in a Monte Carlo sample (exit 3, nothing written), two
# decks where a plain case and a study both fail (the lower case's message,
# whichever fails first) and a bad deck (exit 2). NAME:STATUS[:MESSAGE].
if(MISTFLUT_MPI)
  foreach(deck studies:0 arrange:0 forced:0 cases:0 fails:3 bad:2
          "cases_fail_item:3:case 2 (RING ON ITS N=2 FREQUENCY"
          "cases_fail_study:3:case 2 (MONTE CARLO WITH 60 PERCENT")
    string(REPLACE ":" ";" parts "${deck}")
    list(GET parts 0 name)
    list(GET parts 1 status)
    set(expect "")
    list(LENGTH parts fields)
    if(fields GREATER 2)
      list(GET parts 2 text)
      set(expect "-DMESSAGE=${text}")
    endif()
    add_test(NAME mpi.${name}
             COMMAND ${CMAKE_COMMAND} -DMISTFLUT=$<TARGET_FILE:mistflut> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                     -DDECK=${CMAKE_CURRENT_SOURCE_DIR}/mpi/${name}.nml -DSTATUS=${status} ${expect}
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/mpi_${name}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_compare.cmake)
    set_tests_properties(mpi.${name} PROPERTIES LABELS mpi TIMEOUT 120 PROCESSORS 2 ENVIRONMENT
                         "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  endforeach()
endif()
