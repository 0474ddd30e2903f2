cmake_minimum_required(VERSION 3.16)
project(mistflut VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Reproducible listings: no contraction of a*b+c into FMA, no fast math.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math)

option(MISTFLUT_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(MISTFLUT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(LAPACK REQUIRED)
find_package(Boost 1.71 REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)
# mf_test and mf_register_gtest, for every directory's GoogleTest executables.
include(${CMAKE_SOURCE_DIR}/tests/mf_test.cmake)

# The input library and the listing comparator know nothing of flutter;
# each directory owns its build and its tests.
add_subdirectory(namelist)
add_subdirectory(compare)

# One library per routine family.
add_library(mf_smith STATIC src/smith.cpp src/smith_numerics.cpp src/smith_flow.cpp
            src/smith_kernel.cpp src/smith_collocation.cpp src/smith_rows.cpp
            src/smith_tail.cpp)
target_include_directories(mf_smith PUBLIC src)
# Smith's routine at -O3: its fixed-length loops (table rows, Horner chains, LU eliminations)
# are then unrolled and vectorised lane by lane; no reassociation (no fast math, no FMA), so
# the results are the same bits as at -O2 (checked over 214 coefficient sets), 6 % fewer
# instructions.
target_compile_options(mf_smith PRIVATE $<$<OR:$<CONFIG:RelWithDebInfo>,$<CONFIG:Release>>:-O3>)

add_library(mf_ring STATIC src/ring.cpp)
target_include_directories(mf_ring PUBLIC src)

add_library(mf_flutter STATIC src/flutter.cpp src/lapack.cpp)
target_include_directories(mf_flutter PUBLIC src)
target_link_libraries(mf_flutter PUBLIC ${LAPACK_LIBRARIES})

add_library(mf_deck STATIC src/deck.cpp src/deck_table.cpp src/deck_check.cpp src/deck_check_strips.cpp src/deck_cards.cpp
            src/deck_check_studies.cpp src/deck_cards_strips.cpp)
target_include_directories(mf_deck PUBLIC src)
target_link_libraries(mf_deck PUBLIC namelist)

add_library(mf_run STATIC src/analysis.cpp src/strips.cpp src/arrangement.cpp src/arrangement_search.cpp
            src/listing_arrangement.cpp src/arrangement_plots.cpp src/studies.cpp src/forced.cpp src/forced_rotor.cpp src/forced_study.cpp src/listing_forced.cpp src/forced_plots.cpp src/sweep.cpp src/listing.cpp src/listing_blade.cpp src/listing_strips.cpp src/pk.cpp src/pk_screen.cpp src/tables.cpp src/plots.cpp src/study_plots.cpp src/strip_plots.cpp src/vg_plots.cpp src/sweep_modes.cpp src/plot_labels.cpp
            src/locus_labels.cpp src/gnuplot.cpp)
target_include_directories(mf_run PUBLIC src)
target_link_libraries(mf_run PUBLIC mf_deck mf_smith mf_ring mf_flutter Threads::Threads)

# One run of decks (run.hpp), its files and its progress line.
target_sources(mf_run PRIVATE src/run.cpp src/files.cpp src/progress.cpp)
# The held-speed (IPK = 1) forced response, the panel series it shares with the p-k screen
# and the safeguarded secant it shares with pk.cpp.
target_sources(mf_run PRIVATE src/forced_pk.cpp src/panel_series.cpp src/fixed_point.cpp)

# Parts split off the files above along their seams (listing sections, locus
# pictures, value checks); the driver of each stays in its file.
target_sources(mf_run PRIVATE src/listing_sections.cpp src/plots_locus.cpp)
target_sources(mf_deck PRIVATE src/deck_values.cpp)
# SIGTERM or SIGINT during a run: the empty output directories it made are removed.
target_sources(mf_run PRIVATE src/interrupt.cpp)

# The items of a study over the ranks of an MPI job (README "Running on a
# cluster"); without MISTFLUT_MPI src/distributed.cpp is a one-rank stub.
option(MISTFLUT_MPI "Build mistflut with MPI (Open MPI): mpirun spreads the studies' items" OFF)
target_sources(mf_run PRIVATE src/distributed.cpp)
if(MISTFLUT_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  set_source_files_properties(src/distributed.cpp PROPERTIES COMPILE_DEFINITIONS MISTFLUT_MPI)
  target_link_libraries(mf_run PUBLIC MPI::MPI_CXX)
endif()

add_executable(mistflut src/main.cpp)
target_link_libraries(mistflut PRIVATE mf_run Boost::program_options)
target_compile_definitions(mistflut PRIVATE MISTFLUT_VERSION="${PROJECT_VERSION}")

add_subdirectory(tests)

# libFuzzer targets for the input readers (clang only; tests/fuzz/CMakeLists.txt).
option(MISTFLUT_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(MISTFLUT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
