// The frequency-consistent form (IPK = 1, the p-k method; src/pk.cpp,
// docs/theory.md §8.1). Expected values come from the independent typical
// section of tests/reference/typical_section.hpp (Theodorsen's C(k), its own
// p-k iteration) and from the 2x2 determinant of the consistent equations
// written out here.
#include "analysis.hpp"
#include "deck.hpp"
#include "flutter.hpp"
#include "listing.hpp"
#include "pk.hpp"
#include "studies.hpp"

#include "monte_carlo_test_util.hpp"
#include "pk_test_cases.hpp"
#include "typical_section.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

using namespace mistflut;

namespace {

// Hodges & Pierce's section in deck variables (docs/notes_bending_torsion.md §4).
const typsec::BladeDeck kHodgesPierce{0.4, 0.05, std::sqrt(0.06), 4.0 / (20.0 * 0.06), 0.4, 0.0};

// The tuned section on Smith's theory at s/c, M = 0, converged coefficients,
// IPK = 1 with npk modes made consistent.
Case pk_case(double lam0, double soverc, int npk)
{
    Case c;
    c.number = 1;
    c.title = "PK";
    c.nblade = 4;
    c.fref_hz = 100.0;
    c.iblade = 2;
    c.fbend_hz = 100.0 * kHodgesPierce.sigma;
    c.xalpha = kHodgesPierce.xalpha;
    c.ralpha = kHodgesPierce.ralpha;
    c.iaero = 1;
    c.soverc = soverc;
    c.staggr_deg = 30.0;
    c.rfreq = lam0;
    c.eta = kHodgesPierce.eta;
    c.amu = kHodgesPierce.amu;
    c.iconv = 1;
    c.atol = 1e-10;
    c.gamma.assign(4, 0.0);
    c.dpi.assign(4, 0.0);
    c.jrat.assign(4, 1.0);
    c.gammab.assign(4, 0.0);
    c.dpib.assign(4, 0.0);
    c.ipk = 1;
    c.npk = npk;
    return c;
}

}  // namespace

// Expected: a consistent mode is a fixed point: its coefficients' lam is
// RFREQ Re sqrt(1+p) (to 1e-10 relative, the iteration's tolerance, times the
// contraction factor: 1e-9 asserted), and Omega^2 = 1 + p solves the
// consistent equations of its own phase, det(Kbar - (mu/lam0^2) A(lam) -
// Omega^2 Mbar) = 0 with A from Smith's coefficients at that lam, written out
// here (relative to the product of the row norms: 1e-9, the eigenvalue's
// residual after 1e-10 in lam).
TEST(PkMethod, ConsistentModeIsAFixedPoint)
{
    const Case c = pk_case(1.1, 2.0, 1);
    const CaseResult r = analyse_case(c);
    const FlutterMode& m = r.eigen.modes.front();
    ASSERT_GT(m.pk_iterations, 0);
    const double lam = m.rfreq_mode;
    EXPECT_NEAR(lam, c.rfreq * std::sqrt(1.0 + m.p).real(), 1e-9 * lam);
    Case s = c;
    s.rfreq = lam;
    const std::vector<PhaseResult> phases = case_phases(s);
    const double ra2 = c.ralpha * c.ralpha, f = c.amu / (c.rfreq * c.rfreq);
    const double sig2 = std::pow(c.fbend_hz / c.fref_hz, 2);
    const cplx o2 = 1.0 + m.p;
    double best = 1e300;
    for (const PhaseResult& ph : phases) {
        const std::array<cplx, 4> a = strip_load_matrix(ph.smith.c, c.eta, lam);
        const cplx d11 = sig2 / ra2 - f * a[0] - o2 / ra2;
        const cplx d12 = -f * a[1] - o2 * c.xalpha / ra2;
        const cplx d21 = -f * a[2] - o2 * c.xalpha / ra2;
        const cplx d22 = 1.0 - f * a[3] - o2;
        const double norm = (std::abs(d11) + std::abs(d12)) * (std::abs(d21) + std::abs(d22));
        best = std::min(best, std::abs(d11 * d22 - d12 * d21) / norm);
    }
    EXPECT_LT(best, 1e-9);
}

// Expected: the consistent mode is the full eigensolve's mode at its own lam
// (zgeev on Z rebuilt at that lam with the case's support): the follow takes p, the
// shape's harmonics, the nodal diameter and the bending and torsion shares
// from its Rayleigh-quotient iteration, stopped at a residual of
// pk_follow_residual |Z|_F (1e-12), so p is zgeev's to about that residual
// times the eigenvalue's condition and the shares, quadratic in the vector,
// to about the residual over the gap to the next eigenvalue (printed): 1e-9
// leaves room for conditions and 1/gap up to 1e3.
TEST(PkMethod, ConsistentModeIsTheEigensolvesMode)
{
    const Case c = pk_case(1.1, 2.0, 1);
    const CaseResult r = analyse_case(c);
    const FlutterMode& m = r.eigen.modes.front();
    ASSERT_GT(m.pk_iterations, 0);
    std::size_t best = 0;
    const FlutterResult e = rebuilt_at_own_lam(c, r.support, m, best);
    const FlutterMode& x = e.modes[best];
    ASSERT_EQ(m.share.size(), 2u);
    ASSERT_EQ(x.share.size(), 2u);
    double gap = 1e300;
    for (std::size_t j = 0; j < e.modes.size(); ++j)
        if (j != best) gap = std::min(gap, std::abs(e.modes[j].nu - x.nu));
    const double dp = std::abs(m.p - x.p), dshare = std::fabs(m.share[0] - x.share[0]);
    std::printf("  gap to the next eigenvalue of Z %.3g; |dp| %.1e, |d share| %.1e\n", gap, dp,
                dshare);
    EXPECT_NEAR(m.p.real(), x.p.real(), 1e-9);
    EXPECT_NEAR(m.p.imag(), x.p.imag(), 1e-9);
    EXPECT_EQ(m.nd, x.nd);
    for (std::size_t k = 0; k < 2; ++k) EXPECT_NEAR(m.share[k], x.share[k], 1e-9) << k;
    ASSERT_EQ(m.harmonics.size(), x.harmonics.size());
    for (std::size_t k = 0; k < x.harmonics.size(); ++k)
        EXPECT_NEAR(m.harmonics[k], x.harmonics[k], 1e-9) << k;
}

// Expected: NPK = 1 makes the screen's least stable mode consistent; NPK = 0
// makes every mode consistent, that one among them: the consistent
// mode of NPK = 1 is one of NPK = 0's (1e-12 relative: the same iteration
// from the same start, independent of the other modes).
TEST(PkMethod, AllModesAndLeastStableAgree)
{
    const CaseResult one = analyse_case(pk_case(0.88, 2.0, 1));
    const CaseResult all = analyse_case(pk_case(0.88, 2.0, 0));
    const cplx p1 = one.eigen.modes.front().p;
    ASSERT_GT(one.eigen.modes.front().pk_iterations, 0);
    double best = 1e300;
    for (const FlutterMode& m : all.eigen.modes) {
        EXPECT_GT(m.pk_iterations, 0);
        best = std::min(best, std::abs(m.p - p1));
    }
    EXPECT_LT(best, 1e-12 * std::abs(p1));
    int consistent = 0;
    for (const FlutterMode& m : one.eigen.modes) consistent += m.pk_iterations > 0;
    EXPECT_EQ(consistent, 1);
}

// Expected: in the isolated limit (s/c = 100, M = 0) the consistent modes are
// the reference's p-k eigenvalues of the typical section (typsec::pk_mode at
// V = 2/RFREQ from each still-air frequency, 1 + p = -lambda^2), both branches,
// below and beyond the flutter speed (RFREQ_F = 0.9158). Tolerance: 2 dc |1+p|,
// dc the largest |Smith - Theodorsen| of the four coefficients at the mode's
// lam (the gap effect), as for the report form's isolated limit.
TEST(PkMethod, IsolatedLimitIsTheTypicalSectionPk)
{
    const typsec::Section sec = typsec::to_theodorsen(kHodgesPierce);
    const std::array<double, 2> w = typsec::still_air_frequencies(sec);
    for (double lam0 : {1.3, 0.85}) {
        const CaseResult r = analyse_case(pk_case(lam0, 100.0, 0));
        for (double w0 : w) {
            const typsec::PkMode ref = typsec::pk_mode(sec, 2.0 / lam0, cplx(0.0, w0));
            const cplx p_ref = -ref.lambda * ref.lambda - 1.0;
            const FlutterMode* m = &r.eigen.modes.front();
            for (const FlutterMode& x : r.eigen.modes)
                if (std::abs(x.p - p_ref) < std::abs(m->p - p_ref)) m = &x;
            double dc = 0.0;
            const typsec::LeCoeffs t = typsec::isolated_le(m->rfreq_mode);
            for (const PhaseResult& ph : case_phases(pk_case(m->rfreq_mode, 100.0, 1)))
                for (cplx e : {ph.smith.c.cfa - t.cfa, ph.smith.c.cma - t.cma,
                               ph.smith.c.cfq - t.cfq, ph.smith.c.cmq - t.cmq})
                    dc = std::max(dc, std::abs(e));
            const double diff = std::abs(m->p - p_ref);
            std::printf(
                "  RFREQ %.2f: p %.9f%+.9fi, reference %.9f%+.9fi, |diff| %.2e, gap "
                "effect %.2e\n",
                lam0, m->p.real(), m->p.imag(), p_ref.real(), p_ref.imag(), diff, dc);
            EXPECT_LT(std::abs(m->p - p_ref), 2.0 * dc * std::abs(1.0 + p_ref));
            EXPECT_EQ(m->p.imag() < 0.0, p_ref.imag() < 0.0);
        }
    }
}

// Expected: the Monte Carlo with IPK = 1 takes, for each sample, the least
// stable consistent mode of that sample's rotor: the same as analyse_case of
// the sample's case written out here (same draws, sample_normals), to 1e-12.
TEST(PkMethod, MonteCarloSamplesAreConsistentCases)
{
    Case c = pk_case(0.9, 2.0, 1);
    c.iconv = 0;
    c.nmc = 3;
    c.sigmaf = 0.02;
    const CaseResult base = analyse_case(c);
    const MonteCarloResult mc = monte_carlo(c, base, 1);
    for (int i = 0; i < c.nmc; ++i) {
        const Case s = monte_carlo_test::sample_case(c, i);
        const CaseResult rs = analyse_case(s);
        const FlutterMode& m = rs.eigen.modes.front();
        EXPECT_NEAR(mc.samples[i].min_damping, m.p.imag(), 1e-12);
        EXPECT_NEAR(mc.samples[i].freq_hz, m.freq_hz, 1e-10 * m.freq_hz);
    }
}

// Expected: the deck's IPK and NPK in both forms (control card columns 71-72
// and the p-k card, namelist/README.md) give the same Case; IPK = 1 needs
// Smith's theory, NPK needs IPK = 1 (docs/deck.md).
TEST(PkMethod, DeckFormsAndRules)
{
    const std::string head =
        "PK\n&CASE NBLADE = 2, FREF = 100., SOVERC = 1., STAGGR = 30.,\n"
        " RFREQ = 1., ETA = 0.4, AMU = 0.1,";
    const Case a = read_deck(head + " IPK = 1, NPK = 0 /\n", "t.nml", 1).at(0);
    EXPECT_EQ(a.ipk, 1);
    EXPECT_EQ(a.npk, 0);
    char ctl[96];
    std::snprintf(ctl, sizeof ctl, "%5d%65s%2d", 2, "", 1);  // NBLADE, IPK in 71-72
    const std::string cards = "PK\n" + std::string(ctl) +
        "\n        1.     30.          0.        1.       0.4       0.1"
        "      100.\n\n\n    0\n";
    const Case b = read_deck(cards, "t.crd", 1).at(0);
    EXPECT_EQ(b.ipk, a.ipk);
    EXPECT_EQ(b.npk, a.npk);
    EXPECT_EQ(b.rfreq, a.rfreq);
    auto error = [](const std::string& text) {
        try {
            read_deck(text, "t.nml", 1);
        } catch (const nml::Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(error("PK\n&CASE NBLADE = 2, FREF = 100., IAERO = 0, IPK = 1 /\n")
                  .find("allowed IPK = 1 with IAERO = 1"),
              std::string::npos);
    EXPECT_NE(error(head + " NPK = 2 /\n").find("NPK = 2 has no effect without IPK = 1"),
              std::string::npos);
}

// Expected: ITERF with IPK = 1 reaches its fixed point: the damping term is
// evaluated at the frequency of the least stable consistent mode (1e-8
// relative, ITERF's tolerance), and that mode is consistent (lam = RFREQ Re
// sqrt(1+p) to 1e-9).
TEST(PkMethod, IterfWithConsistentModes)
{
    Case c = pk_case(0.88, 2.0, 1);
    c.iconv = 0;
    c.dpi.assign(4, 0.02);
    c.dpib.assign(4, 0.02);
    c.iterf = 1;
    const CaseResult one = analyse_case(c);
    const IterfResult it = iterate_frequency(c, one);
    ASSERT_TRUE(it.converged);
    const FlutterMode& m = it.consistent.eigen.modes.front();
    EXPECT_NEAR(m.freq_hz, it.history_hz.back(), 1e-8 * m.freq_hz);
    ASSERT_GT(m.pk_iterations, 0);
    EXPECT_NEAR(m.rfreq_mode, c.rfreq * std::sqrt(1.0 + m.p).real(), 1e-9 * m.rfreq_mode);
}

// Expected: with IPK = 1 the RFREQ at which the least damping crosses zero is
// the flutter speed, RFREQ_F = 2/V_F with V_F = U_F/(b w_alpha) of the
// reference's k-method flutter point (0.915786574705 for Hodges & Pierce),
// and lam_F/RFREQ_F = Re sqrt(1 + p_F) = w_F/w_alpha. On Smith's theory at
// s/c = 100: to 2e-4 relative, twice the gap effect on the coefficients there
// (about 1e-4, measured in the other isolated-limit tests).
TEST(PkMethod, FlutterSpeedIsTheKMethodSpeed)
{
    const typsec::FlutterPoint kf = typsec::k_method_flutter(typsec::to_theodorsen(kHodgesPierce));
    ASSERT_TRUE(kf.found);
    const double expected = 2.0 / kf.speed;
    auto damping = [](double lam0) {  // two blades: the phases 180 and 360 deg
        Case c = pk_case(lam0, 100.0, 0);
        c.nblade = 2;
        for (auto* v : {&c.gamma, &c.dpi, &c.gammab, &c.dpib}) v->assign(2, 0.0);
        c.jrat.assign(2, 1.0);
        c.iconv = 0;
        c.ncoll = 8;
        return analyse_case(c).eigen.modes.front();
    };
    // Flutter below the flutter RFREQ (higher speed); the zero by the
    // Illinois variant of regula falsi, to 1e-9 in RFREQ.
    double a = 0.85, b = 1.0, fa = damping(a).p.imag(), fb = damping(b).p.imag();
    ASSERT_LT(fa, 0.0);
    ASSERT_GT(fb, 0.0);
    int side = 0;
    while (b - a > 1e-9) {
        const double x = b - fb * (b - a) / (fb - fa), fx = damping(x).p.imag();
        if (fx == 0.0) a = b = x;
        if ((fx < 0.0) == (fa < 0.0)) {
            a = x;
            fa = fx;
            if (side == -1) fb /= 2.0;
            side = -1;
        } else {
            b = x;
            fb = fx;
            if (side == 1) fa /= 2.0;
            side = 1;
        }
        if (std::fabs(fx) < 1e-13) break;
    }
    const double got = fa == 0.0 ? a : b - fb * (b - a) / (fb - fa);
    const FlutterMode m = damping(got);
    std::printf("  RFREQ_F %.9f (k-method speed gives %.9f), w_F/w_a %.9f (%.9f)\n", got, expected,
                std::sqrt(1.0 + m.p).real(), kf.omega_ratio);
    EXPECT_NEAR(got, expected, 2e-4 * expected);
    EXPECT_NEAR(std::sqrt(1.0 + m.p).real(), kf.omega_ratio, 2e-4 * kf.omega_ratio);
    EXPECT_NEAR(m.rfreq_mode / got, std::sqrt(1.0 + m.p).real(), 1e-9);
}

namespace {

// Expected: m is a fixed point of the p-k map: lam0 Re sqrt(1+p) = lam (1e-9
// relative: the 1e-10 tolerance times a contraction below 10), and the p-k
// eigenproblem rebuilt from scratch at lam (all N phases recomputed, no reuse
// of the report form's, no support: IMECH = 0) has m.p among its eigenvalues
// (1e-9: the last step's change of lam, below 1e-10 lam, times dp/dlam, about
// 2 here as the iteration shows, plus rounding).
void expect_fixed_point(const Case& c, const FlutterMode& m)
{
    const double lam0 = c.rfreq, lam = m.rfreq_mode;
    EXPECT_NEAR(lam, lam0 * std::sqrt(1.0 + m.p).real(), 1e-9 * lam);
    std::size_t k = 0;
    const FlutterResult r = rebuilt_at_own_lam(c, {}, m, k);
    EXPECT_LT(std::abs(r.modes[k].p - m.p), 1e-9);
}

}  // namespace

// Expected: the nearly tuned six-blade row converges with the bracketed
// search (the old secant failed here) and every mode (NPK = 0) is a fixed
// point, checked through the report form (expect_fixed_point). The least
// stable one settles below the crossing, at lam = 1.83711 (the sign change
// of lam0 Re sqrt(1+p) - lam lies between 1.8097 and 1.8364, seen in the
// iteration; 1e-4 asserted, the range of that bracket).
TEST(PkMethod, NearlyTunedRowConvergesAcrossACrossing)
{
    const Case c = six_blade_case(0);
    const CaseResult r = analyse_case(c);
    ASSERT_EQ(r.eigen.modes.size(), 6u);
    for (const FlutterMode& m : r.eigen.modes) {
        ASSERT_GT(m.pk_iterations, 0);
        expect_fixed_point(c, m);
    }
    EXPECT_NEAR(r.eigen.modes.front().rfreq_mode, 1.83711, 1e-4);
}

// Expected: a Monte Carlo with IPK = 1 on the same cascade (SIGMAF 1e-4, the
// nearly tuned draws about the six-blade row) runs, and each sample's
// consistent mode is a fixed point (expect_fixed_point on the sample's case,
// same draws, sample_normals).
TEST(PkMethod, MonteCarloSamplesAreFixedPoints)
{
    Case c = six_blade_case(1);
    c.gamma.assign(6, 0.0);
    c.nmc = 3;
    c.sigmaf = 1e-4;
    const CaseResult base = analyse_case(c);
    const MonteCarloResult mc = monte_carlo(c, base, 1);
    for (int i = 0; i < c.nmc; ++i) {
        const Case s = monte_carlo_test::sample_case(c, i);
        const CaseResult rs = analyse_case(s);
        const FlutterMode& m = rs.eigen.modes.front();
        EXPECT_NEAR(mc.samples[i].min_damping, m.p.imag(), 1e-12);
        expect_fixed_point(s, m);
    }
}

// Expected: a 38-blade TP125 Monte Carlo sample (Table 2's cascade, SIGMAF
// 0.05, ISEED 2, sample 85 of NMC 100 through the deck) whose result the
// bracketed search changed (the plain secant ended at ND -8, Im p 0.0408;
// now ND -16, Im p 0.0374): it is a fixed point (expect_fixed_point), and
// its damping is the deck run's (the CSV's 10 digits: 1e-9).
TEST(PkMethod, MistunedTp125SampleIsAFixedPoint)
{
    Case c = six_blade_case(1);
    c.nblade = 38;
    c.fref_hz = 1098.0;
    c.sigmaf = 0.05;
    c.iseed = 2;
    c.gamma = monte_carlo_test::sample_departures(c.iseed, 85, c.nblade, c.sigmaf);
    c.dpi.assign(38, 0.0);
    c.jrat.assign(38, 1.0);
    c.sigmaf = 0.0;
    const CaseResult r = analyse_case(c);
    const FlutterMode& m = r.eigen.modes.front();
    ASSERT_GT(m.pk_iterations, 0);
    expect_fixed_point(c, m);
    EXPECT_NEAR(m.p.imag(), 0.03735891936, 1e-9);  // the deck run's sample 85
}

namespace {

// Expected: NPK = 1 follows the mode the screen ranks least stable, NPK = 0
// every mode, each from its report-form start, so NPK = 1's consistent mode
// is NPK = 0's least stable one when the screen ranks it first: the same
// fixed point, lam to 2 pk_tolerance lam (each stopped within pk_tolerance of
// it, the map contracting) and p to 10 pk_tolerance (that lam times |dp/dlam|
// lam0, below 5 on these decks: the p-k passes move Im p by at most 0.05 for
// lam moving by 0.05). followed: the modes NPK = 1 makes consistent (a tuned
// row also follows the report form's NPK least stable). Returns NPK = 0's
// least stable mode.
FlutterMode expect_screen_finds_least_stable(const Case& one, int followed)
{
    Case all = one;
    all.npk = 0;
    const CaseResult r1 = analyse_case(one), r0 = analyse_case(all);
    const FlutterMode &m1 = r1.eigen.modes.front(), &m0 = r0.eigen.modes.front();
    EXPECT_GT(m1.pk_iterations, 0);
    EXPECT_NEAR(m1.rfreq_mode, m0.rfreq_mode, 2.0 * pk_tolerance * m0.rfreq_mode);
    EXPECT_NEAR(m1.p.real(), m0.p.real(), 10.0 * pk_tolerance);
    EXPECT_NEAR(m1.p.imag(), m0.p.imag(), 10.0 * pk_tolerance);
    EXPECT_EQ(m1.nd, m0.nd);
    int consistent = 0;
    for (const FlutterMode& m : r1.eigen.modes) consistent += m.pk_iterations > 0;
    EXPECT_EQ(consistent, followed);
    return m0;
}

}  // namespace

// Expected: TP125 tuned (reference_cases/fig09_tp125.nml) with IPK = 1: the
// report form's least stable mode (ND -7) settles stable (Im p 0.0377), but
// the screen ranks ND -5 first (one pass already: Im p -0.011; but one pass
// puts ND -6 at +0.028, far from its -0.0046) and NPK = 1 follows it
// to NPK = 0's least stable consistent mode, which flutters (Im p about
// -0.0083 near 1140 Hz, NPK = 0's listing as theory §8.1 quotes it; 1e-3 on the value,
// 1 Hz on the frequency: only to identify the mode); the listing's caveat
// says a mode the screen ranks lower may still settle less stable, and the
// verdict's count keeps the two consistent modes (the screen's ND -5 and, a
// tuned row, the report form's least stable ND -7) apart from the 36
// report-form ones (consistent_split: "1 OF 2 CONSISTENT").
TEST(PkMethod, ScreenFindsTheLeastStableAtTp125)
{
    const Case one = reference_pk_case("fig09_tp125.nml", 1, 1);
    const FlutterMode m0 = expect_screen_finds_least_stable(one, 2);
    EXPECT_NEAR(m0.p.imag(), -0.0083, 1e-3);
    EXPECT_NEAR(m0.freq_hz, 1140.0, 1.0);
    EXPECT_EQ(m0.nd, -5);
    const std::string listing = case_listing(one, analyse_case(one));
    EXPECT_NE(listing.find("VERDICT: FLUTTER"), std::string::npos);
    EXPECT_NE(listing.find("IM P < 0: 1 OF 2 CONSISTENT, "), std::string::npos);
    EXPECT_NE(listing.find("EVERY MODE WAS SCREENED BY A LOOSE P-K ITERATION"), std::string::npos);
}

// Expected: as above on the nearly tuned six-blade row (NPK = 0 checked
// against the report form in NearlyTunedRowConvergesAcrossACrossing), where
// one pass is not enough: the report form's least stable mode (ND -1, Im p
// -0.0003 at lam 1.892) moves to Im p 0.031 after one pass at its own lam,
// above ND 2 (0.029), and settles at 0.0029 (lam 1.837) across the crossing
// near 1.8507; the screen's loose iteration follows it there.
TEST(PkMethod, ScreenFindsTheLeastStableOfTheSixBladeRow)
{
    const FlutterMode m0 = expect_screen_finds_least_stable(six_blade_case(1), 1);
    EXPECT_EQ(m0.nd, -1);
}

// Expected: tuned TP125 at RFREQ 1.878 (3 % above the deck's), NPK = 1 gives
// NPK = 0's least stable consistent mode, ND -5 (Im p -0.0021 at lam 1.915):
// the screen's loose iteration settles ND -5 on another fixed point of its
// branch (Im p +0.021) and ranks ND -4 (+0.0067) first, but ND -5 is the
// report form's least stable (Im p -0.011), which a tuned row follows too.
TEST(PkMethod, TunedRowAlsoFollowsTheReportFormsLeastStable)
{
    Case one = reference_pk_case("fig09_tp125.nml", 1, 1);
    one.rfreq = 1.878;
    const FlutterMode m0 = expect_screen_finds_least_stable(one, 2);
    EXPECT_EQ(m0.nd, -5);
    EXPECT_LT(m0.p.imag(), 0.0);
}

// Expected: the screen's estimate of every mode of the six-blade row is near
// the mode's consistent p, consistent_mode from the same report-form start:
// the screen stops a mode once a pass moves lam by at most pk_screen_settle
// lam, so the estimate is off by about that step times |dp/dlam|; |dp/dlam|
// is below 2 on this row (ND -1: p moves by 0.064 while lam moves by 0.055),
// so 2 pk_screen_settle lam0 (3.6e-3) is asserted on Re p and Im p.
TEST(PkMethod, ScreenEstimatesAreNearTheConsistentModes)
{
    const Case c = six_blade_case(1);
    Case report = c;
    report.ipk = 0;
    const CaseResult r = analyse_case(report);
    const PkScreen screen = screen_modes(c, r.support, r.eigen.modes, r.phases);
    ASSERT_EQ(screen.p.size(), r.eigen.modes.size());
    const double tol = 2.0 * pk_screen_settle * c.rfreq;
    for (std::size_t j = 0; j < r.eigen.modes.size(); ++j) {
        const FlutterMode m = consistent_mode(c, r.support, r.eigen.modes[j], 1.0, &r.phases);
        EXPECT_NEAR(screen.p[j].real(), m.p.real(), tol) << "mode " << j;
        EXPECT_NEAR(screen.p[j].imag(), m.p.imag(), tol) << "mode " << j;
    }
}
