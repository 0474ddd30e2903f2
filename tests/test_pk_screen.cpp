// The screen of IPK = 1, NPK > 0 with interpolated coefficients (src/pk.cpp
// screen_coefficients, the series of src/forced_pk.cpp; docs/theory.md §8.1).
// Expected values: closed forms for the series' maps, Smith's coefficients
// computed exactly at the same lam, and the screen run with exact
// coefficients at every group's lam (interpolate = false) as before.
#include "analysis.hpp"
#include "deck.hpp"
#include "forced_pk.hpp"
#include "listing.hpp"
#include "pk.hpp"
#include "pk_test_cases.hpp"
#include "smith.hpp"
#include "smith_kernel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

using namespace mistflut;

namespace {

// The report form of an IPK = 1 case.
CaseResult report_form(const Case& c)
{
    Case r = c;
    r.ipk = 0;
    return analyse_case(r);
}

// The screen of a case's report form, interpolated (fast) and with exact
// coefficients at every group's lam (exact), and the bound of an estimate's
// difference: 4 (mu/lam0^2) |1 + p| pk_screen_tolerance 0.6 (see below).
struct Screens {
    CaseResult report;
    PkScreen fast, exact;
    double tol(const Case& c, cplx p) const
    {
        return 4.0 * c.amu / (c.rfreq * c.rfreq) * std::abs(1.0 + p) * pk_screen_tolerance * 0.6;
    }
};
Screens screens(const Case& c)
{
    Screens s;
    s.report = report_form(c);
    const CaseResult& r = s.report;
    s.fast = screen_modes(c, r.support, r.eigen.modes, r.phases);
    s.exact = screen_modes(c, r.support, r.eigen.modes, r.phases, 1.0, pk_screen_width, false);
    return s;
}

// The index the NPK = 1 ranking follows: least Im p, then least Re p.
std::size_t least_stable(const std::vector<cplx>& p)
{
    std::size_t best = 0;
    for (std::size_t j = 1; j < p.size(); ++j)
        if (p[j].imag() < p[best].imag() ||
            (p[j].imag() == p[best].imag() && p[j].real() < p[best].real()))
            best = j;
    return best;
}

}  // namespace

// Expected: the panel maps make the closed forms polynomials in s, so the
// series reproduces them to rounding: on [0.9, c] (plain lo, branch hi at the
// crossing c = 1.05) w = c - (c - 0.9)(1 - s)^2 and on [c, 1.2] (branch lo,
// plain hi) w = c + (1.2 - c) s^2, so sqrt|w - c| is linear and w^2 quartic
// in s: level 4 is exact, its check at level 8's nodes passes and the kept
// level 8 is exact too. 1e-13: about ten terms of size 1 rounded.
TEST(PkScreenSeries, PlainAndBranchEndsReproduceTheirClosedForms)
{
    const double cross = 1.05;
    auto f = [cross](double w) {
        return std::vector<cplx>{cplx(w * w, 0.0), cplx(0.0, std::sqrt(std::fabs(w - cross)))};
    };
    SeriesRule rule;
    rule.start = 1;
    rule.tolerance = 1e-12;
    rule.max_intervals = 16;
    rule.branch_band_ends = false;
    PiecewiseSeries s;
    const TermLoads t = term_series(f, {cross}, 0, 0.9, 1.2, rule, 1, s);
    ASSERT_EQ(s.panels.size(), 2u);
    EXPECT_FALSE(s.panels[0].branch_lo);
    EXPECT_TRUE(s.panels[0].branch_hi);
    EXPECT_TRUE(s.panels[1].branch_lo);
    EXPECT_FALSE(s.panels[1].branch_hi);
    EXPECT_TRUE(t.converged);
    std::vector<cplx> v;
    for (int i = 0; i <= 60; ++i) {
        const double w = 0.9 + 0.3 * i / 60.0;
        series_at(s, w, v);
        const std::vector<cplx> e = f(w);
        for (std::size_t k = 0; k < e.size(); ++k)
            EXPECT_LT(std::abs(v[k] - e[k]), 1e-13) << "w " << w << " entry " << k;
    }
}

// Expected: at every mode's final screen lam (lam0 Re sqrt(1 + p) of its
// estimate) the interpolated coefficients are Smith's computed there, to the
// rule's bound: pk_screen_tolerance of the largest coefficient. That bound is
// the coarser level's error at the kept level's new nodes, so the kept series
// should do better; the measured error is printed.
TEST(PkScreen, InterpolatedCoefficientsAreSmithsAtTheScreensLam)
{
    const Case c = six_blade_case(1);
    const CaseResult r = report_form(c);
    const ScreenCoefficients sc = screen_coefficients(c, r.eigen.modes, r.phases);
    const PkScreen screen = screen_modes(c, r.support, r.eigen.modes, r.phases);
    EXPECT_LE(sc.bound, pk_screen_tolerance);
    double worst = 0.0;
    for (const cplx& p : screen.p) {
        Case s = c;
        s.rfreq = c.rfreq * std::sqrt(1.0 + p).real();
        const std::vector<PhaseResult> exact = case_phases(s);
        const std::vector<PhaseResult> got = screen_phases(sc, r.phases, s.rfreq, c.rfreq);
        double big = 0.0, err = 0.0;
        for (std::size_t k = 0; k < exact.size(); ++k) {
            ASSERT_FALSE(sc.phase[k].panels.empty());
            const LeCoefficients &a = exact[k].smith.c, &b = got[k].smith.c;
            for (cplx x : {a.cfa, a.cma, a.cfq, a.cmq}) big = std::max(big, std::abs(x));
            err = std::max({err, std::abs(a.cfa - b.cfa), std::abs(a.cma - b.cma),
                            std::abs(a.cfq - b.cfq), std::abs(a.cmq - b.cmq)});
        }
        worst = std::max(worst, err / big);
        EXPECT_LE(err, pk_screen_tolerance * big) << "lam " << s.rfreq;
    }
    std::printf(
        "  largest interpolation error at the screen's lam: %.2e of the largest "
        "coefficient (bound %.0e)\n",
        worst, pk_screen_tolerance);
}

// Expected: a screen node (screen_node: ATOL pk_screen_atol on a kernel
// fitted to pk_screen_fit) is Smith's coefficient set on the full fit to ATOL
// 1e-10 within pk_screen_fit of the largest coefficient. The fit drops
// Chebyshev terms below pk_screen_fit of the kernel's largest and the
// coefficients are integrals of the kernel, so their error is of that order
// (an empirical bound, the fit's error being what counts: ATOL 1e-6 alone
// errs by 2e-8); measured (printed): 1.9e-7 of the largest at TP125, 8.9e-8
// at w = 1.045 next to phase 33's crossing (1.04533; 3.3e-7 at that phase's
// own series nodes next to it), 5.2e-6 and 3.1e-6 at
// the two hard points (s/c 0.5, stagger 45 deg, M 0.8, lam 10; s/c 1,
// 30 deg, M 0.9, lam 4), a margin of 1.9 at least. Half of TP125's phases
// at w 0.9, 1, 1.045, 1.1. And the loose fit is shorter than the full one
// (fewer Chebyshev terms of R on x > 0), so the nodes are cheaper.
TEST(PkScreen, LooselyFittedNodesAreWithinTheFitTolerance)
{
    struct Point {
        double soverc, staggr, mach, lam;
        int nblade;
    };
    const Point points[] = {{0.8134, 29.75, 0.795, 1.79 * 0.9, 38},
                            {0.8134, 29.75, 0.795, 1.79, 38},
                            {0.8134, 29.75, 0.795, 1.79 * 1.045, 38},
                            {0.8134, 29.75, 0.795, 1.79 * 1.1, 38},
                            {0.5, 45.0, 0.8, 10.0, 4},
                            {1.0, 30.0, 0.9, 4.0, 4}};
    for (const Point& q : points) {
        Case c;
        c.soverc = q.soverc;
        c.staggr_deg = q.staggr;
        c.mach = q.mach;
        c.rfreq = q.lam;
        c.iconv = 1;
        Cascade exact_cascade = case_cascade(c);
        SmithOptions exact;
        exact.converged = true;
        exact.atol = 1e-10;
        double worst = 0.0;
        for (int r = 1; r < q.nblade; r += 2) {
            const double beta = 2.0 * pi * r / q.nblade;
            const LeCoefficients a = smith_coefficients(exact_cascade, beta, exact).c;
            const LeCoefficients b = screen_node(c, beta, q.lam);
            double big = 0.0, err = 0.0;
            for (cplx x : {a.cfa, a.cma, a.cfq, a.cmq}) big = std::max(big, std::abs(x));
            err = std::max({std::abs(a.cfa - b.cfa), std::abs(a.cma - b.cma),
                            std::abs(a.cfq - b.cfq), std::abs(a.cmq - b.cmq)});
            EXPECT_LE(err, pk_screen_fit * big) << "lam " << q.lam << " r " << r;
            worst = std::max(worst, err / big);
            const smith_detail::Flow f = smith_detail::make_flow(exact_cascade, beta);
            EXPECT_LT(smith_detail::fit_kernel(f, pk_screen_fit).reg[0].c.size(),
                      smith_detail::fit_kernel(f).reg[0].c.size());
        }
        std::printf("  s/c %.4g M %.3g lam %.4g: node error %.1e of the largest coefficient\n",
                    q.soverc, q.mach, q.lam, worst);
    }
}

// Expected: the interpolated screen's estimates are those of the screen with
// exact coefficients at every group's lam (the screen before the series):
// the estimate moves with the coefficients by about (mu/lam0^2) |1 + p| dC,
// dC the coefficient error, at most pk_screen_tolerance times the largest
// coefficient (0.6 here); a factor 4 is allowed for the carried estimates
// (each mode's estimate carried along its secant from the group's lam) and
// the non-normal rotor. And NPK = 1 follows the same mode (ND -1, the least
// stable consistent one, tests/test_pk.cpp).
TEST(PkScreen, InterpolatedEstimatesAreTheExactScreens)
{
    const Case c = six_blade_case(1);
    const Screens s = screens(c);
    EXPECT_EQ(s.exact.smith_phases, 0);
    for (std::size_t j = 0; j < s.fast.p.size(); ++j) {
        EXPECT_NEAR(s.fast.p[j].real(), s.exact.p[j].real(), s.tol(c, s.exact.p[j])) << j;
        EXPECT_NEAR(s.fast.p[j].imag(), s.exact.p[j].imag(), s.tol(c, s.exact.p[j])) << j;
    }
    EXPECT_EQ(least_stable(s.fast.p), least_stable(s.exact.p));
    EXPECT_EQ(s.report.eigen.modes[least_stable(s.fast.p)].nd, -1);
}

// Expected: on the report's mistuned TP125 deck (fig13_tp125_mistuned, 38
// blades, every phase in every mode) the interpolated screen ranks the same
// mode first as the exact one, ND -5 (the least stable consistent mode of
// NPK = 0 as well, Im p about -0.0008: theory §8.1, checked by running NPK =
// 0), and its estimate is the exact screen's to the bound of the test above.
// It needs far fewer coefficient sets than the exact screen's groups: fewer
// than 10 per phase.
TEST(PkScreen, MistunedTp125RanksTheSameModeFirst)
{
    const Case c = reference_pk_case("fig13_tp125_mistuned.nml", 1, 1);
    const Screens s = screens(c);
    const std::size_t j = least_stable(s.fast.p);
    EXPECT_EQ(j, least_stable(s.exact.p));
    EXPECT_EQ(s.report.eigen.modes[j].nd, -5);
    EXPECT_NEAR(s.fast.p[j].real(), s.exact.p[j].real(), s.tol(c, s.exact.p[j]));
    EXPECT_NEAR(s.fast.p[j].imag(), s.exact.p[j].imag(), s.tol(c, s.exact.p[j]));
    EXPECT_LT(s.fast.smith_phases, 10 * c.nblade);
    std::printf("  ND -5: interpolated %.6f%+.6fi, exact %.6f%+.6fi, %d coefficient sets\n",
                s.fast.p[j].real(), s.fast.p[j].imag(), s.exact.p[j].real(), s.exact.p[j].imag(),
                s.fast.smith_phases);
}

// Expected: on the mistuned TP125 deck NPK = 1 follows the mode NPK = 0
// finds least stable among all 38 consistent ones (ND -5, Im p -0.000757 at
// lam 1.86048 with the deck's coefficients, NPK = 0's listing; 1e-5 and 1e-4
// only identify it), by the same search from the same start with the same
// series (so to 1e-12 relative, as PkMethod.AllModesAndLeastStableAgree);
// only that one mode is consistent with NPK = 1.
TEST(PkScreen, MistunedTp125LeastStableAsNpk0)
{
    const Case one = reference_pk_case("fig13_tp125_mistuned.nml", 1, 1);
    Case all = one;
    all.npk = 0;
    const CaseResult r1 = analyse_case(one), r0 = analyse_case(all);
    const FlutterMode &m1 = r1.eigen.modes.front(), &m0 = r0.eigen.modes.front();
    ASSERT_GT(m1.pk_iterations, 0);
    for (const FlutterMode& m : r0.eigen.modes) EXPECT_GT(m.pk_iterations, 0);
    EXPECT_EQ(m1.nd, m0.nd);
    EXPECT_EQ(m0.nd, -5);
    EXPECT_NEAR(m1.p.real(), m0.p.real(), 1e-12 * std::abs(m0.p));
    EXPECT_NEAR(m1.p.imag(), m0.p.imag(), 1e-12 * std::abs(m0.p));
    EXPECT_NEAR(m0.p.imag(), -0.000757, 1e-5);
    EXPECT_NEAR(m0.rfreq_mode, 1.86048, 1e-4);
    int consistent = 0;
    for (const FlutterMode& m : r1.eigen.modes) consistent += m.pk_iterations > 0;
    EXPECT_EQ(consistent, 1);
}

// Expected: with converged coefficients (the benchmark's case) the mistuned
// TP125 deck's followed mode settles in two exact passes, the second
// carrying some phases from the first by the series' change over the step
// (4.7e-8 in lam): at least one, and only phases whose harmonic in the
// consistent mode is at most pk_carry_harmonic (the rule also asks it of the
// start's). It is still a fixed point of Smith's coefficients: rebuilt from
// scratch at its lam (every phase computed), the eigenproblem has m.p among
// its eigenvalues and lam0 Re sqrt(1 + p) = lam within pk_tolerance lam, as
// the carry's check estimates. For p the check allows lam0 |d sqrt(1 + p)|
// up to pk_tolerance lam, so |dp| up to 2 |sqrt(1 + p)| pk_tolerance lam /
// lam0 (2.2e-10 here); measured 8.0e-15 (printed) with 22 phases carried.
TEST(PkScreen, CarriedConfirmingPassIsAFixedPointOfSmithsCoefficients)
{
    Case c = reference_pk_case("fig13_tp125_mistuned.nml", 1, 1);
    c.iconv = 1;
    const CaseResult r = analyse_case(c);
    const FlutterMode& m = r.eigen.modes.front();
    ASSERT_EQ(m.pk_iterations, 2);
    int allowed = 0;
    for (double h : m.harmonics) allowed += h <= pk_carry_harmonic;
    EXPECT_GT(m.pk_carried, 0);
    EXPECT_LE(m.pk_carried, allowed);
    std::size_t k = 0;
    const FlutterResult exact = rebuilt_at_own_lam(c, r.support, m, k);
    const cplx p = exact.modes[k].p;
    const double dp = std::abs(p - m.p), lam = m.rfreq_mode;
    EXPECT_LT(dp, 2.0 * std::abs(std::sqrt(1.0 + p)) * pk_tolerance * lam / c.rfreq);
    EXPECT_LE(std::fabs(c.rfreq * std::sqrt(1.0 + p).real() - lam), pk_tolerance * lam);
    std::printf("  %d phase sets carried; against exact coefficients |dp| %.1e\n", m.pk_carried,
                dp);
}

// Expected: on the mistuned TP125 deck a phase with no crossing near its band
// has the band centred on w = 1 (lo + hi = 2), so w = 1 is the middle node of
// its Lobatto levels and the series there returns the report form's
// coefficients: an interpolant at its node, to the rounding of the Chebyshev
// sums (a few ulps of terms of size 1: 1e-13). Such a phase then costs two
// coefficient sets when its first level passes (lo and hi; w = 1 is free).
TEST(PkScreen, CentredBandTakesTheReportFormAtItsMiddleNode)
{
    const Case c = reference_pk_case("fig13_tp125_mistuned.nml", 1, 1);
    const CaseResult r = report_form(c);
    const ScreenCoefficients sc = screen_coefficients(c, r.eigen.modes, r.phases);
    int centred = 0;
    for (int k = 0; k < c.nblade; ++k) {
        const PiecewiseSeries& s = sc.phase[k];
        if (s.panels.size() != 1 || std::fabs(s.lo() + s.hi() - 2.0) > 1e-12) continue;
        ++centred;
        std::vector<cplx> v;
        series_at(s, 1.0, v);
        const LeCoefficients& e = r.phases[k].smith.c;
        const cplx want[4] = {e.cfa, e.cma, e.cfq, e.cmq};
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(std::abs(v[j] - want[j]), 0.0, 1e-13) << k;
    }
    EXPECT_GT(centred, c.nblade / 2);
}

// Expected: on the mistuned TP125 deck the series' coefficient sets are one
// per distinct node of a phase's panels (panel_node of each panel's level,
// counted here), w = 1 excepted (the report form's): a crossing between two
// panels is the last node of one and the first of the next, the same w to
// the bit, and is computed once.
TEST(PkScreen, SharedCrossingNodeIsComputedOnce)
{
    const Case c = reference_pk_case("fig13_tp125_mistuned.nml", 1, 1);
    const CaseResult r = report_form(c);
    const ScreenCoefficients sc = screen_coefficients(c, r.eigen.modes, r.phases);
    int nodes = 0, shared = 0;
    for (const PiecewiseSeries& s : sc.phase) {
        std::vector<double> w;
        for (const ChebyshevSeries& p : s.panels) {
            const int n = static_cast<int>(p.coef.size()) - 1;
            for (int i = 0; i <= n; ++i)
                w.push_back(panel_node(p.lo, p.hi, i, n, p.branch_lo, p.branch_hi));
        }
        const std::size_t all = w.size();
        std::sort(w.begin(), w.end());
        w.erase(std::unique(w.begin(), w.end()), w.end());
        shared += static_cast<int>(all - w.size());
        nodes += static_cast<int>(w.size() - std::count(w.begin(), w.end(), 1.0));
    }
    EXPECT_EQ(sc.smith_phases, nodes);
    EXPECT_GT(shared, 0);
    std::printf("  %d coefficient sets, %d crossing nodes shared by two panels\n", nodes, shared);
}

namespace {

// ND k's p-k eigenvalue of a tuned row at lam from the report form at RFREQ =
// lam (IPK = 0): a tuned IBLADE = 1 row has one eigenvalue per nodal
// diameter, 1 + nu = 1/Omega^2 with Omega^2 = 1 + p, and holding the flow
// speed at lam0 instead scales the aerodynamic part of 1/Omega^2 - 1 by
// (lam/lam0)^2: 1 + p_pk = 1 - (lam/lam0)^2 (1/(1 + p_rf) - 1).
cplx tuned_pk_p(Case c, double lam, int nd)
{
    const double lam0 = c.rfreq;
    c.ipk = 0;
    c.rfreq = lam;
    for (const FlutterMode& m : analyse_case(c).eigen.modes)
        if (m.nd == nd) return -(lam / lam0) * (lam / lam0) * (1.0 / (1.0 + m.p) - 1.0);
    ADD_FAILURE() << "no mode of nodal diameter " << nd;
    return 0.0;
}

}  // namespace

// Expected: on a branch with several fixed points the least stable is the
// consistent mode. Eight tuned TP125-cascade blades, NPK = 0. At RFREQ 1.085
// ND 4's f(lam) = lam0 Re sqrt(1 + p(lam)) - lam, from the report form at each
// lam (tuned_pk_p, not the p-k code), changes sign three times on [1.10, 1.13]
// (at 1.1101 just below its phase's resonance crossing at 1.11099, where Im p
// = -0.045, and at 1.1160 and 1.1233, both stable); the search from the report
// form reaches 1.1233 (Im p = +0.107: the run said STABLE before the branch
// was searched). At RFREQ 1.12 the fluttering root (Im p about -0.004) lies
// below lam0, outside the span of lam0, the report-form lam and the search's
// root (the first range searched said STABLE there too). The roots here: a
// 2e-4 grid (the cusp's root lies 9e-4 below the crossing at 1.085) and 60
// bisections (below 1e-15 in lam). Asserted: the listed least stable mode is
// ND 4 with the smallest Im p of those roots, to 1e-7 (the program stops at
// 1e-10 in lam; |dp/dlam| is below 1e3 there), and it flutters.
TEST(PkMethod, LeastStableFixedPointOfABranch)
{
    for (const char* rfreq : {"1.085", "1.12"}) {
        const Case c =
            read_deck(
                std::string("T\n&CASE NBLADE = 8, FREF = 1000., SOVERC = 0.8134, STAGGR = 29.75,"
                            " MACH = 0.795, ETA = 0.44, AMU = 0.76, IPK = 1, NPK = 0, RFREQ = ") +
                    rfreq + " /\n",
                "t.nml", 1)
                .at(0);
        const double lam0 = c.rfreq;
        auto f = [&](double lam) {
            return lam0 * std::sqrt(1.0 + tuned_pk_p(c, lam, 4)).real() - lam;
        };
        double least = 1e300;
        int roots = 0;
        double a = 1.10, fa = f(a);
        for (double b = a + 2e-4; b <= 1.13; b += 2e-4) {
            const double fb = f(b);
            if ((fa > 0.0) != (fb > 0.0)) {
                double lo = a, hi = b, flo = fa;
                for (int i = 0; i < 60; ++i) {
                    const double mid = 0.5 * (lo + hi), fm = f(mid);
                    if ((fm > 0.0) == (flo > 0.0)) {
                        lo = mid;
                        flo = fm;
                    } else {
                        hi = mid;
                    }
                }
                least = std::min(least, tuned_pk_p(c, 0.5 * (lo + hi), 4).imag());
                ++roots;
            }
            a = b;
            fa = fb;
        }
        EXPECT_GE(roots, 2) << rfreq;
        const CaseResult r = analyse_case(c);
        const FlutterMode& m = r.eigen.modes.front();
        EXPECT_EQ(m.nd, 4) << rfreq;
        EXPECT_NEAR(m.p.imag(), least, 1e-7) << rfreq;
        EXPECT_LT(m.p.imag(), 0.0) << rfreq;
    }
}

// Expected: NPK at least the number of modes follows every mode, as NPK = 0
// (eight tuned blades, IBLADE = 1: 8 modes; NPK = 100), and the listing says
// EVERY MODE, not "THE 100 LEAST STABLE"; equal results (the same
// computation), hence equality.
TEST(PkMethod, NpkAboveTheModesFollowsEveryMode)
{
    const std::string deck =
        "T\n&CASE NBLADE = 8, FREF = 1000., SOVERC = 0.8134, STAGGR = 29.75, MACH = 0.795,"
        " RFREQ = 1.2, ETA = 0.44, AMU = 0.76, IPK = 1, NPK = ";
    const Case all = read_deck(deck + "0 /\n", "t.nml", 1).at(0);
    const Case many = read_deck(deck + "100 /\n", "t.nml", 1).at(0);
    const CaseResult r0 = analyse_case(all), r1 = analyse_case(many);
    ASSERT_EQ(r0.eigen.modes.size(), r1.eigen.modes.size());
    for (std::size_t j = 0; j < r0.eigen.modes.size(); ++j) {
        EXPECT_EQ(r0.eigen.modes[j].p, r1.eigen.modes[j].p) << j;
        EXPECT_GT(r1.eigen.modes[j].pk_iterations, 0) << j;
    }
    const std::string listing = case_listing(many, r1);
    EXPECT_NE(listing.find("IPK = 1: EVERY MODE MADE FREQUENCY-CONSISTENT"), std::string::npos);
    EXPECT_EQ(listing.find("THE 100 LEAST STABLE"), std::string::npos);
}
