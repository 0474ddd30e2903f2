// Independent checks of Smith's cascade routine (src/smith.hpp, docs/theory.md).
//
// Nothing here reuses the routine's method. The references live in tests/reference/ (each
// checked there against the others and published numbers, tests named Reference*):
//   * Theodorsen's isolated-aerofoil theory (closed form, M = 0), theodorsen.hpp;
//   * a frequency-domain vortex lattice at M = 0 for the staggered cascade, Richardson-
//     extrapolated in the panel count, vortex_lattice.hpp;
//   * docs/theory.md's modal kernel in a doublet lattice for compressible cascades,
//     Richardson-extrapolated, doublet_lattice.hpp.
// Here also: Prandtl-Glauert (steady, compressible), mirror symmetry, Eq. (13) against a direct
// solve, the work per cycle from the pressure distribution, and Eq. (4) against the modes of D(k).
//
// Conventions (docs/theory.md): c = U = rho = 1, time factor exp(+i lam t), X from the LE along
// the chord, Y normal; alpha nose-down (TE towards +Y), q towards +Y, F towards +Y, moment
// nose-down, about the LE; coefficients per pi rho U^2 c (alpha or qdot/U), c^2 for moments.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "smith_checks_util.hpp"

#include "checks.hpp"
#include "doublet_lattice.hpp"
#include "smith.hpp"
#include "theodorsen.hpp"
#include "vortex_lattice.hpp"

using namespace reference;

using namespace smith_checks;

namespace {

// =============================================================================================
// The routine against the references.
// =============================================================================================

TEST(SmithVsTheodorsen, LargeGap)
{
    // At s/c = 100 and lam >= 1 the routine sums ~800-1650 explicit modes (0.25-0.6 s a call),
    // so the set there is kept small; lam = 0.2 is cheap and fully covered.
    struct Case {
        double lam, xi, beta;
    };
    std::vector<Case> cases;
    for (double xi : {0.0, kXi30})
        for (double beta : {kPi / 2.0, kPi, 1.5 * kPi}) cases.push_back({0.2, xi, beta});
    cases.insert(cases.end(),
                 {{1.0, 0.0, kPi / 2.0},
                  {1.0, 0.0, kPi},
                  {1.0, 0.0, 1.5 * kPi},
                  {1.0, kXi30, kPi / 2.0},
                  {2.0, 0.0, kPi},
                  {2.0, kXi30, 1.5 * kPi}});
    for (const Case& k : cases) {
        const double lam = k.lam, xi = k.xi, beta = k.beta;
        {
            {
                const Cascade c = make_cascade(100.0, xi, 0.0, lam);
                mistflut::SmithResult res;
                if (!run_smith(c, beta, converged_options(), &res)) continue;
                const LeCoefficients got = res.c;
                char what[160];
                std::snprintf(what, sizeof what,
                              "s/c=100 M=0 lam=%.1f xi=%.3f beta=%.3f vs Theodorsen", lam, xi,
                              beta);
                print_rel(got, theodorsen_le(lam), what);
                expect_close(got, theodorsen_le(lam), lam < 0.5 ? 1e-3 : 1e-4, what);
            }
        }
    }
}

// Expected: the M = 0 vortex lattice of this file, Richardson-extrapolated (error estimate
// < 1e-7, checked here, 1% of the tolerance; ReferenceLattice.CascadeMirrorAndConvergence), for the staggered cascade s/c = 1,
// xi = 45 deg, several phases (not beta = 0, where the closed-form image sum does not apply),
// against the routine's converged solution. Tolerance 1e-5 relative per coefficient: docs/theory.md
// §2's figure for lattice-vs-exact after Richardson; the lattice is in fact ~1e-8, so any
// difference above 1e-5 is the routine's.
TEST(SmithVsLattice, StaggeredCascade)
{
    struct Case {
        double lam, beta;
    };
    const Case cases[] = {{1.0, kPi / 4.0}, {1.0, kPi / 2.0}, {1.0, kPi}, {1.0, 4.5}, {1.0, 5.5},
                          {0.5, 1.0},       {0.5, 3.5},       {2.0, 2.0}, {2.0, 5.0}};
    for (const Case& k : cases) {
        const LatticeResult ref =
            lattice_richardson(cascade_geometry(1.0, kXi45, k.beta, k.lam), 50);
        EXPECT_LT(ref.error, 1e-7);
        const Cascade c = make_cascade(1.0, kXi45, 0.0, k.lam);
        mistflut::SmithResult res;
        if (!run_smith(c, k.beta, converged_options(), &res)) continue;
        const LeCoefficients got = res.c;
        char what[160];
        std::snprintf(what, sizeof what, "s/c=1 xi=45 M=0 lam=%.1f beta=%.3f vs lattice", k.lam,
                      k.beta);
        print_rel(got, ref.c, what);
        expect_close(got, ref.c, 1e-5, what);
    }
}

// Expected: the vortex lattice for the tuned (in-phase, beta = 0) cascade, the r = 0 phase that
// every eigenproblem contains; the image sum is then the symmetric cot form and the wake's
// non-decaying downstream part is integrated exactly (WakeImages). The routine must take the
// k = 0 double-root limit there (docs/theory.md). s/c = 1 and 0.8, xi = 45 deg and TP125-like,
// lam = 0.5, 1, 2. Tolerance 1e-5 relative, as for the other phases; lattice estimate < 1e-7.
TEST(SmithVsLattice, InPhaseCascade)
{
    struct Case {
        double gap, xi, lam;
    };
    const Case cases[] = {{1.0, kXi45, 0.5},
                          {1.0, kXi45, 1.0},
                          {1.0, kXi45, 2.0},
                          {0.8, kXi45, 1.0},
                          {0.8, kXiTP125, 1.79}};
    for (const Case& k : cases) {
        const LatticeResult ref = lattice_richardson(cascade_geometry(k.gap, k.xi, 0.0, k.lam), 50);
        EXPECT_LT(ref.error, 1e-7);
        mistflut::SmithResult res;
        if (!run_smith(make_cascade(k.gap, k.xi, 0.0, k.lam), 0.0, converged_options(), &res))
            continue;
        char what[128];
        std::snprintf(what, sizeof what, "beta=0 s/c=%.1f xi=%.3f lam=%.2f vs lattice", k.gap, k.xi,
                      k.lam);
        print_rel(res.c, ref.c, what);
        expect_close(res.c, ref.c, 1e-5, what);
    }
}

// Expected: the same lattice; checks that the routine's own error estimate (SmithResult.error,
// converged solution, atol 1e-8) is honest: |routine - lattice| <= 2 (routine error estimate +
// lattice error estimate) + 1e-9 (1e-9: rounding of two ~1e-1 solutions and the lattice's LU).
// Cases: the staggered cascade above and the large gap.
TEST(SmithVsLattice, ErrorEstimateIsHonest)
{
    struct Case {
        double gap, xi, lam, beta;
    };
    const Case cases[] = {{1.0, kXi45, 1.0, kPi / 2.0},
                          {1.0, kXi45, 1.0, 5.5},
                          {1.0, kXi45, 2.0, 2.0},
                          {100.0, kXi30, 1.0, kPi / 2.0}};
    for (const Case& k : cases) {
        const LatticeResult ref =
            lattice_richardson(cascade_geometry(k.gap, k.xi, k.beta, k.lam), 50);
        mistflut::SmithResult res;
        if (!run_smith(make_cascade(k.gap, k.xi, 0.0, k.lam), k.beta, converged_options(), &res))
            continue;
        const cplx g[4] = {res.c.cfa, res.c.cma, res.c.cfq, res.c.cmq};
        const cplx e[4] = {res.error.cfa, res.error.cma, res.error.cfq, res.error.cmq};
        const cplx w[4] = {ref.c.cfa, ref.c.cma, ref.c.cfq, ref.c.cmq};
        for (int i = 0; i < 4; ++i) {
            const double diff = std::abs(g[i] - w[i]);
            // cppcheck 2.10 takes std::abs(cplx) for the int overload: a false positive.
            // cppcheck-suppress invalidPrintfArgType_float
            std::printf(
                "s/c=%g lam=%g beta=%.3f coef %d: |routine - lattice| %.2e, routine est %.2e, "
                "lattice est %.2e\n",
                k.gap, k.lam, k.beta, i, diff, std::abs(e[i]), ref.error);
            EXPECT_LE(diff, 2.0 * (std::abs(e[i]) + ref.error) + 1e-9)
                << "s/c=" << k.gap << " lam=" << k.lam << " beta=" << k.beta << " coefficient " << i
                << ": routine " << g[i] << " lattice " << w[i] << " routine error estimate "
                << e[i];
        }
    }
}

// Expected: Prandtl-Glauert (docs/theory.md): as lam -> 0 both forces tend to -1/sqrt(1 - M^2)
// and both moments to -1/(4 sqrt(1 - M^2)) (loading shape unchanged). s/c = 100, xi = 0,
// beta = pi: there the O(c/s) interference (a uniform upwash ~ sin xi (pi - beta)) vanishes and
// the O((c/s)^2) one remains. By the similarity of the next test it is the M = 0 interference at
// the gap s sqrt(1 - M^2); measured with the lattice (M = 0, lam = 1e-6, beta = pi): forces
// +4.1e-5 relative at s/c = 100 and 1.14e-4 at 60 (M = 0.8), moments 6.2e-5 and 1.7e-4. lam = 1e-6
// leaves an unsteady part ~ 2e-6 (lattice: lam = 1e-6 vs 2e-6 moves the coefficients 7e-7).
// Tolerance 3e-4 relative. (Eq. (4): the resonances sit at beta ~ s lam M/(1 - M^2) ~ 1e-4 rad.)
TEST(SmithCompressibleSteady, PrandtlGlauertLargeGap)
{
    for (double m : {0.3, 0.6, 0.8}) {
        const Cascade c = make_cascade(100.0, 0.0, m, 1e-6);
        ASSERT_GT(resonance_distance(c, kPi), 1.0);
        mistflut::SmithResult res;
        if (!run_smith(c, kPi, converged_options(), &res)) continue;
        const LeCoefficients got = res.c;
        const double pg = 1.0 / std::sqrt(1.0 - m * m);
        LeCoefficients want;
        want.cfa = want.cfq = -pg;
        want.cma = want.cmq = -0.25 * pg;
        char what[64];
        std::snprintf(what, sizeof what, "steady PG M=%.1f", m);
        print_rel(got, want, what);
        expect_close(got, want, 3e-4, what);
    }
}

// Expected: steady Prandtl-Glauert similarity for the whole cascade, from the M = 0 lattice.
// Steady linearised flow obeys (1 - M^2) phi_XX + phi_YY = 0; with Y' = sqrt(1 - M^2) Y it is
// Laplace's equation, the chords stay on Y' = 0 and the blade-n offset n s (sin xi, cos xi)
// becomes n s (sin xi, b cos xi), b = sqrt(1 - M^2): an incompressible cascade with
// s' = s sqrt(sin^2 xi + b^2 cos^2 xi), tan xi' = tan xi / b, and the upwash condition
// phi_Y = v becomes phi_Y' = v/b, so every coefficient is C(M; s, xi) = C_inc(s', xi')/b (the
// phase beta is untouched). Cases s/c = 1, xi = 45 deg, beta = pi/2 and pi, and the large gap
// of the previous test (its interference included exactly here), M = 0.3, 0.6, 0.8. lam = 1e-7 in
// both: the similarity holds for steady flow only, and the O(lam) parts differ (measured: the
// difference is 4.9 lam relative at s/c = 100, M = 0.8, proportional to lam from 1e-5 to 1e-7,
// i.e. 5e-7 here; resonances ~ 1e-5 rad away from 0). Tolerance 1e-5 relative, as for the
// lattice at lam > 0.
TEST(SmithCompressibleSteady, PrandtlGlauertCascadeSimilarity)
{
    const double lam = 1e-7;
    struct Case {
        double gap, xi, beta;
    };
    const Case cases[] = {{1.0, kXi45, kPi / 2.0}, {1.0, kXi45, kPi}, {100.0, 0.0, kPi}};
    for (double m : {0.3, 0.6, 0.8}) {
        const double b = std::sqrt(1.0 - m * m);
        for (const Case& k : cases) {
            const double sx = std::sin(k.xi), cx = std::cos(k.xi);
            const double gap2 = k.gap * std::sqrt(sx * sx + b * b * cx * cx);
            const double xi2 = std::atan2(sx, b * cx);
            const Cascade c = make_cascade(k.gap, k.xi, m, lam);
            ASSERT_GT(resonance_distance(c, k.beta), 1.0);
            const LatticeResult ref =
                lattice_richardson(cascade_geometry(gap2, xi2, k.beta, lam), 50);
            const LeCoefficients want = combine(ref.c, ref.c, 1.0 / b, 0.0);
            mistflut::SmithResult res;
            if (!run_smith(c, k.beta, converged_options(), &res)) continue;
            const LeCoefficients got = res.c;
            char what[128];
            std::snprintf(what, sizeof what,
                          "steady PG cascade M=%.1f s/c=%g xi=%.3f beta=%.3f vs lattice", m, k.gap,
                          k.xi, k.beta);
            print_rel(got, want, what);
            expect_close(got, want, 1e-5, what);
        }
    }
}

// Expected: mirror symmetry (docs/theory.md). Reflecting the plane in the chord line Y -> -Y maps
// the cascade with stagger xi and phase beta onto the one with -xi, -beta (blade n goes to
// n s (sin xi, -cos xi) = (-n) s (sin(-xi), cos(-xi)) and carries e^{i n beta} = e^{i (-n)(-beta)}),
// while alpha, q, F and the moment each change sign, so all four coefficients are unchanged.
// An identity of the equations: to rounding, 1e-10 absolute (coefficients are O(1)), for the
// legacy and the converged solution, several M and lam, TP125-like stagger and gap. beta is
// passed negative for the mirror, so the routine's reduction mod 2 pi is exercised too.
TEST(SmithSymmetry, MirrorStaggerAndPhase)
{
    for (bool converged : {false, true}) {
        const SmithOptions opt = converged ? converged_options() : legacy_options();
        for (double m : {0.0, 0.5, 0.8}) {
            for (double lam : {0.5, 1.79}) {
                for (double beta : {0.7, 2.5, 4.0}) {
                    const Cascade a = make_cascade(0.8, kXiTP125, m, lam);
                    const Cascade b = make_cascade(0.8, -kXiTP125, m, lam);
                    if (resonance_distance(a, beta) < 0.05) continue;
                    mistflut::SmithResult ra, rb;
                    if (!run_smith(a, beta, opt, &ra) || !run_smith(b, -beta, opt, &rb)) continue;
                    const LeCoefficients ca = ra.c, cb = rb.c;
                    EXPECT_LT(max_abs_diff(ca, cb), 1e-10)
                        << (converged ? "converged" : "legacy") << " M=" << m << " lam=" << lam
                        << " beta=" << beta << ": C_Ma " << ca.cma << " vs " << cb.cma << ", C_Fa "
                        << ca.cfa << " vs " << cb.cfa << ", C_Fq " << ca.cfq << " vs " << cb.cfq
                        << ", C_Mq " << ca.cmq << " vs " << cb.cmq;
                }
            }
        }
    }
}

// Expected: Eq. (13) (docs/theory.md). Pitch about eta c is pitch about the LE minus a translation
// of displacement eta (h = X - eta, v = 1 - i lam eta + i lam X), and the moment about eta is
// M_LE - eta F; the flow is linear in v, so moment_about_axis() on the LE coefficients must equal
// the direct solve with smith_pressure_jump(v0 = 1 - i lam eta, v1 = i lam) to rounding: 1e-10
// absolute. Legacy and converged, several eta, M, lam. Likewise the translation solve against
// C_Fq, C_Mq.
TEST(SmithTransfer, Eq13EqualsDirectSolveAboutAxis)
{
    for (bool converged : {false, true}) {
        const SmithOptions opt = converged ? converged_options() : legacy_options();
        for (double m : {0.0, 0.5, 0.8}) {
            for (double lam : {0.3, 1.79}) {
                const Cascade c = make_cascade(0.8, kXiTP125, m, lam);
                const double beta = 2.0;
                if (resonance_distance(c, beta) < 0.05) continue;
                mistflut::SmithResult res;
                if (!run_smith(c, beta, opt, &res)) continue;
                const LeCoefficients le = res.c;
                for (double eta : {0.0, 0.25, 0.4, 0.6, 1.0}) {
                    cplx force, moment;
                    try {
                        mistflut::smith_pressure_jump(c, beta, opt, 1.0 - kI * lam * eta, kI * lam,
                                                      std::vector<double>{0.5}, &force, &moment);
                    } catch (const std::exception& e) {
                        ADD_FAILURE() << "smith_pressure_jump threw, M=" << m << " lam=" << lam
                                      << " eta=" << eta << ": " << e.what();
                        continue;
                    }
                    const cplx direct = moment - eta * force;
                    const cplx transfer = mistflut::moment_about_axis(le, eta, lam);
                    EXPECT_LT(std::abs(transfer - direct), 1e-10)
                        << (converged ? "converged" : "legacy") << " M=" << m << " lam=" << lam
                        << " eta=" << eta << ": Eq. 13 " << transfer << " direct " << direct;
                    // And the routine's Eq. (13) is the formula (written out above).
                    EXPECT_LT(std::abs(transfer - moment_about(le, eta, lam)), 1e-14);
                }
                // smith_pressure_jump is "the same solution" (smith.hpp): translation with
                // qdot/U = 1 (v0 = 1, v1 = 0) must give C_Fq, C_Mq of smith_coefficients.
                cplx force, moment;
                try {
                    mistflut::smith_pressure_jump(c, beta, opt, 1.0, 0.0, std::vector<double>{0.5},
                                                  &force, &moment);
                    EXPECT_LT(std::abs(force - le.cfq) + std::abs(moment - le.cmq), 1e-10)
                        << (converged ? "converged" : "legacy") << " M=" << m << " lam=" << lam
                        << ": translation F " << force << " vs C_Fq " << le.cfq << ", M_LE "
                        << moment << " vs C_Mq " << le.cmq;
                } catch (const std::exception& e) {
                    ADD_FAILURE() << "smith_pressure_jump threw, M=" << m << " lam=" << lam << ": "
                                  << e.what();
                }
            }
        }
    }
}

// Expected: docs/theory.md energy statement, from the pressure distribution. With exp(+i w t),
// twist alpha about eta c, h(X, t) = Re[alpha (X - eta) e^{i lam t}], load per unit chord
// J(X, t) = Re[J(X) e^{i lam t}] towards +Y (J for unit alpha, upwash v0 = 1 - i lam eta,
// v1 = i lam). The air does work at the rate int J(X,t) dh/dt dX, so per cycle (period 2 pi/lam,
// time average of Re[a e^{iwt}] Re[b e^{iwt}] = Re(a conj b)/2):
//   W = (pi/lam) Re int J conj(i lam alpha (X - eta)) dX = pi |alpha|^2 Im int J (X - eta) dX
// and int J (X - eta) dX = pi C_M(eta), so W/(pi rho U^2 c^2) = pi |alpha|^2 Im C_M(eta).
// Quadrature: J ~ X^(-1/2) at the LE and ~ (1 - X)^(1/2) at the TE; with X = (1 - cos th)/2,
// dX = sin th/2 dth, J sin th is smooth in th, so the midpoint rule in th (Gauss-Chebyshev) is
// spectrally accurate for a smooth loading; with N = 600 its error, estimated as the change from
// N = 200, must be < 1e-9 and the integral must equal pi C_M(eta) (from smith_coefficients and
// Eq. 13) to 1e-8 absolute. Besides, the sign of W must be that of Im C_M: the cases include
// both signs (checked, so the sign test is not vacuous).
TEST(SmithEnergy, WorkPerCycleFromPressure)
{
    // Midpoint nodes th = (k + 1/2) pi/N for N = 600; every third one (k = 3j + 1) is the
    // N = 200 rule, so one call gives both.
    const int n_fine = 600;
    std::vector<double> x(n_fine);
    for (int k = 0; k < n_fine; ++k) x[k] = 0.5 * (1.0 - std::cos(kPi * (k + 0.5) / n_fine));
    auto integral = [&](const std::vector<cplx>& j, int stride, int first, double eta) {
        const int n = n_fine / stride;
        cplx sum = 0.0;
        for (int k = first; k < n_fine; k += stride) {
            const double th = kPi * (k + 0.5) / n_fine;
            sum += kPi / n * 0.5 * std::sin(th) * j[k] * (x[k] - eta);
        }
        return sum;
    };
    int positive = 0, negative = 0;
    for (double m : {0.0, 0.5, 0.8}) {
        for (double lam : {0.3, 1.0}) {
            for (double beta : {0.5, 2.0, 4.5}) {
                const Cascade c = make_cascade(0.8, kXiTP125, m, lam);
                if (resonance_distance(c, beta) < 0.05) continue;
                const SmithOptions opt = converged_options();
                mistflut::SmithResult res;
                if (!run_smith(c, beta, opt, &res)) continue;
                for (double eta : {0.0, 0.5, 0.8}) {
                    const cplx v0 = 1.0 - kI * lam * eta, v1 = kI * lam;
                    std::vector<cplx> j;
                    try {
                        j = mistflut::smith_pressure_jump(c, beta, opt, v0, v1, x, nullptr,
                                                          nullptr);
                    } catch (const std::exception& e) {
                        ADD_FAILURE() << "smith_pressure_jump threw, M=" << m << " lam=" << lam
                                      << " beta=" << beta << " eta=" << eta << ": " << e.what();
                        continue;
                    }
                    ASSERT_EQ(j.size(), x.size());
                    const cplx q_fine = integral(j, 1, 0, eta), q_coarse = integral(j, 3, 1, eta);
                    const cplx cm = mistflut::moment_about_axis(res.c, eta, lam);
                    const double work = kPi * q_fine.imag();  // per pi rho U^2 c^2, |alpha| = 1
                    EXPECT_LT(std::abs(q_fine - q_coarse), 1e-9)
                        << "quadrature not converged: M=" << m << " lam=" << lam
                        << " beta=" << beta;
                    EXPECT_LT(std::abs(q_fine - kPi * cm), 1e-8)
                        << "M=" << m << " lam=" << lam << " beta=" << beta << " eta=" << eta
                        << ": int J (X - eta) dX = " << q_fine << ", pi C_M(eta) = " << kPi * cm;
                    EXPECT_EQ(work > 0.0, cm.imag() > 0.0)
                        << "M=" << m << " lam=" << lam << " beta=" << beta << " eta=" << eta;
                    (cm.imag() > 0.0 ? positive : negative)++;
                }
            }
        }
    }
    EXPECT_GT(positive, 0);
    EXPECT_GT(negative, 0);
}
}  // namespace
