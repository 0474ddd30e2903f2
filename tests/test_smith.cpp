// Tests of Smith's cascade coefficients (src/smith.cpp): convergence of the legacy
// collocation and the converged solution, steady limits, acoustic resonance (Eq. 4),
// incipient flutter (Eq. 3), the TP125 phase sweep and the closed-form log integral of the
// matrix assembly. The independent methods (Theodorsen, vortex lattice, mirror symmetry,
// Eq. 13, energy) are in test_smith_checks.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "failure.hpp"
#include "smith.hpp"
#include "smith_collocation.hpp"

using namespace mistflut;

namespace {

const double kPi = 3.14159265358979323846;

// TP125 (reference deck): s/c 0.8134, STAGGR 29.75 deg -> xi = 60.25 deg, M 0.795, lam 1.79.
Cascade tp125()
{
    Cascade c;
    c.gap_chord = 0.8134;
    c.stagger_xi = (90.0 - 29.75) * kPi / 180.0;
    c.mach = 0.795;
    c.reduced_frequency = 1.79;
    return c;
}

double maxdiff(const LeCoefficients& a, const LeCoefficients& b)
{
    return std::max(std::max(std::abs(a.cfa - b.cfa), std::abs(a.cma - b.cma)),
                    std::max(std::abs(a.cfq - b.cfq), std::abs(a.cmq - b.cmq)));
}
double maxabs(const LeCoefficients& e)
{
    return std::max(std::max(std::abs(e.cfa), std::abs(e.cma)),
                    std::max(std::abs(e.cfq), std::abs(e.cmq)));
}

SmithOptions legacy(int n)
{
    SmithOptions o;
    o.ncoll = n;
    return o;
}
SmithOptions converged(double atol)
{
    SmithOptions o;
    o.converged = true;
    o.atol = atol;
    return o;
}

}  // namespace

// Expected: the legacy solution (NCOLL Glauert terms at NCOLL points) is a truncation of
// the same equation, so its distance d(N) to a reference solve (atol 1e-10) must fall with
// NCOLL, geometrically: the series converges like rho^-N, rho the Bernstein-ellipse parameter
// of the nearest singularity of the solution (the neighbouring blades at complex X, about 0.3
// chord off the blade at TP125: rho ~ 1 + 0.3/sqrt(X(1 - X)) ~ 1.6, a decade per 5 terms).
// Checks, as ratios: d falls monotonically while above 1e-7 (100 times the reference's atol,
// where the reference's own error would decide the order); from 4 to 12 terms by at least
// rho^-8 / 10 = 2.3e-3 (the tenth allows the pre-asymptotic start), from 8 to 16 and 12 to 20
// likewise by 2.3e-3, unless d has reached the reference floor 1e-7 + 10 atol_ref. d(4) is
// below 0.35, the report's Fig. 10 statement that NCOLL = 4 and 5 give the same flutter picture
// (the coefficients are O(1), so a 35 % error would change it).
TEST(SmithConvergence, LegacyNcollApproachesConverged)
{
    const Cascade c = tp125();
    const double rate8 = std::pow(1.6, -8.0) / 10.0, floor = 1e-7 + 10.0 * 1e-10;
    for (int r : {10, 31}) {
        const double beta = 2.0 * kPi * r / 38.0;
        const SmithResult ref = smith_coefficients(c, beta, converged(1e-10));
        const int ns[] = {4, 5, 6, 8, 12, 16, 20};
        double prev = 1e300;
        std::vector<double> d;
        for (int n : ns) {
            const SmithResult s = smith_coefficients(c, beta, legacy(n));
            EXPECT_EQ(s.terms, n);
            d.push_back(maxdiff(s.c, ref.c));
        }
        for (size_t i = 0; i + 1 < d.size(); ++i) {
            if (d[i] > 1e-7) {
                EXPECT_LT(d[i + 1], prev) << "r=" << r << " NCOLL index " << i;
            }
            prev = d[i];
        }
        EXPECT_LT(d[0], 0.35) << "NCOLL = 4, r = " << r;
        EXPECT_LT(d[4] / d[0], rate8) << "4 -> 12 terms, r = " << r;
        EXPECT_LT(d[5], std::max(floor, rate8 * d[3])) << "8 -> 16 terms, r = " << r;
        EXPECT_LT(d[6], std::max(floor, rate8 * d[4])) << "12 -> 20 terms, r = " << r;
    }
}

// Expected: tightening atol from 1e-8 to 1e-12 moves the answer by less than the first
// solve's own error estimate (the estimate is honest), and by less than atol.
// The estimate is the difference of the last two levels, so it should bound the true error;
// measured at TP125 r = 10: true 6.7e-11 against estimate 4.1e-9. The reference reaches its
// 1e-12 with N = 32 (estimate ~3e-14: the log part of the kernel is integrated exactly and the
// remainder is smooth, so the series converges exponentially). The 1e-12 slack is the
// reference's own error.
TEST(SmithConvergence, ConvergedErrorEstimateIsHonest)
{
    const Cascade c = tp125();
    for (int r : {0, 10, 31, 32, 36}) {
        const double beta = 2.0 * kPi * r / 38.0;
        const SmithResult a = smith_coefficients(c, beta, converged(1e-8));
        const SmithResult b = smith_coefficients(c, beta, converged(1e-12));
        EXPECT_LT(maxabs(a.error), 1e-8);
        EXPECT_LT(maxabs(b.error), 1e-12);
        EXPECT_GT(b.terms, a.terms);
        EXPECT_LE(std::abs(a.c.cfa - b.c.cfa), std::abs(a.error.cfa) + 1e-12) << "r=" << r;
        EXPECT_LE(std::abs(a.c.cma - b.c.cma), std::abs(a.error.cma) + 1e-12) << "r=" << r;
        EXPECT_LE(std::abs(a.c.cfq - b.c.cfq), std::abs(a.error.cfq) + 1e-12) << "r=" << r;
        EXPECT_LE(std::abs(a.c.cmq - b.c.cmq), std::abs(a.error.cmq) + 1e-12) << "r=" << r;
        EXPECT_LT(maxdiff(a.c, b.c), 1e-8) << "r=" << r;
    }
}

// Expected: an atol no double-precision solve can reach must end in NumericalFailure
// (naming the routine), never a silently unconverged value.
TEST(SmithConvergence, UnreachableAtolThrows)
{
    const Cascade c = tp125();
    try {
        smith_coefficients(c, 1.0, converged(1e-17));
        FAIL() << "no exception";
    } catch (const NumericalFailure& e) {
        EXPECT_NE(std::string(e.what()).find("smith_coefficients"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("beta"), std::string::npos);
    }
}

// Expected (docs/theory.md): isolated aerofoil (s/c = 100), lam -> 0, M = 0: C_Fa = C_Fq = -1,
// C_Ma = C_Mq = -1/4; with M = 0.6 both forces -> -1/sqrt(1 - M^2) = -1.25.
// Deviation allowed at lam = 1e-4: the unsteady correction is O(k) = O(lam/2) (Theodorsen
// 1 - C(k) ~ pi k/2 ~ 8e-5) plus cascade interference O((c/s)^2) ~ 1e-4; measured 1.8e-5
// (M = 0) and 3.5e-5 (M = 0.6). The deviations must also shrink roughly tenfold per decade of lam.
TEST(SmithSteady, IsolatedAerofoilLimits)
{
    Cascade c;
    c.gap_chord = 100.0;
    c.stagger_xi = 0.0;
    double prev_dev = 1e300;
    for (double lam : {1e-2, 1e-3, 1e-4}) {
        c.reduced_frequency = lam;
        c.mach = 0.0;
        const SmithResult s = smith_coefficients(c, 1.0, legacy(6));
        const double dev = std::abs(s.c.cfa + 1.0);
        EXPECT_LT(dev, 0.3 * prev_dev) << "lam=" << lam;
        prev_dev = dev;
        if (lam == 1e-4) {
            EXPECT_NEAR(s.c.cfa.real(), -1.0, 1e-4);
            EXPECT_NEAR(s.c.cfq.real(), -1.0, 1e-4);
            EXPECT_NEAR(s.c.cma.real(), -0.25, 2.5e-5);
            EXPECT_NEAR(s.c.cmq.real(), -0.25, 2.5e-5);
            EXPECT_LT(std::abs(s.c.cfa.imag()) + std::abs(s.c.cfq.imag()), 1e-3);
            c.mach = 0.6;
            const SmithResult p = smith_coefficients(c, 1.0, legacy(6));
            EXPECT_NEAR(p.c.cfa.real(), -1.25, 1.25e-4);
            EXPECT_NEAR(p.c.cfq.real(), -1.25, 1.25e-4);
        }
    }
}

// Expected: M = 0, beta = 0 has the k = 0 double root (docs/theory.md); the value must be the
// limit beta -> 0 from either side. The coefficients are smooth in beta there (no acoustic
// resonance at M = 0), so the change over 1e-9 rad is O(1e-9); 1e-8 allows the solver's
// rounding (the 5-term solve is accurate to ~1e-13 in its own terms).
TEST(SmithSteady, IncompressibleZeroPhaseIsTheLimit)
{
    Cascade c;
    c.gap_chord = 1.0;
    c.stagger_xi = 0.5;
    c.mach = 0.0;
    c.reduced_frequency = 1.0;
    const SmithResult z = smith_coefficients(c, 0.0, legacy(5));
    const SmithResult p = smith_coefficients(c, 1e-9, legacy(5));
    const SmithResult m = smith_coefficients(c, 2.0 * kPi - 1e-9, legacy(5));
    EXPECT_LT(maxdiff(z.c, p.c), 1e-8);
    EXPECT_LT(maxdiff(z.c, m.c), 1e-8);
    EXPECT_TRUE(std::isfinite(z.c.cma.real()) && std::isfinite(z.c.cma.imag()));
}

// Expected: Eq. (4) is the cut-off condition, i.e. some cascade mode kap = (beta + 2 pi m)/s
// has a double root of D(k): M^2 (lam + kap sx)^2 = a2 kap^2 (docs/theory.md). Checked here
// from that definition, not from Eq. (4)'s closed form; 1e-9 relative is rounding.
TEST(SmithResonance, Eq4IsTheDoubleRootCondition)
{
    for (double M : {0.3, 0.795, 0.95}) {
        Cascade c = tp125();
        c.mach = M;
        const Resonance r = acoustic_resonance(c);
        const double sx = std::sin(c.stagger_xi), cx = std::cos(c.stagger_xi);
        const double a2 = 1.0 - M * M * cx * cx, lam = c.reduced_frequency;
        for (double b : {r.beta_plus, r.beta_minus}) {
            EXPECT_GE(b, 0.0);
            EXPECT_LT(b, 2.0 * kPi);
            double best = 1e300;
            for (int m = -20; m <= 20; ++m) {
                const double kap = (b + 2.0 * kPi * m) / c.gap_chord;
                const double disc = M * M * (lam + kap * sx) * (lam + kap * sx) - a2 * kap * kap;
                best = std::min(best, std::abs(disc) / (1.0 + kap * kap));
            }
            EXPECT_LT(best, 1e-9) << "M=" << M;
        }
    }
    // TP125 values: beta+ = 290.01 deg, beta- = 318.78 deg (Eq. 4 evaluated by hand:
    // (s/c) lam M/(1-M^2) = 3.0672, M sin xi = 0.6902, sqrt(1 - M^2 cos^2 xi) = 0.9187).
    const Resonance r = acoustic_resonance(tp125());
    EXPECT_NEAR(r.beta_plus * 180.0 / kPi, 290.01, 0.01);
    EXPECT_NEAR(r.beta_minus * 180.0 / kPi, 318.78, 0.01);
}

// Expected: between the two Eq. (4) phases (the short arc 290-319 deg at TP125) no acoustic
// mode propagates (subresonant); outside it one does. Checked at the arc's ends +-1e-6.
TEST(SmithResonance, SubresonantArcIsBoundedByEq4)
{
    const Cascade c = tp125();
    const Resonance r = acoustic_resonance(c);
    EXPECT_TRUE(subresonant(c, r.beta_plus + 1e-6));
    EXPECT_FALSE(subresonant(c, r.beta_plus - 1e-6));
    EXPECT_TRUE(subresonant(c, r.beta_minus - 1e-6));
    EXPECT_FALSE(subresonant(c, r.beta_minus + 1e-6));
    EXPECT_TRUE(subresonant(c, 0.5 * (r.beta_plus + r.beta_minus)));
    EXPECT_FALSE(subresonant(c, 1.0));
}

// Expected: at Eq. (4) the coefficient is finite and flagged near_resonance (the limit,
// kLimitBeta = 1e-15 rad: about an ulp of 2 pi); off it the value follows the square-root
// approach C(b0 + d) = C0 + a sqrt|d| + b |d| + ... all the way in, so |C - C0| / sqrt|d| at
// d = 1e-8, 1e-10 and 1e-12 rad is the same as at 1e-6 to 2 % (the next term changes the
// ratio by (b/a) sqrt|d|, measured at most 0.8 % at 1e-6 on five cascades; rounding, eps/|gam|
// of a coefficient, is 1e-10 of it at 1e-12). A window returning the limit wider than the
// nearest d (the former 1e-6 rad) makes that ratio about 0 there: the value off by a sqrt|d|,
// 2e-3 at 1e-7 rad here. Just outside 1e-6 rad the value is continuous with the limit (1e-5
// rad moves it by ~1e-2; the bound 0.05 is that times 5), and the change is sharp exactly
// there: the secant slope over 2e-6 rad exceeds that over 2e-4 rad by about sqrt(100) = 10
// (checked > 5), whereas at an ordinary phase (1 rad) the two slopes agree within 20%.
TEST(SmithResonance, FiniteAndSharpExactlyAtEq4)
{
    const Cascade c = tp125();
    const Resonance r = acoustic_resonance(c);
    for (double b0 : {r.beta_plus, r.beta_minus}) {
        const SmithResult at = smith_coefficients(c, b0, legacy(5));
        EXPECT_TRUE(at.near_resonance);
        for (cplx z : {at.c.cfa, at.c.cma, at.c.cfq, at.c.cmq})
            EXPECT_TRUE(std::isfinite(z.real()) && std::isfinite(z.imag()));
        for (double sgn : {-1.0, 1.0}) {
            auto root_slope = [&](double d) {
                const SmithResult v = smith_coefficients(c, b0 + sgn * d, legacy(5));
                EXPECT_FALSE(v.near_resonance) << "d = " << d;
                return maxdiff(v.c, at.c) / std::sqrt(d);
            };
            const double a = root_slope(1e-6);
            for (double d : {1e-8, 1e-10, 1e-12})
                EXPECT_NEAR(root_slope(d) / a, 1.0, 0.02) << "b0=" << b0 << " side " << sgn;
            const SmithResult n1 = smith_coefficients(c, b0 + sgn * 2e-6, legacy(5));
            const SmithResult n2 = smith_coefficients(c, b0 + sgn * 2e-4, legacy(5));
            EXPECT_LT(maxdiff(n1.c, at.c), 0.05);
            const double slope1 = maxdiff(n1.c, at.c) / 2e-6;
            const double slope2 = maxdiff(n2.c, at.c) / 2e-4;
            EXPECT_GT(slope1, 5.0 * slope2) << "b0=" << b0 << " side " << sgn;
        }
        const SmithResult cv = smith_coefficients(c, b0, converged(1e-8));
        EXPECT_TRUE(cv.near_resonance);
        EXPECT_LT(maxabs(cv.error), 1e-8);
    }
    const SmithResult o0 = smith_coefficients(c, 1.0, legacy(5));
    const SmithResult o1 = smith_coefficients(c, 1.0 + 2e-6, legacy(5));
    const SmithResult o2 = smith_coefficients(c, 1.0 + 2e-4, legacy(5));
    const double s1 = maxdiff(o1.c, o0.c) / 2e-6, s2 = maxdiff(o2.c, o0.c) / 2e-4;
    EXPECT_NEAR(s1 / s2, 1.0, 0.2);
}

// Expected: Eq. (3) roots are the axes where Im C_M(eta) (Eq. 13) vanishes; |Im C_M| at a
// root is rounding of an O(1) quadratic, so 1e-12. Every TP125 phase is tried; phases with
// roots in [0, 1] must exist (the report's Fig. 11 flutter regions have boundaries).
TEST(SmithFlutter, IncipientAxesZeroImaginaryMoment)
{
    const Cascade c = tp125();
    int with_roots = 0;
    for (int r = 0; r < 38; ++r) {
        const SmithResult s = smith_coefficients(c, 2.0 * kPi * r / 38.0, legacy(5));
        const std::vector<double> eta = incipient_flutter_axes(s.c, c.reduced_frequency);
        if (!eta.empty()) ++with_roots;
        for (size_t i = 0; i < eta.size(); ++i) {
            EXPECT_GE(eta[i], 0.0);
            EXPECT_LE(eta[i], 1.0);
            if (i > 0) {
                EXPECT_LE(eta[i - 1], eta[i]);
            }
            EXPECT_LT(std::abs(moment_about_axis(s.c, eta[i], c.reduced_frequency).imag()), 1e-12)
                << "r=" << r << " eta=" << eta[i];
        }
    }
    EXPECT_GT(with_roots, 0);
}

// Expected (report, "Results": TP125 coefficients form a nearly continuous curve except for
// "three" separate ones near acoustic resonance, and tuned flutter occurs only at a limited
// number of phases close to resonance). What this solver finds at TP125, N = 38:
//  * r = 31, 32, 33 (293.7, 303.2, 312.6 deg) are exactly the phases on the subresonant arc
//    between beta+ = 290.0 and beta- = 318.8 deg: the report's three separate points;
//  * their C_M(0.44) departs from the smooth curve: the second difference over r is > 0.1
//    there and below 0.02 at every phase away from the arc (measured 0.2-0.4 vs <= 0.006);
//  * Im C_M(0.44) > 0 (tuned flutter) only at r = 31, the phase just inside beta+ (legacy
//    NCOLL = 5: +0.0163; converged: +0.0108); every other r has Im C_M < -0.014 for NCOLL = 5
//    and converged, and < -0.008 for NCOLL = 4 (r = 32); the margin checked is -0.005.
// The same set for NCOLL = 4, 5 and the converged solution shows this is not an artefact of
// the collocation count (the report's Fig. 10 check).
TEST(SmithTp125, ResonancePhasesStandApartAndOnlyOneFlutters)
{
    const Cascade c = tp125();
    const int N = 38;
    const double eta = 0.44;
    std::vector<SmithOptions> opts = {legacy(4), legacy(5), converged(1e-8)};
    for (const SmithOptions& o : opts) {
        std::vector<cplx> cm(N);
        std::set<int> flutter, sub;
        for (int r = 0; r < N; ++r) {
            const double beta = 2.0 * kPi * r / N;
            const SmithResult s = smith_coefficients(c, beta, o);
            cm[r] = moment_about_axis(s.c, eta, c.reduced_frequency);
            if (cm[r].imag() > 0.0) flutter.insert(r);
            if (subresonant(c, beta)) sub.insert(r);
        }
        EXPECT_EQ(sub, (std::set<int>{31, 32, 33}));
        EXPECT_EQ(flutter, (std::set<int>{31}))
            << "ncoll=" << o.ncoll << " converged=" << o.converged;
        for (int r = 0; r < N; ++r) {
            const cplx d2 = cm[(r + 1) % N] - 2.0 * cm[r] + cm[(r + N - 1) % N];
            if (r >= 31 && r <= 33) {
                EXPECT_GT(std::abs(d2), 0.1) << "r=" << r;
            }
            if (r < 29 || r > 35) {
                EXPECT_LT(std::abs(d2), 0.02) << "r=" << r;
            }
            if (r != 31) {
                EXPECT_LT(cm[r].imag(), -0.005) << "r=" << r;
            }
        }
    }
}

// Expected: the closed-form log integral the matrix assembly uses (src/smith.cpp header,
// "P log|x|: exact"), Lam_m = int_0^pi log|X - X0| cos(m th) dth with X - X0 =
// (cos th - cos th_i)/2, i.e. int_0^pi log|cos th - cos th_i| cos(m th) dth = -pi cos(m th_i)/m
// (m >= 1) and -pi log 2 (m = 0), minus pi log 2 at m = 0 for the 1/2. Source of the closed form:
// the Chebyshev expansion log|cos th - cos th_i| = -log 2 - 2 sum_n cos(n th) cos(n th_i)/n and
// orthogonality; checked here against tanh-sinh quadrature written below, on [0, th_i] and
// [th_i, pi] so the log singularity sits at an end, the integrand written through
// cos th - cos th_i = -2 sin((th + th_i)/2) sin((th - th_i)/2) to keep its digits there.
// Tanh-sinh with step 1/64 reaches rounding: measured max deviation 1.1e-14 over these N, i, m;
// 1e-13 allows the cancellation of an integrand of size ~40 (the log next to th_i) to an O(1/m)
// result, and still fails a closed form off by 0.1% (deviation >= 2e-3 then).
TEST(SmithKernel, LogMomentsMatchQuadrature)
{
    // int_0^len g(u) du, u the distance from the singular end, by tanh-sinh.
    auto tanh_sinh = [](auto g, double len) {
        const double h = 1.0 / 64.0;
        double sum = 0.0;
        for (int k = -6 * 64; k <= 6 * 64; ++k) {
            const double t = k * h, e = std::exp(-kPi * std::sinh(t));
            if (!std::isfinite(e)) continue;
            const double u = len / (1.0 + e);  // accurate near u = 0 (t -> -inf)
            const double w = len * kPi * std::cosh(t) * e / ((1.0 + e) * (1.0 + e));
            if (!(u > 0.0 && u < len) || w < 1e-300) continue;
            sum += w * g(u);
        }
        return h * sum;
    };
    for (int N : {5, 20, 96}) {
        for (int i : {1, N / 2 + 1, N}) {
            const double thi = 2.0 * kPi * i / (2.0 * N + 1.0);
            const int count = 70;
            const std::vector<double> lam = smith_detail::log_moments(N, i, count);
            ASSERT_EQ(int(lam.size()), count);
            for (int m = 0; m < count; ++m) {
                // log|X - X0| = log|sin((th + th_i)/2)| + log|sin((th - th_i)/2)|, th = th_i -+ u
                auto below = [&](double u) {
                    const double th = thi - u;
                    return (std::log(std::abs(std::sin(0.5 * (th + thi)))) +
                            std::log(std::sin(0.5 * u))) *
                        std::cos(m * th);
                };
                auto above = [&](double u) {
                    const double th = thi + u;
                    return (std::log(std::abs(std::sin(0.5 * (th + thi)))) +
                            std::log(std::sin(0.5 * u))) *
                        std::cos(m * th);
                };
                const double quad = tanh_sinh(below, thi) + tanh_sinh(above, kPi - thi);
                EXPECT_NEAR(lam[m], quad, 1e-13) << "N=" << N << " i=" << i << " m=" << m;
            }
        }
    }
    EXPECT_NEAR(smith_detail::log_moments(5, 1, 1)[0], -2.0 * kPi * std::log(2.0), 1e-15);
    EXPECT_THROW(smith_detail::log_moments(5, 6, 3), std::invalid_argument);
}

// Expected: inputs outside the theory are refused with std::invalid_argument.
TEST(SmithInputs, OutsideTheoryRejected)
{
    const SmithOptions o = legacy(5);
    Cascade c = tp125();
    c.mach = 1.0;
    EXPECT_THROW(smith_coefficients(c, 1.0, o), std::invalid_argument);
    c.mach = -0.1;
    EXPECT_THROW(smith_coefficients(c, 1.0, o), std::invalid_argument);
    c = tp125();
    c.reduced_frequency = 0.0;
    EXPECT_THROW(smith_coefficients(c, 1.0, o), std::invalid_argument);
    c = tp125();
    c.gap_chord = 0.0;
    EXPECT_THROW(smith_coefficients(c, 1.0, o), std::invalid_argument);
    c = tp125();
    c.stagger_xi = 0.5 * kPi;
    EXPECT_THROW(smith_coefficients(c, 1.0, o), std::invalid_argument);
    c.stagger_xi = -0.5 * kPi;
    EXPECT_THROW(acoustic_resonance(c), std::invalid_argument);
    EXPECT_THROW(smith_coefficients(tp125(), std::nan(""), o), std::invalid_argument);
}

namespace {

// The LE coefficients of the N-term series on the routine's own fitted kernel (internals:
// src/smith_collocation.hpp), for the twice-the-terms check.
LeCoefficients coefficients_with_terms(const Cascade& c, double beta, int N)
{
    using namespace smith_detail;
    const Flow f = make_flow(c, beta);
    const KernelFit kf = fit_kernel(f);
    const LogTransform lt = log_transform(kf);
    const cplx v0[2] = {1.0, 1.0}, v1[2] = {cplx(0.0, c.reduced_frequency), 0.0};
    const std::vector<cplx> a = solve_fitted(f, kf, lt, N, v0, v1, 2);
    auto force = [&](const cplx* q) { return 0.5 * q[0] + 0.25 * q[1]; };
    auto moment = [&](const cplx* q) { return 0.125 * (q[0] + q[1]) - 0.0625 * q[2]; };
    return {force(&a[0]), moment(&a[0]), force(&a[N]), moment(&a[N])};
}

}  // namespace

// Expected: the converged solution (ICONV = 1) converges to atol = 1e-8 over the subsonic
// domain the deck accepts: Mach 0 to 0.95, s/c 0.2 to 2, stagger 10 to 70 deg, lam 0.1 to 20,
// including the corners where a fixed 96-term cap failed (tight staggered cascades, many
// acoustic wavelengths per chord); a sample of that grid, two phases each (the full grid is
// bench_smith's BM_DomainGrid). Its error estimate (the last level difference) must bound the
// difference to the solution with twice the terms on the same kernel: the ratio
// |C(N) - C(2N)| / (estimate + atol) stays below 1. (atol: beyond the series' truncation, the
// kernel fit's rounding noise -- up to ~1e-9 at M = 0.95 where hundreds of explicit modes are
// summed -- moves the 2N solution by up to ~1e-9, which the level difference does not see.)
TEST(SmithDomain, ConvergesWithHonestEstimate)
{
    struct Point {
        double mach, gap, staggr, lam;
    };
    const Point grid[] = {{0.0, 0.2, 10.0, 1.0},  {0.0, 2.0, 60.0, 20.0}, {0.5, 0.2, 30.0, 20.0},
                          {0.5, 0.3, 70.0, 4.0},  {0.8, 0.3, 70.0, 4.0},  {0.9, 0.2, 60.0, 4.0},
                          {0.9, 1.2, 50.0, 4.0},  {0.95, 2.0, 10.0, 4.0}, {0.95, 0.5, 40.0, 0.1},
                          {0.95, 2.0, 40.0, 2.0}, {0.95, 1.0, 40.0, 1.5}, {0.3, 1.0, 45.0, 0.1},
                          {0.8, 1.0, 40.0, 20.0}, {0.9, 1.0, 40.0, 20.0}};
    const double atol = 1e-8;
    for (const Point& p : grid) {
        Cascade c;
        c.gap_chord = p.gap;
        c.stagger_xi = (90.0 - p.staggr) * kPi / 180.0;
        c.mach = p.mach;
        c.reduced_frequency = p.lam;
        for (double beta : {0.835, 3.19}) {
            SmithResult s;
            try {
                s = smith_coefficients(c, beta, converged(atol));
            } catch (const std::exception& e) {
                ADD_FAILURE() << "M=" << p.mach << " s/c=" << p.gap << " STAGGR=" << p.staggr
                              << " lam=" << p.lam << " beta=" << beta << ": " << e.what();
                continue;
            }
            EXPECT_LT(maxabs(s.error), atol);
            const LeCoefficients twice = coefficients_with_terms(c, beta, 2 * s.terms);
            const double ratio = maxdiff(s.c, twice) / (maxabs(s.error) + atol);
            EXPECT_LT(ratio, 1.0) << "M=" << p.mach << " s/c=" << p.gap << " STAGGR=" << p.staggr
                                  << " lam=" << p.lam << " beta=" << beta << " N=" << s.terms;
        }
    }
}

// Expected: the legacy solution reports its own accuracy. With legacy_error the difference to
// the converged solution is reported for every phase and equals the one computed here from
// two separate calls (to rounding: 1e-12); without it, the cheap indicator (NCOLL against
// NCOLL + 2) must trigger the converged solution wherever the legacy coefficients are more
// than kLegacyWarn = 1e-2 off, so a warning appears there, and the reported difference
// exceeds 1e-2 nowhere else (it is the same number). The points: TP125's 38 phases (NCOLL = 5:
// 7e-4 at most phases, 0.1 next to resonance) and the tight cascade s/c 0.3, STAGGR 10, M 0,
// lam 1.5 (legacy 10-20 % off against the doublet lattice), NCOLL 4 and 5.
TEST(SmithLegacy, WarnsWhereAndOnlyWhereOff)
{
    Cascade tight;
    tight.gap_chord = 0.3;
    tight.stagger_xi = 80.0 * kPi / 180.0;
    tight.mach = 0.0;
    tight.reduced_frequency = 1.5;
    int warned = 0, quiet = 0;
    for (const Cascade& c : {tp125(), tight})
        for (int ncoll : {4, 5})
            for (int r = 0; r < 38; r += (c.gap_chord == 0.3 ? 9 : 2)) {
                const double beta = 2.0 * kPi * r / 38.0;
                SmithOptions o = legacy(ncoll);
                const SmithResult plain = smith_coefficients(c, beta, o);
                o.legacy_error = true;
                const SmithResult asked = smith_coefficients(c, beta, o);
                const SmithResult conv = smith_coefficients(c, beta, converged(1e-8));
                const double truth = maxdiff(plain.c, conv.c);
                ASSERT_GE(asked.legacy_difference, 0.0);
                EXPECT_NEAR(asked.legacy_difference, truth, 1e-12);
                if (truth > kLegacyWarn) {
                    ++warned;
                    EXPECT_NEAR(plain.legacy_difference, truth, 1e-12)
                        << "r=" << r << " ncoll=" << ncoll;
                } else {
                    ++quiet;
                    EXPECT_LE(plain.legacy_difference, kLegacyWarn)
                        << "r=" << r << " ncoll=" << ncoll;
                }
            }
    EXPECT_GT(warned, 0);
    EXPECT_GT(quiet, 0);
}
