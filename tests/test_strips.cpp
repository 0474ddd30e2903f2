// The modal blade on aerodynamic strips (IBLADE = 3, docs/theory.md §8.2).
// Expected values come from the other blade models of this program run on the
// same physics (IBLADE = 1 and 2, whose own tests check them against closed
// forms and Theodorsen), from closed forms (FNDM's tuned frequencies), from
// the quadrature rule's known order (midpoint: 2), and from the p-k
// definition itself (a fixed point).
#include "analysis.hpp"
#include "deck.hpp"
#include "flutter.hpp"
#include "pk.hpp"
#include "strip_plots.hpp"
#include "strips.hpp"
#include "tp125_deck.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

using namespace mistflut;

namespace {

Case one_case(const std::string& text)
{
    const std::vector<Case> cases = read_deck(text, "test.nml", 1);
    EXPECT_EQ(cases.size(), 1u);
    return cases.at(0);
}

// The largest distance from an eigenvalue of a to the nearest of b (same count).
double eigenvalue_distance(const FlutterResult& a, const FlutterResult& b)
{
    EXPECT_EQ(a.modes.size(), b.modes.size());
    double worst = 0.0;
    for (const FlutterMode& x : a.modes) {
        double best = 1e300;
        for (const FlutterMode& y : b.modes) best = std::min(best, std::abs(x.p - y.p));
        worst = std::max(worst, best);
    }
    return worst;
}

// One strip j's NAMELIST lines from f(j) = {SDR, SCHORD, SRHO, SSOVERC,
// SSTAGGR, SMACH, SRFREQ, SETA, QMODE(j,1..), AMODE(j,1..)}.
struct StripValues {
    double dr, chord, rho, soverc, staggr, mach, rfreq, eta;
    std::vector<double> q, a;
};

std::string strip_deck(int nblade, const std::vector<double>& fmode,
                       const std::vector<double>& gmass, int nstrip,
                       const std::function<StripValues(int)>& strip, const std::string& extra = "")
{
    std::ostringstream s;
    s.precision(17);
    s << "STRIPS\n&CASE NBLADE = " << nblade << ", FREF = 1000., IBLADE = 3, NSTRIP = " << nstrip
      << ", NMODE = " << fmode.size() << ", IVEC = 2,\n";
    for (std::size_t m = 0; m < fmode.size(); ++m)
        s << " FMODE(" << m + 1 << ") = " << fmode[m] << ", GMASS(" << m + 1 << ") = " << gmass[m]
          << ",\n";
    for (int j = 1; j <= nstrip; ++j) {
        const StripValues v = strip(j);
        s << " SDR(" << j << ") = " << v.dr << ", SCHORD(" << j << ") = " << v.chord << ", SRHO("
          << j << ") = " << v.rho << ", SSOVERC(" << j << ") = " << v.soverc << ", SSTAGGR(" << j
          << ") = " << v.staggr << ", SMACH(" << j << ") = " << v.mach << ", SRFREQ(" << j
          << ") = " << v.rfreq << ", SETA(" << j << ") = " << v.eta << ",\n";
        for (std::size_t m = 0; m < v.q.size(); ++m)
            s << " QMODE(" << j << "," << m + 1 << ") = " << v.q[m] << ", AMODE(" << j << ","
              << m + 1 << ") = " << v.a[m] << ",\n";
    }
    s << extra << " /\n";
    return s.str();
}

// The TP125 cascade on 12 blades (a small N keeps the tests fast).
StripValues tp125_strip(double dr, double rho, std::vector<double> q, std::vector<double> a)
{
    return StripValues{dr, 1.0, rho, 0.8134, 29.75, 0.795, 1.79, 0.44, std::move(q), std::move(a)};
}

}  // namespace

// A one-strip blade whose two modes are the structural modes of an IBLADE = 2
// section gives that section's eigenvalues (tuned, undamped, with air). The
// section's modes phi_m solve K phi = w^2 M phi (2x2, closed form below); in
// modal coordinates Gbar = diag(phi^T M phi), Kbar = diag(phi^T K phi), and
// the strip's loads phi^T A phi are the section's transformed: the two
// problems are similar matrices. Chord 1 m, width 1 m, J0 = 1 kg m^2 per m,
// rho = AMU/pi, so pi rho c^4/J0 = AMU. Tolerance: zgeev's backward error on
// two similar 24 x 24 matrices of norm ~10, 1e-10 (about 1e5 eps).
TEST(Strips, OneStripOfSectionModesIsTheSection)
{
    const double ra = 0.5, xa = 0.1, sigma = 0.6, amu = 0.76;
    const Case section = one_case(
        "SECTION\n&CASE NBLADE = 12, FREF = 1000., IBLADE = 2, FBEND = 600., XALPHA = 0.1,"
        " RALPHA = 0.5, SOVERC = 0.8134, STAGGR = 29.75, MACH = 0.795, RFREQ = 1.79,"
        " ETA = 0.44, AMU = 0.76, IVEC = 2 /\n");
    // M = [[1/ra^2, xa/ra^2], [xa/ra^2, 1]], K = diag(sigma^2/ra^2, 1): det(K - w2 M) = 0.
    const double m11 = 1 / (ra * ra), m12 = xa / (ra * ra), k11 = sigma * sigma / (ra * ra);
    const double qa = m11 - m12 * m12, qb = -(k11 + m11), qc = k11;
    std::vector<double> w2 = {(-qb - std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa),
                              (-qb + std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa)};
    std::vector<double> h, alpha, fmode, gmass;
    for (double w : w2) {
        // (k11 - w m11) h - w m12 alpha = 0 with alpha = 1.
        const double hm = w * m12 / (k11 - w * m11);
        h.push_back(hm);
        alpha.push_back(1.0);
        gmass.push_back(hm * hm * m11 + 2 * hm * m12 + 1.0);
        fmode.push_back(1000.0 * std::sqrt(w));
    }
    const Case strips = one_case(
        strip_deck(12, fmode, gmass, 1, [&](int) { return tp125_strip(1.0, amu / pi, h, alpha); }));
    const FlutterResult a = analyse_case(section).eigen;
    const FlutterResult b = analyse_case(strips).eigen;
    EXPECT_LT(eigenvalue_distance(a, b), 1e-10);
    EXPECT_LT(eigenvalue_distance(b, a), 1e-10);
}

// Three identical strips of width 1/3 m equal one strip of width 1 m: the sum
// of three equal terms against one (rounding only; 1e-12 on |p| ~ 1).
TEST(Strips, IdenticalStripsEqualOneStripOfSummedWidth)
{
    const std::vector<double> f = {400.0, 1000.0}, g = {0.2, 0.01};
    const std::vector<double> q = {0.5, 0.05}, a = {0.1, 1.0};
    const Case three =
        one_case(strip_deck(12, f, g, 3, [&](int) { return tp125_strip(1.0 / 3.0, 0.1, q, a); }));
    const Case one =
        one_case(strip_deck(12, f, g, 1, [&](int) { return tp125_strip(1.0, 0.1, q, a); }));
    EXPECT_LT(eigenvalue_distance(analyse_case(three).eigen, analyse_case(one).eigen), 1e-12);
}

// A pure-twist single mode on one strip is the report's torsion blade
// (IBLADE = 1): FMODE = FREF, GMASS = J0 = 1, c = dr = 1, rho = AMU/pi, and
// GAMMAM, DPIM = GAMMA, DPI (alternate mistuning with damping). The two
// assemble the same numbers in the same order but for the weight factor
// (AMU/pi) pi / 1.79^2 against AMU / 1.79^2: 1e-12 on |p| ~ 1.
TEST(Strips, PureTwistModeIsTheTorsionBlade)
{
    std::ostringstream g1, g3;
    for (int k = 1; k <= 12; ++k) {
        const double gamma = k % 2 ? 0.02 : -0.02;
        g1 << " GAMMA(" << k << ") = " << gamma << ", DPI(" << k << ") = 0.0044,";
        g3 << " GAMMAM(" << k << ",1) = " << gamma << ", DPIM(" << k << ",1) = 0.0044,";
    }
    const Case torsion = one_case("TORSION\n&CASE NBLADE = 12, FREF = 1000.," +
                                  std::string(tp125_deck::cascade) + " IVEC = 2," + g1.str() +
                                  " /\n");
    const Case strip = one_case(strip_deck(
        12, {1000.0}, {1.0}, 1, [&](int) { return tp125_strip(1.0, 0.76 / pi, {0.0}, {1.0}); },
        g3.str()));
    EXPECT_LT(eigenvalue_distance(analyse_case(torsion).eigen, analyse_case(strip).eigen), 1e-12);
}

// Spanwise convergence: a smoothly varying blade (chord, gap, stagger, Mach,
// lam and both mode shapes smooth in the span x) cut into 4, 8, 16, 32
// midpoint strips. The midpoint rule's error is O(h^2) for a smooth integrand,
// so successive differences of an eigenvalue fall by 4: the observed order
// log2(d_8-16 / d_16-32) is 2 within 0.25 (the h^4 term at h = 1/16 is a few
// per cent of the h^2 term).
TEST(Strips, SpanwiseConvergenceIsSecondOrder)
{
    auto blade = [](int ns) {
        return strip_deck(4, {300.0, 1000.0}, {0.03, 1e-4}, ns, [ns](int j) {
            const double x = (j - 0.5) / ns;
            const double chord = 0.1 * (1.0 + 0.2 * x);
            return StripValues{0.25 / ns,
                               chord,
                               1.2,
                               0.6 + 0.2 * x,
                               45.0 - 15.0 * x,
                               0.5 + 0.25 * x,
                               2.4 - 0.6 * x,
                               0.42 + 0.02 * x,
                               {x * x, 0.0},
                               {0.05 * x, std::sin(pi * x / 2)}};
        });
    };
    std::vector<cplx> p;
    for (int ns : {4, 8, 16, 32}) {
        const FlutterResult r = analyse_case(one_case(blade(ns))).eigen;
        // Follow the least stable mode of the coarsest blade by its eigenvalue.
        cplx best = r.modes[0].p;
        if (!p.empty())
            for (const FlutterMode& m : r.modes)
                if (std::abs(m.p - p.back()) < std::abs(best - p.back())) best = m.p;
        p.push_back(best);
    }
    const double d1 = std::abs(p[1] - p[0]), d2 = std::abs(p[2] - p[1]), d3 = std::abs(p[3] - p[2]);
    EXPECT_NEAR(std::log2(d1 / d2), 2.0, 0.25);
    EXPECT_NEAR(std::log2(d2 / d3), 2.0, 0.25);
}

// p-k per strip is a fixed point: the consistent mode's frequency ratio
// Re sqrt(1+p) (rfreq_mode / RFREQ of the reference strip) reproduces it when
// every strip's coefficients are taken at that ratio: the mode's p is an
// eigenvalue of that p-k matrix to the iteration's tolerance (1e-10 relative in
// lam; p moves by dp/dlam ~ 1 times that: 1e-9).
TEST(Strips, FrequencyConsistentModeIsAFixedPoint)
{
    const Case c = one_case(strip_deck(
        6, {400.0, 1000.0}, {0.2, 0.01}, 2,
        [](int j) {
            return tp125_strip(0.5, 0.3, {0.3 * j, 0.0}, {0.02 * j, 0.5 * j});
        },
        " IPK = 1,"));
    const CaseResult r = analyse_case(c);
    const FlutterMode& m = r.eigen.modes[0];
    ASSERT_GT(m.pk_iterations, 0);
    const double ratio = m.rfreq_mode / c.rfreq;
    EXPECT_NEAR(ratio, std::sqrt(1.0 + m.p).real(), 1e-9 * ratio);
    const FlutterInput in = strip_flutter_input(c, strip_aerodynamics(c, ratio, 1), ratio, 1.0);
    const FlutterResult again = eigen_of(in, assemble_z_pk(in, 1.0));
    double best = 1e300;
    for (const FlutterMode& x : again.modes) best = std::min(best, std::abs(x.p - m.p));
    EXPECT_LT(best, 1e-9);
}

// FNDM gives the tuned family frequencies exactly: without air and
// mistuning each family's support is the circulant of section 5.8, so its
// eigenvalues are 1 + p = (FNDM(nd,m)/FREF)^2 per nodal diameter. Tolerance
// 1e-11 relative on the frequency: zgeev on a real symmetric-circulant block
// matrix (about 100 eps).
TEST(Strips, FamilySupportGivesTheTunedFrequencies)
{
    std::ostringstream fnd;
    std::vector<double> want;
    for (int m = 1; m <= 2; ++m)
        for (int nd = 0; nd <= 4; ++nd) {
            const double f = (m == 1 ? 400.0 : 1000.0) * (1.0 + 0.01 * nd + 0.002 * nd * nd);
            fnd << " FNDM(" << nd << "," << m << ") = " << f << ",";
            const int copies = nd == 0 || nd == 4 ? 1 : 2;  // forward and backward waves
            for (int i = 0; i < copies; ++i) want.push_back(f);
        }
    std::ostringstream deck;
    deck.precision(17);
    deck << "FNDM\n&CASE NBLADE = 8, FREF = 1000., IBLADE = 3, NSTRIP = 1, NMODE = 2, IAERO = 0,"
            " IMECH = 4, FMODE = 410., 1020., GMASS = 0.2, 0.01,"
         << fnd.str() << " IVEC = 0 /\n";
    const FlutterResult r = analyse_case(one_case(deck.str())).eigen;
    std::vector<double> got;
    for (const FlutterMode& x : r.modes) got.push_back(x.freq_hz);
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-11 * want[i]);
}

// The strips' coefficient sets do not depend on the thread count (each
// phase of each strip is one independent solve), and a strip whose cascade is
// unchanged is taken from the earlier analysis unchanged.
TEST(Strips, CoefficientsIndependentOfThreadsAndReused)
{
    const Case c = one_case(strip_deck(6, {400.0}, {0.2}, 3, [](int j) {
        return StripValues{0.1, 0.1,           1.2,  0.6 + 0.1 * j, 35.0,
                           0.6, 1.5 + 0.1 * j, 0.44, {1.0},         {0.1}};
    }));
    const CaseResult one = analyse_case(c, nullptr, 1), two = analyse_case(c, nullptr, 2);
    for (std::size_t j = 0; j < one.strips.size(); ++j)
        for (std::size_t r = 0; r < one.strips[j].size(); ++r)
            EXPECT_EQ(one.strips[j][r].cm, two.strips[j][r].cm);
    Case moved = c;
    moved.srfreq[0] = 1.4;  // only the root strip changes
    const CaseResult again = analyse_case(moved, &one, 1);
    EXPECT_NE(again.strips[0][2].cm, one.strips[0][2].cm);
    EXPECT_EQ(again.strips[1][2].cm, one.strips[1][2].cm);
}

// The deck refuses what the strip model cannot mean (docs/theory.md §8.2):
// a ring on a modal blade, a sweep of ETA, the single cascade's SOVERC beside
// the strips, a strip variable without IBLADE = 3, and a strip table with a
// strip missing. Each message names the rule.
TEST(Strips, DeckRefusesWhatTheStripModelCannotMean)
{
    auto errors = [](const std::string& extra, int iblade = 3) {
        const std::string text = iblade == 3
            ? strip_deck(
                  6, {400.0}, {0.2}, 2, [](int) { return tp125_strip(0.5, 0.3, {1.0}, {0.1}); },
                  extra)
            : "T\n&CASE NBLADE = 6, FREF = 1000., SOVERC = 1., STAGGR = 30., RFREQ = 1.,"
              " ETA = 0.4, AMU = 0.5," +
                extra + " /\n";
        try {
            read_deck(text, "test.nml", 1);
        } catch (const nml::Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(errors(" IMECH = 3, ASUP(1,1) = 0.1,").find("allowed IMECH = 0 or 4"),
              std::string::npos);
    EXPECT_NE(errors(" SWEEP = 'ETA', SWFROM = 0.3, SWTO = 0.5, NSWEEP = 3,")
                  .find("SWEEP = 'ETA' with IBLADE = 3"),
              std::string::npos);
    EXPECT_NE(errors(" SOVERC = 0.8,").find("has no effect when IBLADE = 3"), std::string::npos);
    EXPECT_NE(errors(" SDR(1) = 0.1,", 1).find("has no effect unless IBLADE = 3"),
              std::string::npos);
    std::string one_strip_missing =
        strip_deck(6, {400.0}, {0.2}, 2, [](int) { return tp125_strip(0.5, 0.3, {1.0}, {0.1}); });
    const std::size_t at = one_strip_missing.find(", SETA(2) = 0.44");
    ASSERT_NE(at, std::string::npos);
    one_strip_missing.erase(at, std::string(", SETA(2) = 0.44").size());
    try {
        read_deck(one_strip_missing, "test.nml", 1);
        ADD_FAILURE() << "a strip table without SETA(2) was accepted";
    } catch (const nml::Error& e) {
        EXPECT_NE(std::string(e.what()).find("SETA(2) is missing"), std::string::npos) << e.what();
    }
    EXPECT_EQ(errors(""), "");
}

// The pictures of the strip model exist for IBLADE = 3 only, and carry the
// mode shapes and every eigenvalue's participation inline.
TEST(Strips, PicturesOfShapesAndParticipation)
{
    const Case c = one_case(strip_deck(6, {400.0, 1000.0}, {0.2, 0.01}, 2, [](int j) {
        return tp125_strip(0.5, 0.3, {0.25 * j, 0.0}, {0.0, 0.5 * j});
    }));
    const CaseResult r = analyse_case(c);
    const std::map<std::string, std::string> gp = strip_plot_scripts(c, r);
    ASSERT_EQ(gp.count("case01_strip_modes.gp"), 1u);
    ASSERT_EQ(gp.count("case01_participation.gp"), 1u);
    // Strip 2's midpoint is 0.75 m with mode 1's q = 0.5 m and mode 2's twist 1 rad.
    EXPECT_NE(gp.at("case01_strip_modes.gp").find("\n0.75,0.5,0,0,1\n"), std::string::npos);
    Case torsion = c;
    torsion.iblade = 1;
    EXPECT_TRUE(strip_plot_scripts(torsion, r).empty());
}
