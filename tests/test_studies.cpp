// Tests of the studies beyond the report (src/studies.cpp): Monte Carlo
// mistuning, sweeps with flutter boundaries, the frequency-consistent ring.
// The aerodynamics are supplied (IAERO = 2 or 3) so that these tests do not
// depend on Smith's routine; each expected value is computed here by an
// independent route (own assembly, own generator, own bisection, Eq. 3).
#include "analysis.hpp"
#include "listing.hpp"
#include "studies.hpp"

#include "boundary_bisection.hpp"
#include "tables.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace mistflut;

namespace {

// A 12-blade case with supplied C_M(eta): a smooth curve in beta whose
// imaginary part is slightly positive (tuned flutter) near beta = 120 deg
// and negative elsewhere, so that mistuning decides the verdict.
Case cmeta_case(int n = 12)
{
    Case c;
    c.number = 1;
    c.title = "SUPPLIED CMETA";
    c.nblade = n;
    c.fref_hz = 1000.0;
    c.iaero = 2;
    c.rfreq = 1.0;
    c.amu = 0.05;
    c.gamma.assign(n, 0.0);
    c.dpi.assign(n, 0.0);
    c.jrat.assign(n, 1.0);
    for (int r = 1; r <= n; ++r) {
        const double b = 2.0 * pi * r / n;
        c.cmeta.push_back(
            cplx(-0.3 + 0.1 * std::cos(b), -0.05 + 0.07 * std::cos(b - 2.0 * pi / 3.0)));
    }
    return c;
}

// Straightforward eigenvalues of Z = abar (Jbar + (mu/lam^2) E C E^-1) with
// the plain triple product, for the test's own Monte Carlo.
double own_min_damping(const Case& c, const std::vector<double>& gamma)
{
    const int n = c.nblade;
    std::vector<cplx> e(n * n), einv(n * n), z(n * n, 0.0);
    for (int k = 1; k <= n; ++k)
        for (int r = 1; r <= n; ++r) {
            e[(k - 1) * n + (r - 1)] = std::polar(1.0, k * 2.0 * pi * r / n);
            einv[(r - 1) * n + (k - 1)] = std::conj(e[(k - 1) * n + (r - 1)]) / double(n);
        }
    const double scale = c.amu / (c.rfreq * c.rfreq);
    for (int j = 0; j < n; ++j)
        for (int l = 0; l < n; ++l) {
            cplx a = 0.0;
            for (int r = 0; r < n; ++r) a += e[j * n + r] * c.cmeta[r] * einv[r * n + l];
            a *= scale;
            if (j == l) a += c.jrat[j];
            // abar is diagonal here (no support): 1/((J)(1+gamma)(1 + i g/sqrt(1+gamma)))
            const cplx abar = 1.0 /
                (c.jrat[j] * (1.0 + gamma[j]) * cplx(1.0, c.dpi[j] / std::sqrt(1.0 + gamma[j])));
            z[j * n + l] = abar * a;
        }
    std::vector<cplx> values, vectors;
    complex_eigen(n, z, false, values, vectors);
    double least = 1e300;
    for (const cplx& lam : values) least = std::min(least, (-(lam - 1.0) / lam).imag());
    return least;
}

}  // namespace

// Expected: a plain Monte Carlo written here (its own assembly with the O(N^3)
// triple product, std::minstd_rand with the Marsaglia polar method, so a
// different stream of the same distribution). Two independent estimates of
// one mean differ by less than 4 combined standard errors with probability
// > 0.9999; likewise the flutter probabilities with binomial errors.
TEST(MonteCarlo, AgreesWithAStraightforwardMonteCarlo)
{
    Case c = cmeta_case();
    c.nmc = 400;
    c.sigmaf = 0.002;  // P(flutter) about 0.3 for this case: both outcomes occur
    c.iseed = 7;
    const CaseResult base = analyse_case(c);
    const MonteCarloResult mc = monte_carlo(c, base, 2);

    std::minstd_rand gen(12345);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto polar_normal = [&]() {
        for (;;) {
            const double x = u(gen), y = u(gen), s = x * x + y * y;
            if (s > 0.0 && s < 1.0) return x * std::sqrt(-2.0 * std::log(s) / s);
        }
    };
    const int m = 400;
    double sum = 0.0, ss = 0.0;
    int unstable = 0;
    std::vector<double> d;
    for (int i = 0; i < m; ++i) {
        std::vector<double> gamma(c.nblade);
        for (double& g : gamma) {
            const double ratio = 1.0 + c.sigmaf * polar_normal();
            g = ratio * ratio - 1.0;
        }
        const double v = own_min_damping(c, gamma);
        d.push_back(v);
        sum += v;
        unstable += v < 0.0;
    }
    const double mean = sum / m;
    for (double v : d) ss += (v - mean) * (v - mean);
    const double se = std::sqrt(ss / (m - 1) / m);
    const double p = double(unstable) / m;
    const double pse = std::sqrt(p * (1 - p) / m);
    const double mc_pse = std::sqrt(mc.flutter_probability * (1 - mc.flutter_probability) / m);
    EXPECT_LT(std::fabs(mc.mean - mean), 4.0 * std::hypot(se, mc.stderr_mean));
    EXPECT_LT(std::fabs(mc.flutter_probability - p), 4.0 * std::hypot(pse, mc_pse) + 1e-12);
    // The 95 % interval holds the estimate of its own samples.
    EXPECT_EQ(mc.unstable, static_cast<int>(std::lround(mc.flutter_probability * m)));
    EXPECT_LE(mc.flutter_interval.lower, mc.flutter_probability);
    EXPECT_GE(mc.flutter_interval.upper, mc.flutter_probability);
    // The case must exercise both outcomes, or the probability test is empty.
    EXPECT_GT(p, 0.02);
    EXPECT_LT(p, 0.98);
}

// Expected: sample_normals is the documented transform (studies.hpp); its
// first moments over 200000 draws are those of N(0,1) to 5 standard errors
// (mean se 1/sqrt(n) = 0.0022, variance se sqrt(2/n) = 0.0032).
TEST(MonteCarlo, NormalsHaveUnitVariance)
{
    double s1 = 0.0, s2 = 0.0;
    const int samples = 2000, per = 100;
    for (int i = 1; i <= samples; ++i)
        for (double z : sample_normals(1, i, per)) {
            s1 += z;
            s2 += z * z;
        }
    const double n = double(samples) * per;
    EXPECT_LT(std::fabs(s1 / n), 5.0 / std::sqrt(n));
    EXPECT_LT(std::fabs(s2 / n - 1.0), 5.0 * std::sqrt(2.0 / n));
}

// Expected: every sample is an independent function of (ISEED, sample), so
// the CSV is byte-identical for 1 and 2 threads and from run to run.
TEST(MonteCarlo, ByteIdenticalForAnyThreadCount)
{
    Case c = cmeta_case();
    c.nmc = 64;
    c.sigmaf = 0.02;
    const CaseResult base = analyse_case(c);
    Studies one, two, again;
    one.have_monte_carlo = two.have_monte_carlo = again.have_monte_carlo = true;
    one.monte_carlo = monte_carlo(c, base, 1);
    two.monte_carlo = monte_carlo(c, base, 2);
    again.monte_carlo = monte_carlo(c, base, 2);
    const auto a = study_tables(c, one), b = study_tables(c, two), d = study_tables(c, again);
    ASSERT_EQ(a.count("case01_montecarlo.csv"), 1u);
    EXPECT_EQ(a.at("case01_montecarlo.csv"), b.at("case01_montecarlo.csv"));
    EXPECT_EQ(a.at("case01_montecarlo.csv"), d.at("case01_montecarlo.csv"));
}

// Expected: the boundary in AMU equals the zero of the least damping found by
// this test's own bisection on single runs of analyse_case (60 halvings of the
// bracketing sweep interval), to the 1e-6 the sweep promises.
TEST(Sweep, BoundaryEqualsOwnBisection)
{
    Case c = cmeta_case();
    c.sweep = "AMU";
    c.swfrom = 0.0;
    c.swto = 0.2;
    c.nsweep = 5;
    c.amu = 0.0;
    const CaseResult base = analyse_case(c);
    const SweepResult sw = sweep(c, base, 2);
    int grid = 0;
    for (const SweepPoint& p : sw.points) grid += p.kind == NodeKind::Grid;
    ASSERT_EQ(grid, 5);  // AMU moves no Eq. (4) phase: grid and halvings only
    ASSERT_EQ(sw.boundaries.size(), 1u);
    auto g = [&](double amu) {
        Case s = c;
        s.amu = amu;
        return least_stable(analyse_case(s)).min_damping;
    };
    EXPECT_NEAR(sw.boundaries[0].value, mistflut_test::bisected_boundary(sw, g), 1e-6);
}

// Expected: for a tuned row without damping the least damping is
// min_r Im p_r with p_r = -nu_r/(1+nu_r), nu_r = (mu/lam^2) C_M(eta; beta_r)
// (docs/theory.md §6.5), so it changes sign in ETA exactly where Im C_M(eta) of one
// phase does: a root of Eq. (3), lam Re C_Fq eta^2 - (Im C_Fa + lam Re C_Mq)
// eta + Im C_Ma = 0, solved here by the quadratic formula.
TEST(Sweep, TunedEtaBoundaryIsAnEq3Root)
{
    const int n = 8;
    Case c = cmeta_case(n);
    c.iaero = 3;
    c.cmeta.clear();
    for (int r = 1; r <= n; ++r) {
        const double b = 2.0 * pi * r / n;
        c.cfa.push_back(cplx(-1.0 + 0.1 * std::cos(b), -0.4 + 0.1 * std::sin(b)));
        c.cma.push_back(cplx(-0.25, -0.05 + 0.04 * std::sin(b)));
        c.cfq.push_back(cplx(-0.9, 0.2));
        c.cmq.push_back(cplx(-0.2 + 0.02 * std::cos(b), 0.05));
    }
    c.sweep = "ETA";
    c.swfrom = 0.0;
    c.swto = 1.0;
    c.nsweep = 11;
    c.eta = 0.5;
    c.amu = 0.02;
    const CaseResult base = analyse_case(c);
    const SweepResult sw = sweep(c, base, 2);
    ASSERT_FALSE(sw.boundaries.empty());
    const double lam = c.rfreq;
    for (const Boundary& bd : sw.boundaries) {
        double nearest = 1e300;
        for (int r = 0; r < n; ++r) {
            const double qa = lam * c.cfq[r].real();
            const double qb = -(c.cfa[r].imag() + lam * c.cmq[r].real());
            const double qc = c.cma[r].imag();
            const double disc = qb * qb - 4 * qa * qc;
            if (disc < 0) continue;
            for (double sgn : {-1.0, 1.0})
                nearest = std::min(nearest,
                                   std::fabs((-qb + sgn * std::sqrt(disc)) / (2 * qa) - bd.value));
        }
        EXPECT_LT(nearest, 1e-6);
    }
}

// Expected: the consistent answer is a fixed point: characterising the ring
// and the damping at its own least-stable frequency again gives that
// frequency to the 1e-8 relative the iteration promises (times a small
// factor for the last step's contraction).
TEST(Iterf, ConvergedFrequencyIsAFixedPoint)
{
    Case c = cmeta_case();
    // The report's 12-blade ring (EI = 8863.7 N m^2; EI/(m R^3) = 5.089e5 s^-2,
    // r/R = 0.0469, docs/theory.md §5.3), with R = 0.5 m; K0 chosen so that the ring
    // moves the least stable frequency by some hertz.
    c.imech = 2;
    c.eiring = 8863.7;
    c.rring = 0.5;
    c.rgyr = 0.02345;
    c.rmass = 0.1393;
    c.ksupp = 0.0;
    c.kblade = 3000.0;
    c.fring_hz = c.fref_hz;
    c.dpi.assign(c.nblade, 0.003);
    const CaseResult one = analyse_case(c);
    const IterfResult it = iterate_frequency(c, one);
    ASSERT_TRUE(it.converged);
    const double f = least_stable(it.consistent).freq_hz;
    Case again = c;
    again.fring_hz = f;
    const FlutterResult r = flutter_eigen(
        flutter_input(again, one.phases, support_compliance(again, f), f / c.fref_hz));
    EXPECT_NEAR(r.modes.front().freq_hz, f, 1e-7 * f);
    // The ring moved the frequency, so the iteration had work to do.
    EXPECT_GT(it.history_hz.size(), 2u);
}

// Expected: with no support (a rigid ring) and no blade damping nothing
// depends on the characterisation frequency, so the consistent answer is the
// one-shot answer exactly.
TEST(Iterf, RigidRingEqualsOneShot)
{
    Case c = cmeta_case();
    c.fring_hz = c.fref_hz;
    const CaseResult one = analyse_case(c);
    const IterfResult it = iterate_frequency(c, one);
    ASSERT_TRUE(it.converged);
    EXPECT_EQ(least_stable(it.consistent).min_damping, least_stable(one).min_damping);
    EXPECT_EQ(least_stable(it.consistent).freq_hz, least_stable(one).freq_hz);
}

// Expected: known order statistics. 1..101 in any order: h = q (n - 1) = 100 q
// is an integer, so the 5/50/95 percentiles are the order statistics 6, 51,
// 96 exactly. {10, 20, 30, 40, 50}: h = 0.2, 2, 3.8, so 12, 30, 48 (the
// linear rule of R's and NumPy's default, type 7); the nearest-rank rule
// gives 10 and 50, h = q (n + 1) gives 10 (clamped) and 50: both fail.
TEST(Statistics, PercentilesAreKnownOrderStatistics)
{
    std::vector<double> v;
    for (int i = 1; i <= 101; ++i) v.push_back((i * 37) % 101 + 1.0);  // a permutation of 1..101
    std::sort(v.begin(), v.end());
    EXPECT_EQ(percentile(v, 0.05), 6.0);
    EXPECT_EQ(percentile(v, 0.50), 51.0);
    EXPECT_EQ(percentile(v, 0.95), 96.0);
    const std::vector<double> five = {10, 20, 30, 40, 50};
    EXPECT_NEAR(percentile(five, 0.05), 12.0, 1e-12);
    EXPECT_NEAR(percentile(five, 0.50), 30.0, 1e-12);
    EXPECT_NEAR(percentile(five, 0.95), 48.0, 1e-12);
    EXPECT_EQ(percentile(five, 0.0), 10.0);
    EXPECT_EQ(percentile(five, 1.0), 50.0);
    EXPECT_EQ(percentile({7.0}, 0.3), 7.0);
}

// Expected: {2, 4, 4, 4, 5, 5, 7, 9}: mean 5, squared deviations sum to 32,
// so the (n - 1) standard deviation is sqrt(32/7) = 2.1380899352993950 (the
// n-divisor value 2 fails) and the standard error of the mean sqrt(32/7)/sqrt(8);
// rounding only (1e-15 relative).
TEST(Statistics, StandardDeviationAndStandardError)
{
    const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
    EXPECT_NEAR(sample_mean(x), 5.0, 1e-15);
    EXPECT_NEAR(sample_stddev(x), 2.1380899352993950, 2e-15 * 2.14);
    EXPECT_EQ(sample_stddev({3.0}), 0.0);
}

// Expected: Newcombe (Stat. Med. 17, 857, 1998), Table I, Wilson score
// intervals to the 4 decimals printed there: 81/263 -> 0.2553, 0.3662;
// 15/148 -> 0.0624, 0.1605; 0/20 -> 0, 0.1611; 1/29 -> 0.0061, 0.1718.
// And 0 of 5000: the closed form z^2/(n + z^2) = 7.677e-4, not 0 +- 0.
TEST(Statistics, WilsonIntervalsAsPublished)
{
    struct Row {
        long long k, n;
        double lo, hi;
    };
    for (const Row& r : {Row{81, 263, 0.2553, 0.3662}, Row{15, 148, 0.0624, 0.1605},
                         Row{0, 20, 0.0, 0.1611}, Row{1, 29, 0.0061, 0.1718}}) {
        const Interval w = wilson_interval(r.k, r.n);
        EXPECT_NEAR(w.lower, r.lo, 0.5e-4) << r.k << "/" << r.n;
        EXPECT_NEAR(w.upper, r.hi, 0.5e-4) << r.k << "/" << r.n;
    }
    const double z = 1.959963984540054;
    const Interval none = wilson_interval(0, 5000);
    EXPECT_EQ(none.lower, 0.0);
    EXPECT_NEAR(none.upper, z * z / (5000 + z * z), 1e-15);
    const Interval all = wilson_interval(5000, 5000);
    EXPECT_EQ(all.upper, 1.0);
    EXPECT_NEAR(all.lower, 1.0 - z * z / (5000 + z * z), 1e-15);
    // The ends solve the score equation |k/n - p| = z sqrt(p (1 - p)/n).
    const Interval w = wilson_interval(12, 400);
    for (double p : {w.lower, w.upper})
        EXPECT_NEAR(std::fabs(0.03 - p), z * std::sqrt(p * (1 - p) / 400), 1e-14);
}

// Expected: the Monte Carlo summary is those statistics of its own samples,
// recomputed here by sorting the samples and applying the type-7 rule and the
// two-pass variance (a percentile or divisor error in the wiring fails; the
// tolerance is rounding of sums of 64 terms).
TEST(MonteCarlo, SummaryIsTheStatisticsOfItsSamples)
{
    Case c = cmeta_case();
    c.nmc = 64;
    c.sigmaf = 0.002;
    const CaseResult base = analyse_case(c);
    const MonteCarloResult mc = monte_carlo(c, base, 2);
    std::vector<double> d;
    for (const LeastStable& s : mc.samples) d.push_back(s.min_damping);
    std::sort(d.begin(), d.end());
    const double n = double(d.size());
    double mean = 0.0, ss = 0.0;
    for (double v : d) mean += v / n;
    for (double v : d) ss += (v - mean) * (v - mean);
    const double scale = std::fabs(d.front()) + std::fabs(d.back());
    EXPECT_NEAR(mc.mean, mean, 1e-14 * scale);
    EXPECT_NEAR(mc.stddev, std::sqrt(ss / (n - 1)), 1e-12 * scale);
    EXPECT_NEAR(mc.stderr_mean, std::sqrt(ss / (n - 1) / n), 1e-12 * scale);
    // 63 q: 3.15, 31.5, 59.85
    EXPECT_NEAR(mc.p05, d[3] + 0.15 * (d[4] - d[3]), 1e-14 * scale);
    EXPECT_NEAR(mc.p50, 0.5 * (d[31] + d[32]), 1e-14 * scale);
    EXPECT_NEAR(mc.p95, d[59] + 0.85 * (d[60] - d[59]), 1e-14 * scale);
    int unstable = 0;
    for (double v : d) unstable += v < 0.0;
    EXPECT_EQ(mc.unstable, unstable);
}

// The Monte Carlo study of c alone (two threads), as the listing takes it.
static Studies monte_carlo_studies(const Case& c)
{
    Studies st;
    st.have_monte_carlo = true;
    st.monte_carlo = monte_carlo(c, analyse_case(c), 2);
    return st;
}

// Expected: a case that never flutters (blade loss factor 0.05 against
// aerodynamic damping of order 0.01) run with 5000 samples: 0 of 5000, and
// the listing gives the upper end of the 95 % Wilson interval,
// z^2/(n + z^2) = 7.677E-04 (closed form), instead of "0.0000 +- 0.0000".
TEST(MonteCarlo, NoFlutterIn5000GivesTheUpperBound)
{
    Case c = cmeta_case();
    c.dpi.assign(c.nblade, 0.05);
    c.nmc = 5000;
    c.sigmaf = 0.002;
    const Studies st = monte_carlo_studies(c);
    ASSERT_EQ(st.monte_carlo.unstable, 0);
    const std::string text = studies_listing(c, st);
    EXPECT_NE(text.find("0 OF 5000 SAMPLES, AT MOST  7.677E-04"), std::string::npos) << text;
    EXPECT_EQ(text.find("+-"), std::string::npos);
}

// Expected: with NMC = 1 the sample standard deviation (divisor n - 1 = 0) and
// the standard error of the mean are undefined, so the listing prints
// UNDEFINED in their 11 columns and says "(1 SAMPLE)" instead of 0.000000;
// the mean is the one sample's least damping, printed as with more samples.
TEST(MonteCarlo, OneSampleHasNoSpread)
{
    Case c = cmeta_case();
    c.nmc = 1;
    c.sigmaf = 0.002;
    const Studies st = monte_carlo_studies(c);
    ASSERT_EQ(st.monte_carlo.samples.size(), 1u);
    const std::string text = studies_listing(c, st);
    const std::string mean = fortran_f(st.monte_carlo.samples[0].min_damping, 11, 6);
    EXPECT_NE(text.find("    MEAN " + mean +
                        "   STD DEV   UNDEFINED   STD ERROR OF THE MEAN   UNDEFINED (1 SAMPLE)\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("NMC = 1 SAMPLE,"), std::string::npos) << text;
    EXPECT_NE(text.find(" OF 1 SAMPLE"), std::string::npos) << text;
    EXPECT_EQ(text.find(" 1 SAMPLES"), std::string::npos) << text;
}
