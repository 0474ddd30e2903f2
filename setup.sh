#!/usr/bin/env bash
# mistflut set-up on Debian 12 (run as root, or with sudo available).
#   ./setup.sh run    install what is missing, build, run the report's reference deck
#   ./setup.sh test   install what is missing, build, run every test (ctest)
set -euo pipefail
cd "$(dirname "$0")"
what="${1:-run}"

packages="build-essential cmake liblapack-dev libblas-dev libboost-program-options-dev \
libgtest-dev libbenchmark-dev gfortran gnuplot-nox numdiff"
# test also runs the hardening checks: clang with libFuzzer (libclang-rt-14-dev,
# not pulled in by clang on Debian 12), cppcheck and clang-format.
if [ "$what" = test ]; then packages="$packages clang libclang-rt-14-dev cppcheck clang-format"; fi
# The MPI build (README "Running on a cluster"): test installs Open MPI, and
# build/ has MPI whenever Open MPI is there (its tests run in the ctest below).
if [ "$what" = test ]; then packages="$packages libopenmpi-dev openmpi-bin"; fi
missing=""
for p in $packages; do
  dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
done
if [ -n "$missing" ]; then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends $missing
fi

jobs=$(nproc 2>/dev/null || echo 2)
mpi=OFF; if command -v mpicxx >/dev/null 2>&1 && command -v mpirun >/dev/null 2>&1; then mpi=ON; fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMISTFLUT_MPI="$mpi"
# run needs the program alone; test builds everything (tests, benchmarks, listcmp)
if [ "$what" = run ]; then cmake --build build -j"$jobs" --target mistflut
else cmake --build build -j"$jobs"; fi

case "$what" in
  run)
    ./build/mistflut reference_cases/fig09_tp125.nml -o build/tp125.lst
    sed -n '/ SUMMARY/,$p' build/tp125.lst
    echo "(the whole listing of the report's test point 125, tuned, is in build/tp125.lst)"
    ;;
  test)
    ctest --test-dir build --output-on-failure -j"$jobs" | tee build/ctest.log

    # One brace style: every C++ source as .clang-format lays it out (a
    # difference fails the run; clang-format -i applies it).
    if [ -d .git ]; then sources=$(git ls-files '*.cpp' '*.hpp')
    else sources=$(find src namelist compare tests bench -name '*.cpp' -o -name '*.hpp'); fi
    # shellcheck disable=SC2086
    clang-format --dry-run -Werror $sources

    # Hardening (README, "Hardening"). 1. cppcheck: any finding fails the run;
    # each suppression is inline, with its reason.
    cppcheck --enable=warning,performance,portability --std=c++17 --inline-suppr \
      --library=googletest --error-exitcode=1 --quiet -j"$jobs" \
      -I src -I namelist src namelist compare tests

    # 2. The suite again under AddressSanitizer (with leak detection) and
    # UndefinedBehaviorSanitizer (first report fatal). No benchmarks there.
    # Three tests are left to the ordinary run, each because it repeats code
    # the sanitized suite already runs, at a cost it multiplies by three to
    # five under the sanitizers: the card-form twin of the arrangement case
    # (the search is regression.arrange_tp125; its one extra card is in the
    # catalogue and the unit tests), every reference case drawn by gnuplot
    # (the picture scripts are written, and checked, by the DrawnPictures and
    # Plots unit tests), and the progress line on a pseudo-terminal (three
    # runs of 4.6 s each, made long on purpose; progress.cpp is unit-tested).
    # Each GoogleTest executable runs there as four shards (tests/mf_test.cmake):
    # one process per shard instead of one per case (a start costs about 0.2 s
    # under the sanitizers); the drawn-pictures case is left out by its filter.
    asan_skip='^(regression[.]twin[.]arrange_tp125|badinput[.]progress_terminal)$'
    asan_gtest_skip='Plots.EveryReferenceCasePictureFromTheBinary'
    # Line tables only (-g1): the sanitizers' reports keep file and line, and
    # the build, the longest step of the run, takes a fifth less. The test
    # sources themselves at -O0 (the code they test keeps -O2): measured here,
    # the 32 test sources built in 1.5 min instead of about 5, the sanitized
    # suite ran 15 s longer.
    cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMISTFLUT_SANITIZE=ON \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
      -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=TRUE -DMISTFLUT_MPI=OFF \
      -DMISTFLUT_TESTS_PER_EXECUTABLE=ON -DMISTFLUT_GTEST_SKIP="$asan_gtest_skip" \
      -DMISTFLUT_TEST_COMPILE_OPTIONS=-O0
    cmake --build build-asan -j"$jobs"
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      ctest --test-dir build-asan --output-on-failure -j"$jobs" -E "$asan_skip"

    # 3. libFuzzer on the input readers, 60 s each, the three at once (each
    # from its committed seed corpus and dictionary of deck tokens; new inputs
    # go to a scratch directory).
    # A crash, leak, out-of-memory or an input taking over 10 s fails the run;
    # the input is kept as build-fuzz/artifacts/<target>-crash-... to add to
    # tests/fuzz/corpus_<target>/ once fixed.
    CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
      -DMISTFLUT_FUZZ=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=TRUE
    cmake --build build-fuzz -j"$jobs" --target fuzz_namelist fuzz_cards fuzz_deck
    mkdir -p build-fuzz/artifacts
    pids=""
    for t in namelist cards deck; do
      rm -rf "build-fuzz/work_$t"; mkdir -p "build-fuzz/work_$t"
      ./build-fuzz/tests/fuzz/fuzz_$t -max_total_time=60 -rss_limit_mb=2048 -timeout=10 \
        -dict="tests/fuzz/$t.dict" -artifact_prefix="build-fuzz/artifacts/$t-" \
        "build-fuzz/work_$t" "tests/fuzz/corpus_$t" \
        >"build-fuzz/fuzz_$t.log" 2>&1 &
      pids="$pids $!:$t"
    done
    fuzz_failed=""
    for p in $pids; do
      if wait "${p%%:*}"; then
        tail -n 1 "build-fuzz/fuzz_${p#*:}.log"
      else
        tail -n 40 "build-fuzz/fuzz_${p#*:}.log"; fuzz_failed="$fuzz_failed ${p#*:}"
      fi
    done
    if [ -n "$fuzz_failed" ]; then
      echo "fuzzing failed:$fuzz_failed (inputs in build-fuzz/artifacts/)" >&2; exit 1
    fi
    # Closing line: the ordinary suite's count (the sanitizer run repeats it).
    total=$(sed -n 's/.*tests failed out of \([0-9]*\).*/\1/p' build/ctest.log | tail -n 1)
    echo "summary: ${total:-0} passed, 0 failed"
    ;;
  *)
    echo "usage: $0 run|test" >&2; exit 2 ;;
esac
