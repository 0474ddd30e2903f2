# libFuzzer targets (tests/fuzz/), built only with clang and -DMISTFLUT_FUZZ=ON:
#   fuzz_namelist  nml::read_group on a fixed group spec
#   fuzz_cards     cards::read_card on the card deck's formats
#   fuzz_deck      mistflut::read_deck, both forms, every validation rule
# The input code is compiled again here with coverage instrumentation and
# ASan+UBSan, so the rest of this build keeps its own flags. Each target's
# seed corpus is corpus_<name>/; setup.sh test runs each for a bounded time.
# The same corpora are replayed without libFuzzer in every build
# (tests/CMakeLists.txt, fuzz.replay.*).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MISTFLUT_FUZZ needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()

set(mf_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                  -fno-omit-frame-pointer -g -O1)
# The readers' sources are those of the namelist and mf_deck libraries (one
# list, so a file split off a reader cannot be missing here), compiled again
# with the fuzzer's instrumentation.
get_target_property(mf_fuzz_namelist_sources namelist SOURCES)
get_target_property(mf_fuzz_deck_sources mf_deck SOURCES)
list(TRANSFORM mf_fuzz_namelist_sources PREPEND ${CMAKE_SOURCE_DIR}/namelist/)
list(TRANSFORM mf_fuzz_deck_sources PREPEND ${CMAKE_SOURCE_DIR}/)
add_library(mf_fuzz_input STATIC ${mf_fuzz_namelist_sources} ${mf_fuzz_deck_sources})
target_include_directories(mf_fuzz_input PUBLIC ${CMAKE_SOURCE_DIR}/namelist ${CMAKE_SOURCE_DIR}/src)
target_compile_options(mf_fuzz_input PRIVATE ${mf_fuzz_flags})

foreach(name namelist cards deck)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE ${mf_fuzz_flags})
  target_link_libraries(fuzz_${name} PRIVATE mf_fuzz_input)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  # Corpus run only (-runs=0: every seed once, no mutation): a cheap check in
  # this build that no committed input crashes.
  add_test(NAME fuzz.corpus.${name}
           COMMAND fuzz_${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus_${name})
  set_tests_properties(fuzz.corpus.${name} PROPERTIES LABELS fuzz)
endforeach()
