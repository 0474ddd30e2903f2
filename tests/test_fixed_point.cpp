// Tests of the safeguarded secant for lam = g(lam) (src/fixed_point.hpp), the
// step the p-k iteration (pk.cpp) and the forced response's consistent pole
// (forced_pk.cpp) share. Expected values: a printed constant and a jump whose
// place is known by construction.
#include "fixed_point.hpp"

#include <gtest/gtest.h>

#include <cmath>

using mistflut::fixed_point_next;
using mistflut::FixedPointSearch;

namespace {

// The caller's loop: f = g(lam) - lam, stop at |f| <= tol lam or after cap steps.
template <class G>
double iterate(G g, double lam, double tol, int cap, FixedPointSearch& r, int& steps)
{
    double f = g(lam) - lam;
    for (steps = 0; steps < cap && std::fabs(f) > tol * lam && !r.jump; ++steps) {
        lam = fixed_point_next(r, lam, f, tol);
        if (!r.jump) f = g(lam) - lam;
    }
    return lam;
}

}  // namespace

// g(lam) = cos(lam): the fixed point is the Dottie number 0.739085133215160641...
// (printed value, the root of cos x = x). At the stop |f| <= tol lam, and
// |lam - lam*| = |f| / |1 - g'(xi)| with g' = -sin lam* = -0.674, so the error
// is below tol lam / 1.67 < tol lam. The secant converges superlinearly: far
// fewer steps than the plain fixed-point iteration's (contraction 0.674 per
// step, about 70 steps to 1e-12; the secant takes 6 here), the cap 20 is ample.
TEST(FixedPoint, SecantReachesTheFixedPointOfCos)
{
    constexpr double dottie = 0.739085133215160641655;
    constexpr double tol = 1e-12;
    FixedPointSearch r;
    int steps = 0;
    const double lam = iterate([](double x) { return std::cos(x); }, 1.0, tol, 20, r, steps);
    EXPECT_FALSE(r.jump);
    EXPECT_LT(steps, 20);
    EXPECT_LE(std::fabs(lam - dottie), tol * dottie);
}

// g jumps across lam = 1 (f = +0.1 below, -0.1 above): no fixed point. The
// fixed-point steps march up to the sign change, the bracket then closes on
// lam = 1 (Illinois, bisection at worst: 0.1 / 2^k below 1e-10 after ~30
// halvings; 16 steps in all here, the cap 200 ample) and the search reports the jump, with
// a <= 1 <= b and b - a <= tol b.
TEST(FixedPoint, AJumpOfGIsReportedWithItsBracket)
{
    constexpr double tol = 1e-10;
    FixedPointSearch r;
    int steps = 0;
    iterate([](double x) { return x < 1.0 ? x + 0.1 : x - 0.1; }, 0.55, tol, 200, r, steps);
    ASSERT_TRUE(r.jump);
    EXPECT_LT(steps, 200);
    EXPECT_LE(r.a, 1.0);
    EXPECT_GE(r.b, 1.0);
    EXPECT_LE(r.b - r.a, tol * r.b);
}

// g(lam) = 0.3 + 0.4 lam: the fixed point is 0.3 / 0.6 = 0.5 (closed form),
// f = 0.3 - 0.6 lam. With the slope of f known before the first evaluation
// (-0.6, as the p-k search takes it from its search on the interpolated
// coefficients) the first step is Newton's and lands on 0.5 to rounding (a
// few ulps of terms of size 1: 1e-15), so one step; without it the first
// step is the fixed-point one (error times g' = 0.4), and more follow.
TEST(FixedPoint, AKnownSlopeMakesTheFirstStepNewtons)
{
    auto g = [](double x) { return 0.3 + 0.4 * x; };
    FixedPointSearch seeded;
    seeded.lam_prev = 0.45;  // a start that is no evaluation, as the p-k stage's
    seeded.slope = -0.6;
    const double once = fixed_point_next(seeded, 0.45, g(0.45) - 0.45, 1e-12);
    EXPECT_NEAR(once, 0.5, 1e-15);
    FixedPointSearch plain;
    plain.lam_prev = 0.45;
    const double step = fixed_point_next(plain, 0.45, g(0.45) - 0.45, 1e-12);
    EXPECT_NEAR(step, g(0.45), 1e-15);  // the fixed-point step
    int steps = 0;
    FixedPointSearch again;
    again.lam_prev = 0.45;
    again.slope = -0.6;
    EXPECT_NEAR(iterate(g, 0.45, 1e-12, 20, again, steps), 0.5, 1e-12 * 0.5);
    EXPECT_EQ(steps, 1);
}
