// Benchmarks of the eigen driver (report Appendix A Eq. 21; docs/theory.md §6):
// a bare zgeev on a 38 x 38 complex matrix (TP125's 38 blades), eigenvalues
// only and with right eigenvectors, and flutter_eigen for 38 blades with
// support and aerodynamics for each vectors setting (0 none, 1 least stable, 2 all);
// the same for bending-torsion blades (IBLADE = 2, docs/theory.md §8.1): 76 unknowns;
// and one evaluation of the arrangement search's objective beside them.
// The matrix is a fixed random one (std::mt19937_64, seed 38), the same on
// every platform.
#include "analysis.hpp"
#include "arrangement.hpp"
#include "flutter.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

using mistflut::cplx;

namespace {

constexpr int nblade = 38;

double uniform(std::mt19937_64& gen, double lo, double hi)
{
    return lo + (hi - lo) * (static_cast<double>(gen() >> 11) * 0x1p-53);
}

// A mistuned wheel: gamma in +-0.05, J/J0 in [0.95, 1.05], g in [0, 0.01],
// a symmetric circulant support of size 0.02, C_M in the unit square.
mistflut::FlutterInput wheel(int vectors)
{
    std::mt19937_64 gen(38);
    const int n = nblade;
    mistflut::FlutterInput in;
    in.nblade = n;
    in.abar.assign(static_cast<std::size_t>(n) * n, cplx(0.0, 0.0));
    std::vector<double> support(n, 0.0);
    for (int m = 0; 2 * m <= n; ++m) support[m] = support[(n - m) % n] = uniform(gen, -0.02, 0.02);
    for (int k = 0; k < n; ++k) {
        const double gamma = uniform(gen, -0.05, 0.05), jrat = uniform(gen, 0.95, 1.05);
        const double g = uniform(gen, 0.0, 0.01);
        in.jrat.push_back(jrat);
        in.cm.push_back(cplx(uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0)));
        for (int l = 0; l < n; ++l) in.abar[k * n + l] = support[((k - l) % n + n) % n];
        in.abar[k * n + k] += 1.0 / (jrat * (1.0 + gamma) * cplx(1.0, g / std::sqrt(1.0 + gamma)));
    }
    in.mu = 0.2;
    in.reduced_frequency = 1.79;
    in.fref_hz = 1098.0;
    in.vectors = vectors;
    return in;
}

void BM_zgeev(benchmark::State& state)
{
    const bool want_vectors = state.range(0) != 0;
    const std::vector<cplx> z = mistflut::assemble_z(wheel(0));
    std::vector<cplx> values, vectors;
    for (auto _ : state) {
        mistflut::complex_eigen(nblade, z, want_vectors, values, vectors);
        benchmark::DoNotOptimize(values.data());
        benchmark::ClobberMemory();
    }
    state.SetLabel(want_vectors ? "38x38, JOBVR=V" : "38x38, JOBVR=N");
}
BENCHMARK(BM_zgeev)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_assemble_z(benchmark::State& state)
{
    const mistflut::FlutterInput in = wheel(0);
    for (auto _ : state) {
        std::vector<cplx> z = mistflut::assemble_z(in);
        benchmark::DoNotOptimize(z.data());
    }
    state.SetLabel("38 blades");
}
BENCHMARK(BM_assemble_z)->Unit(benchmark::kMicrosecond);

void BM_flutter_eigen(benchmark::State& state)
{
    const mistflut::FlutterInput in = wheel(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        mistflut::FlutterResult r = mistflut::flutter_eigen(in);
        benchmark::DoNotOptimize(r.modes.data());
    }
    state.SetLabel("38 blades, vectors=" + std::to_string(state.range(0)));
}
BENCHMARK(BM_flutter_eigen)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// The wheel with bending-torsion blades: two unknowns per blade (h, alpha),
// mass blocks with x_a = 0.03, r_a = 0.27, bending compliance with sigma =
// 0.44 and its own scatter, loads from random coefficients per mode pair.
mistflut::FlutterInput bending_torsion_wheel(int vectors)
{
    const mistflut::FlutterInput t = wheel(vectors);
    std::mt19937_64 gen(76);
    const int n = nblade, dim = 2 * n;
    mistflut::FlutterInput in = t;
    in.nmode = 2;
    in.cm.clear();
    in.abar.assign(static_cast<std::size_t>(dim) * dim, cplx(0.0, 0.0));
    const double ra2 = 0.27 * 0.27, xa = 0.03, sigma = 0.44;
    for (int k = 0; k < n; ++k) {
        const double gb = uniform(gen, -0.05, 0.05);
        in.abar[k * dim + k] = ra2 / (t.jrat[k] * sigma * sigma * (1.0 + gb));
        for (int l = 0; l < n; ++l) in.abar[(n + k) * dim + n + l] = t.abar[k * n + l];
        for (double v : {1.0 / ra2, xa / ra2, xa / ra2, 1.0}) in.mass.push_back(t.jrat[k] * v);
    }
    for (int i = 0; i < 4 * n; ++i)
        in.qaero.push_back(cplx(uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0)));
    return in;
}

void BM_flutter_eigen_bending_torsion(benchmark::State& state)
{
    const mistflut::FlutterInput in = bending_torsion_wheel(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        mistflut::FlutterResult r = mistflut::flutter_eigen(in);
        benchmark::DoNotOptimize(r.modes.data());
    }
    state.SetLabel("38 blades x 2 (IBLADE = 2), vectors=" + std::to_string(state.range(0)));
}
BENCHMARK(BM_flutter_eigen_bending_torsion)->Arg(0)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_zgeev_bending_torsion(benchmark::State& state)
{
    const std::vector<cplx> z = mistflut::assemble_z(bending_torsion_wheel(0));
    std::vector<cplx> values, vectors;
    for (auto _ : state) {
        mistflut::complex_eigen(2 * nblade, z, false, values, vectors);
        benchmark::DoNotOptimize(values.data());
        benchmark::ClobberMemory();
    }
    state.SetLabel("76x76, JOBVR=N");
}
BENCHMARK(BM_zgeev_bending_torsion)->Unit(benchmark::kMicrosecond);

// The arrangement search's evaluation (src/arrangement.cpp, docs/theory.md
// §8.4): the least damping of one arrangement of 38 blades, cycling through
// 64 random arrangements; the wheel's blades, C_M and support as a case
// (IAERO = 2, IMECH = 3 circulant ASUP), and for Arg 2 bending-torsion blades
// (IBLADE = 2, IAERO = 3, 76 unknowns). Its ratio to BM_arrangement_zgeev
// (bare eigenvalue-only zgeev on the Z of the same arrangements) is the cost
// of one evaluation in zgeev solves (the target is at most 1.2).
mistflut::Case wheel_case(int iblade)
{
    std::mt19937_64 gen(38);
    const int n = nblade;
    mistflut::Case c;
    c.nblade = n;
    c.fref_hz = 1098.0;
    c.rfreq = 1.79;
    c.amu = 0.2;
    c.iaero = iblade == 2 ? 3 : 2;
    c.eta = 0.4;
    c.imech = 3;
    std::vector<double> support(n, 0.0);
    for (int m = 0; 2 * m <= n; ++m) support[m] = support[(n - m) % n] = uniform(gen, -0.02, 0.02);
    for (int k = 0; k < n; ++k)
        for (int l = 0; l < n; ++l) c.asup.push_back(support[((k - l) % n + n) % n]);
    auto random_cplx = [&]() { return cplx(uniform(gen, -1.0, 1.0), uniform(gen, -1.0, 1.0)); };
    for (int k = 0; k < n; ++k) {
        c.gamma.push_back(uniform(gen, -0.05, 0.05));
        c.jrat.push_back(uniform(gen, 0.95, 1.05));
        c.dpi.push_back(uniform(gen, 0.0, 0.01));
        c.cmeta.push_back(random_cplx());
        if (iblade != 2) continue;
        c.gammab.push_back(uniform(gen, -0.05, 0.05));
        c.dpib.push_back(uniform(gen, 0.0, 0.01));
        for (auto* v : {&c.cfa, &c.cma, &c.cfq, &c.cmq}) v->push_back(0.3 * random_cplx());
    }
    if (iblade == 2) {
        c.cmeta.clear();
        c.iblade = 2;
        c.fbend_hz = 0.44 * c.fref_hz;
        c.xalpha = 0.03;
        c.ralpha = 0.27;
    }
    return c;
}

void BM_arrangement_evaluation(benchmark::State& state)
{
    const mistflut::Case c = wheel_case(static_cast<int>(state.range(0)));
    const mistflut::CaseResult base = mistflut::analyse_case(c);
    const mistflut::ArrangementObjective f = mistflut::least_damping_objective(c, base);
    std::vector<mistflut::Arrangement> orders;
    for (int s = 1; s <= 64; ++s) orders.push_back(mistflut::random_arrangement(1, s, nblade));
    std::size_t i = 0;
    for (auto _ : state) {
        double d = f(orders[i++ % orders.size()]);
        benchmark::DoNotOptimize(d);
    }
    state.SetLabel(state.range(0) == 2 ? "38 blades x 2 (IBLADE = 2), 76x76" : "38 blades, 38x38");
}
BENCHMARK(BM_arrangement_evaluation)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// The reference for BM_arrangement_evaluation: bare eigenvalue-only zgeev on
// the Z of the same 64 arrangements (assembled by the eigen driver beforehand).
void BM_arrangement_zgeev(benchmark::State& state)
{
    const mistflut::Case c = wheel_case(static_cast<int>(state.range(0)));
    const mistflut::CaseResult base = mistflut::analyse_case(c);
    std::vector<std::vector<cplx>> zs;
    for (int s = 1; s <= 64; ++s) {
        const mistflut::Case a =
            mistflut::arranged_case(c, mistflut::random_arrangement(1, s, nblade));
        zs.push_back(
            mistflut::assemble_z(mistflut::flutter_input(a, base.phases, base.support, 1.0)));
    }
    const int dim = static_cast<int>(std::sqrt(static_cast<double>(zs[0].size())) + 0.5);
    std::vector<cplx> values, vectors;
    std::size_t i = 0;
    for (auto _ : state) {
        mistflut::complex_eigen(dim, zs[i++ % zs.size()], false, values, vectors);
        benchmark::DoNotOptimize(values.data());
        benchmark::ClobberMemory();
    }
    state.SetLabel(state.range(0) == 2 ? "76x76, JOBVR=N, same Z" : "38x38, JOBVR=N, same Z");
}
BENCHMARK(BM_arrangement_zgeev)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
