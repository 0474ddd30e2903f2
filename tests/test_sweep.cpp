// Tests of the sweep search (src/sweep.cpp): the Eq. (4) resonance nodes and
// the promise that the boundaries found do not depend on NSWEEP. The rotor is
// a cascade with narrow flutter windows (s/c 0.9, STAGGR 35, M 0.7, ETA 0.4, AMU 0.5, DPI 0.001)
// with 8 blades instead of 24 so that the dense reference runs in seconds;
// mistuning alternates GAMMA = +0.02, -0.02 round the wheel (blade 1 +0.02).
#include "analysis.hpp"
#include "deck.hpp"
#include "listing.hpp"
#include "parallel.hpp"
#include "studies.hpp"
#include "test_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

using namespace mistflut;

namespace {

Case rotor(int n = 8)
{
    Case c;
    c.number = 1;
    c.title = "ALTERNATELY MISTUNED ROTOR";
    c.nblade = n;
    c.fref_hz = 100.0;
    c.iaero = 1;
    c.soverc = 0.9;
    c.staggr_deg = 35.0;
    c.mach = 0.7;
    c.rfreq = 1.0;
    c.eta = 0.4;
    c.amu = 0.5;
    c.ivec = 0;
    for (int k = 0; k < n; ++k) {
        c.gamma.push_back(k % 2 == 0 ? 0.02 : -0.02);
        c.dpi.push_back(0.001);
        c.jrat.push_back(1.0);
    }
    c.sweep = "RFREQ";
    c.swfrom = 0.1;
    c.swto = 2.0;
    c.nsweep = 20;
    return c;
}

// Case 1 of a reference deck (reference_cases/) swept in var from `from` to `to`.
Case reference_swept(const std::string& deck, const char* var, double from, double to, int n)
{
    const std::string path = std::string(MF_SOURCE_DIR) + "/reference_cases/" + deck;
    Case c = read_deck(test_files::slurp(path), path, 1).at(0);
    c.sweep = var;
    c.swfrom = from;
    c.swto = to;
    c.nsweep = n;
    return c;
}

double least_damping_at(const Case& c, double x)
{
    return least_stable(analyse_case(with_sweep_value(c, x))).min_damping;
}

}  // namespace

// Expected: at every crossing the report's Eq. (4) phase as Smith's routine
// computes it (acoustic_resonance, reduced to [0, 2 pi)) equals the blade
// phase 2 pi r/N, to 1e-9 rad (bisection to rounding of x; the phase's
// derivative is below 10 rad per unit here). The number of crossings is an
// independent count: 20000 steps of that reduced phase, unwrapped, and the
// multiples of 2 pi/N each step passes.
TEST(SweepNodes, CrossingsAreWhereEq4MeetsABladePhase)
{
    struct Range {
        const char* var;
        double from, to;
    };
    for (const Range& g : {Range{"RFREQ", 0.1, 2.0}, Range{"MACH", 0.8, 0.3},
                           Range{"SOVERC", 0.5, 1.5}, Range{"STAGGR", 10.0, 60.0}}) {
        Case c = rotor();
        c.sweep = g.var;
        const int n = c.nblade;
        const std::vector<ResonanceCrossing> xs = resonance_crossings(c, g.from, g.to, 0.0);
        for (const ResonanceCrossing& x : xs) {
            const Resonance res = acoustic_resonance(case_cascade(with_sweep_value(c, x.value)));
            const double beta = x.sign > 0 ? res.beta_plus : res.beta_minus;
            EXPECT_NEAR(std::remainder(beta - 2.0 * pi * x.r / n, 2.0 * pi), 0.0, 1e-9)
                << g.var << " " << x.value;
        }
        for (std::size_t i = 1; i < xs.size(); ++i)  // sweep order
            EXPECT_GE((xs[i].value - xs[i - 1].value) * (g.to - g.from), 0.0) << g.var;
        int count = 0;
        for (int sign : {+1, -1}) {
            auto reduced = [&](double x) {
                const Resonance res = acoustic_resonance(case_cascade(with_sweep_value(c, x)));
                return sign > 0 ? res.beta_plus : res.beta_minus;
            };
            double unwrapped = reduced(g.from), last = unwrapped;
            const int steps = 20000;
            for (int i = 1; i <= steps; ++i) {
                const double b = reduced(g.from + (g.to - g.from) * i / steps);
                const double next = unwrapped + std::remainder(b - last, 2.0 * pi);
                const double step = 2.0 * pi / n;
                count += std::abs(static_cast<int>(std::floor(next / step)) -
                                  static_cast<int>(std::floor(unwrapped / step)));
                unwrapped = next;
                last = b;
            }
        }
        EXPECT_EQ(static_cast<int>(xs.size()), count) << g.var;
        EXPECT_GT(count, 0) << g.var;
    }
}

// Expected (issue: boundaries with 20 points equal those with 2000): a dense
// scan written here, a different method from the sweep's (2000 equally
// spaced runs of analyse_case, no Eq. (4) nodes, no refinement, and a plain
// bisection of 14 halvings of each bracketing step, 0.00095 / 2^14 = 6e-8).
// Its step is a third of the narrowest window it finds (0.0028), so it sees
// every window of this range. Same count; each value within 1e-6: the sweep's
// 2.5e-7 (half its final bracket) plus the scan's 6e-8. A 20-point grid alone
// sees fewer sign changes (asserted: the nodes do the work).
TEST(SweepSearch, BoundariesWith20PointsEqualADense2000PointScan)
{
    const Case c = rotor();
    const CaseResult base = analyse_case(c);
    const SweepResult sw = sweep(c, base, 2);

    const int dense = 2000;
    std::vector<double> xs(dense), fs(dense);
    parallel_for(dense, 2, [&](int i) {
        xs[i] = c.swfrom + (c.swto - c.swfrom) * i / (dense - 1);
        fs[i] = least_damping_at(c, xs[i]);
    });
    std::vector<std::pair<double, double>> brackets;
    for (int i = 0; i + 1 < dense; ++i)
        if ((fs[i] < 0.0) != (fs[i + 1] < 0.0)) brackets.emplace_back(xs[i], xs[i + 1]);
    std::vector<double> roots(brackets.size());
    parallel_for(static_cast<int>(brackets.size()), 2, [&](int k) {
        double a = brackets[k].first, b = brackets[k].second;
        const bool neg_a = least_damping_at(c, a) < 0.0;
        for (int it = 0; it < 14; ++it) {
            const double m = 0.5 * (a + b);
            ((least_damping_at(c, m) < 0.0) == neg_a ? a : b) = m;
        }
        roots[k] = 0.5 * (a + b);
    });
    ASSERT_EQ(sw.boundaries.size(), roots.size());
    for (std::size_t k = 0; k < roots.size(); ++k) {
        EXPECT_NEAR(sw.boundaries[k].value, roots[k], 1e-6) << k;
        EXPECT_FALSE(sw.boundaries[k].jump()) << k;  // the report form's damping is continuous
    }
    EXPECT_GE(roots.size(), 7u);

    int grid_changes = 0;
    double last = 0.0;
    bool first = true;
    for (const SweepPoint& p : sw.points) {
        if (p.kind != NodeKind::Grid) continue;
        if (!first && (last < 0.0) != (p.least.min_damping < 0.0)) ++grid_changes;
        last = p.least.min_damping;
        first = false;
    }
    EXPECT_LT(grid_changes, static_cast<int>(roots.size()));

    // The listing: verdict at the deck's value with the count, and the search.
    const std::string text =
        studies_listing(c, Studies{false, {}, true, sw, false, {}, nullptr, false, {}});
    EXPECT_NE(text.find("AT THE DECK'S OWN RFREQ =  1.000000E+00;"), std::string::npos);
    EXPECT_NE(text.find("FINDS " + std::to_string(roots.size()) + " FLUTTER BOUNDARIES"),
              std::string::npos);
    EXPECT_NE(text.find("GUARANTEED:"), std::string::npos);
}

// Expected: the flags of a node are those of the coefficient table of the
// case rerun at that value, for the phase of the least stable nodal diameter
// (S subresonant, R within 1 deg of Eq. 4), checked at every crossing node.
// And the nodes are one function of the deck: identical values, damping and
// boundaries for 1 and 2 threads (each round decides after its batch).
TEST(SweepSearch, FlagsAndThreadIndependence)
{
    Case c = rotor();
    c.swfrom = 0.80;
    c.swto = 0.90;
    c.nsweep = 5;
    const CaseResult base = analyse_case(c);
    const SweepResult one = sweep(c, base, 1), two = sweep(c, base, 2);
    ASSERT_EQ(one.points.size(), two.points.size());
    for (std::size_t i = 0; i < one.points.size(); ++i) {
        EXPECT_EQ(one.points[i].value, two.points[i].value);
        EXPECT_EQ(one.points[i].least.min_damping, two.points[i].least.min_damping);
        EXPECT_EQ(one.points[i].flags, two.points[i].flags);
    }
    ASSERT_EQ(one.boundaries.size(), two.boundaries.size());
    for (std::size_t k = 0; k < one.boundaries.size(); ++k)
        EXPECT_EQ(one.boundaries[k].value, two.boundaries[k].value);
    EXPECT_EQ(one.boundaries.size(), 2u);  // the window of r = 2 at RFREQ 0.852 to 0.855

    int crossings = 0;
    for (const SweepPoint& p : one.points) {
        if (p.kind != NodeKind::Crossing) continue;
        ++crossings;
        const CaseResult r = analyse_case(with_sweep_value(c, p.value));
        const int k = ((p.least.nd % c.nblade) + c.nblade) % c.nblade;
        const PhaseResult& ph = r.phases[(k == 0 ? c.nblade : k) - 1];
        EXPECT_EQ(p.flags, std::string(ph.subresonant ? "S" : "") + (ph.near_resonance ? "R" : ""));
    }
    EXPECT_EQ(crossings, 1);
}

namespace {

// Expected: SIGMAF enters only the Monte Carlo, so the verdict of a SIGMAF
// sweep is that of the deck's own blades, and the listing says so instead of
// naming "the deck's own SIGMAF" (whose Monte Carlo mean may flutter while the
// deck's blades do not); the sweep line says its values are Monte Carlo means.
// The text is checked, not a number: SweepResult is filled by hand.
TEST(SweepListing, SigmafVerdictIsThatOfTheDecksBlades)
{
    Case c = rotor();
    c.sweep = "SIGMAF";
    c.swfrom = 0.0;
    c.swto = 0.01;
    c.nsweep = 3;
    c.nmc = 10;
    c.sigmaf = 0.003;
    SweepResult sw;
    sw.at_deck_value.modes = 8;
    const std::string text =
        studies_listing(c, Studies{false, {}, true, sw, false, {}, nullptr, false, {}});
    EXPECT_NE(text.find("OF THE DECK'S OWN BLADES (GAMMA);"), std::string::npos) << text;
    EXPECT_EQ(text.find("AT THE DECK'S OWN SIGMAF"), std::string::npos);
    EXPECT_NE(text.find("(BELOW, MONTE CARLO MEANS) FINDS 0 FLUTTER BOUNDARIES"),
              std::string::npos);
}

}  // namespace

// IPK = 1, NPK = 1 swept in AMU: the six TP125 blades of
// reference_cases/forced_held_speed.nml with ETA 0.44 (no forcing, no Monte
// Carlo), where at the deck's own AMU the one consistent mode is stable and a
// report-form root has Im p < 0 (the premise, asserted). Expected: the swept
// verdict splits its count as a single case's does, with the numbers counted
// here from the deck value's eigenvalues (pk_iterations > 0: consistent;
// Im p < 0: unstable); every node's MIN IM P is the least Im p of that
// node's consistent modes, rerun here (the same computation: equal), so a
// report-form root never makes a node flutter, and the sweep section says
// so.
TEST(SweepListing, PkVerdictSplitsConsistentFromReportFormRoots)
{
    Case c = reference_swept("forced_held_speed.nml", "AMU", 0.7, 0.8, 3);
    c.iforce = 0;
    c.nmc = 0;
    c.eta = 0.44;
    c.npk = 1;
    ASSERT_EQ(c.ipk, 1);
    const CaseResult base = analyse_case(c);
    int consistent = 0, consistent_unstable = 0, report_unstable = 0;
    for (const FlutterMode& m : base.eigen.modes) {
        const bool followed = m.pk_iterations > 0;
        consistent += followed ? 1 : 0;
        consistent_unstable += followed && m.p.imag() < 0.0 ? 1 : 0;
        report_unstable += !followed && m.p.imag() < 0.0 ? 1 : 0;
    }
    const int modes = static_cast<int>(base.eigen.modes.size());
    ASSERT_EQ(consistent, 1);
    ASSERT_EQ(consistent_unstable, 0);  // the premise: only a report-form root flutters
    ASSERT_GT(report_unstable, 0);
    const SweepResult sw = sweep(c, base, 1);
    const std::string listing =
        studies_listing(c, Studies{false, {}, true, sw, false, {}, nullptr, false, {}});
    char expected[160];
    std::snprintf(expected, sizeof expected,
                  "  VERDICT: FLUTTER (%d OF %d EIGENVALUES WITH IM P < 0: %d OF %d CONSISTENT, %d "
                  "OF %d AT THE REPORT FORM)\n           AT THE DECK'S OWN AMU",
                  consistent_unstable + report_unstable, modes, consistent_unstable, consistent,
                  report_unstable, modes - consistent);
    EXPECT_NE(listing.find(expected), std::string::npos) << expected << "\n" << listing;
    EXPECT_NE(listing.find("MIN IM P AT EACH POINT: THE LEAST STABLE OF ITS NPK = 1"),
              std::string::npos);
    ASSERT_GE(sw.points.size(), 3u);
    for (const SweepPoint& p : sw.points) {
        const CaseResult r = analyse_case(with_sweep_value(c, p.value), &base);
        double least = 1e300;
        for (const FlutterMode& m : r.eigen.modes)
            if (m.pk_iterations > 0) least = std::min(least, m.p.imag());
        EXPECT_EQ(p.least.min_damping, least) << p.value;
        EXPECT_GT(p.least.min_damping, 0.0) << p.value;  // hence no boundary
    }
    EXPECT_TRUE(sw.boundaries.empty());
}

// Expected: an IPK = 1 sweep whose least damping changes sign by a jump says
// so. Tuned TP125 (reference_cases/fig09_tp125.nml), NPK = 1, RFREQ 1.87 to
// 1.89: ND -5's fluttering fixed point ends near 1.88076 (Im p about -0.0004
// just below, ND -4's +0.0063 just above: the analyse_case runs here, 1e-6
// either side of the listed value, not the sweep's nodes). Asserted: both
// runs' least damping exceed jump_damping (1e-4) in size with opposite signs,
// the boundary is flagged a jump, and the listing says it is not a zero.
TEST(SweepListing, PkJumpIsNotListedAsAZero)
{
    Case c = reference_swept("fig09_tp125.nml", "RFREQ", 1.87, 1.89, 2);
    c.ipk = 1;
    c.npk = 1;
    c.ivec = 0;
    const CaseResult base = analyse_case(c);
    const SweepResult sw = sweep(c, base, 2);
    const auto jump =
        std::find_if(sw.boundaries.begin(), sw.boundaries.end(),
                     [](const Boundary& b) { return std::fabs(b.value - 1.88076) < 1e-4; });
    ASSERT_NE(jump, sw.boundaries.end());
    const double below = least_damping_at(c, jump->value - 1e-6);
    const double above = least_damping_at(c, jump->value + 1e-6);
    EXPECT_LT(below * above, 0.0);
    EXPECT_GT(std::min(std::fabs(below), std::fabs(above)), jump_damping);
    EXPECT_TRUE(jump->jump());
    const std::string listing =
        studies_listing(c, Studies{false, {}, true, sw, false, {}, nullptr, false, {}});
    EXPECT_NE(listing.find("A JUMP, NOT A ZERO"), std::string::npos);
}
