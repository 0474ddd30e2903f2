// Independent checks of Smith's routine, continued from test_smith_checks.cpp
// (same conventions): compressible cascades against the doublet lattice on
// docs/theory.md's modal kernel (tests/reference/doublet_lattice.hpp), and
// Eq. (4) and the subresonant arc against the modes of D(k).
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

using namespace reference;
using namespace smith_checks;

namespace {

// True when some cascade mode propagates at this phase: D(k) = 0 has real roots for some m
// (docs/theory.md), i.e. the phase is superresonant. Written from D directly, not from Eq. (4).
bool propagating_mode_exists(const Cascade& c, double beta)
{
    const double m2 = c.mach * c.mach, cx = std::cos(c.stagger_xi), sx = std::sin(c.stagger_xi);
    const double a2 = 1.0 - m2 * cx * cx;
    for (int m = -50; m <= 50; ++m) {
        const double kap = (reduce_phase(beta) + 2.0 * kPi * m) / c.gap_chord;
        const double w = c.reduced_frequency + kap * sx;
        const double qb = -2.0 * m2 * cx * w, qc = kap * kap - m2 * w * w;
        if (qb * qb - 4.0 * a2 * qc > 0.0) return true;
    }
    return false;
}

// Expected: the doublet lattice on docs/theory.md's kernel (above), Richardson P = 50..400, for
// compressible cascades, against the routine's converged solution. Cases on both arcs of Eq. (4)
// (superresonant: a mode propagates, real k+- sorted by causality; subresonant: none), the
// TP125-like stagger with its narrow subresonant arc, and phases 0.017 and 0.033 rad either
// side of a resonance. Tolerance 1e-5 relative, as at M = 0; the lattice's error estimate must be
// below 5e-6 (measured 3e-9 to 2.7e-6; its actual agreement with the routine is 1e-9 to 4e-7).
TEST(SmithVsDoubletLattice, CompressibleCascade)
{
    struct Case {
        double mach, lam, beta, gap, xi;
    };
    const Case cases[] = {{0.5, 1.0, 2.0, 0.8, kXiTP125},  {0.5, 1.0, 4.5, 0.8, kXiTP125},
                          {0.8, 1.0, 0.5, 0.8, kXiTP125},  {0.8, 1.0, 2.0, 0.8, kXiTP125},
                          {0.8, 1.0, 2.85, 0.8, kXiTP125}, {0.8, 1.0, 2.9, 0.8, kXiTP125},
                          {0.8, 1.79, 4.5, 0.8, kXiTP125}, {0.8, 1.79, 5.35, 0.8, kXiTP125},
                          {0.7, 1.79, 3.0, 1.0, -0.5},     {0.3, 0.5, 1.0, 1.0, kXi45}};
    int super = 0, sub = 0;
    for (const Case& k : cases) {
        const Cascade c = make_cascade(k.gap, k.xi, k.mach, k.lam);
        const bool prop = propagating_mode_exists(c, k.beta);
        (prop ? super : sub)++;
        const LatticeResult ref = doublet_lattice_richardson(c, k.beta, 50);
        EXPECT_LT(ref.error, 5e-6);
        mistflut::SmithResult res;
        if (!run_smith(c, k.beta, converged_options(), &res)) continue;
        char what[192];
        std::snprintf(what, sizeof what,
                      "M=%.1f lam=%.2f beta=%.3f s/c=%.1f xi=%.3f (%s, %.3f rad from Eq. 4) vs "
                      "doublet lattice",
                      k.mach, k.lam, k.beta, k.gap, k.xi, prop ? "superresonant" : "subresonant",
                      resonance_distance(c, k.beta));
        print_rel(res.c, ref.c, what);
        expect_close(res.c, ref.c, 1e-5, what);
    }
    EXPECT_GE(super, 3);
    EXPECT_GE(sub, 3);
}

// Expected: Eq. (4) in xi (docs/theory.md; resonance_distance() above writes it out) for
// acoustic_resonance(), to rounding (1e-12 rad); and subresonant() must agree with the direct
// definition, no mode with real roots of D(k) (propagating_mode_exists()), at phases at least
// 1e-3 rad from a resonance. Also checks docs/theory.md's claim that Eq. (4) is where D has a double
// root: just inside and outside each resonance the count of propagating modes changes.
TEST(SmithResonance, Eq4AndSubresonantArc)
{
    for (double m : {0.3, 0.5, 0.8}) {
        for (double lam : {0.5, 1.79}) {
            for (double xi : {kXiTP125, -0.5, 0.0}) {
                const Cascade c = make_cascade(0.8, xi, m, lam);
                const mistflut::Resonance r = mistflut::acoustic_resonance(c);
                const double root = std::sqrt(1.0 - m * m * std::cos(xi) * std::cos(xi));
                const double bp =
                    reduce_phase(0.8 * lam * m / (1.0 - m * m) * (m * std::sin(xi) + root));
                const double bm =
                    reduce_phase(0.8 * lam * m / (1.0 - m * m) * (m * std::sin(xi) - root));
                EXPECT_NEAR(r.beta_plus, bp, 1e-12) << "M=" << m << " lam=" << lam << " xi=" << xi;
                EXPECT_NEAR(r.beta_minus, bm, 1e-12) << "M=" << m << " lam=" << lam << " xi=" << xi;
                EXPECT_NE(propagating_mode_exists(c, bp - 1e-6),
                          propagating_mode_exists(c, bp + 1e-6));
                EXPECT_NE(propagating_mode_exists(c, bm - 1e-6),
                          propagating_mode_exists(c, bm + 1e-6));
                for (int q = 0; q < 24; ++q) {
                    const double beta = 2.0 * kPi * (q + 0.5) / 24.0;
                    if (resonance_distance(c, beta) < 1e-3) continue;
                    EXPECT_EQ(mistflut::subresonant(c, beta), !propagating_mode_exists(c, beta))
                        << "M=" << m << " lam=" << lam << " xi=" << xi << " beta=" << beta;
                }
            }
        }
    }
}

// Expected: smith.hpp's claim that at Eq. (4) the value returned is the limit, from both sides.
// Near a resonance C(beta_AR + d) = C0 + a sqrt|d| + b |d| + c |d|^(3/2) + ... on each side (the
// cut-off mode's gamma ~ sqrt|d|), so Richardson in h = sqrt|d| with d = 4e-6, 1.6e-5, 6.4e-5
// (off the routine's 1e-15 rad limit window): R1 = 2 C(h) - C(2h), R2 = (4 R1(h) - R1(2h))/3
// approach C0 by a factor ~h |c/a| per step (measured 0.03 to 0.12 at these cases). Test: with
// C0 the routine's value at beta_AR, |R1 - C0| < 0.3 |C(h) - C0| and |R2 - C0| < 0.3 |R1 - C0|,
// each side, each coefficient; a C0 off by a few 1e-4 or more (the size of |R1 - R2| here)
// drives the last ratio towards 1.
// Also near_resonance must be set at beta_AR and clear 1e-4 rad away.
TEST(SmithResonance, ValueAtResonanceIsTheLimitFromBothSides)
{
    struct Case {
        double mach, lam;
        bool plus;
    };
    const Case cases[] = {{0.8, 1.0, true}, {0.8, 1.79, true}, {0.5, 1.79, false}};
    for (const Case& k : cases) {
        const Cascade c = make_cascade(0.8, kXiTP125, k.mach, k.lam);
        const mistflut::Resonance r = mistflut::acoustic_resonance(c);
        const double bar = k.plus ? r.beta_plus : r.beta_minus;
        mistflut::SmithResult at;
        if (!run_smith(c, bar, converged_options(), &at)) continue;
        EXPECT_TRUE(at.near_resonance) << "M=" << k.mach << " lam=" << k.lam << " beta=" << bar;
        for (double side : {-1.0, 1.0}) {
            mistflut::SmithResult v[3];
            bool ok = true;
            for (int q = 0; q < 3; ++q)
                ok = ok &&
                    run_smith(c, bar + side * 4e-6 * std::pow(4.0, q), converged_options(), &v[q]);
            if (!ok) continue;
            EXPECT_FALSE(v[2].near_resonance);
            const cplx c0[4] = {at.c.cfa, at.c.cma, at.c.cfq, at.c.cmq};
            for (int i = 0; i < 4; ++i) {
                auto get = [&](const mistflut::SmithResult& x) {
                    const cplx a[4] = {x.c.cfa, x.c.cma, x.c.cfq, x.c.cmq};
                    return a[i];
                };
                const cplx r1a = 2.0 * get(v[0]) - get(v[1]), r1b = 2.0 * get(v[1]) - get(v[2]);
                const cplx r2 = (4.0 * r1a - r1b) / 3.0;
                const double e0 = std::abs(get(v[0]) - c0[i]), e1 = std::abs(r1a - c0[i]),
                             e2 = std::abs(r2 - c0[i]);
                EXPECT_LT(e1, 0.3 * e0) << "M=" << k.mach << " lam=" << k.lam << " beta_AR=" << bar
                                        << " side " << side << " coefficient " << i << ": |C-C0| "
                                        << e0 << " |R1-C0| " << e1 << ", C0 = " << c0[i];
                EXPECT_LT(e2, 0.3 * e1) << "M=" << k.mach << " lam=" << k.lam << " beta_AR=" << bar
                                        << " side " << side << " coefficient " << i << ": |R1-C0| "
                                        << e1 << " |R2-C0| " << e2 << ", C0 = " << c0[i];
            }
        }
    }
}

// Expected: the doublet lattice (tests/reference/doublet_lattice.hpp; at M = 0 its kernel is
// the vortex picture's, ReferenceModelKernel), Richardson-extrapolated from P = 100..800 panels,
// at the corners where the routine's series once stopped at 96 terms: a tight, highly
// staggered cascade (s/c 0.3, STAGGR 10 deg: the neighbour's leading edge 0.052 chord off the
// blade at 0.295 chord; the point where the 5-term legacy solution is 10-20 % off) and high M
// with lam = 4 (several acoustic wavelengths per chord). The agreement is judged by the ratio
// |C_smith - C_lattice| / (err_lattice + err_smith + 1e-8), which must stay below 1: the two
// error estimates are the only allowance (1e-8 the routine's atol).
TEST(SmithVsDoubletLattice, HardCorners)
{
    struct Case {
        double mach, lam, beta, gap, staggr;
    };
    const Case cases[] = {{0.0, 1.5, 1.0, 0.3, 10.0},
                          {0.0, 1.5, 4.0, 0.3, 10.0},
                          {0.9, 4.0, 2.0, 1.0, 40.0},
                          {0.9, 4.0, 5.0, 0.6, 30.0}};
    for (const Case& k : cases) {
        const Cascade c = make_cascade(k.gap, (90.0 - k.staggr) * kPi / 180.0, k.mach, k.lam);
        const LatticeResult ref = doublet_lattice_richardson(c, k.beta, 100);
        mistflut::SmithResult res;
        if (!run_smith(c, k.beta, converged_options(), &res)) continue;
        const double esmith = std::max({std::abs(res.error.cfa), std::abs(res.error.cma),
                                        std::abs(res.error.cfq), std::abs(res.error.cmq)});
        const double ratio = max_abs_diff(res.c, ref.c) / (ref.error + esmith + 1e-8);
        std::printf(
            "M=%.2f lam=%.1f beta=%.1f s/c=%.1f STAGGR=%.0f: |diff| %.2e lattice err %.2e "
            "smith err %.2e (N %d) ratio %.2f\n",
            k.mach, k.lam, k.beta, k.gap, k.staggr, max_abs_diff(res.c, ref.c), ref.error, esmith,
            res.terms, ratio);
        EXPECT_LT(ratio, 1.0);
    }
}

}  // namespace
