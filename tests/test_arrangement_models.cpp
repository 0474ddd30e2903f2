// Tests of the blade arrangement search (src/arrangement.cpp; docs/theory.md
// §8.4) with the modal blade on strips (IBLADE = 3) and with the
// amplification-factor objective (IFORCE = 1). Expected values come from the
// torsion blade (IBLADE = 1) that a one-strip pure-twist mode equals (its
// equivalence is tests/test_strips.cpp's), and from enumerations of every
// arrangement written here: the blades' inputs permuted here, each rotor
// through the case's own eigen driver or its own forced response.
#include "arrangement.hpp"
#include "forced.hpp"
#include "tp125_deck.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

using namespace mistflut;

namespace {

Case one_case(const std::string& text)
{
    const std::vector<Case> cases = read_deck(text, "test.nml", 1);
    EXPECT_EQ(cases.size(), 1u);
    return cases.at(0);
}

// The TP125 cascade (one strip, c = dr = 1 m, rho = AMU/pi) on 6 blades, with
// blade k's (k = 1..6) departure and loss distinct: as the torsion blade with
// GAMMA, DPI (IBLADE = 1) or as one pure-twist mode with GAMMAM, DPIM (IBLADE = 3).
const double gamma6[6] = {0.03, -0.02, 0.011, -0.035, 0.004, 0.022};
const double dpi6[6] = {0.0044, 0.001, 0.003, 0.0005, 0.002, 0.0035};

std::string torsion_deck()
{
    std::ostringstream s;
    s.precision(17);
    s << "TORSION\n&CASE NBLADE = 6, FREF = 1000.," << tp125_deck::cascade
      << " IVEC = 2, IARR = 1, NARR = 20,";
    for (int k = 0; k < 6; ++k)
        s << " GAMMA(" << k + 1 << ") = " << gamma6[k] << ", DPI(" << k + 1 << ") = " << dpi6[k]
          << ",";
    s << " /\n";
    return s.str();
}

// nmode = 1: the pure-twist mode (Q = 0, A = 1); nmode = 2 adds a bending
// mode (Q = 0.5, A = 0.1 at 400 Hz) whose departures are others again.
std::string strip_deck(int nmode, const std::string& extra = "")
{
    std::ostringstream s;
    s.precision(17);
    s << "STRIP\n&CASE NBLADE = 6, FREF = 1000., IBLADE = 3, NSTRIP = 1, NMODE = " << nmode
      << ", IVEC = 2, IARR = 1, NARR = 20, SDR(1) = 1., SCHORD(1) = 1., SRHO(1) = " << 0.76 / pi
      << ", SSOVERC(1) = 0.8134, SSTAGGR(1) = 29.75, SMACH(1) = 0.795, SRFREQ(1) = 1.79,"
         " SETA(1) = 0.44,";
    if (nmode == 1)
        s << " FMODE(1) = 1000., GMASS(1) = 1., QMODE(1,1) = 0., AMODE(1,1) = 1.,";
    else
        s << " FMODE = 1000., 400., GMASS = 1., 0.2, QMODE(1,1) = 0., AMODE(1,1) = 1.,"
             " QMODE(1,2) = 0.5, AMODE(1,2) = 0.1,";
    for (int k = 0; k < 6; ++k) {
        s << " GAMMAM(" << k + 1 << ",1) = " << gamma6[k] << ", DPIM(" << k + 1
          << ",1) = " << dpi6[k] << ",";
        if (nmode == 2)
            s << " GAMMAM(" << k + 1 << ",2) = " << gamma6[(2 * k + 1) % 6] << ", DPIM(" << k + 1
              << ",2) = " << dpi6[(k + 4) % 6] << ",";
    }
    s << extra << " /\n";
    return s.str();
}

// The case with slot s holding blade order[s], permuted here (IBLADE 1:
// GAMMA, DPI, JRAT; IBLADE 3: GAMMAM(k,m), DPIM(k,m), mode-major [m N + k]).
Case own_arranged(const Case& c, const Arrangement& order)
{
    Case s = c;
    const std::size_t n = order.size();
    for (std::size_t k = 0; k < n; ++k) {
        s.gamma[k] = c.gamma[order[k]];
        s.dpi[k] = c.dpi[order[k]];
        s.jrat[k] = c.jrat[order[k]];
        for (int m = 0; m < c.nmode && c.iblade == 3; ++m) {
            s.gammam[m * n + k] = c.gammam[m * n + order[k]];
            s.dpim[m * n + k] = c.dpim[m * n + order[k]];
        }
    }
    return s;
}

// Slot s holds order[(-s) mod N].
Arrangement mirrored(const Arrangement& a)
{
    const int n = static_cast<int>(a.size());
    Arrangement b(a.size());
    for (int s = 0; s < n; ++s) b[s] = a[(n - s) % n];
    return b;
}

struct Enumerated {
    double best = -1e300, worst = 1e300;
    Arrangement best_order;
};

// Every arrangement with blade 0 in slot 0 scored by f(own_arranged case).
Enumerated enumerate(const Case& c, const std::function<double(const Case&)>& f)
{
    Arrangement a(c.nblade);
    std::iota(a.begin(), a.end(), 0);
    Enumerated e;
    do {
        const double x = f(own_arranged(c, a));
        if (x > e.best) {
            e.best = x;
            e.best_order = a;
        }
        e.worst = std::min(e.worst, x);
    } while (std::next_permutation(a.begin() + 1, a.end()));
    return e;
}

}  // namespace

// Expected: the torsion blade's search (IBLADE = 1). The one-strip pure-twist
// mode assembles the same numbers but for the weight factor (AMU/pi) pi
// against AMU (test_strips.cpp: 1e-12 on |p| ~ 1), so each score agrees to
// 1e-10 (a margin of 100 over that) and the best arrangement is the same
// (the scores of distinct arrangements differ by far more than 1e-10).
TEST(ArrangementModels, PureTwistStripEqualsTorsionBlade)
{
    const Case torsion = one_case(torsion_deck());
    const Case strip = one_case(strip_deck(1));
    const CaseResult bt = analyse_case(torsion), bs = analyse_case(strip);
    const ArrangementResult at = arrange_blades(torsion, bt, 2);
    const ArrangementResult as = arrange_blades(strip, bs, 2);
    ASSERT_TRUE(at.exhaustive && as.exhaustive);
    // The mirror image of an arrangement scores the same here to rounding, so
    // the first found of a mirrored pair may differ: either is the same rotor score.
    EXPECT_TRUE(as.best == at.best || as.best == mirrored(at.best));
    EXPECT_TRUE(as.worst == at.worst || as.worst == mirrored(at.worst));
    EXPECT_NEAR(as.given_score, at.given_score, 1e-10);
    EXPECT_NEAR(as.best_score, at.best_score, 1e-10);
    EXPECT_NEAR(as.worst_score, at.worst_score, 1e-10);
    ASSERT_EQ(as.random_scores.size(), at.random_scores.size());
    for (std::size_t i = 0; i < as.random_scores.size(); ++i)
        EXPECT_NEAR(as.random_scores[i], at.random_scores[i], 1e-10);
    // The listed least stable mode of the best is its score.
    EXPECT_NEAR(as.best_least.min_damping, as.best_score, 1e-10);
}

// Expected: the enumeration written here (GAMMAM, DPIM of both modes permuted
// here, each rotor through the case's own eigen driver), without and with the
// IMECH = 4 family support (FNDM). The fast objective sums the same products
// in another order: zgeev's eigenvalues of the 12 x 12 Z (|Z| ~ 1, condition
// below 10) differ by about D eps times 10, so 1e3 D eps is a wide margin
// that still catches a wrong permutation (those move min Im p by 1e-4 or more).
TEST(ArrangementModels, TwoModeStripSearchEqualsEnumeration)
{
    std::ostringstream fnd;
    fnd.precision(17);
    for (int m = 1; m <= 2; ++m)
        for (int nd = 0; nd <= 3; ++nd)
            fnd << " FNDM(" << nd << "," << m
                << ") = " << (m == 1 ? 1000.0 : 400.0) * (1.0 + 0.01 * nd) << ",";
    for (const std::string& extra : {std::string(), " IMECH = 4," + fnd.str()}) {
        const Case c = one_case(strip_deck(2, extra));
        const CaseResult base = analyse_case(c);
        const Enumerated e = enumerate(c, [&](const Case& s) {
            CaseResult r;
            r.eigen = flutter_eigen(case_flutter_input(s, base, base.support, 1.0));
            return least_stable(r).min_damping;
        });
        const double tol = 1e3 * 12 * std::numeric_limits<double>::epsilon();
        const ArrangementResult a = arrange_blades(c, base, 2);
        EXPECT_TRUE(a.exhaustive);
        EXPECT_NEAR(a.best_score, e.best, tol) << extra;
        EXPECT_NEAR(a.worst_score, e.worst, tol) << extra;
        EXPECT_EQ(a.best, e.best_order) << extra;
        ArrangementOptions forced;
        forced.force_search = true;
        const ArrangementResult s = arrange_blades(c, base, 2, forced);
        EXPECT_NEAR(s.best_score, e.best, tol) << extra;
        EXPECT_NEAR(s.worst_score, e.worst, tol) << extra;
        // Identical blades in every mode are refused; one blade's second mode differs: accepted.
        EXPECT_GT(e.best - e.worst, 1e-4) << extra;
    }
}

// Expected: the enumeration written here of the amplification factor (blades
// permuted here, each rotor's AF by the forced response forced_response): the
// search's best score is -(the smallest AF) and its worst -(the largest), the
// same function on the same numbers, so to 1e-12 relative (rounding only);
// and the best AF never exceeds the as-given one. The test arrangement
// scores spread by more than 1e-3, so a wrong permutation fails it.
TEST(ArrangementModels, AmplificationSearchEqualsEnumeration)
{
    Case c = one_case(torsion_deck());
    c.iforce = 1;
    c.eo = 2;
    const CaseResult base = analyse_case(c);
    const Enumerated e =
        enumerate(c, [&](const Case& s) { return -forced_response(s, base).amp.af; });
    const ArrangementResult a = arrange_blades(c, base, 2);
    ASSERT_TRUE(a.exhaustive);
    EXPECT_NEAR(a.best_score, e.best, 1e-12 * std::fabs(e.best));
    EXPECT_NEAR(a.worst_score, e.worst, 1e-12 * std::fabs(e.worst));
    EXPECT_EQ(a.best, e.best_order);
    EXPECT_NEAR(a.given_score, -forced_response(c, base).amp.af, 1e-12 * std::fabs(e.best));
    EXPECT_LE(a.best_score * -1.0, a.given_score * -1.0);
    EXPECT_GT(e.best - e.worst, 1e-3);  // the arrangements differ: the test can fail
    ArrangementOptions forced;
    forced.force_search = true;
    // The seeded search (forced, as for N > 9) keeps the as-given among what
    // it saw and cannot pass the proved extremes; it is not proved to reach
    // them (6 of 20 seeds stop at a best AF 1.155 or 1.163 for 1.147 here).
    for (long long seed : {1LL, 4LL, 16LL}) {
        c.iseed = seed;
        const ArrangementResult s = arrange_blades(c, base, 2, forced);
        EXPECT_GE(s.best_score, s.given_score) << seed;  // -AF: best AF <= as-given AF
        EXPECT_LE(s.best_score, e.best + 1e-12 * std::fabs(e.best)) << seed;
        EXPECT_GE(s.worst_score, e.worst - 1e-12 * std::fabs(e.worst)) << seed;
    }
}
