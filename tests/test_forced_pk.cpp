// Tests of the held-speed forced response, IPK = 1 (src/forced_pk.cpp and its
// use in src/forced_rotor.cpp; docs/theory.md §8.3). Smith's theory (IAERO =
// 1, the only aerodynamics IPK = 1 takes) on TP125's cascade with few blades.
// The expected values come from second routes written here: Smith's
// coefficients computed directly at the frequency, a dynamic matrix and
// circulant assembled and solved in the test, the travelling wave's scalar
// response maximised by golden section, the report form (IPK = 0) on a narrow
// band, and the IBLADE = 1 deck for a one-strip, one-mode IBLADE = 3 blade.
#include "forced_study.hpp"
#include "listing_forced.hpp"
#include "monte_carlo_test_util.hpp"
#include "strips.hpp"
#include "forced_pk_test_cases.hpp"
#include "tp125_deck.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

using namespace mistflut;

namespace {

// The load circulant (mu/lam0^2) E C E^-1 at Omega from Smith's coefficients
// computed here at lam = Omega lam0 (h[m] = (1/N) sum_r C_M,r exp(i m beta_r)).
std::vector<cplx> exact_loads(const Case& c, double omega)
{
    Case s = c;
    s.rfreq = omega * c.rfreq;
    const std::vector<PhaseResult> ph = case_phases(s);
    const int n = c.nblade;
    std::vector<cplx> h(n), a(static_cast<std::size_t>(n) * n);
    for (int m = 0; m < n; ++m)
        for (int r = 1; r <= n; ++r)
            h[m] += ph[r - 1].cm * std::exp(cplx(0.0, m * 2.0 * pi * r / n)) / double(n);
    for (int k = 0; k < n; ++k)
        for (int l = 0; l < n; ++l)
            a[k * n + l] = c.amu / (c.rfreq * c.rfreq) * h[((k - l) % n + n) % n];
    return a;
}

// Gaussian elimination with partial pivoting (row-major), several right sides.
std::vector<cplx> solve(int n, std::vector<cplx> a, std::vector<cplx> b, int nrhs = 1)
{
    for (int c = 0; c < n; ++c) {
        int p = c;
        for (int i = c + 1; i < n; ++i)
            if (std::abs(a[i * n + c]) > std::abs(a[p * n + c])) p = i;
        for (int j = 0; j < n; ++j) std::swap(a[c * n + j], a[p * n + j]);
        for (int q = 0; q < nrhs; ++q) std::swap(b[c * nrhs + q], b[p * nrhs + q]);
        for (int i = c + 1; i < n; ++i) {
            const cplx f = a[i * n + c] / a[c * n + c];
            for (int j = c; j < n; ++j) a[i * n + j] -= f * a[c * n + j];
            for (int q = 0; q < nrhs; ++q) b[i * nrhs + q] -= f * b[c * nrhs + q];
        }
    }
    for (int i = n - 1; i >= 0; --i)
        for (int q = 0; q < nrhs; ++q) {
            cplx s = b[i * nrhs + q];
            for (int j = i + 1; j < n; ++j) s -= a[i * n + j] * b[j * nrhs + q];
            b[i * nrhs + q] = s / a[i * n + i];
        }
    return b;
}

double frobenius(const std::vector<cplx>& a)
{
    double s = 0.0;
    for (const cplx& x : a) s += std::norm(x);
    return std::sqrt(s);
}

double largest(const std::vector<cplx>& a)
{
    double s = 0.0;
    for (const cplx& x : a) s = std::max(s, std::abs(x));
    return s;
}

// H = I - Omega^2 diag(a J) - diag(a) Aload of the torsion rotor (IMECH = 0).
std::vector<cplx> dynamic_matrix(const Case& c, const std::vector<cplx>& loads, double omega)
{
    const int n = c.nblade;
    const std::vector<cplx> a = blade_compliance_diagonal(c, c.gamma, 1.0);
    std::vector<cplx> h(static_cast<std::size_t>(n) * n);
    for (int k = 0; k < n; ++k)
        for (int l = 0; l < n; ++l)
            h[k * n + l] = (k == l ? 1.0 - omega * omega * a[k] * c.jrat[k] : 0.0) -
                a[k] * loads[k * n + l];
    return h;
}

// ||H^-1||_F by solving H X = I.
double inverse_norm(int n, const std::vector<cplx>& h)
{
    std::vector<cplx> eye(static_cast<std::size_t>(n) * n, cplx(0.0, 0.0));
    for (int k = 0; k < n; ++k) eye[k * n + k] = 1.0;
    return frobenius(solve(n, h, eye, n));
}

}  // namespace

// (1) The interpolated loads at random frequencies of the domain equal Smith's
// computed directly there within the stated bound: the bound is level n's
// error at level 2n's new nodes and the series kept is level 2n's, which for
// a function analytic on each panel (in the panel's s) is the smaller one.
// IBLADE = 1 (the report's cascade, several resonance crossings in a +-10 %
// band) and IBLADE = 3 (two strips, two modes).
TEST(ForcedPk, InterpolatedLoadsWithinTheStatedBound)
{
    const Case c = torsion_case();
    const FrequencyLoads l = interpolate_loads(c, 0.9, 1.1);
    EXPECT_FALSE(l.crossings.empty());  // the test covers panels at resonance crossings
    EXPECT_EQ(l.aload.panels.size(), l.crossings.size() + 1);
    std::mt19937_64 gen(11);
    std::uniform_real_distribution<double> u(0.9, 1.1);
    std::vector<cplx> v;
    for (int i = 0; i < 8; ++i) {
        const double w = u(gen);
        const std::vector<cplx> exact = exact_loads(c, w);
        series_at(l.aload, w, v);
        double err = 0.0;
        for (std::size_t e = 0; e < v.size(); ++e) err = std::max(err, std::abs(v[e] - exact[e]));
        EXPECT_LE(err / largest(exact), std::max(l.bound, 1e-13)) << "Omega " << w;
    }
    const Case s = one_case(
        "S\n&CASE NBLADE = 4, FREF = 1000., IBLADE = 3, NSTRIP = 2, NMODE = 2, IPK = 1,"
        " SDR = 0.5, 0.5, SCHORD = 0.1, 0.1, SRHO = 1.2, 1.2, SSOVERC = 0.6, 0.8134,"
        " SSTAGGR = 40., 29.75, SMACH = 0.6, 0.795, SRFREQ = 2.2, 1.79, SETA = 0.44, 0.44,"
        " FMODE = 600., 1000., GMASS = 0.03, 7.E-5, QMODE(1:2,1) = 0.2, 0.8,"
        " AMODE(1:2,1) = 0.0, 0.01, AMODE(1:2,2) = 0.5, 1.0,"
        " IFORCE = 1, EO = 1, FEXCM(1) = (0.2,0.), FEXCM(2) = (1.,0.) /\n");
    const FrequencyLoads ls = interpolate_loads(s, 0.95, 1.05);
    for (double w : {0.957, 0.991, 1.033}) {
        const std::vector<cplx> exact = held_speed_loads(s, w);
        series_at(ls.aload, w, v);
        double err = 0.0;
        for (std::size_t e = 0; e < v.size(); ++e) err = std::max(err, std::abs(v[e] - exact[e]));
        EXPECT_LE(err / largest(exact), std::max(ls.bound, 1e-13)) << "Omega " << w;
    }
}

// (2) The IPK = 1 response at random band frequencies equals the solve of the
// dynamic matrix assembled here from coefficients computed exactly at that
// frequency. The interpolated loads differ entrywise by at most bound *
// max|Aload|, so ||dH||_F <= max|a| N bound max|Aload| and the responses by
// ||H^-1||_F ||dH||_F relative (first order), plus 1e-12 for the solves.
TEST(ForcedPk, ResponseIsTheDirectSolveWithExactCoefficients)
{
    const Case c = torsion_case();
    const CaseResult base = analyse_case(c);
    const ForcedResult fr = forced_response(c, base);
    ASSERT_TRUE(fr.loads);
    ASSERT_TRUE(fr.rotor.held);
    const int n = c.nblade;
    const std::vector<cplx> a = blade_compliance_diagonal(c, c.gamma, 1.0);
    std::vector<cplx> g(n);
    for (int k = 1; k <= n; ++k)
        g[k - 1] = a[k - 1] * std::exp(cplx(0.0, 2.0 * pi * k * c.eo / n)) * c.fexca;
    std::mt19937_64 gen(5);
    std::uniform_real_distribution<double> u(fr.band.lo, fr.band.hi);
    for (int i = 0; i < 6; ++i) {
        const double w = u(gen);
        const std::vector<cplx> loads = exact_loads(c, w);
        const std::vector<cplx> h = dynamic_matrix(c, loads, w);
        const std::vector<cplx> y = solve(n, h, g);
        const double tol = inverse_norm(n, h) * largest(a) * n * fr.loads->bound * largest(loads) +
            1e-12;
        for (int k = 0; k < n; ++k) {
            const cplx got = blade_response(fr.rotor, k, w)[0];
            EXPECT_LE(std::abs(got - y[k]) / frobenius(y), tol) << "Omega " << w << " blade " << k;
        }
    }
}

// (3) A tuned rotor with IPK = 1: AF = 1 (every blade's peak is the wave's),
// and the tuned peak is the maximum over Omega of the excited wave's scalar
// response y = a f / (1 - Omega^2 a - a (mu/lam0^2) C_M(beta_EO; Omega lam0)),
// C_M computed directly at each Omega, found here by a scan and golden section.
// Tolerance: the interpolated C_M differs by at most bound max|Aload| N (the
// circulant's eigenvalue is a sum of N entries), moving the peak amplitude by
// that times |a| |y| / |1 - ...| at the peak, doubled; the golden section's
// own 1e-10 in Omega costs nothing at a maximum (quadratic).
TEST(ForcedPk, TunedPeakIsTheWavesScalarMaximum)
{
    Case c = torsion_case();
    c = tuned_case(c);
    const CaseResult base = report_base(c);
    const ForcedResult fr = forced_response(c, base);
    EXPECT_NEAR(fr.amp.af, 1.0, 1e-8);
    const cplx a = blade_compliance_diagonal(c, c.gamma, 1.0)[0];
    const int r = c.eo == 0 ? c.nblade : c.eo;
    auto wave = [&](double w) {
        Case s = c;
        s.rfreq = w * c.rfreq;
        const cplx cm = case_phases(s)[r - 1].cm;
        return std::abs(a * c.fexca / (1.0 - w * w * a - a * c.amu / (c.rfreq * c.rfreq) * cm));
    };
    const double lo = fr.tuned.band.lo, hi = fr.tuned.band.hi;
    int best = 0;
    std::vector<double> f(201);
    for (int i = 0; i <= 200; ++i) {
        f[i] = wave(lo + (hi - lo) * i / 200.0);
        if (f[i] > f[best]) best = i;
    }
    double x0 = lo + (hi - lo) * std::max(best - 1, 0) / 200.0;
    double x3 = lo + (hi - lo) * std::min(best + 1, 200) / 200.0;
    const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = x3 - gr * (x3 - x0), x2 = x0 + gr * (x3 - x0), f1 = wave(x1), f2 = wave(x2);
    while (x3 - x0 > 1e-10) {
        if (f1 >= f2) {
            x3 = x2;
            x2 = x1;
            f2 = f1;
            x1 = x3 - gr * (x3 - x0);
            f1 = wave(x1);
        } else {
            x0 = x1;
            x1 = x2;
            f1 = f2;
            x2 = x0 + gr * (x3 - x0);
            f2 = wave(x2);
        }
    }
    const double peak = std::max(f1, f2), at = f1 >= f2 ? x1 : x2;
    const double tol = 2.0 * std::abs(a) * c.nblade * fr.loads->bound *
            largest(exact_loads(c, at)) * peak / std::abs(a * c.fexca) +
        1e-9;
    EXPECT_LE(std::fabs(fr.tuned.peak.amp - peak) / peak, tol);
    EXPECT_NEAR(fr.tuned.peak.omega, at, 1e-4 * at);  // a flat maximum: sqrt of the amplitude's
}

// (4) A narrow band about the datum frequency (blades within +-0.6 %) at Mach
// 0.5 (no resonance crossing near): the two forms differ by dH = a (Aload(Omega)
// - Omega^2 Aload(1)), of order |Omega - 1| |dAload/dOmega - 2 Aload|, so the
// response at a peak changes by |H^-1 dH y| / |y| to first order (computed
// here at the deck's and the tuned peak): the peaks agree to twice that, AF
// (a ratio of two peaks) to four times, and the order is small (< 0.1).
TEST(ForcedPk, NarrowBandAgreesWithTheReportForm)
{
    std::ostringstream g;
    g.precision(17);
    for (int k = 1; k <= 6; ++k) g << " GAMMA(" << k << ") = " << 0.006 * std::sin(2.1 * k) << ",";
    const std::string deck =
        "PK\n&CASE NBLADE = 6, FREF = 1000., SOVERC = 0.8134, STAGGR = 29.75,"
        " MACH = 0.5, RFREQ = 1.79, ETA = 0.44, AMU = 0.76," +
        g.str() + " DPI = 6*0.004, IFORCE = 1, EO = 2, FRFROM = 985., FRTO = 1015.,";
    const Case held = one_case(deck + " IPK = 1 /\n"), report = one_case(deck + " /\n");
    const ForcedResult h = forced_response(held, report_base(held));
    const ForcedResult r = forced_response(report, report_base(report));
    const int n = held.nblade;
    const std::vector<cplx> comp = blade_compliance_diagonal(held, held.gamma, 1.0);
    std::vector<cplx> force(n);
    for (int k = 1; k <= n; ++k)
        force[k - 1] = comp[k - 1] * std::exp(cplx(0.0, 2.0 * pi * k * held.eo / n)) * held.fexca;
    double order = 0.0;
    for (double w : {h.amp.freq_hz / 1000.0, h.tuned.peak.omega}) {
        const std::vector<cplx> aw = exact_loads(held, w), a1 = exact_loads(held, 1.0);
        const std::vector<cplx> hm = dynamic_matrix(held, aw, w);
        const std::vector<cplx> y = solve(n, hm, force);
        std::vector<cplx> dy(n);  // dH y, then H^-1 dH y: the first-order change
        for (int k = 0; k < n; ++k)
            for (int l = 0; l < n; ++l)
                dy[k] += comp[k] * (aw[k * n + l] - w * w * a1[k * n + l]) * y[l];
        order = std::max(order, frobenius(solve(n, hm, dy)) / frobenius(y));
    }
    EXPECT_LT(order, 0.1);
    EXPECT_LE(std::fabs(h.amp.af - r.amp.af) / r.amp.af, 4.0 * order) << order;
    EXPECT_LE(std::fabs(h.tuned.peak.amp - r.tuned.peak.amp) / r.tuned.peak.amp, 2.0 * order);
}

// (5) IBLADE = 3 with one strip of the reference cascade and one pure twist
// mode is the IBLADE = 1 rotor (docs/theory.md §8.2), with IPK = 1 as well:
// the deck's peaks, the tuned peak, AF and every Monte Carlo sample agree to
// the interpolation (both interpolate the same function on the same nodes:
// to 1e-9 relative, rounding in the two assemblies times the conditioning),
// and the worst-case search (IWORST = 1) finds the same factor.
TEST(ForcedPk, OneStripTwistModeIsTheTorsionBladeWithHeldSpeed)
{
    const tp125_deck::TwistTwins twins = tp125_deck::twist_twins(
        6, 0.004, " IPK = 1, IFORCE = 1, EO = 2, NMC = 3, SIGMAF = 0.01, ISEED = 3, IWORST = 1,");
    const Case torsion = one_case(twins.torsion);
    const Case s = one_case(twins.strip);
    const ForcedStudy a = forced_study(s, analyse_case(s), 1);
    const ForcedStudy b = forced_study(torsion, analyse_case(torsion), 2);
    auto rel = [](double x, double y) { return std::fabs(x - y) / std::fabs(y); };
    for (std::size_t k = 0; k < b.deck.peaks.size(); ++k) {
        EXPECT_LT(rel(a.deck.peaks[k].amp, b.deck.peaks[k].amp), 1e-9) << "blade " << k + 1;
        EXPECT_LT(rel(a.deck.peaks[k].omega, b.deck.peaks[k].omega), 1e-9) << "blade " << k + 1;
    }
    EXPECT_LT(rel(a.deck.amp.af, b.deck.amp.af), 1e-9);
    ASSERT_EQ(a.monte_carlo.samples.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_LT(rel(a.monte_carlo.samples[i].af, b.monte_carlo.samples[i].af), 1e-9);
    // The same search on the same numbers (to the assemblies' rounding).
    EXPECT_LT(rel(a.worst.amp.af, b.worst.amp.af), 1e-6);
}

namespace {

// The distance in rad of Eq. (4)'s beta+ and beta- of strip j's cascade at
// Omega from the nearest phase 2 pi r/N.
double resonance_miss(const Case& c, int j, double omega)
{
    const Resonance res = acoustic_resonance(strip_cascade(c, j, omega));
    double miss = 1e300;
    for (double b : {res.beta_plus, res.beta_minus})
        for (int r = 1; r <= c.nblade; ++r)
            miss = std::min(miss, std::fabs(std::remainder(b - 2.0 * pi * r / c.nblade, 2.0 * pi)));
    return miss;
}

}  // namespace

// (6) IBLADE = 3 with two strips whose cascades cross acoustic resonances at
// different frequencies: each strip's share has its own panels, whose inner
// ends are that strip's crossings (there its beta+ or beta- is a phase to
// 1e-9 rad: bisection to 1e-15 relative in Omega times a slope of order 10,
// with margin; the other strip's misses every phase by more than 1e-3 rad).
// Each strip's series equals its share computed directly (its own Smith
// coefficients) within its own bound, and the summed series equals the loads
// of both strips computed and assembled together directly within the stated
// bound (the strips' absolute errors summed over the largest summed load),
// at random frequencies; 1e-13 is the floor of the assemblies' rounding.
TEST(ForcedPk, StripsInterpolatedOnTheirOwnPanels)
{
    const Case s = one_case(
        "S\n&CASE NBLADE = 6, FREF = 1000., IBLADE = 3, NSTRIP = 2, NMODE = 2, IPK = 1,"
        " SDR = 0.5, 0.5, SCHORD = 0.1, 0.1, SRHO = 1.2, 1.2, SSOVERC = 0.7, 0.8134,"
        " SSTAGGR = 35., 29.75, SMACH = 0.7, 0.795, SRFREQ = 2.2, 1.79, SETA = 0.44, 0.44,"
        " FMODE = 600., 1000., GMASS = 0.03, 7.E-5, QMODE(1:2,1) = 0.2, 0.8,"
        " AMODE(1:2,1) = 0.0, 0.01, AMODE(1:2,2) = 0.5, 1.0,"
        " IFORCE = 1, EO = 1, FEXCM(1) = (0.2,0.), FEXCM(2) = (1.,0.) /\n");
    const double lo = 0.9, hi = 1.1;
    const FrequencyLoads l = interpolate_loads(s, lo, hi);
    ASSERT_EQ(l.terms.size(), 2u);
    EXPECT_FALSE(l.terms[0].crossings.empty());  // both strips' panels end at crossings
    EXPECT_FALSE(l.terms[1].crossings.empty());
    std::vector<PiecewiseSeries> own(2);
    for (const ChebyshevSeries& p : l.aload.panels) own.at(p.term).panels.push_back(p);
    for (int j = 0; j < 2; ++j) {
        const TermLoads& t = l.terms[j];
        ASSERT_EQ(own[j].panels.size(), t.crossings.size() + 1) << "strip " << j + 1;
        EXPECT_EQ(own[j].lo(), lo);
        EXPECT_EQ(own[j].hi(), hi);
        for (std::size_t i = 0; i < t.crossings.size(); ++i) {
            EXPECT_EQ(own[j].panels[i].hi, t.crossings[i]);
            EXPECT_EQ(own[j].panels[i + 1].lo, t.crossings[i]);
            EXPECT_LT(resonance_miss(s, j, t.crossings[i]), 1e-9) << "strip " << j + 1;
            EXPECT_GT(resonance_miss(s, 1 - j, t.crossings[i]), 1e-3) << "strip " << j + 1;
        }
    }
    std::mt19937_64 gen(17);
    std::uniform_real_distribution<double> u(lo, hi);
    std::vector<cplx> v;
    for (int i = 0; i < 6; ++i) {
        const double w = u(gen);
        for (int j = 0; j < 2; ++j) {
            const std::vector<cplx> exact = strip_held_speed_loads(s, j, w);
            series_at(own[j], w, v);
            double err = 0.0;
            for (std::size_t e = 0; e < v.size(); ++e)
                err = std::max(err, std::abs(v[e] - exact[e]));
            EXPECT_LE(err / largest(exact), std::max(l.terms[j].bound, 1e-13))
                << "Omega " << w << " strip " << j + 1;
        }
        const std::vector<cplx> exact = held_speed_loads(s, w);
        series_at(l.aload, w, v);
        double err = 0.0;
        for (std::size_t e = 0; e < v.size(); ++e) err = std::max(err, std::abs(v[e] - exact[e]));
        EXPECT_LE(err / largest(exact), std::max(l.bound, 1e-13)) << "Omega " << w;
    }
}

// (7) A held-speed Monte Carlo sample is the deck of that sample's blades:
// sample i's departures gamma_k = (1 + SIGMAF z_k)^2 - 1 with z =
// sample_normals(ISEED, i + 1, N) (the draws forced_study.cpp documents),
// written into the deck as GAMMA(k) with NMC = 0, give the same AF, blade and
// peak frequency. The two routes share only the interpolated loads' method:
// the sample goes through SampleSystem's split Z = D (Mbar + A) + S (Mbar + A),
// the deck through the case's own assembly, and the sample's loads are
// interpolated over the band widened by 5 SIGMAF. So they agree to the two
// interpolations' stated bounds (1e-6 of the largest load) times the
// response's sensitivity near a peak, taken as 1e3 (a lightly damped peak's
// amplitude moves by 1/(2 zeta) ~ 1e2-1e3 times a relative change of the
// dynamic matrix): 1e-3 relative on AF and 1e-5 on the frequency ratio.
TEST(ForcedPk, MonteCarloSampleIsTheDeckOfItsBlades)
{
    const Case c = torsion_case(" NMC = 3, SIGMAF = 0.02, ISEED = 5,");
    const ForcedStudy st = forced_study(c, analyse_case(c), 1);
    ASSERT_EQ(st.monte_carlo.samples.size(), 3u);
    for (int i = 0; i < 3; ++i) {
        const Case s = monte_carlo_test::sample_case(c, i);
        const ForcedStudy d = forced_study(s, analyse_case(s), 1);
        const Amplification& a = st.monte_carlo.samples[i];
        EXPECT_NEAR(a.af, d.deck.amp.af, 1e-3 * d.deck.amp.af) << "sample " << i + 1;
        EXPECT_EQ(a.blade, d.deck.amp.blade) << "sample " << i + 1;
        EXPECT_NEAR(a.freq_hz, d.deck.amp.freq_hz, 1e-5 * d.deck.amp.freq_hz) << "sample " << i + 1;
    }
}

namespace {

// The poles Omega = 1/sqrt(lambda) (Re > 0) of the test's frozen p-k matrix
// Z_a = (I - diag(a_k) Aload(a))^-1 diag(a_k J_k), Aload from Smith at lam = a
// lam0 (exact_loads), with Z_a and I - diag(a_k) Aload(a) (imal).
std::vector<cplx> exact_frozen_poles(const Case& c, double a, std::vector<cplx>& z,
                                     std::vector<cplx>& imal)
{
    const int n = c.nblade;
    const std::vector<cplx> comp = blade_compliance_diagonal(c, c.gamma, 1.0);
    const std::vector<cplx> loads = exact_loads(c, a);
    std::vector<cplx> rm(static_cast<std::size_t>(n) * n, cplx(0.0, 0.0));
    imal = rm;
    for (int k = 0; k < n; ++k)
        for (int l = 0; l < n; ++l) {
            imal[k * n + l] = (k == l ? 1.0 : 0.0) - comp[k] * loads[k * n + l];
            rm[k * n + l] = k == l ? comp[k] * c.jrat[k] : 0.0;
        }
    z = solve(n, imal, rm, n);
    std::vector<cplx> values, none;
    complex_eigen(n, z, false, values, none);
    for (cplx& v : values) v = std::sqrt(1.0 / v) * (std::sqrt(1.0 / v).real() < 0.0 ? -1.0 : 1.0);
    return values;
}

cplx nearest_pole(const std::vector<cplx>& poles, cplx to)
{
    return *std::min_element(poles.begin(), poles.end(),
                             [to](cplx x, cplx y) { return std::abs(x - to) < std::abs(y - to); });
}

// Blade k's modal terms at Omega with the loads frozen there: |v_jk c_j / (1 -
// Omega^2 lambda_j)|, c = w^H g / w^H v (right vectors of Z_Omega, left ones
// of Z_Omega^H), g = (I - diag(a) Aload)^-1 diag(a) f, so that their sum is
// H(Omega)^-1 diag(a) f; the term of the pole nearest `pole`, the sum of the
// others' in `others`.
double mode_term(const Case& c, double omega, cplx pole, int k, double& others)
{
    const int n = c.nblade;
    std::vector<cplx> z, imal, lv, rv, lw, rw;
    exact_frozen_poles(c, omega, z, imal);
    std::vector<cplx> zh(z.size());
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) zh[i * n + j] = std::conj(z[j * n + i]);
    complex_eigen(n, z, true, lv, rv);
    complex_eigen(n, zh, true, lw, rw);
    const std::vector<cplx> comp = blade_compliance_diagonal(c, c.gamma, 1.0);
    std::vector<cplx> g(n);
    for (int b = 1; b <= n; ++b)
        g[b - 1] = comp[b - 1] * std::exp(cplx(0.0, 2.0 * pi * b * c.eo / n)) * c.fexca;
    g = solve(n, imal, g);
    const cplx mine = 1.0 / (pole * pole);  // lambda of the pole: the nearest is its own
    int own = 0;
    for (int j = 1; j < n; ++j)
        if (std::abs(lv[j] - mine) < std::abs(lv[own] - mine)) own = j;
    double single = 0.0;
    others = 0.0;
    for (int j = 0; j < n; ++j) {
        int m = 0;  // the left vector of conj(lambda_j)
        for (int i = 1; i < n; ++i)
            if (std::abs(lw[i] - std::conj(lv[j])) < std::abs(lw[m] - std::conj(lv[j]))) m = i;
        cplx wg(0.0, 0.0), wv(0.0, 0.0);
        for (int i = 0; i < n; ++i) {
            wg += std::conj(rw[m * n + i]) * g[i];
            wv += std::conj(rw[m * n + i]) * rv[j * n + i];
        }
        const double term = std::abs(rv[j * n + k] * wg / wv / (1.0 - omega * omega * lv[j]));
        (j == own ? single : others) += term;
    }
    return single;
}

}  // namespace

// (8) A peak on a lightly damped consistent mode is its single-mode resonance
// |v_k c| / |1 - Omega^2 lambda| ~ |v_k c| a / (2 Im Omega), Re Omega = a: the
// damping governs it, as for TP125's samples near 1140 Hz with IPK = 1 (AF ~
// 137, theory §8.3). Six blades, ETA = 0.53, no mechanical damping, EO = 5
// (its wave's mode Im p ~ 0.0073, the others' >= 0.035). Expected, with Smith
// at each frequency and Z assembled here: the pole by the secant on Re Omega(a)
// - a, the mode's term maximised by golden section. Tolerances: Im p to 2 bound
// |a| max|Aload| / a^2 + 1e-9 (first-order eigenvalue shift by the
// interpolation error, condition taken as 2); the peak to the other modes'
// terms (triangle inequality) plus 1e-6 (golden section); a / (2 Im Omega) to
// 1 % (first order in Im Omega / a = 0.004).
TEST(ForcedPk, PeakOnALightlyDampedModeIsItsSingleModeResonance)
{
    Case c = torsion_case(" FRFROM = 1018., FRTO = 1032.,");
    c.eta = 0.53;
    c.eo = 5;
    std::fill(c.dpi.begin(), c.dpi.end(), 0.0);  // aerodynamic damping only
    const ForcedResult fr = forced_response(c, report_base(c));
    ASSERT_TRUE(fr.amp.peak_mode);
    const int k = fr.amp.blade - 1;
    const double w0 = fr.peaks[k].omega;
    std::vector<cplx> z, imal;
    double a1 = w0, a0 = 0.0, f0 = 0.0, f1 = 1.0;
    cplx pole(w0, 0.0);
    for (int it = 0; it < 30 && std::fabs(f1) > 1e-12; ++it) {
        pole = nearest_pole(exact_frozen_poles(c, a1, z, imal), pole);
        f1 = pole.real() - a1;
        const double next = it == 0 ? pole.real() : a1 - f1 * (a1 - a0) / (f1 - f0);
        a0 = a1;
        f0 = f1;
        a1 = std::fabs(f1) > 1e-12 ? next : a1;
    }
    ASSERT_LE(std::fabs(f1), 1e-10);
    const std::vector<cplx> comp = blade_compliance_diagonal(c, c.gamma, 1.0);
    const double aload = largest(exact_loads(c, a1)) * largest(comp) / (a1 * a1);
    const double damping = (pole * pole).imag();
    EXPECT_NEAR(fr.amp.peak_damping, damping, 2.0 * fr.loads->bound * aload + 1e-9);
    const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
    double lo = a1 - 3.0 * pole.imag(), hi = a1 + 3.0 * pole.imag(), others = 0.0;
    while (hi - lo > 1e-7 * a1) {
        const double x1 = hi - gr * (hi - lo), x2 = lo + gr * (hi - lo);
        if (mode_term(c, x1, pole, k, others) > mode_term(c, x2, pole, k, others))
            hi = x2;
        else
            lo = x1;
    }
    const double single = mode_term(c, 0.5 * (lo + hi), pole, k, others);
    EXPECT_LT(others, 0.1 * single);  // the premise: one mode carries the peak
    EXPECT_NEAR(fr.peaks[k].amp, single, others + 1e-6 * single);
    // ~ modal force / (2 damping): 1 / |1 - a^2 / Omega^2| = a / (2 Im Omega), first order.
    EXPECT_NEAR(std::abs(1.0 - a1 * a1 / (pole * pole)) * a1, 2.0 * pole.imag(),
                0.02 * pole.imag());
}

// (9) The listing says when the largest peak is on a nearly neutral consistent
// mode: (8)'s blades with a quarter of the mistuning forced by EO = 3 (the tuned
// wave's mode Im p ~ 0.05, the largest peak's ~ 0.0026). Expected: the caveat.
TEST(ForcedPk, ListingSaysWhenThePeakIsOnANearlyNeutralMode)
{
    Case c = neutral_rotor(1018.0, 1032.0);
    const ForcedStudy st = forced_study(c, report_base(c), 1);
    ASSERT_TRUE(st.deck.amp.peak_mode && st.deck.tuned.mode.settled);
    EXPECT_GE(st.deck.amp.peak_damping, 0.0);
    EXPECT_LT(st.deck.amp.peak_damping, neutral_fraction * st.deck.tuned.mode.damping);
    const std::string s = forced_listing(c, st, nullptr);
    EXPECT_NE(s.find("THE LARGEST PEAK IS ON A NEARLY NEUTRAL CONSISTENT MODE"), std::string::npos)
        << s;
    EXPECT_EQ(s.find("FLUTTERS"), std::string::npos) << s;
}
