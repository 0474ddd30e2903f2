// Benchmarks of the modal blade on strips (IBLADE = 3, src/strips.cpp): a
// 10-strip, 2-mode, 38-blade fan (tip strip TP125, inner strips as
// reference_cases/strip_fan.nml's rule) in the report form with converged
// coefficients, on one thread, in its parts: the strips' coefficients (380
// Smith solves), the assembly of Z (generalised loads and the 76 x 76
// matrix), the eigenvalues with vectors, and the whole analyse_case. The
// issue's figure: the whole case in at most 1 s on one core.
#include "analysis.hpp"
#include "deck.hpp"
#include "flutter.hpp"
#include "strips.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <sstream>

using namespace mistflut;

namespace {

Case ten_strip_fan()
{
    std::ostringstream s;
    s << "TEN STRIPS\n&CASE NBLADE = 38, FREF = 1098., IBLADE = 3, NSTRIP = 10, NMODE = 2,"
         " ICONV = 1, FMODE = 350., 1098., GMASS = 0.0285, 6.6E-5,\n";
    for (int j = 1; j <= 10; ++j) {
        const double x = (j - 0.5) / 10, f = 0.5 + 0.5 * x;
        const double mach = 0.795 * std::sqrt((0.25 + f * f) / 1.25);
        s << " SDR(" << j << ") = 0.025, SCHORD(" << j << ") = 0.1016, SRHO(" << j
          << ") = 1.2, SSOVERC(" << j << ") = " << 0.8134 * f << ", SSTAGGR(" << j
          << ") = " << 29.75 + (1 - f) * 40 << ", SMACH(" << j << ") = " << mach << ", SRFREQ(" << j
          << ") = " << 1.79 * 0.795 / mach << ", SETA(" << j << ") = 0.44, QMODE(" << j
          << ",1) = " << x * x << ", AMODE(" << j << ",2) = " << std::sin(3.14159265 * x / 2)
          << ",\n";
    }
    s << " /\n";
    return read_deck(s.str(), "bench", 1).at(0);
}

void BM_strip_coefficients(benchmark::State& state)
{
    const Case c = ten_strip_fan();
    for (auto _ : state) benchmark::DoNotOptimize(strip_aerodynamics(c, 1.0, 1));
}
BENCHMARK(BM_strip_coefficients)->Unit(benchmark::kMillisecond);

void BM_strip_assembly(benchmark::State& state)
{
    const Case c = ten_strip_fan();
    const std::vector<std::vector<PhaseResult>> strips = strip_aerodynamics(c, 1.0, 1);
    for (auto _ : state)
        benchmark::DoNotOptimize(assemble_z(strip_flutter_input(c, strips, 1.0, 1.0)));
}
BENCHMARK(BM_strip_assembly)->Unit(benchmark::kMillisecond);

void BM_strip_eigenvalues(benchmark::State& state)
{
    const Case c = ten_strip_fan();
    const FlutterInput in = strip_flutter_input(c, strip_aerodynamics(c, 1.0, 1), 1.0, 1.0);
    const std::vector<cplx> z = assemble_z(in);
    for (auto _ : state) benchmark::DoNotOptimize(eigen_of(in, z));
}
BENCHMARK(BM_strip_eigenvalues)->Unit(benchmark::kMillisecond);

void BM_strip_case(benchmark::State& state)
{
    const Case c = ten_strip_fan();
    for (auto _ : state) benchmark::DoNotOptimize(analyse_case(c, nullptr, 1));
}
BENCHMARK(BM_strip_case)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
