// Blade and support models beyond the report: the support coupling from tuned
// system frequencies per nodal diameter (IMECH = 4, docs/theory.md §5.8) and
// the bending-torsion blade (IBLADE = 2, docs/theory.md §8.1). Expected values
// come from closed forms written here, from the independent typical-section
// reference (tests/reference/typical_section.hpp: Theodorsen's C(k), k-method)
// and from straightforward assemblies written in the test.
#include "analysis.hpp"
#include "deck.hpp"
#include "listing.hpp"
#include "run.hpp"
#include "studies.hpp"
#include "typical_section.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

using namespace mistflut;

namespace {

Case one_case(const std::string& text)
{
    const std::vector<Case> cases = read_deck(text, "test.nml", 1);
    EXPECT_EQ(cases.size(), 1u);
    return cases.at(0);
}

// The deck errors of text, joined ("" when it reads).
std::string deck_errors(const std::string& text)
{
    try {
        read_deck(text, "test.nml", 1);
    } catch (const nml::Error& e) {
        return e.what();
    }
    return "";
}

// A tuned IMECH = 4 wheel without air: N blades, FREF 100 Hz, FND(nd) =
// 100 + 1.25 nd + 0.390625 nd^2 Hz (binary fractions: exact in both forms).
std::string fnd_deck(int n, std::vector<double>* fnd)
{
    std::ostringstream s;
    s.precision(17);
    s << "FND WHEEL\n&CASE NBLADE = " << n << ", FREF = 100., IAERO = 0, IMECH = 4,\n";
    fnd->clear();
    for (int nd = 0; nd <= n / 2; ++nd) {
        fnd->push_back(100.0 + 1.25 * nd + 0.390625 * nd * nd);
        s << " FND(" << nd << ") = " << fnd->back() << ",\n";
    }
    s << " IVEC = 0 /\n";
    return s.str();
}

}  // namespace

// Expected: with no air and no mistuning Z = I + E diag(s_r) E^-1, whose
// eigenvalues are 1 + s_r, so 1 + p = (FND(nd)/FREF)^2 with nd = min(r, N-r):
// nd = 0 once, N/2 once when N is even, every other nd twice (the forward and
// backward waves). The circulant is formed by an O(N^2) DFT and zgeev solves
// a non-symmetric problem: agreement to 1e-12 (about 100 N eps relative).
TEST(TunedFrequencySupport, EigenvaluesAreTheTunedFrequenciesWithMultiplicities)
{
    for (int n : {7, 8, 12}) {
        std::vector<double> fnd;
        const Case c = one_case(fnd_deck(n, &fnd));
        ASSERT_EQ(c.fnd.size(), static_cast<std::size_t>(n / 2 + 1));
        const CaseResult r = analyse_case(c);
        std::vector<double> expected;
        for (int r_ = 1; r_ <= n; ++r_) {
            const int nd = std::min(r_ % n, n - r_ % n);
            expected.push_back(std::pow(fnd[nd] / 100.0, 2) - 1.0);
        }
        std::vector<double> got;
        for (const FlutterMode& m : r.eigen.modes) {
            EXPECT_NEAR(m.p.imag(), 0.0, 1e-12);
            got.push_back(m.p.real());
        }
        std::sort(expected.begin(), expected.end());
        std::sort(got.begin(), got.end());
        ASSERT_EQ(got.size(), expected.size());
        for (std::size_t i = 0; i < got.size(); ++i)
            EXPECT_NEAR(got[i], expected[i], 1e-12) << "N = " << n << ", eigenvalue " << i;
        // The support matrix is a real symmetric circulant.
        for (int k = 0; k < n; ++k)
            for (int l = 0; l < n; ++l) {
                EXPECT_NEAR(r.support[k * n + l], r.support[l * n + k], 1e-15);
                EXPECT_NEAR(r.support[k * n + l], r.support[((k + 1) % n) * n + (l + 1) % n],
                            1e-15);
            }
    }
}

// Expected: the deck table's rules: FND is required for every nd = 0..N/2
// when IMECH = 4, each value > 0, and an index outside 0..N/2 is named.
TEST(TunedFrequencySupport, DeckRefusesMissingOrBadFrequencies)
{
    const std::string head = "T\n&CASE NBLADE = 6, FREF = 100., IAERO = 0, IMECH = 4,\n";
    const std::string missing = deck_errors(head + " FND(0) = 90., FND(1) = 95., FND(2) = 99. /\n");
    EXPECT_NE(missing.find("FND(3) is missing"), std::string::npos) << missing;
    const std::string zero =
        deck_errors(head + " FND(0) = 0., FND(1) = 95., FND(2) = 99., FND(3) = 101. /\n");
    EXPECT_NE(zero.find("FND(0) = 0 is out of range"), std::string::npos) << zero;
    const std::string index = deck_errors(head + " FND(0:3) = 4*100., FND(4) = 1. /\n");
    EXPECT_NE(index.find("FND(4) = 1: index 4 is outside 0..3"), std::string::npos) << index;
    const std::string bounds =
        deck_errors(head + " FND(-1) = 1. /\n");  // the reader's, in its words
    EXPECT_NE(bounds.find("FND(-1): index -1 is outside 0..3 (NBLADE = 6); allowed 0 <= nd <= 3"),
              std::string::npos)
        << bounds;
    const std::string beyond =
        deck_errors("T\n&CASE NBLADE = 6, FREF = 100., IAERO = 0, IMECH = 4, FND = 5*100. /\n");
    EXPECT_NE(beyond.find("FND(4) = 100: index 4 is outside 0..3"), std::string::npos) << beyond;
}

// Expected: the card form of the same case (FND cards, 7F10.0, namelist/README.md)
// gives the same Case and so the same listing, character for character.
TEST(TunedFrequencySupport, CardFormGivesTheSameListing)
{
    std::vector<double> fnd;
    const Case a = one_case(fnd_deck(12, &fnd));
    char buf[96];
    // Control card: NBLADE, IAERO, NCOLL, ICONV, IMECH, NHARM, ITERF, IVEC (I5 each).
    std::snprintf(buf, sizeof buf, "%5d%5d%5s%5s%5d%5s%5s%5d", 12, 0, "", "", 4, "", "", 0);
    std::string cards = "FND WHEEL\n" + std::string(buf) + "\n";
    std::snprintf(buf, sizeof buf, "%60s%10s", "", "100.");  // cascade card: FREF
    cards += std::string(buf) + "\n\n\n";                    // blank ring and study cards
    std::string card;
    for (int nd = 0; nd <= 6; ++nd) {
        std::snprintf(buf, sizeof buf, "%10.6f", fnd[nd]);
        card += buf;
    }
    cards += card + "\n";
    const Case b = one_case(cards);
    EXPECT_EQ(b.fnd, a.fnd);
    Case a2 = a;
    a2.card_form = true;
    EXPECT_EQ(case_listing(a2, analyse_case(a2)), case_listing(b, analyse_case(b)));
}

// ---- Bending-torsion blades (IBLADE = 2) ----

namespace {

const cplx I1(0.0, 1.0);

// Hodges & Pierce's and Theodorsen & Garrick's sections in deck variables
// (docs/notes_bending_torsion.md §4): ETA, XALPHA, RALPHA, AMU, sigma = FBEND/FREF.
const typsec::BladeDeck kHodgesPierce{0.4, 0.05, std::sqrt(0.06), 4.0 / (20.0 * 0.06), 0.4, 0.0};
const typsec::BladeDeck kTheodorsenGarrick{0.3, 0.1, 0.25, 16.0, 0.25, 0.0};

// A tuned IBLADE = 2 case of N blades with the section's deck variables and
// the LE coefficients supplied per phase (IAERO = 3; le(r) for r = 1..N).
Case section_case(const typsec::BladeDeck& d, int n, double lam,
                  const std::function<typsec::LeCoeffs(int)>& le)
{
    Case c;
    c.number = 1;
    c.title = "SECTION";
    c.nblade = n;
    c.fref_hz = 100.0;
    c.iblade = 2;
    c.fbend_hz = 100.0 * d.sigma;
    c.xalpha = d.xalpha;
    c.ralpha = d.ralpha;
    c.iaero = 3;
    c.rfreq = lam;
    c.eta = d.eta;
    c.amu = d.amu;
    c.gamma.assign(n, 0.0);
    c.dpi.assign(n, d.g);
    c.jrat.assign(n, 1.0);
    c.gammab.assign(n, 0.0);
    c.dpib.assign(n, d.g);
    for (int r = 1; r <= n; ++r) {
        const typsec::LeCoeffs x = le(r);
        c.cfa.push_back(x.cfa);
        c.cma.push_back(x.cma);
        c.cfq.push_back(x.cfq);
        c.cmq.push_back(x.cmq);
    }
    return c;
}

// The same section on Smith's theory: an isolated-looking cascade (s/c, M = 0,
// stagger 30 deg), converged coefficients.
Case smith_section_case(const typsec::BladeDeck& d, int n, double lam, double soverc)
{
    Case c = section_case(d, n, lam, [](int) { return typsec::LeCoeffs{}; });
    c.iaero = 1;
    c.cfa.clear();
    c.cma.clear();
    c.cfq.clear();
    c.cmq.clear();
    c.soverc = soverc;
    c.staggr_deg = 30.0;
    c.mach = 0.0;
    c.iconv = 1;
    c.atol = 1e-10;
    return c;
}

double least_damping(const Case& c) { return analyse_case(c).eigen.modes.front().p.imag(); }

// The lam in [lo, hi] where the least damping of make(lam) crosses zero,
// by bisection to 1e-12 relative (the least damping changes sign once there).
double flutter_lam(const std::function<Case(double)>& make, double lo, double hi)
{
    double dlo = least_damping(make(lo));
    EXPECT_LT(dlo * least_damping(make(hi)), 0.0) << "no crossing in [" << lo << ", " << hi << "]";
    while (hi - lo > 1e-12 * hi) {
        const double mid = 0.5 * (lo + hi), dm = least_damping(make(mid));
        if ((dm < 0.0) == (dlo < 0.0)) {
            lo = mid;
            dlo = dm;
        } else {
            hi = mid;
        }
    }
    return 0.5 * (lo + hi);
}

// The smaller distance from z to either of two values.
double nearest(cplx z, const std::array<cplx, 2>& roots)
{
    return std::min(std::abs(z - roots[0]), std::abs(z - roots[1]));
}

}  // namespace

// Expected: with the isolated plate's coefficients (Theodorsen's C(k) in the
// test reference, the same at every phase) each of the 2N eigenvalues is
// p = 1/Z - 1 (1 + p = (w/w_0)^2 = 1/Z), Z a root of the reference's k-method determinant at k = lam/2
// (the two problems are the same up to row and column scaling, notes §4); N
// copies of each. To rounding: 1e-12 relative (a 2N zgeev against a quadratic).
TEST(BendingTorsion, IsolatedCoefficientsGiveTheKMethodRoots)
{
    for (const typsec::BladeDeck& d : {kHodgesPierce, kTheodorsenGarrick})
        for (double lam : {0.3, 0.6, 1.5}) {
            const Case c = section_case(d, 5, lam, [&](int) { return typsec::isolated_le(lam); });
            const std::array<cplx, 2> z = typsec::k_method_roots(typsec::to_theodorsen(d), lam / 2);
            const std::array<cplx, 2> p = {1.0 / z[0] - 1.0, 1.0 / z[1] - 1.0};
            const CaseResult r = analyse_case(c);
            ASSERT_EQ(r.eigen.modes.size(), 10u);
            int near0 = 0;
            for (const FlutterMode& m : r.eigen.modes) {
                EXPECT_LT(nearest(m.p, p), 1e-12 * std::abs(m.p))
                    << "lam " << lam << ": " << m.p << " vs " << p[0] << ", " << p[1];
                near0 += std::abs(m.p - p[0]) < std::abs(m.p - p[1]);
            }
            EXPECT_EQ(near0, 5);
        }
}

// Expected: the flutter point of the tuned rotor on Smith's theory at s/c =
// 100, M = 0 is the isolated section's k-method flutter point (the reference's
// k_method_flutter: lam_F = 2 k_F and w_F/w_alpha), for both textbook
// sections. Tolerance: the gap's effect on the coefficients, measured here as
// dc = the largest |Smith - Theodorsen| of the four coefficients over the
// phases at lam_F; the flutter point moves by at most 2 dc relative (the
// flutter determinant's sensitivity to a coefficient is of order one in these
// units: the measured ratio error/dc is 0.6-0.8 for Hodges & Pierce, 0.07 for
// Theodorsen & Garrick; at s/c = 25 the same bound holds and the error is
// larger, showing the gap effect shrinking).
TEST(BendingTorsion, IsolatedLimitFlutterPointIsTheKMethodPoint)
{
    for (const typsec::BladeDeck& d : {kHodgesPierce, kTheodorsenGarrick}) {
        const typsec::FlutterPoint kf = typsec::k_method_flutter(typsec::to_theodorsen(d));
        ASSERT_TRUE(kf.found);
        const double lam_f = 2.0 * kf.k;
        double previous = 1e300;
        for (double gap : {25.0, 100.0}) {
            auto make = [&](double lam) { return smith_section_case(d, 4, lam, gap); };
            const double got = flutter_lam(make, 0.9 * lam_f, 1.1 * lam_f);
            const CaseResult at = analyse_case(make(got));
            double dc = 0.0;
            const typsec::LeCoeffs t = typsec::isolated_le(got);
            for (const PhaseResult& ph : at.phases)
                for (cplx e : {ph.smith.c.cfa - t.cfa, ph.smith.c.cma - t.cma,
                               ph.smith.c.cfq - t.cfq, ph.smith.c.cmq - t.cmq})
                    dc = std::max(dc, std::abs(e));
            const double err = std::fabs(got - lam_f) / lam_f;
            const double ratio = at.eigen.modes.front().freq_hz / 100.0;
            EXPECT_LT(err, 2.0 * dc) << "s/c " << gap << ", lam_F " << lam_f << " got " << got;
            EXPECT_LT(std::fabs(ratio - kf.omega_ratio), 2.0 * dc * kf.omega_ratio);
            EXPECT_LT(err, previous);
            previous = err;
            std::printf(
                "  s/c %5.0f: lam_F %.9f (k-method %.9f), rel. error %.2e, "
                "w_F/w_a %.9f (%.9f), coefficient gap effect %.2e\n",
                gap, got, lam_f, err, ratio, kf.omega_ratio, dc);
        }
    }
}

// Expected: a tuned cascade's 2N problem splits into N problems of size 2,
// one per phase, whose eigenvalues are the roots of the closed-form quadratic
// of the reference (typsec::tuned_phase_roots, notes §2), fed with the four
// coefficients the program used at beta_r. Smith's coefficients at a real
// cascade (s/c 0.9, M 0.5), loss factor 0.02 on both springs. 1e-11 relative:
// rounding in a 16 x 16 zgeev against a quadratic formula.
TEST(BendingTorsion, TunedCascadeSplitsIntoPerPhaseQuadratics)
{
    typsec::BladeDeck d = kHodgesPierce;
    d.g = 0.02;
    Case c = smith_section_case(d, 8, 0.7, 0.9);
    c.mach = 0.5;
    c.iconv = 0;
    const CaseResult r = analyse_case(c);
    std::vector<cplx> expected;
    for (const PhaseResult& ph : r.phases) {
        const LeCoefficients& x = ph.smith.c;
        for (cplx z : typsec::tuned_phase_roots({x.cfa, x.cma, x.cfq, x.cmq}, d, c.rfreq))
            expected.push_back(1.0 / z - 1.0);
    }
    ASSERT_EQ(r.eigen.modes.size(), expected.size());
    for (const FlutterMode& m : r.eigen.modes) {
        double best = 1e300;
        for (cplx e : expected) best = std::min(best, std::abs(m.p - e));
        EXPECT_LT(best, 1e-11 * std::abs(m.p)) << m.p;
    }
}

namespace {

// A mistuned 6-blade rotor on Smith's theory (s/c 0.8, M 0.6) with a tuned
// disk coupling (IMECH = 4), as IBLADE = 1.
Case mistuned_torsion_case()
{
    Case c = smith_section_case(kHodgesPierce, 6, 1.2, 0.8);
    c.iblade = 1;
    c.mach = 0.6;
    c.iconv = 0;
    c.amu = 0.5;
    c.gamma = {0.01, -0.02, 0.015, 0.0, -0.01, 0.03};
    c.dpi.assign(6, 0.002);
    c.imech = 4;
    c.fnd = {97.0, 99.0, 101.0, 103.0};
    return c;
}

// The blade-space aerodynamic matrix of the case, written out here: block
// (i, j) of 2N x 2N is E diag(A_ij(beta_r)) E^-1 with E_kr = exp(i k beta_r)
// formed explicitly, A(beta_r) the strip load matrix.
std::vector<cplx> own_aero_matrix(const Case& c, const CaseResult& r)
{
    const int n = c.nblade, dim = 2 * n;
    std::vector<cplx> a(dim * dim, 0.0);
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            for (int k = 1; k <= n; ++k)
                for (int l = 1; l <= n; ++l) {
                    cplx sum = 0.0;
                    for (int q = 1; q <= n; ++q) {
                        const double b = 2.0 * pi * q / n;
                        const std::array<cplx, 4> m =
                            strip_load_matrix(r.phases[q - 1].smith.c, c.eta, c.rfreq);
                        sum += std::polar(1.0, k * b) * m[2 * i + j] * std::polar(1.0, -l * b);
                    }
                    a[(i * n + k - 1) * dim + j * n + l - 1] = sum / double(n);
                }
    return a;
}

}  // namespace

// Expected: with XALPHA = 0 and the bending frequency far above the torsion
// one, the torsion-dominated eigenvalues of IBLADE = 2 are IBLADE = 1's (the
// bending row feeds the twist only through aerodynamic cross terms, at order
// (FREF/FBEND)^2, notes §5). The difference must fall by about 100 when FBEND
// rises by 10 (asserted: by more than 50) and be below 1e-3 at FBEND = 100 FREF.
// Mistuned, damped, with the IMECH = 4 support on the twist.
TEST(BendingTorsion, ZeroUnbalanceAndStiffBendingReduceToTorsion)
{
    Case t = mistuned_torsion_case();
    const CaseResult rt = analyse_case(t);
    double diff[2] = {0.0, 0.0};
    int i = 0;
    for (double sigma : {10.0, 100.0}) {
        Case b = t;
        b.iblade = 2;
        b.xalpha = 0.0;
        b.ralpha = 0.25;
        b.fbend_hz = sigma * t.fref_hz;
        b.gammab.assign(6, 0.0);
        b.dpib.assign(6, 0.0);
        const CaseResult rb = analyse_case(b);
        ASSERT_EQ(rb.eigen.modes.size(), 12u);
        int torsion = 0;
        for (const FlutterMode& m : rb.eigen.modes) {
            if (m.share[1] < 0.5) continue;
            ++torsion;
            double best = 1e300;
            for (const FlutterMode& x : rt.eigen.modes) best = std::min(best, std::abs(m.p - x.p));
            diff[i] = std::max(diff[i], best);
        }
        EXPECT_EQ(torsion, 6);
        ++i;
    }
    std::printf("  max |p(IBLADE=2) - p(IBLADE=1)|: %.3e at FBEND = 10 FREF, %.3e at 100 FREF\n",
                diff[0], diff[1]);
    EXPECT_GT(diff[0], 50.0 * diff[1]);
    EXPECT_LT(diff[1], 1e-3);
}

// Expected: for an undamped structure (Kbar, Mbar real symmetric) every
// eigenvector y of Kbar y = Omega^2 (Mbar + s Abar) y, s = mu/lam^2, obeys
// y^H Kbar y = Omega^2 (y^H Mbar y + s y^H Abar y), so Im p = Im Omega^2 has
// the sign of -Im(y^H Abar y), i.e. of minus the work per cycle the air does
// on the blades (pi Im(y^H Abar y) per pi rho U^2 c^2, docs/theory.md §2.6):
// a flutter mode draws energy from the flow. Both the quotient (1e-10, zgeev's
// backward error times the condition of a 12-vector Rayleigh quotient) and
// the sign are checked, on a mistuned rotor with flutter and stable modes,
// with the load matrix assembled here by explicit E.
TEST(BendingTorsion, WorkPerCycleHasTheSignOfTheDamping)
{
    Case c = mistuned_torsion_case();
    c.iblade = 2;
    c.imech = 0;
    c.fnd.clear();
    c.dpi.assign(6, 0.0);
    c.xalpha = 0.1;
    c.ralpha = 0.3;
    c.fbend_hz = 60.0;
    c.gammab = {0.0, 0.02, -0.01, 0.0, 0.01, -0.02};
    c.dpib.assign(6, 0.0);
    c.amu = 2.0;
    c.rfreq = 0.5;
    const CaseResult r = analyse_case(c);
    const std::vector<cplx> a = own_aero_matrix(c, r);
    const int n = c.nblade, dim = 2 * n;
    const double s = c.amu / (c.rfreq * c.rfreq), ra2 = c.ralpha * c.ralpha;
    const double sigma = c.fbend_hz / c.fref_hz;
    int flutter = 0, stable = 0;
    for (const FlutterMode& m : r.eigen.modes) {
        const std::vector<cplx>& y = m.shape;
        ASSERT_EQ(y.size(), static_cast<std::size_t>(dim));
        cplx kyy = 0.0, myy = 0.0, ayy = 0.0;
        for (int k = 0; k < n; ++k) {
            const cplx h = y[k], al = y[n + k];
            kyy += std::norm(h) * sigma * sigma * (1.0 + c.gammab[k]) / ra2 +
                std::norm(al) * (1.0 + c.gamma[k]);
            myy += (std::norm(h) + c.xalpha * (std::conj(h) * al + std::conj(al) * h)) / ra2 +
                std::norm(al);
        }
        for (int i = 0; i < dim; ++i)
            for (int j = 0; j < dim; ++j) ayy += std::conj(y[i]) * a[i * dim + j] * y[j];
        const cplx omega2 = kyy / (myy + s * ayy);
        EXPECT_LT(std::abs(omega2 - (1.0 + m.p)), 1e-10 * std::abs(1.0 + m.p));
        const double work = pi * ayy.imag();
        if (std::fabs(m.p.imag()) > 1e-9) {
            EXPECT_EQ(work > 0.0, m.p.imag() < 0.0) << m.p << " work " << work;
            (m.p.imag() < 0.0 ? flutter : stable)++;
        }
    }
    EXPECT_GT(flutter, 0);
    EXPECT_GT(stable, 0);
}

// Expected: the Monte Carlo of an IBLADE = 2 rotor, sample by sample, equals a
// straightforward one written here: the documented draws (sample_normals,
// studies.hpp) give gamma_k = (1 + SIGMAF z_k)^2 - 1 of the torsion springs;
// Z = Kbar^-1 (Mbar + s Abar) + support is assembled with explicit E and
// solved with zgeev; least Im p to 1e-10 absolute (two orderings of the same
// sums), its frequency to 1e-8 relative.
TEST(BendingTorsion, MonteCarloAgreesWithAStraightforwardLoop)
{
    Case c = mistuned_torsion_case();
    c.iblade = 2;
    c.xalpha = 0.1;
    c.ralpha = 0.3;
    c.fbend_hz = 60.0;
    c.gammab = {0.0, 0.02, -0.01, 0.0, 0.01, -0.02};
    c.dpib.assign(6, 0.003);
    c.amu = 2.0;
    c.rfreq = 0.5;
    c.nmc = 40;
    c.sigmaf = 0.01;
    c.iseed = 3;
    const CaseResult base = analyse_case(c);
    const MonteCarloResult mc = monte_carlo(c, base, 2);
    const std::vector<cplx> a = own_aero_matrix(c, base);
    const int n = c.nblade, dim = 2 * n;
    const double s = c.amu / (c.rfreq * c.rfreq), ra2 = c.ralpha * c.ralpha;
    const double sigma = c.fbend_hz / c.fref_hz;
    const std::vector<double> sup = tuned_frequency_support(c.fref_hz, c.fnd, n);
    int unstable = 0;
    for (int i = 0; i < c.nmc; ++i) {
        const std::vector<double> z = sample_normals(c.iseed, i + 1, n);
        std::vector<cplx> comp(dim * dim, 0.0), b(dim * dim, 0.0), zm(dim * dim, 0.0);
        for (int k = 0; k < n; ++k) {
            const double gam = std::pow(1.0 + c.sigmaf * z[k], 2) - 1.0;
            const double gb = c.gammab[k];
            comp[k * dim + k] = 1.0 /
                (sigma * sigma / ra2 * (1.0 + gb) * cplx(1.0, c.dpib[k] / std::sqrt(1.0 + gb)));
            comp[(n + k) * dim + n + k] = 1.0 /
                ((1.0 + gam) * cplx(1.0, c.dpi[k] / std::sqrt(1.0 + gam)));
            for (int l = 0; l < n; ++l) comp[(n + k) * dim + n + l] += sup[k * n + l];
            b[k * dim + k] += 1.0 / ra2;
            b[k * dim + n + k] += c.xalpha / ra2;
            b[(n + k) * dim + k] += c.xalpha / ra2;
            b[(n + k) * dim + n + k] += 1.0;
        }
        for (int q = 0; q < dim * dim; ++q) b[q] += s * a[q];
        for (int p = 0; p < dim; ++p)
            for (int q = 0; q < dim; ++q)
                for (int t = 0; t < dim; ++t) zm[p * dim + t] += comp[p * dim + q] * b[q * dim + t];
        std::vector<cplx> values, vectors;
        complex_eigen(dim, zm, false, values, vectors);
        cplx least(0.0, 1e300);
        for (cplx v : values) {
            const cplx p = 1.0 / v - 1.0;
            if (p.imag() < least.imag()) least = p;
        }
        EXPECT_NEAR(mc.samples[i].min_damping, least.imag(), 1e-10) << "sample " << i + 1;
        EXPECT_NEAR(mc.samples[i].freq_hz, c.fref_hz * std::sqrt(1.0 + least).real(),
                    1e-8 * c.fref_hz);
        unstable += least.imag() < 0.0;
    }
    EXPECT_EQ(mc.unstable, unstable);
    std::printf("  Monte Carlo IBLADE = 2: %d of %d samples flutter\n", unstable, c.nmc);
}

// Expected: the studies run on the 2N problem: a sweep of RFREQ on the
// isolated-limit Hodges & Pierce section finds the boundary this test's own
// bisection finds (the sweep's boundaries are to 1e-6 relative), and ITERF
// with damping on both springs converges to a fixed point (the frequency used
// for the damping term is the least stable mode's, to 1e-8 relative).
TEST(BendingTorsion, SweepAndIterfWorkOnTheTwoDofProblem)
{
    auto make = [](double lam) { return smith_section_case(kHodgesPierce, 4, lam, 100.0); };
    const double own = flutter_lam(make, 0.5, 0.7);
    Case c = make(0.55);
    c.sweep = "RFREQ";
    c.swfrom = 0.5;
    c.swto = 0.7;
    c.nsweep = 5;
    const CaseResult base = analyse_case(c);
    const Studies st = run_studies(c, base, 2);
    ASSERT_TRUE(st.have_sweep);
    ASSERT_EQ(st.sweep.boundaries.size(), 1u);
    EXPECT_NEAR(st.sweep.boundaries[0].value, own, 2e-6 * own);

    Case it = mistuned_torsion_case();
    it.iblade = 2;
    it.xalpha = 0.1;
    it.ralpha = 0.3;
    it.fbend_hz = 60.0;
    it.gammab.assign(6, 0.0);
    it.dpib.assign(6, 0.01);
    it.dpi.assign(6, 0.01);
    it.iterf = 1;
    const CaseResult one = analyse_case(it);
    const IterfResult res = iterate_frequency(it, one);
    ASSERT_TRUE(res.converged);
    const double f = res.history_hz.back();
    EXPECT_NEAR(least_stable(res.consistent).freq_hz, f, 1e-8 * f);
    const CaseResult again = analyse_case(it);  // the iteration did not change the case
    EXPECT_EQ(again.eigen.modes.front().p, one.eigen.modes.front().p);
}

// Expected: the deck's IBLADE = 2 variables as docs/deck.md defines them:
// FBLADEB(k) gives GAMMAB(k) = (FBLADEB(k)/FBEND)^2 - 1 (to rounding, 1e-15),
// XALPHA defaults to 0, GAMMAB and DPIB to 0; the card form of the same case
// (bending card and blade cards, namelist/README.md) gives the same Case.
TEST(BendingTorsion, DeckVariablesAndBothForms)
{
    const Case a = one_case(
        "BT\n&CASE NBLADE = 3, FREF = 100., IBLADE = 2, FBEND = 40.,\n"
        " RALPHA = 0.25, IAERO = 0, FBLADEB = 40., 44., 36., DPIB(2) = 0.01 /\n");
    EXPECT_EQ(a.iblade, 2);
    EXPECT_EQ(a.xalpha, 0.0);
    ASSERT_EQ(a.gammab.size(), 3u);
    EXPECT_NEAR(a.gammab[0], 0.0, 1e-15);
    EXPECT_NEAR(a.gammab[1], 0.21, 1e-15);
    EXPECT_NEAR(a.gammab[2], -0.19, 1e-15);
    EXPECT_EQ(a.dpib, (std::vector<double>{0.0, 0.01, 0.0}));
    char ctl[96], casc[96];
    std::snprintf(ctl, sizeof ctl, "%5d%5d%30s%5d%5d%15s%5d", 3, 0, "", 1, 3, "", 2);
    std::snprintf(casc, sizeof casc, "%60s%10s", "", "100.");
    std::string cards = "BT\n" + std::string(ctl) + "\n" + casc + "\n\n\n";
    cards += "       40.                0.25\n";
    const char* fb[] = {"40.", "44.", "36."};
    for (int k = 1; k <= 3; ++k) {  // K, 3 blank fields, FBLADEB(K), DPIB(K)
        char card[96];
        std::snprintf(card, sizeof card, "%5d%30s%10s%10s", k, "", fb[k - 1], k == 2 ? "0.01" : "");
        cards += std::string(card) + "\n";
    }
    const Case b = one_case(cards);
    EXPECT_EQ(b.iblade, 2);
    EXPECT_EQ(b.gammab, a.gammab);
    EXPECT_EQ(b.dpib, a.dpib);
    EXPECT_EQ(b.ralpha, a.ralpha);
    EXPECT_EQ(b.fbend_hz, a.fbend_hz);
}
