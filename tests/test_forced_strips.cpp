// Forced response of modal blades on strips (IFORCE = 1 with IBLADE = 3;
// docs/theory.md §8.3). Expected values come from the other blade models of
// this program on the same physics (a one-strip pure-twist mode is the
// report's torsion blade, a one-strip blade of uncoupled flap and twist
// modes is the bending-torsion section; tests/test_strips.cpp builds the same
// equivalences for the eigenvalues), whose forced responses tests/test_forced.cpp
// checks against closed forms, and from a direct solve of the dynamic
// stiffness written here. The deck rules of FEXCM are checked by their
// messages and the card form against the NAMELIST form.
#include "forced_study.hpp"
#include "tp125_deck.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace mistflut;

namespace {

Case one_case(const std::string& text, const std::string& file = "test.nml")
{
    const std::vector<Case> cases = read_deck(text, file, 1);
    EXPECT_EQ(cases.size(), 1u);
    return cases.at(0);
}

std::string read_error(const std::string& text)
{
    try {
        read_deck(text, "test.nml", 1);
    } catch (const nml::Error& e) {
        return e.what();
    }
    return "";
}

// Relative difference |a - b| / |b|.
double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

// Checks two forced studies blade by blade: peaks, tuned peak, AF and the
// Monte Carlo samples' AF, each to tol relative.
void expect_same_study(const ForcedStudy& a, const ForcedStudy& b, double tol)
{
    ASSERT_EQ(a.deck.peaks.size(), b.deck.peaks.size());
    for (std::size_t k = 0; k < a.deck.peaks.size(); ++k) {
        EXPECT_LT(rel(a.deck.peaks[k].amp, b.deck.peaks[k].amp), tol) << "blade " << k + 1;
        EXPECT_LT(rel(a.deck.peaks[k].omega, b.deck.peaks[k].omega), tol) << "blade " << k + 1;
    }
    EXPECT_LT(rel(a.deck.tuned.peak.amp, b.deck.tuned.peak.amp), tol);
    EXPECT_LT(rel(a.deck.amp.af, b.deck.amp.af), tol);
    EXPECT_EQ(a.deck.amp.blade, b.deck.amp.blade);
    ASSERT_EQ(a.monte_carlo.samples.size(), b.monte_carlo.samples.size());
    for (std::size_t s = 0; s < a.monte_carlo.samples.size(); ++s)
        EXPECT_LT(rel(a.monte_carlo.samples[s].af, b.monte_carlo.samples[s].af), tol)
            << "sample " << s + 1;
}

}  // namespace

// (a) A one-strip blade with one pure-twist mode (FMODE = FREF, GMASS = J0 =
// 1, AMODE = 1) is the torsion blade: GAMMAM, DPIM = GAMMA, DPI, and FEXCM(1)
// = FEXCA since both are forces per K0 = GMASS(1) w0^2. The two assemble the
// same Z but for the strip weight's rounding (AMU/pi) pi against AMU (1 ulp),
// so peaks, the tuned wave, AF and the Monte Carlo AF (the same scatter of
// each blade) agree to rounding amplified by the resonances' sharpness (loss
// factor ~ 0.004: 1/g ~ 250) and the zgeev backward error (~1e-14): 1e-10.
TEST(ForcedStrips, PureTwistModeIsTheTorsionBlade)
{
    const tp125_deck::TwistTwins twins = tp125_deck::twist_twins(
        12, 0.003, " IFORCE = 1, EO = 3, NMC = 4, SIGMAF = 0.01, ISEED = 3,");
    const Case torsion = one_case(twins.torsion);
    const Case strip = one_case(twins.strip);
    ASSERT_EQ(strip.fexcm.size(), 1u);
    const ForcedStudy a = forced_study(strip, analyse_case(strip), 1);
    const ForcedStudy b = forced_study(torsion, analyse_case(torsion), 1);
    expect_same_study(a, b, 1e-10);
    EXPECT_GT(b.deck.amp.af, 1.05);  // the mistuning does amplify: not a trivial match
}

// (b) A one-strip blade of two uncoupled modes, flap (QMODE = c = 1 m, GMASS
// = J0/RALPHA^2, FMODE = FBEND) and twist (AMODE = 1, GMASS = J0, FMODE =
// FREF), is the bending-torsion section with XALPHA = 0 (its mass block is
// then diagonal, the air still couples the two). Every term of IBLADE = 3 is
// the section's divided by GMASS(1)/J0, so the modal projection of the force
// shape is FEXCM(m) = phi_m^T (FEXCH, FEXCA) J0/GMASS(1), phi_m the unit
// vectors: FEXCM = RALPHA^2 (FEXCH, FEXCA); GAMMAM(k,1), DPIM(k,1) =
// GAMMAB, DPIB and GAMMAM(k,2), DPIM(k,2) = GAMMA, DPI. The modal
// coordinates are then (h, alpha) themselves, so peaks and AF agree; the
// tolerance is (a)'s, the Z differing by the rounding of the scaling.
TEST(ForcedStrips, UncoupledFlapAndTwistModesAreTheSection)
{
    const double ra = 0.5;
    const cplx fh(0.5, 0.2), fa(1.0, -0.1);
    std::ostringstream g2, g3;
    g2.precision(17);
    g3.precision(17);
    for (int k = 1; k <= 12; ++k) {
        const double gt = k % 2 ? 0.01 : -0.01, gb = 0.02 * std::cos(1.3 * k);
        g2 << " GAMMA(" << k << ") = " << gt << ", GAMMAB(" << k << ") = " << gb << ", DPIB(" << k
           << ") = 0.004, DPI(" << k << ") = 0.003,";
        g3 << " GAMMAM(" << k << ",2) = " << gt << ", GAMMAM(" << k << ",1) = " << gb << ", DPIM("
           << k << ",1) = 0.004, DPIM(" << k << ",2) = 0.003,";
    }
    // No Monte Carlo: IBLADE = 2 scatters the torsion spring only, IBLADE = 3
    // every mode of a blade (docs/theory.md §8.3), so their samples differ.
    const std::string forced = " IFORCE = 1, EO = 2,";
    std::ostringstream section, strip;
    section.precision(17);
    strip.precision(17);
    section << "SECTION\n&CASE NBLADE = 12, FREF = 1000., IBLADE = 2, FBEND = 600., RALPHA = " << ra
            << "," << tp125_deck::cascade << g2.str() << forced << " FEXCH = (" << fh.real() << ","
            << fh.imag() << "), FEXCA = (" << fa.real() << "," << fa.imag() << ") /\n";
    const double scale = ra * ra;  // J0 / GMASS(1)
    strip << "STRIP\n&CASE NBLADE = 12, FREF = 1000., IBLADE = 3, NSTRIP = 1, NMODE = 2,"
          << " FMODE = 600., 1000., GMASS = " << 1.0 / (ra * ra) << ", 1.,"
          << " QMODE(1,1) = 1., AMODE(1,2) = 1.," << tp125_deck::strip() << g3.str() << forced
          << " FEXCM(1) = (" << scale * fh.real() << "," << scale * fh.imag() << "), FEXCM(2) = ("
          << scale * fa.real() << "," << scale * fa.imag() << ") /\n";
    const Case a = one_case(strip.str()), b = one_case(section.str());
    expect_same_study(forced_study(a, analyse_case(a), 1), forced_study(b, analyse_case(b), 1),
                      1e-10);
}

// (c) The modal sum of forced_response equals a direct solve of
// (Kbar - Omega^2 (Mbar + A)) y = f, Kbar = abar^-1, at random frequencies in
// the band, for a mistuned 3-strip 2-mode blade with the family supports of
// IMECH = 4. Both routes start from the same FlutterInput (case_flutter_input),
// so what is checked is the eigen-decomposition route (left and right vectors,
// clusters) against elimination: 1e-10 relative to the response's size
// (condition of the 12 x 12 dynamic stiffness near a resonance, ~1e3, times
// the backward errors ~1e-14).
TEST(ForcedStrips, ModalSumIsTheDirectSolve)
{
    std::ostringstream d;
    d.precision(17);
    d << "THREE STRIPS\n&CASE NBLADE = 6, FREF = 1000., IBLADE = 3, NSTRIP = 3, NMODE = 2,"
         " IMECH = 4, FMODE = 420., 1010., GMASS = 0.2, 0.01,"
         " IFORCE = 1, EO = 1, FEXCM(1) = (0.3,0.1), FEXCM(2) = (1.,0.),";
    for (int j = 1; j <= 3; ++j) {
        const double x = (j - 0.5) / 3.0;
        d << " SDR(" << j << ") = 0.1, SCHORD(" << j << ") = 0.1, SRHO(" << j << ") = 1.2, SSOVERC("
          << j << ") = " << 0.6 + 0.2 * x << ", SSTAGGR(" << j << ") = " << 45.0 - 15.0 * x
          << ", SMACH(" << j << ") = " << 0.5 + 0.2 * x << ", SRFREQ(" << j
          << ") = " << 2.2 - 0.5 * x << ", SETA(" << j << ") = 0.44, QMODE(" << j
          << ",1) = " << x * x << ", AMODE(" << j << ",1) = " << 0.05 * x << ", AMODE(" << j
          << ",2) = " << std::sin(pi * x / 2) << ",";
    }
    for (int m = 1; m <= 2; ++m)
        for (int nd = 0; nd <= 3; ++nd)
            d << " FNDM(" << nd << "," << m << ") = " << (m == 1 ? 420.0 : 1010.0) * (1 + 0.01 * nd)
              << ",";
    for (int k = 1; k <= 6; ++k)
        d << " GAMMAM(" << k << ",1) = " << 0.03 * std::sin(1.7 * k) << ", GAMMAM(" << k
          << ",2) = " << 0.02 * std::cos(2.3 * k) << ", DPIM(" << k << ",2) = " << 0.002 * k << ",";
    d << " /\n";
    const Case c = one_case(d.str());
    const CaseResult base = analyse_case(c);
    const ForcedResult r = forced_response(c, base);
    const FlutterInput in = case_flutter_input(c, base, base.support, 1.0);
    const std::vector<cplx> f = engine_order_force(c.nblade, c.eo, c.fexcm);
    const int n = static_cast<int>(f.size());
    // D = Mbar + A (assemble_z with abar = I); Kbar = abar^-1 by columns.
    FlutterInput unit = in;
    std::fill(unit.abar.begin(), unit.abar.end(), cplx(0.0, 0.0));
    for (int k = 0; k < n; ++k) unit.abar[k * n + k] = 1.0;
    const std::vector<cplx> dm = assemble_z(unit);
    auto solve = [n](std::vector<cplx> a, std::vector<cplx> b) {
        for (int col = 0; col < n; ++col) {
            int p = col;
            for (int i = col + 1; i < n; ++i)
                if (std::abs(a[i * n + col]) > std::abs(a[p * n + col])) p = i;
            for (int j = 0; j < n; ++j) std::swap(a[col * n + j], a[p * n + j]);
            std::swap(b[col], b[p]);
            for (int i = col + 1; i < n; ++i) {
                const cplx q = a[i * n + col] / a[col * n + col];
                for (int j = col; j < n; ++j) a[i * n + j] -= q * a[col * n + j];
                b[i] -= q * b[col];
            }
        }
        for (int i = n - 1; i >= 0; --i) {
            for (int j = i + 1; j < n; ++j) b[i] -= a[i * n + j] * b[j];
            b[i] /= a[i * n + i];
        }
        return b;
    };
    std::vector<cplx> kbar(static_cast<std::size_t>(n) * n);
    for (int j = 0; j < n; ++j) {
        std::vector<cplx> e(n, 0.0);
        e[j] = 1.0;
        const std::vector<cplx> col = solve(in.abar, e);
        for (int i = 0; i < n; ++i) kbar[i * n + j] = col[i];
    }
    unsigned state = 12345u;
    for (int t = 0; t < 8; ++t) {
        state = state * 1103515245u + 12345u;
        const double u = static_cast<double>(state >> 8) / 16777216.0;
        const double omega = r.band.lo + (r.band.hi - r.band.lo) * u;
        std::vector<cplx> a(kbar.size());
        for (std::size_t i = 0; i < a.size(); ++i) a[i] = kbar[i] - omega * omega * dm[i];
        const std::vector<cplx> y = solve(a, f);
        double size = 0.0, err = 0.0;
        for (int k = 0; k < c.nblade; ++k) {
            const std::vector<cplx> yk = blade_response(r.rotor, k, omega);
            for (int m = 0; m < c.nmode; ++m) {
                size = std::max(size, std::abs(y[m * c.nblade + k]));
                err = std::max(err, std::abs(yk[m] - y[m * c.nblade + k]));
            }
        }
        EXPECT_LT(err, 1e-10 * size) << "Omega " << omega;
    }
}

// FEXCM's rules: required for every mode with IFORCE = 1 and IBLADE = 3;
// FEXCH, FEXCA refused with IBLADE = 3; FEXCM refused with IBLADE 1, 2 and
// without IFORCE = 1. The card form's modal-force cards give the NAMELIST's Case.
TEST(ForcedStrips, DeckRulesAndCardTwin)
{
    const std::string head =
        "T\n&CASE NBLADE = 4, FREF = 1000., IBLADE = 3, NSTRIP = 1, NMODE = 2,"
        " IAERO = 0, FMODE = 400., 1000., GMASS = 0.2, 0.01,";
    EXPECT_NE(read_error(head + " IFORCE = 1, EO = 1, FEXCM(1) = (1.,0.) /\n")
                  .find("FEXCM(2) is missing (required for every m = 1..2 when IFORCE = 1 and "
                        "IBLADE = 3)"),
              std::string::npos);
    EXPECT_NE(
        read_error(head + " IFORCE = 1, EO = 1, FEXCM = (1.,0.), (0.,0.), FEXCA = (1.,0.) /\n")
            .find("FEXCA = (1,0) has no effect when IBLADE = 3"),
        std::string::npos);
    EXPECT_NE(read_error(head + " FEXCM(1) = (1.,0.) /\n")
                  .find("FEXCM(1) = (1,0) has no effect without IFORCE = 1"),
              std::string::npos);
    EXPECT_NE(read_error("T\n&CASE NBLADE = 4, FREF = 1000., IAERO = 0, IFORCE = 1, EO = 1,"
                         " FEXCM(1) = (1.,0.) /\n")
                  .find("FEXCM(1) = (1,0) has no effect when IBLADE = 1"),
              std::string::npos);
    const Case nml =
        one_case(head + " IFORCE = 1, EO = 1, FEXCM(2) = (0.5,-0.25), FEXCM(1) = (1.,0.) /\n");
    // The same case on cards: control (IAERO 0, IBLADE 3), cascade, ring,
    // study (IFORCE in column 71), forced card, strip-model, strip, two mode
    // cards, then the two modal-force cards in any order.
    const std::string cards =
        "T\n"
        "    4    0                                                           3\n"
        "                                                                 1000.\n"
        "\n"
        "                                                                      1\n"
        "    1\n"
        "    1    2\n"
        "    1\n"
        "    1      400.       0.2\n"
        "    2     1000.      0.01\n"
        "    2            0.5          -0.25\n"
        "    1             1.\n";
    const Case crd = one_case(cards, "test.crd");
    ASSERT_EQ(crd.fexcm.size(), 2u);
    EXPECT_EQ(crd.fexcm, nml.fexcm);
    EXPECT_EQ(nml.fexcm[1], cplx(0.5, -0.25));
}
