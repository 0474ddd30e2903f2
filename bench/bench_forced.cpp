// Cost of one amplification-factor sample of a 38-blade rotor (the forced
// response's Monte Carlo and worst-case search, src/forced_rotor.cpp) against
// one bare zgeev with right vectors of the same size: the budget is 2 zgeev.
// The rotor is TP125-like, supplied C_M(eta) (no Smith's routine in the loop),
// loss factor 0.0044 and 1 % frequency scatter.
#include "forced.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

using mistflut::cplx;

namespace {

constexpr int nblade = 38;

mistflut::Case rotor()
{
    mistflut::Case c;
    c.number = 1;
    c.nblade = nblade;
    c.fref_hz = 1098.0;
    c.iaero = 2;
    c.rfreq = 1.79;
    c.amu = 0.76;
    c.gamma.assign(nblade, 0.0);
    c.dpi.assign(nblade, 0.0044);
    c.jrat.assign(nblade, 1.0);
    for (int r = 1; r <= nblade; ++r) {
        const double b = 2.0 * mistflut::pi * r / nblade;
        c.cmeta.push_back(cplx(-0.3 + 0.1 * std::cos(b), -0.05 + 0.03 * std::sin(b)));
    }
    c.iforce = 1;
    c.eo = 3;
    return c;
}

std::vector<double> scatter()
{
    std::mt19937_64 gen(38);
    std::normal_distribution<double> z(0.0, 0.01);
    std::vector<double> g(nblade);
    for (double& v : g) v = std::pow(1.0 + z(gen), 2) - 1.0;
    return g;
}

void BM_zgeev_right_vectors(benchmark::State& state)
{
    const mistflut::Case c = rotor();
    const mistflut::CaseResult base = mistflut::analyse_case(c);
    const mistflut::SampleSystem sys(c, base);
    std::vector<cplx> z, g, values, vectors;
    sys.build(scatter(), z, g);
    for (auto _ : state) {
        mistflut::complex_eigen(nblade, z, true, values, vectors);
        benchmark::DoNotOptimize(values.data());
        benchmark::ClobberMemory();
    }
    state.SetLabel("38x38, JOBVR=V");
}
BENCHMARK(BM_zgeev_right_vectors)->Unit(benchmark::kMicrosecond);

void BM_amplification_sample(benchmark::State& state)
{
    mistflut::Case c = rotor();
    const mistflut::CaseResult base = mistflut::analyse_case(c);
    const double tuned = mistflut::tuned_peak(c, base).peak.amp;
    const mistflut::SampleSystem sys(c, base);
    const std::vector<double> gamma = scatter();
    for (auto _ : state) {
        const mistflut::Amplification a = mistflut::sample_amplification(sys, c, gamma, tuned);
        benchmark::DoNotOptimize(a.af);
    }
    state.SetLabel("38 blades: Z, zgeev JOBVL=JOBVR=V, modal sum, 38 located peaks");
}
BENCHMARK(BM_amplification_sample)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
