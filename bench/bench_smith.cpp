// Timing of Smith's coefficients for the 38 TP125 phases (reference deck: s/c 0.8134,
// xi = 60.25 deg, M 0.795, lam 1.79), legacy NCOLL = 4, 5 and converged to atol 1e-8; one
// phase of a large-gap cascade (s/c = 100, the isolated-aerofoil check of test_smith_checks:
// ~830 explicit modes a side, long-double tail); the two hard points of the converged
// solution, 8 phases each (M = 0.9 with lam = 4 at s/c 1, STAGGR 40; s/c = 0.3 at STAGGR = 10,
// M 0 and M 0.9, lam 1.5: the neighbour's leading edge 0.052 chord off the blade); and, opt-in
// (--benchmark_filter=DomainGrid), the whole 240-point domain grid (M 0 to 0.95, s/c 0.3 to
// 1.2, STAGGR 10 to 70, lam 0.3 to 4, 8 phases each), which counts the points that fail.
// Figures (callgrind instructions per pass, tables built; docs/theory.md §4.14 Cost, §4.16):
// Tp125Converged 107.0 M -> 60.2 M -> 45.9 M (7.6 ms -> 5.2 ms -> 3.65 ms of CPU on one core,
// the other core busy; the aim is 4 ms), Tp125Legacy/5 97.7 M -> 43.2 M, /4 108.5 M -> 47.9 M,
// HardHighMach 74.7 M -> 40.3 M, HardTightStagger/0 3.57 G -> 2.31 G (/90: 2.8-3.4 s of CPU
// either way); LargeGapPhase (one phase again and again, so its shared long-double tail sums
// are computed once) converged 3.06 ms -> 0.58 ms, legacy 4.24 ms -> 1.76 ms. The coefficients
// within 5e-13 of the earlier revisions at TP125 and the hard points.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "smith.hpp"

namespace {

mistflut::Cascade tp125()
{
    mistflut::Cascade c;
    c.gap_chord = 0.8134;
    c.stagger_xi = (90.0 - 29.75) * 3.14159265358979323846 / 180.0;
    c.mach = 0.795;
    c.reduced_frequency = 1.79;
    return c;
}

void run(benchmark::State& state, const mistflut::SmithOptions& o)
{
    const mistflut::Cascade c = tp125();
    for (auto _ : state) {
        for (int r = 0; r < 38; ++r) {
            const mistflut::SmithResult s =
                mistflut::smith_coefficients(c, 2.0 * 3.14159265358979323846 * r / 38.0, o);
            benchmark::DoNotOptimize(s.c.cma);
        }
    }
}

void BM_Tp125Legacy(benchmark::State& state)
{
    mistflut::SmithOptions o;
    o.ncoll = int(state.range(0));
    run(state, o);
}
BENCHMARK(BM_Tp125Legacy)->Arg(4)->Arg(5)->Unit(benchmark::kMillisecond);

void BM_Tp125Converged(benchmark::State& state)
{
    mistflut::SmithOptions o;
    o.converged = true;
    o.atol = 1e-8;
    run(state, o);
}
BENCHMARK(BM_Tp125Converged)->Unit(benchmark::kMillisecond);

// s/c = 100, xi = 30 deg, M = 0, lam = 1, beta = 1 rad.
void BM_LargeGapPhase(benchmark::State& state)
{
    mistflut::Cascade c;
    c.gap_chord = 100.0;
    c.stagger_xi = 30.0 * 3.14159265358979323846 / 180.0;
    c.mach = 0.0;
    c.reduced_frequency = 1.0;
    mistflut::SmithOptions o;
    o.converged = state.range(0) != 0;
    for (auto _ : state) {
        const mistflut::SmithResult s = mistflut::smith_coefficients(c, 1.0, o);
        benchmark::DoNotOptimize(s.c.cma);
    }
}
BENCHMARK(BM_LargeGapPhase)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

mistflut::Cascade cascade(double gap, double staggr_deg, double mach, double lam)
{
    mistflut::Cascade c;
    c.gap_chord = gap;
    c.stagger_xi = (90.0 - staggr_deg) * 3.14159265358979323846 / 180.0;
    c.mach = mach;
    c.reduced_frequency = lam;
    return c;
}

// 8 phases 2 pi r/8 + 0.05, converged to 1e-8; counter: largest series length.
void converged_phases(benchmark::State& state, const mistflut::Cascade& c)
{
    mistflut::SmithOptions o;
    o.converged = true;
    int terms = 0;
    for (auto _ : state) {
        for (int r = 0; r < 8; ++r) {
            const mistflut::SmithResult s =
                mistflut::smith_coefficients(c, 2.0 * 3.14159265358979323846 * r / 8.0 + 0.05, o);
            terms = std::max(terms, s.terms);
            benchmark::DoNotOptimize(s.c.cma);
        }
    }
    state.counters["max_terms"] = terms;
}

void BM_HardHighMach(benchmark::State& state)
{
    converged_phases(state, cascade(1.0, 40.0, 0.9, 4.0));
}
BENCHMARK(BM_HardHighMach)->Unit(benchmark::kMillisecond);

void BM_HardTightStagger(benchmark::State& state)
{
    converged_phases(state, cascade(0.3, 10.0, state.range(0) / 100.0, 1.5));
}
BENCHMARK(BM_HardTightStagger)->Arg(0)->Arg(90)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_DomainGrid(benchmark::State& state)
{
    int failed = 0;
    for (auto _ : state) {
        failed = 0;
        for (double mach : {0.0, 0.5, 0.8, 0.9, 0.95})
            for (double gap : {0.3, 0.6, 1.2})
                for (double staggr : {10.0, 30.0, 50.0, 70.0})
                    for (double lam : {0.3, 1.0, 1.5, 4.0}) {
                        bool ok = true;
                        for (int r = 0; r < 8 && ok; ++r) {
                            mistflut::SmithOptions o;
                            o.converged = true;
                            try {
                                mistflut::smith_coefficients(
                                    cascade(gap, staggr, mach, lam),
                                    2.0 * 3.14159265358979323846 * r / 8.0 + 0.05, o);
                            } catch (const std::exception&) {
                                ok = false;
                            }
                        }
                        if (!ok) ++failed;
                    }
    }
    state.counters["failed_points"] = failed;
}
BENCHMARK(BM_DomainGrid)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv)
{
    // The domain grid takes minutes: left out unless a --benchmark_filter is given.
    bool named = false;
    for (int i = 1; i < argc; ++i)
        named = named || std::string(argv[i]).find("--benchmark_filter") == 0;
    std::vector<char*> args(argv, argv + argc);
    std::string skip = "--benchmark_filter=-BM_DomainGrid";
    if (!named) args.push_back(&skip[0]);
    int n = int(args.size());
    benchmark::Initialize(&n, args.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
