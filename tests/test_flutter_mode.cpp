// Tests of one flutter mode (flutter.hpp): the signed nodal diameter labels,
// and the frequency, stability and log decrement of an eigenvalue p
// (docs/theory.md §6.3), against values printed in the report. Each test
// states where its expected value comes from and why its tolerance is that size.
#include "failure.hpp"
#include "flutter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using mistflut::cplx;
using mistflut::FlutterInput;
using mistflut::FlutterMode;
using mistflut::FlutterResult;
using mistflut::pi;

// Formula: the nodal diameter labelling of docs/theory.md §6.3, r for r <= N/2, else r - N.
TEST(SignedNodalDiameter, LabelsOfTheReport)
{
    EXPECT_EQ(mistflut::signed_nodal_diameter(1, 12), 1);
    EXPECT_EQ(mistflut::signed_nodal_diameter(6, 12), 6);
    EXPECT_EQ(mistflut::signed_nodal_diameter(7, 12), -5);
    EXPECT_EQ(mistflut::signed_nodal_diameter(11, 12), -1);
    EXPECT_EQ(mistflut::signed_nodal_diameter(12, 12), 0);
    EXPECT_EQ(mistflut::signed_nodal_diameter(19, 38), 19);
    EXPECT_EQ(mistflut::signed_nodal_diameter(33, 38), -5);  // report Fig. 19: 5 ND backward
    EXPECT_EQ(mistflut::signed_nodal_diameter(6, 13), 6);
    EXPECT_EQ(mistflut::signed_nodal_diameter(7, 13), -6);
}

// Report, TP125 discussion (Fig. 17): the least damped mode moved from 1175 Hz
// ("7 percent higher than the average blade frequency") to 994 Hz ("9.5 percent
// lower"), with p = 0.1436 + i.0195 (Fig. 14) and p = -.1804 + i.0057 (Fig. 18),
// FREF printed as 1098 Hz. f = FREF Re sqrt(1+p) gives 1174.2 and 994.0 at
// exactly 1098 Hz: 994 to the printed digits, 1175 only within the rounding of
// the printed FREF (1098 +- 0.5 Hz moves f by 0.53 Hz; f itself is printed to
// +- 0.5 Hz, so the tolerance is 1.04 Hz). An FREF that rounds to 1098
// (1098.4 Hz, e.g. the unrounded average of the 38 blades) gives both printed
// values. The percentages: 1175/1098 - 1 = 7.0%, 1 - 994/1098 = 9.5%.
TEST(FlutterMode, ReportTp125FrequencyConversions)
{
    const cplx p1(0.1436, 0.0195), p2(-0.1804, 0.0057);
    const FlutterMode m1 = mistflut::flutter_mode_from_p(p1, 1098.0);
    const FlutterMode m2 = mistflut::flutter_mode_from_p(p2, 1098.0);
    EXPECT_NEAR(m1.freq_hz, 1175.0, 0.5 + 0.5 * std::sqrt(1.1436) + 1e-9);
    EXPECT_EQ(std::lround(m2.freq_hz), 994);
    EXPECT_EQ(std::lround(mistflut::flutter_mode_from_p(p1, 1098.4).freq_hz), 1175);
    EXPECT_EQ(std::lround(mistflut::flutter_mode_from_p(p2, 1098.4).freq_hz), 994);
    EXPECT_EQ(std::lround(1000.0 * (1175.0 / 1098.0 - 1.0)), 70);  // 7.0 percent
    EXPECT_EQ(std::lround(1000.0 * (1.0 - 994.0 / 1098.0)), 95);   // 9.5 percent
    EXPECT_TRUE(m1.stable);
    EXPECT_TRUE(m2.stable);
    // The same through the eigen driver: one blade with abar = 1/(1+p), J = 1,
    // so 1 + nu = 1/(1+p) and p comes back (1e-15: two roundings).
    for (cplx p : {p1, p2}) {
        FlutterInput in;
        in.nblade = 1;
        in.abar = {1.0 / (1.0 + p)};
        in.jrat = {1.0};
        in.fref_hz = 1098.0;
        in.vectors = 1;
        const FlutterResult r = mistflut::flutter_eigen(in);
        EXPECT_LT(std::abs(r.modes[0].p - p), 1e-15);
        EXPECT_NEAR(r.modes[0].freq_hz, mistflut::flutter_mode_from_p(p, 1098.0).freq_hz, 1e-9);
        EXPECT_EQ(r.modes[0].shape, std::vector<cplx>{cplx(1.0, 0.0)});
    }
}

// Formula: Im p < 0 is flutter (docs/theory.md §6.3), and the log decrement has the
// sign of Im sqrt(1+p): for small p, delta ~ pi Im p.
TEST(FlutterMode, StabilityAndLogDecrementSign)
{
    const FlutterMode f = mistflut::flutter_mode_from_p(cplx(0.01, -0.002), 1000.0);
    EXPECT_FALSE(f.stable);
    EXPECT_LT(f.logdec, 0.0);
    EXPECT_NEAR(f.logdec, pi * -0.002, pi * 0.002 * 0.02);  // first order, 2% (|p| ~ 0.01)
    EXPECT_TRUE(mistflut::flutter_mode_from_p(cplx(0.01, 0.0), 1000.0).stable);
    EXPECT_THROW(mistflut::flutter_mode_from_p(cplx(-1.0, 0.0), 1000.0),
                 mistflut::NumericalFailure);
    EXPECT_THROW(mistflut::flutter_mode_from_p(cplx(-2.0, 0.0), 1000.0),
                 mistflut::NumericalFailure);
}

// Formula: 1 + p = (omega/w0)^2. A real eigenvalue with 1 + p <= 0 (p = -3.7, the root a
// new user met with FRING just above the 12-blade ring's n = 2 frequency, 391.6 Hz) is a
// static divergence: no frequency, no log decrement. It must stop the case with a message
// that says so and points at the support, not at an internal routine; 1 + p = +0 is the
// limit (omega = 0) and also has no log decrement. A p just inside, -0.999, is an ordinary
// slow mode: f = FREF sqrt(0.001) to rounding (relative 4 eps: a sqrt and a product).
TEST(FlutterMode, StaticDivergenceIsNamed)
{
    for (double pr : {-3.70762002114878, -1.0}) {
        try {
            mistflut::flutter_mode_from_p(cplx(pr, -0.0), 1000.0);
            ADD_FAILURE() << "p = " << pr << " did not throw";
        } catch (const mistflut::NumericalFailure& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("static divergence"), std::string::npos) << what;
            EXPECT_NE(what.find("FRING"), std::string::npos) << what;
            EXPECT_EQ(what.find("flutter_mode"), std::string::npos) << what;
        }
    }
    const FlutterMode m = mistflut::flutter_mode_from_p(cplx(-0.999, 0.0), 1000.0);
    EXPECT_NEAR(m.freq_hz, 1000.0 * std::sqrt(0.001), 4.0 * 2.2e-16 * m.freq_hz);
}

// Expected: the eigenvalue table's header says the mode's loss factor is
// Im(W^2)/Re(W^2) = Im p / Re(1 + p): with 1 + p = (W_r/W0)^2 (1 + i g) the structural loss
// factor g, and the log decrement is pi g to first order in g (the root
// sqrt(1 + p) = (W_r/W0)(1 + i g/2 + O(g^2))), so the two agree to g^2. A
// bending-like mode far below W0 (p = -0.806883 + 0.001388i, bt_tp125's
// listing) shows that Im p alone is not g there: it is g (W_r/W0)^2, 0.19 g
// (g = 0.0072, from its log decrement 0.022586).
TEST(FlutterMode, LossFactorIsImPOverRe1PlusP)
{
    for (cplx p : {cplx(-0.806883, 0.001388), cplx(0.0776, 0.0211), cplx(-0.18, 0.0057)}) {
        const FlutterMode m = mistflut::flutter_mode_from_p(p, 1098.0);
        const double g = p.imag() / (1.0 + p.real());
        EXPECT_NEAR(m.logdec / pi, g, g * g) << p;
    }
}
