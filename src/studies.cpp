// Monte Carlo mistuning, sweeps with flutter boundaries, and the
// frequency-consistent ring (studies.hpp). Each sample and sweep point is an
// independent run of the eigen driver, so results do not depend on the
// number of threads or the order in which they finish.
#include "studies.hpp"

#include "failure.hpp"
#include "forced_study.hpp"
#include "lapack.hpp"
#include "parallel.hpp"
#include "pk.hpp"
#include "progress.hpp"
#include "strips.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace mistflut {

namespace {

// Eigenvector of Z for the eigenvalue lambda by inverse iteration: one solve
// with Z - lambda (1 + 1e-10) I (LAPACK zgetrf/zgetrs) from a generic start
// leaves the other eigenvectors at 1e-10 relative to the gap, ample for the
// dominant nodal diameter.
std::vector<cplx> inverse_iteration(int n, std::vector<cplx> z_rowmajor, cplx lambda)
{
    // Column-major copy of Z - shift I (transpose of the row-major storage).
    LuFactors lu(n, std::vector<cplx>(static_cast<std::size_t>(n) * n));
    std::vector<cplx>& a = lu.a;
    const cplx shift = lambda * (1.0 + 1e-10) + 1e-14;
    for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
            a[static_cast<std::size_t>(k) * n + j] =
                z_rowmajor[static_cast<std::size_t>(j) * n + k];
    for (int j = 0; j < n; ++j) a[static_cast<std::size_t>(j) * n + j] -= shift;
    const int info = lu.factor("inverse iteration Z - lambda I", Singular::report);
    if (info > 0)
        a[static_cast<std::size_t>(info - 1) * n + (info - 1)] = 1e-300;  // exact eigenvalue
    std::vector<cplx> x(n, cplx(1.0, 0.0));
    for (int k = 0; k < n; ++k) x[k] = cplx(1.0 + 0.1 * k / n, 0.05 * k);  // generic start
    {
        lu.solve(x.data(), 1, "inverse iteration Z - lambda I");
        double big = 0.0;
        for (const cplx& v : x) big = std::max(big, std::abs(v));
        if (!(big > 0.0) || !std::isfinite(big))
            throw NumericalFailure("inverse iteration: vector not finite");
        for (cplx& v : x) v /= big;
    }
    return x;
}

// The least stable eigenvalue of Z (M N unknowns, n blades) and its nodal
// diameter.
LeastStable least_from_eigenvalues(int n, const std::vector<cplx>& z,
                                   const std::vector<cplx>& values, double fref_hz)
{
    // 1 + nu = eigenvalue; p = -nu/(1+nu).
    std::size_t best = 0;
    cplx best_p;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const cplx p = -(values[i] - 1.0) / values[i];
        if (i == 0 || p.imag() < best_p.imag() ||
            (p.imag() == best_p.imag() && p.real() < best_p.real())) {
            best = i;
            best_p = p;
        }
    }
    const FlutterMode m = flutter_mode_from_p(best_p, fref_hz);
    const int dim = static_cast<int>(values.size());  // M N unknowns
    const std::vector<double> h =
        harmonic_strengths(inverse_iteration(dim, z, values[best]), dim / n);
    const int r = static_cast<int>(std::max_element(h.begin(), h.end()) - h.begin()) + 1;
    return LeastStable{m.p.imag(), m.freq_hz, signed_nodal_diameter(r, n)};
}

// The report-form eigenproblem of case c with the coefficients and support
// of base (a Monte Carlo sample: only the blades differ).
FlutterResult flutter_input_eigen(const Case& c, const CaseResult& base)
{
    return flutter_eigen(case_flutter_input(c, base, base.support, 1.0));
}

// IPK = 1: the report form of a sample of base's case (its phases base's, the
// coefficients it shares: the follow reuses them and the screen's series
// starts from them, as analyse_case of the sample's case) with its NPK modes
// made consistent.
CaseResult consistent_sample(const Case& s, const CaseResult& base)
{
    CaseResult r;
    r.phases = base.phases;
    r.eigen = flutter_input_eigen(s, base);
    make_frequency_consistent(s, base.support, r);
    return r;
}

// The statistics of the samples' least damping (MonteCarloResult).
void summarise(MonteCarloResult& mc)
{
    std::vector<double> d;
    for (const LeastStable& s : mc.samples) d.push_back(s.min_damping);
    mc.mean = sample_mean(d);
    mc.stddev = sample_stddev(d);
    mc.stderr_mean = mc.stddev / std::sqrt(static_cast<double>(d.size()));
    std::sort(d.begin(), d.end());
    mc.p05 = percentile(d, 0.05);
    mc.p50 = percentile(d, 0.50);
    mc.p95 = percentile(d, 0.95);
    mc.unstable = 0;
    for (double v : d) mc.unstable += v < 0.0 ? 1 : 0;
    const long long n = static_cast<long long>(d.size());
    mc.flutter_probability = static_cast<double>(mc.unstable) / static_cast<double>(n);
    mc.flutter_interval = wilson_interval(mc.unstable, n);
}

}  // namespace

double sample_mean(const std::vector<double>& x)
{
    double sum = 0.0;
    for (double v : x) sum += v;
    return sum / static_cast<double>(x.size());
}

double sample_stddev(const std::vector<double>& x)
{
    if (x.size() < 2) return 0.0;
    const double mean = sample_mean(x);
    double ss = 0.0;
    for (double v : x) ss += (v - mean) * (v - mean);
    return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

double percentile(const std::vector<double>& ascending, double q)
{
    const std::size_t n = ascending.size();
    if (n == 1) return ascending[0];
    const double h = q * static_cast<double>(n - 1);
    const std::size_t lo = std::min(static_cast<std::size_t>(std::floor(h)), n - 1);
    const std::size_t hi = std::min(lo + 1, n - 1);
    return ascending[lo] + (h - static_cast<double>(lo)) * (ascending[hi] - ascending[lo]);
}

Interval wilson_interval(long long k, long long n, double z)
{
    const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = z * z;
    const double centre = p + z2 / (2.0 * nn);
    const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
    const double scale = 1.0 + z2 / nn;
    // Exact ends for k = 0 and k = n (the formula gives them up to rounding).
    return Interval{k == 0 ? 0.0 : (centre - half) / scale, k == n ? 1.0 : (centre + half) / scale};
}

std::uint64_t splitmix64(std::uint64_t x)
{
    std::uint64_t z = x + 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

std::vector<double> sample_normals(long long iseed, int sample, int count)
{
    std::mt19937_64 gen(splitmix64(splitmix64(static_cast<std::uint64_t>(iseed)) +
                                   static_cast<std::uint64_t>(sample)));
    const double two53 = 9007199254740992.0;
    std::vector<double> z;
    z.reserve(count + 1);
    while (static_cast<int>(z.size()) < count) {
        const double u1 = (static_cast<double>(gen() >> 11) + 1.0) / two53;
        const double u2 = static_cast<double>(gen() >> 11) / two53;
        const double rad = std::sqrt(-2.0 * std::log(u1));
        z.push_back(rad * std::cos(2.0 * pi * u2));
        z.push_back(rad * std::sin(2.0 * pi * u2));
    }
    z.resize(count);
    return z;
}

MonteCarloResult monte_carlo(const Case& c, const CaseResult& base, int nthreads)
{
    MonteCarloResult mc;
    const int n = c.nblade;
    mc.samples.resize(c.nmc);
    // Z = abar (Jbar + A) with abar = D + S, D the diagonal blade compliance (the only part a
    // sample changes) and S the support: Z = D (Jbar + A) + S (Jbar + A), the second term and
    // Jbar + A formed once, so a sample costs O(N^2) besides zgeev. IBLADE = 2: the same with
    // M N unknowns (the blade compliance is still diagonal, bending then torsion; only the
    // torsion part is sampled).
    FlutterInput unit = case_flutter_input(c, base, {}, 1.0);
    const int dim = n * unit.nmode;
    const std::size_t nn = static_cast<std::size_t>(dim) * dim;
    std::fill(unit.abar.begin(), unit.abar.end(), cplx(0.0, 0.0));
    for (int k = 0; k < dim; ++k) unit.abar[static_cast<std::size_t>(k) * dim + k] = 1.0;
    const std::vector<cplx> jpa = assemble_z(unit);  // Jbar + A
    std::vector<cplx> support_part(nn, cplx(0.0, 0.0));
    if (!base.support.empty()) {
        FlutterInput sup = unit;
        sup.abar = support_on_twist(c, base.support);
        support_part = assemble_z(sup);
    }
    auto sample = [&](int i) {
        const std::vector<double> z = sample_normals(c.iseed, i + 1, n);
        std::vector<double> gamma(n);
        for (int k = 0; k < n; ++k) {
            const double ratio = 1.0 + c.sigmaf * z[k];
            if (!(ratio > 0.0))
                throw NumericalFailure("Monte Carlo sample " + std::to_string(i + 1) +
                                       ": blade frequency ratio " + std::to_string(ratio) +
                                       " <= 0 (SIGMAF too large)");
            gamma[k] = ratio * ratio - 1.0;
        }
        const std::vector<cplx> d = blade_compliance_diagonal(c, gamma, 1.0);
        std::vector<cplx> zmat = support_part;
        for (int j = 0; j < dim; ++j)
            for (int k = 0; k < dim; ++k) {
                const std::size_t at = static_cast<std::size_t>(j) * dim + k;
                zmat[at] += d[j] * jpa[at];
            }
        for (const cplx& v : zmat)
            if (!std::isfinite(v.real()) || !std::isfinite(v.imag()))
                throw NumericalFailure("Monte Carlo sample " + std::to_string(i + 1) +
                                       ": Z has a non-finite entry");
        if (c.ipk == 1) {  // the sample's report form, then its NPK modes made consistent
            Case s = c;
            s.gamma = gamma;
            if (c.iblade == 3) s.gammam = modal_departures(c, gamma);
            mc.samples[i] = least_stable(consistent_sample(s, base));
            progress_step("Monte Carlo samples", c.nmc);
            return;
        }
        std::vector<cplx> values, vectors;
        complex_eigen(dim, zmat, false, values, vectors);
        mc.samples[i] = least_from_eigenvalues(n, zmat, values, c.fref_hz);
        progress_step("Monte Carlo samples", c.nmc);
    };
    auto pack = [&](int i, Bytes& b) { b.put(mc.samples[i]); };
    auto unpack = [&](int i, Bytes& b) { b.get(mc.samples[i]); };
    distributed_for(c.nmc, nthreads, sample, pack, unpack, {"Monte Carlo samples"});
    summarise(mc);
    Case tuned = c;
    std::fill(tuned.gamma.begin(), tuned.gamma.end(), 0.0);
    std::fill(tuned.gammam.begin(), tuned.gammam.end(), 0.0);
    if (c.ipk == 1) {
        mc.tuned = least_stable(consistent_sample(tuned, base));
        return mc;
    }
    const FlutterInput in = case_flutter_input(tuned, base, base.support, 1.0);
    const std::vector<cplx> zt = assemble_z(in);
    std::vector<cplx> values, vectors;
    complex_eigen(dim, zt, false, values, vectors);
    mc.tuned = least_from_eigenvalues(n, zt, values, c.fref_hz);
    return mc;
}

IterfResult iterate_frequency(const Case& c, const CaseResult& one_shot)
{
    IterfResult it;
    it.one_shot = least_stable(one_shot);
    double f = c.fring_hz;
    it.history_hz.push_back(f);
    CaseResult r = one_shot;
    for (int pass = 0; pass < 100; ++pass) {
        const double next = least_stable(r).freq_hz;
        it.history_hz.push_back(next);
        if (std::fabs(next - f) <= 1e-8 * std::fabs(f)) {
            it.consistent = r;
            it.converged = true;
            return it;
        }
        f = next;
        Case s = c;
        s.fring_hz = f;
        // Aerodynamics at fixed lam as the report; the ring and the damping
        // term move to f.
        r.support = support_compliance(s, f);
        r.eigen = flutter_eigen(case_flutter_input(s, r, r.support, f / c.fref_hz));
        if (c.ipk == 1) make_frequency_consistent(s, r.support, r, f / c.fref_hz);
    }
    throw NumericalFailure(
        "ITERF: the least stable frequency did not settle to 1e-8 in 100 passes"
        " (last " +
        std::to_string(f) + " Hz)");
}

Studies run_studies(const Case& c, const CaseResult& base, int nthreads)
{
    Studies st;
    if (c.nmc > 0 && c.sweep != "SIGMAF") {
        st.have_monte_carlo = true;
        st.monte_carlo = monte_carlo(c, base, nthreads);
    }
    if (!c.sweep.empty()) {
        st.have_sweep = true;
        st.sweep = sweep(c, base, nthreads);
    }
    if (c.iterf == 1) {
        st.have_iterf = true;
        st.iterf = iterate_frequency(c, base);
    }
    if (c.iforce == 1) st.forced = std::make_shared<ForcedStudy>(forced_study(c, base, nthreads));
    return st;
}

bool has_item_loops(const Case& c)
{
    return c.nmc > 0 || !c.sweep.empty() || c.iforce == 1 || c.iarr == 1 || c.iblade == 3;
}

}  // namespace mistflut
