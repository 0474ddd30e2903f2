// Tests of the forced response (src/forced.cpp, src/forced_rotor.cpp,
// src/forced_study.cpp; docs/theory.md §8.3). The aerodynamics are supplied
// (IAERO = 0, 2 or 3) so that the tests do not depend on Smith's routine.
// Each expected value comes from a second route written here: the closed form
// of the excited travelling wave, a direct solve of the dynamic stiffness,
// a dense scan refined by golden section, Sherman-Morrison on the tuned
// receptance, and Whitehead's bound.
#include "forced_study.hpp"
#include "listing_forced.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <cmath>
#include <limits>
#include <random>

using namespace mistflut;

namespace {

// N blades on supplied C_M(eta), a smooth curve in beta (stable), loss factor g.
Case cmeta_case(int n, double g)
{
    Case c;
    c.number = 1;
    c.title = "FORCED";
    c.nblade = n;
    c.fref_hz = 1000.0;
    c.iaero = 2;
    c.rfreq = 1.0;
    c.amu = 0.05;
    c.gamma.assign(n, 0.0);
    c.dpi.assign(n, g);
    c.jrat.assign(n, 1.0);
    for (int r = 1; r <= n; ++r) {
        const double b = 2.0 * pi * r / n;
        c.cmeta.push_back(cplx(-0.3 + 0.1 * std::cos(b), -0.05 + 0.03 * std::sin(b)));
    }
    c.iforce = 1;
    c.eo = 2;
    c.nfrf = 50;
    return c;
}

// A bending-torsion rotor on supplied LE coefficients (IBLADE = 2, IAERO = 3).
Case section_case(int n)
{
    Case c = cmeta_case(n, 0.01);
    c.cmeta.clear();
    c.iaero = 3;
    c.iblade = 2;
    c.fbend_hz = 600.0;
    c.xalpha = 0.1;
    c.ralpha = 0.5;
    c.eta = 0.4;
    c.gammab.assign(n, 0.0);
    c.dpib.assign(n, 0.01);
    for (int r = 1; r <= n; ++r) {
        const double b = 2.0 * pi * r / n;
        c.cfa.push_back(cplx(-1.0 + 0.2 * std::cos(b), -0.3 + 0.1 * std::sin(b)));
        c.cma.push_back(cplx(-0.25 + 0.05 * std::cos(b), -0.1));
        c.cfq.push_back(cplx(-1.0, -0.2 + 0.1 * std::cos(b)));
        c.cmq.push_back(cplx(-0.25, 0.05 * std::sin(b)));
    }
    c.fexch = cplx(0.5, 0.2);
    return c;
}

// Gaussian elimination with partial pivoting on a row-major n x n system.
std::vector<cplx> solve(int n, std::vector<cplx> a, std::vector<cplx> b)
{
    for (int c = 0; c < n; ++c) {
        int p = c;
        for (int i = c + 1; i < n; ++i)
            if (std::abs(a[i * n + c]) > std::abs(a[p * n + c])) p = i;
        for (int j = 0; j < n; ++j) std::swap(a[c * n + j], a[p * n + j]);
        std::swap(b[c], b[p]);
        for (int i = c + 1; i < n; ++i) {
            const cplx f = a[i * n + c] / a[c * n + c];
            for (int j = c; j < n; ++j) a[i * n + j] -= f * a[c * n + j];
            b[i] -= f * b[c];
        }
    }
    for (int i = n - 1; i >= 0; --i) {
        for (int j = i + 1; j < n; ++j) b[i] -= a[i * n + j] * b[j];
        b[i] /= a[i * n + i];
    }
    return b;
}

// The response y of (Kbar - Omega^2 D) y = f, Kbar = abar^-1 (formed column by
// column with solve()), D = Mbar + (mu/lam^2) Abar (assemble_z with abar = I).
std::vector<cplx> direct_response(const FlutterInput& in, const std::vector<cplx>& f, double omega)
{
    const int n = static_cast<int>(f.size());
    FlutterInput unit = in;
    std::fill(unit.abar.begin(), unit.abar.end(), cplx(0.0, 0.0));
    for (int k = 0; k < n; ++k) unit.abar[k * n + k] = 1.0;
    const std::vector<cplx> d = assemble_z(unit);
    std::vector<cplx> k(n * n), a(n * n);
    for (int j = 0; j < n; ++j) {
        std::vector<cplx> e(n, 0.0);
        e[j] = 1.0;
        const std::vector<cplx> col = solve(n, in.abar, e);
        for (int i = 0; i < n; ++i) k[i * n + j] = col[i];
    }
    for (int i = 0; i < n * n; ++i) a[i] = k[i] - omega * omega * d[i];
    return solve(n, a, f);
}

// The largest of amp(Omega) over [lo, hi]: a scan of `points` samples, then
// golden section on the best sample's neighbours down to 1e-13 relative.
BladePeak scan_peak(const std::function<double(double)>& amp, double lo, double hi, int points)
{
    int best = 0;
    double top = -1.0;
    for (int i = 0; i < points; ++i) {
        const double a = amp(lo + (hi - lo) * i / (points - 1));
        if (a > top) top = a, best = i;
    }
    double a = lo + (hi - lo) * std::max(0, best - 1) / (points - 1);
    double b = lo + (hi - lo) * std::min(points - 1, best + 1) / (points - 1);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    while (b - a > 1e-13 * b) {
        const double x1 = b - g * (b - a), x2 = a + g * (b - a);
        if (amp(x1) >= amp(x2))
            b = x2;
        else
            a = x1;
    }
    return BladePeak{0.5 * (a + b), amp(0.5 * (a + b))};
}

std::vector<double> random_gamma(int n, double sigma, unsigned seed)
{
    std::mt19937 gen(seed);
    std::normal_distribution<double> z(0.0, sigma);
    std::vector<double> g(n);
    for (double& v : g) v = std::pow(1.0 + z(gen), 2) - 1.0;
    return g;
}

}  // namespace

// Expected: the tuned torsion rotor forced in travelling wave EO responds as
// y_k = exp(i k beta_EO) a f / (1 - Omega^2 b), a = 1/(1 + i g) (the blade
// compliance at gamma = 0), b = a (1 + (mu/lam^2) C_M(beta_EO)); |1 - x b| is
// least at x = Re b/|b|^2, where it is |Im b|/|b|, so the peak is
// |a| |b| / |Im b| at Omega = sqrt(Re b)/|b|. AF is then 1 exactly: every blade's
// peak equals the wave's. Tolerances: the amplitude at a located maximum is
// flat to second order, so 1e-11 relative is rounding of the modal sum
// (condition ~ 1/g = 100) with margin; the frequency 1e-8 relative is the
// location accuracy the routine promises.
TEST(Forced, TunedPeakIsTheTravellingWaveClosedFormAndAfIsOne)
{
    for (int eo : {0, 2, 5}) {
        Case c = cmeta_case(12, 0.01);
        c.eo = eo;
        const CaseResult base = analyse_case(c);
        const ForcedResult fr = forced_response(c, base);
        const cplx cm = c.cmeta[eo == 0 ? c.nblade - 1 : eo - 1];
        const cplx a = 1.0 / cplx(1.0, 0.01);
        const cplx b = a * (1.0 + (c.amu / (c.rfreq * c.rfreq)) * cm);
        const double peak = std::abs(a) * std::abs(b) / std::fabs(b.imag());
        const double omega = std::sqrt(b.real()) / std::abs(b);
        EXPECT_NEAR(fr.tuned.peak.amp, peak, 1e-11 * peak) << "EO " << eo;
        EXPECT_NEAR(fr.tuned.peak.omega, omega, 1e-8 * omega) << "EO " << eo;
        EXPECT_TRUE(fr.tuned.travelling_wave);
        EXPECT_NEAR(fr.amp.af, 1.0, 1e-11) << "EO " << eo;
        for (const BladePeak& p : fr.peaks) EXPECT_NEAR(p.amp, peak, 1e-11 * peak);
    }
}

// Expected: a direct solve of the dynamic stiffness (Kbar - Omega^2 D) y = f
// written here (Kbar = abar^-1 by elimination, D with abar = I), on a mistuned
// torsion rotor with a non-symmetric support (ASUP) and on a mistuned
// bending-torsion rotor, at 20 random frequencies of the band. Tolerance
// 1e-10 relative to the largest blade response: both routes are backward
// stable, the condition of the dynamic stiffness near a pole is about 1/g =
// 100, times N M eps ~ 1e-14.
TEST(Forced, ModalSumEqualsDirectSolveAtRandomFrequencies)
{
    Case torsion = cmeta_case(9, 0.01);
    torsion.gamma = random_gamma(9, 0.02, 3);
    torsion.imech = 3;
    torsion.asup.assign(81, 0.0);
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-0.01, 0.01);
    for (double& v : torsion.asup) v = u(gen);
    Case section = section_case(7);
    section.gamma = random_gamma(7, 0.02, 4);
    section.gammab = random_gamma(7, 0.02, 6);
    for (const Case& c : {torsion, section}) {
        const CaseResult base = analyse_case(c);
        const FlutterInput in = flutter_input(c, base.phases, base.support, 1.0);
        const ForcedResult fr = forced_response(c, base);
        const std::vector<cplx> f = engine_order_force(c.nblade, c.eo, force_shape(c, in.nmode));
        for (int t = 0; t < 20; ++t) {
            const double omega = fr.band.lo + (fr.band.hi - fr.band.lo) * (t + 0.37) / 20.0;
            const std::vector<cplx> y = direct_response(in, f, omega);
            double big = 0.0;
            for (const cplx& v : y) big = std::max(big, std::abs(v));
            for (int k = 0; k < c.nblade; ++k) {
                const std::vector<cplx> yk = blade_response(fr.rotor, k, omega);
                for (int m = 0; m < in.nmode; ++m)
                    EXPECT_NEAR(std::abs(yk[m] - y[m * c.nblade + k]), 0.0, 1e-10 * big)
                        << "IBLADE " << c.iblade << " blade " << k + 1 << " Omega " << omega;
            }
        }
    }
}

// Expected: each blade's peak from a dense scan of 20001 points over the band
// refined by golden section to 1e-13 (written here). Tolerances: amplitude
// 1e-12 relative (both are maxima of the same function, flat to second order);
// frequency 1e-8 relative, the promised location accuracy (golden section on
// a peak of curvature ~ 1/g^2 locates it to ~ sqrt(eps) g ~ 1e-10).
TEST(Forced, PeaksAgreeWithDenseScanAndGoldenSection)
{
    Case c = cmeta_case(8, 0.01);
    c.gamma = random_gamma(8, 0.01, 11);
    const CaseResult base = analyse_case(c);
    const ForcedResult fr = forced_response(c, base);
    for (int k = 0; k < c.nblade; ++k) {
        const BladePeak p = scan_peak([&](double w) { return blade_amplitude(fr.rotor, k, w); },
                                      fr.band.lo, fr.band.hi, 20001);
        EXPECT_NEAR(fr.peaks[k].amp, p.amp, 1e-12 * p.amp) << "blade " << k + 1;
        EXPECT_NEAR(fr.peaks[k].omega, p.omega, 1e-8 * p.omega) << "blade " << k + 1;
    }
}

// Expected: one mistuned blade (blade 1, gamma = 0.03) among tuned ones,
// aerodynamic coupling only. The tuned dynamic stiffness T is circulant, its
// inverse E diag(1/t_r) E^-1 with t_r = 1 + i g - Omega^2 (1 + (mu/lam^2)
// C_M(beta_r)) in closed form per phase; blade 1's stiffness differs by
// delta = (1 + gamma)(1 + i g/sqrt(1 + gamma)) - (1 + i g), so by
// Sherman-Morrison y = T^-1 f - T^-1 e_1 delta (T^-1 f)_1 / (1 + delta
// (T^-1)_11). Its peaks by scan and golden section as above. Tolerances as in
// the peak test (1e-10 on the amplitude allows the O(N^2) sums of the two
// routes).
TEST(Forced, OneMistunedBladeMatchesShermanMorrisonModel)
{
    const int n = 10;
    Case c = cmeta_case(n, 0.005);
    c.gamma[0] = 0.03;
    const CaseResult base = analyse_case(c);
    const ForcedResult fr = forced_response(c, base);
    const double scale = c.amu / (c.rfreq * c.rfreq), g = 0.005, gm = 0.03;
    const cplx delta = (1.0 + gm) * cplx(1.0, g / std::sqrt(1.0 + gm)) - cplx(1.0, g);
    auto model = [&](double omega) {
        // Column l of T^-1: h[(k - l) mod N] = (1/N) sum_r exp(i (k - l) beta_r)/t_r.
        std::vector<cplx> h(n, 0.0), y0(n, 0.0), y(n);
        for (int r = 1; r <= n; ++r) {
            const cplx t = cplx(1.0, g) - omega * omega * (1.0 + scale * c.cmeta[r - 1]);
            for (int m = 0; m < n; ++m)
                h[m] += std::polar(1.0, 2.0 * pi * r * m / n) / t / double(n);
        }
        std::vector<cplx> f = engine_order_force(n, c.eo, {cplx(1.0, 0.0)});
        for (int k = 0; k < n; ++k)
            for (int l = 0; l < n; ++l) y0[k] += h[((k - l) % n + n) % n] * f[l];
        const cplx corr = delta * y0[0] / (1.0 + delta * h[0]);
        for (int k = 0; k < n; ++k) y[k] = y0[k] - h[k] * corr;
        return y;
    };
    for (int k = 0; k < n; ++k) {
        const BladePeak p = scan_peak([&](double w) { return std::abs(model(w)[k]); }, fr.band.lo,
                                      fr.band.hi, 4001);
        EXPECT_NEAR(fr.peaks[k].amp, p.amp, 1e-10 * p.amp) << "blade " << k + 1;
        EXPECT_NEAR(fr.peaks[k].omega, p.omega, 1e-8 * p.omega) << "blade " << k + 1;
    }
}

// Expected: Whitehead (1966), AF <= (1 + sqrt N)/2 for light, equal damping
// and weak coupling. A 6-blade rotor coupled only through a weak
// nearest-neighbour support (K0 a^s = 0.002 on the neighbours, no air) with
// loss factor 1e-4: no Monte Carlo sample and not the worst case found exceed
// the bound (1e-9 relative: rounding of located peaks); the worst case comes
// within 10 % of it (the search's measured distance is printed).
TEST(Forced, WhiteheadBoundHoldsAndWorstCaseApproachesIt)
{
    const int n = 6;
    Case c = cmeta_case(n, 1e-4);
    c.iaero = 0;
    c.cmeta.clear();
    c.imech = 3;
    c.asup.assign(n * n, 0.0);
    for (int k = 0; k < n; ++k) {
        c.asup[k * n + (k + 1) % n] = 0.002;
        c.asup[k * n + (k + n - 1) % n] = 0.002;
    }
    c.eo = 1;
    c.nmc = 200;
    c.sigmaf = 0.002;
    c.iworst = 1;
    const CaseResult base = analyse_case(c);
    const ForcedStudy st = forced_study(c, base, 2);
    const double bound = whitehead_bound(n);
    for (const Amplification& a : st.monte_carlo.samples) EXPECT_LE(a.af, bound * (1.0 + 1e-9));
    EXPECT_LE(st.worst.amp.af, bound * (1.0 + 1e-9));
    EXPECT_GE(st.worst.amp.af, 0.9 * bound);
    std::printf("worst case AF %.6f = %.4f of the bound %.6f (Monte Carlo largest %.6f)\n",
                st.worst.amp.af, st.worst.amp.af / bound, bound,
                st.monte_carlo.samples[st.monte_carlo.largest - 1].af);
}

// Expected: the Monte Carlo AF and the worst-case search are independent of
// the thread count and of the run (per-index results, seeded streams): the
// listing and the tables of 1 and 2 threads and of a second run are equal
// byte for byte.
TEST(Forced, MonteCarloIdenticalForAnyThreadCountAndRun)
{
    Case c = cmeta_case(5, 0.005);
    c.nmc = 40;
    c.sigmaf = 0.01;
    c.iworst = 1;
    const CaseResult base = analyse_case(c);
    const ForcedStudy one = forced_study(c, base, 1), two = forced_study(c, base, 2),
                      again = forced_study(c, base, 2);
    EXPECT_EQ(forced_listing(c, one), forced_listing(c, two));
    EXPECT_EQ(forced_listing(c, two), forced_listing(c, again));
    EXPECT_EQ(forced_tables(c, one), forced_tables(c, two));
}

// Expected: the distribution-free interval's ranks from the binomial law of
// K, the samples below the true percentile (published values). n = 100, q =
// 0.5: P(K <= 39) = 0.0176 <= 0.025 < P(K <= 40) = 0.0284, so r = 40, and by
// symmetry s = 61: on x_i = i the interval is [40, 61] (coverage P(40 <= K
// <= 60) = 0.965) around the percentile (definition 7) 50.5. n = 10, q =
// 0.99: P(K <= 8) = 1 - 0.99^10 - 10 0.99^9 0.01 = 0.0043, P(K <= 9) =
// 0.0956, so r = 9, and P(K >= 10) = 0.99^10 = 0.904: no upper end (+inf).
// n = 2, q = 0.5: P(K = 0) = P(K = 2) = 0.25, neither end. Exact ranks, hence
// equality.
TEST(Forced, PercentileIntervalFromOrderStatistics)
{
    std::vector<double> x(100);
    for (int i = 0; i < 100; ++i) x[i] = i + 1;
    const PercentileEstimate p = percentile_estimate(x, 0.5);
    EXPECT_EQ(p.value, 50.5);
    EXPECT_EQ(p.interval.lower, 40.0);
    EXPECT_EQ(p.interval.upper, 61.0);
    x.resize(10);
    const PercentileEstimate p99 = percentile_estimate(x, 0.99);
    EXPECT_EQ(p99.interval.lower, 9.0);
    EXPECT_EQ(p99.interval.upper, std::numeric_limits<double>::infinity());
    x.resize(2);
    const PercentileEstimate two = percentile_estimate(x, 0.5);
    EXPECT_EQ(two.interval.lower, -std::numeric_limits<double>::infinity());
    EXPECT_EQ(two.interval.upper, std::numeric_limits<double>::infinity());
}

namespace {

std::string deck_error(const std::string& deck)
{
    try {
        read_deck(deck, "t.deck", 1);
    } catch (const nml::Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

// Expected: the rules between the forced-response variables of docs/deck.md
// ("Rules between variables"), each message naming FILE:LINE:COL and what is
// allowed; a good deck reads in both forms to the same Case fields.
TEST(Forced, DeckRulesAndBothForms)
{
    const std::string head = "T\n&CASE NBLADE=4, FREF=100., IAERO=0,";
    EXPECT_EQ(deck_error(head + " IFORCE=1, EO=4 /\n"),
              "t.deck:2:50: error: EO = 4 is not an engine order of 4 blades; allowed 0 <= EO "
              "<= NBLADE - 1");
    EXPECT_EQ(deck_error(head + " EO=1 /\n"),
              "t.deck:2:40: error: EO = 1 has no effect without IFORCE = 1; allowed IFORCE = 1 "
              "with EO, or no EO");
    EXPECT_EQ(deck_error(head + " IFORCE=1, EO=1, IWORST=1 /\n"),
              "t.deck:2:60: error: IWORST = 1 searches mistuning patterns with |w_k/w0 - 1| <= "
              "SIGMAF, but SIGMAF = 0; allowed SIGMAF > 0 with IWORST = 1");
    EXPECT_NE(deck_error(head + " IFORCE=1 /\n").find("EO is missing (IFORCE = 1)"),
              std::string::npos);
    const Case n = read_deck(head +
                                 " IFORCE=1, EO=1, IWORST=1, SIGMAF=0.01, FEXCA=(2.,1.),"
                                 " FRFROM=90., FRTO=110., NFRF=20 /\n",
                             "t.deck", 1)
                       .at(0);
    EXPECT_EQ(n.iforce, 1);
    EXPECT_EQ(n.eo, 1);
    EXPECT_EQ(n.iworst, 1);
    EXPECT_EQ(n.fexca, cplx(2.0, 1.0));
    EXPECT_EQ(n.frfrom_hz, 90.0);
    EXPECT_EQ(n.frto_hz, 110.0);
    EXPECT_EQ(n.nfrf, 20);
    // The same case on cards: control, cascade (FREF in 61-70), ring, study
    // (SIGMAF 41-50, IFORCE 71), forced card, force-shape card.
    const std::string cards = "T\n    4    0\n" + std::string(60, ' ') + "      100.\n\n" +
        std::string(40, ' ') + "      0.01" + std::string(20, ' ') + "1\n" +
        "    1   20    1       90.      110.\n" + std::string(30, ' ') +
        "             2.             1.\n";
    const Case k = read_deck(cards, "t.crd", 1).at(0);
    EXPECT_EQ(k.iforce, 1);
    EXPECT_EQ(k.eo, 1);
    EXPECT_EQ(k.iworst, 1);
    EXPECT_EQ(k.sigmaf, 0.01);
    EXPECT_EQ(k.fexca, cplx(2.0, 1.0));
    EXPECT_EQ(k.fexch, cplx(0.0, 0.0));
    EXPECT_EQ(k.frfrom_hz, 90.0);
    EXPECT_EQ(k.frto_hz, 110.0);
    EXPECT_EQ(k.nfrf, 20);
}

// Expected: a rotor that flutters has no steady forced response, and the
// listing says so. Phase r = 1's supplied C_M is given Im C_M = +0.05 (Im p
// takes the sign of -Im C_M: docs/theory.md §2.7) with a loss factor 0.001
// below its aerodynamic share (mu/lam^2) 0.05 = 0.0025, so the flutter
// analysis (an independent route: the eigenvalues) finds Im p < 0; the
// forced section must then carry the caveat, and with NMC = 4 samples of
// SIGMAF 1e-3 (each still fluttering) count exactly the flutter Monte
// Carlo's unstable samples. The stable rotor of cmeta_case has neither line.
TEST(Forced, FlutteringRotorHasNoSteadyStateAndSaysSo)
{
    Case c = cmeta_case(6, 0.001);
    c.cmeta[0] = cplx(-0.2, 0.05);
    c.nmc = 4;
    c.sigmaf = 1e-3;
    const CaseResult base = analyse_case(c);
    ASSERT_LT(base.eigen.modes.front().p.imag(), 0.0);
    const MonteCarloResult mc = monte_carlo(c, base, 1);
    const ForcedStudy st = forced_study(c, base, 1);
    EXPECT_DOUBLE_EQ(st.least_damping, base.eigen.modes.front().p.imag());
    const std::string text = forced_listing(c, st, &mc);
    EXPECT_NE(text.find("THE ROTOR FLUTTERS"), std::string::npos);
    EXPECT_GT(mc.unstable, 0);
    EXPECT_NE(text.find(std::to_string(mc.unstable) + " OF 4 MONTE CARLO SAMPLES FLUTTER"),
              std::string::npos);

    Case s = cmeta_case(6, 0.01);
    s.nmc = 4;
    s.sigmaf = 1e-3;
    const CaseResult sb = analyse_case(s);
    ASSERT_GT(sb.eigen.modes.front().p.imag(), 0.0);
    const MonteCarloResult smc = monte_carlo(s, sb, 1);
    const std::string calm = forced_listing(s, forced_study(s, sb, 1), &smc);
    EXPECT_EQ(calm.find("FLUTTER"), std::string::npos);
}
