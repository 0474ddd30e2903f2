// Tests of the blade arrangement search (src/arrangement.cpp,
// src/arrangement_search.cpp; docs/theory.md §8.4) and of SWEEP = 'GSCALE'
// (docs/theory.md §7.2). The aerodynamics are supplied (IAERO = 2 or 3) so
// that these tests do not depend on Smith's routine; the expected values come
// from a plain assembly of Z written here (the triple product with E and E^-1),
// an enumeration of every arrangement written here, and a bisection written here.
#include "arrangement.hpp"
#include "studies.hpp"

#include "boundary_bisection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

using namespace mistflut;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

// N blades with supplied C_M(eta): Im C_M slightly positive near beta = 120
// deg (the tuned row flutters there) and, with skew != 0, a curve that is not
// even in beta (forward and backward waves differ). Blades: distinct gamma,
// loss factors and inertias, so that every arrangement is a different rotor.
Case cmeta_case(int n, double skew = 2.0 * pi / 3.0)
{
    Case c;
    c.number = 1;
    c.title = "SUPPLIED CMETA";
    c.nblade = n;
    c.fref_hz = 1000.0;
    c.iaero = 2;
    c.rfreq = 1.0;
    c.amu = 0.05;
    for (int k = 0; k < n; ++k) {
        c.gamma.push_back(0.02 * std::sin(1.7 * k + 0.3));
        c.dpi.push_back(0.001 + 0.0005 * ((3 * k) % n) / n);
        c.jrat.push_back(1.0 + 0.02 * std::cos(2.3 * k));
    }
    for (int r = 1; r <= n; ++r) {
        const double b = 2.0 * pi * r / n;
        c.cmeta.push_back(cplx(-0.3 + 0.1 * std::cos(b), -0.05 + 0.07 * std::cos(b - skew)));
    }
    return c;
}

// IMECH = 3 with a real symmetric circulant ASUP (the same support at every slot).
Case with_circulant_support(Case c)
{
    const int n = c.nblade;
    c.imech = 3;
    c.asup.assign(static_cast<std::size_t>(n) * n, 0.0);
    for (int k = 0; k < n; ++k)
        for (int l = 0; l < n; ++l) {
            const int d = std::min((k - l + n) % n, (l - k + n) % n);
            c.asup[k * n + l] = 0.01 / (1.0 + d * d);
        }
    return c;
}

// IBLADE = 2 with supplied LE coefficients (IAERO = 3) and bending data per blade.
Case bending_case(int n)
{
    Case c = cmeta_case(n);
    c.iaero = 3;
    c.cmeta.clear();
    c.eta = 0.4;
    c.iblade = 2;
    c.fbend_hz = 850.0;
    c.xalpha = 0.2;
    c.ralpha = 0.5;
    for (int r = 1; r <= n; ++r) {
        const double b = 2.0 * pi * r / n;
        c.cfa.push_back(cplx(-1.0 + 0.2 * std::cos(b), 0.3 * std::sin(b) - 0.1));
        c.cma.push_back(cplx(-0.25 + 0.05 * std::cos(b), 0.08 * std::sin(b + 1.0)));
        c.cfq.push_back(cplx(-1.0 + 0.1 * std::sin(b), -0.2 + 0.05 * std::cos(b)));
        c.cmq.push_back(cplx(-0.25, 0.03 * std::cos(b - 0.5)));
    }
    for (int k = 0; k < n; ++k) {
        c.gammab.push_back(0.03 * std::cos(1.1 * k));
        c.dpib.push_back(0.002 + 0.001 * (k % 3));
    }
    return c;
}

// Least damping by a plain route: Z = (D + S)(J + (mu/lam^2) E C E^-1), the
// circulant formed as the triple product E C E^-1 with E_kr = exp(i k beta_r),
// D_kk = 1/(J_k (1+gamma_k)(1 + i g_k/sqrt(1+gamma_k))), each of slot k taken
// from blade order[k]; IBLADE = 1 only.
double own_least(const Case& c, const Arrangement& order)
{
    const int n = c.nblade;
    std::vector<cplx> e(n * n), einv(n * n), z(n * n, 0.0), b(n * n);
    for (int k = 1; k <= n; ++k)
        for (int r = 1; r <= n; ++r) {
            e[(k - 1) * n + (r - 1)] = std::polar(1.0, k * 2.0 * pi * r / n);
            einv[(r - 1) * n + (k - 1)] = std::conj(e[(k - 1) * n + (r - 1)]) / double(n);
        }
    const double scale = c.amu / (c.rfreq * c.rfreq);
    for (int j = 0; j < n; ++j)
        for (int l = 0; l < n; ++l) {
            cplx a = 0.0;
            for (int r = 0; r < n; ++r) a += e[j * n + r] * c.cmeta[r] * einv[r * n + l];
            b[j * n + l] = scale * a + (j == l ? c.jrat[order[j]] : 0.0);
        }
    for (int j = 0; j < n; ++j) {
        const int k = order[j];
        const double g = c.gamma[k];
        const cplx d = 1.0 / (c.jrat[k] * (1.0 + g) * cplx(1.0, c.dpi[k] / std::sqrt(1.0 + g)));
        for (int m = 0; m < n; ++m) {
            const cplx a = (m == j ? d : 0.0) + (c.asup.empty() ? 0.0 : c.asup[j * n + m]);
            for (int l = 0; l < n; ++l) z[j * n + l] += a * b[m * n + l];
        }
    }
    std::vector<cplx> values, vectors;
    complex_eigen(n, z, false, values, vectors);
    double least = 1e300;
    for (const cplx& lam : values) least = std::min(least, (-(lam - 1.0) / lam).imag());
    return least;
}

// Every eigenvalue p of an arrangement through the case's own eigen driver, sorted.
std::vector<cplx> all_p(const Case& c, const CaseResult& base, const Arrangement& order)
{
    const FlutterResult r =
        flutter_eigen(flutter_input(arranged_case(c, order), base.phases, base.support, 1.0));
    std::vector<cplx> p;
    for (const FlutterMode& m : r.modes) p.push_back(m.p);
    return p;
}

double largest_difference(const std::vector<cplx>& a, const std::vector<cplx>& b)
{
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
    return d;
}

// Slot s holds order[(s + shift) mod N]; reversed: slot s holds order[(-s) mod N].
Arrangement rotated(const Arrangement& a, int shift)
{
    const int n = static_cast<int>(a.size());
    Arrangement b(a.size());
    for (int s = 0; s < n; ++s) b[s] = a[(s + shift) % n];
    return b;
}
Arrangement reversed(const Arrangement& a)
{
    const int n = static_cast<int>(a.size());
    Arrangement b(a.size());
    for (int s = 0; s < n; ++s) b[s] = a[(n - s) % n];
    return b;
}

// The best and worst least damping over every arrangement with blade 0 in
// slot 0, by the plain route.
std::pair<double, double> enumerated_extremes(const Case& c)
{
    Arrangement a(c.nblade);
    std::iota(a.begin(), a.end(), 0);
    double best = -1e300, worst = 1e300;
    do {
        const double f = own_least(c, a);
        best = std::max(best, f);
        worst = std::min(worst, f);
    } while (std::next_permutation(a.begin() + 1, a.end()));
    return {best, worst};
}

}  // namespace

// Expected: the plain assembly above (triple product, own compliance) on the
// arranged blades, with and without a circulant support. The fast objective
// sums the same products in another order, so the two matrices differ by a few
// ulps of |Z| ~ 1 and zgeev's eigenvalues by about N eps times their
// condition number (here below 10): 1e3 N eps is a wide margin that still
// catches any wrong permutation (those move min Im p by 1e-4 or more).
TEST(Arrangement, FastObjectiveEqualsPlainAssembly)
{
    for (const Case& c : {cmeta_case(9), with_circulant_support(cmeta_case(9))}) {
        const CaseResult base = analyse_case(c);
        const ArrangementObjective f = least_damping_objective(c, base);
        for (long long s = 1; s <= 5; ++s) {
            const Arrangement a = random_arrangement(7, s, c.nblade);
            EXPECT_NEAR(f(a), own_least(c, a), 1e3 * c.nblade * eps) << s;
        }
    }
}

// Expected: the case's own eigen driver on arranged_case (the one function
// that moves the per-blade inputs, GAMMAB and DPIB included), for
// bending-torsion blades with a support; the fast objective permutes the
// compliance diagonal and mass blocks instead. Tolerance as above, with 2N unknowns.
TEST(Arrangement, FastObjectiveEqualsEigenDriverForBendingTorsion)
{
    const Case c = with_circulant_support(bending_case(8));
    const CaseResult base = analyse_case(c);
    const ArrangementObjective f = least_damping_objective(c, base);
    for (long long s = 1; s <= 5; ++s) {
        const Arrangement a = random_arrangement(3, s, c.nblade);
        const double direct = all_p(c, base, a).front().imag();
        EXPECT_NEAR(f(a), direct, 2e3 * c.nblade * eps) << s;
    }
    // The bending data travel with the blade.
    const Arrangement a = random_arrangement(3, 1, c.nblade);
    const Case s = arranged_case(c, a);
    for (int k = 0; k < c.nblade; ++k) {
        EXPECT_EQ(s.gammab[k], c.gammab[a[k]]);
        EXPECT_EQ(s.dpib[k], c.dpib[a[k]]);
        EXPECT_EQ(s.arrangement[k], a[k] + 1);
    }
}

// The eigenvalue scale of Z: the largest |1 + nu| = 1/|1 + p|.
double eigenvalue_scale(const std::vector<cplx>& p)
{
    double m = 0.0;
    for (const cplx& v : p) m = std::max(m, 1.0 / std::abs(1.0 + v));
    return m;
}

// Expected: a rotation of the arrangement is the similarity P^T Z P (every
// coupling is circulant: the aerodynamics, and here a circulant support), so
// every eigenvalue is unchanged. zgeev on the permuted matrix differs by its
// backward error, a few ulps of the eigenvalue scale |1 + nu| per unknown, and
// p = 1/(1 + nu) - 1 inherits it: 16 N eps times the scale.
TEST(Arrangement, RotationChangesNoEigenvalue)
{
    for (const Case& c : {cmeta_case(10), with_circulant_support(cmeta_case(10)),
                          with_circulant_support(bending_case(10))}) {
        const CaseResult base = analyse_case(c);
        const Arrangement a = random_arrangement(11, 1, c.nblade);
        const std::vector<cplx> p = all_p(c, base, a);
        const double dof = static_cast<double>(p.size());
        for (int shift = 1; shift < c.nblade; shift += 3) {
            const std::vector<cplx> q = all_p(c, base, rotated(a, shift));
            EXPECT_LE(largest_difference(p, q), 16.0 * dof * eps * eigenvalue_scale(p)) << shift;
        }
    }
}

// Expected: reversing the order maps blade phase beta to -beta: the reversed
// rotor is the original order with C_M(beta_r) replaced by C_M(beta_{N-r}),
// i.e. each aerodynamic circulant transposed. For torsion blades (one unknown
// each, diagonal J, symmetric compliance abar) that changes no eigenvalue:
// eig(abar (J + A^T)) = eig((J + A^T) abar) = eig((abar (J + A))^T), even for
// a C_M that is not even in beta. For bending-torsion blades only each block
// A_ij is transposed, not the block matrix (A_12 and A_21, the coupling of
// bending and twist through the air, are not exchanged), so forward and
// backward waves differ: some eigenvalue moves by more than 1e-4 and min Im p
// by more than 1e-6 (10^7 times the rounding bound below; bending at 0.85 of
// the torsion frequency, x_a = 0.2), and the reversed rotor equals the
// original order with the mirrored coefficients. Tolerances: the rotation test's 16 N eps bound.
TEST(Arrangement, ReversalSwapsForwardAndBackwardWaves)
{
    const Case t = with_circulant_support(cmeta_case(10));
    const CaseResult tbase = analyse_case(t);
    const Arrangement a = random_arrangement(5, 2, t.nblade);
    const std::vector<cplx> pt = all_p(t, tbase, a), qt = all_p(t, tbase, reversed(a));
    EXPECT_LE(largest_difference(pt, qt), 16.0 * 10 * eps * eigenvalue_scale(pt));

    const Case c = with_circulant_support(bending_case(10));
    const CaseResult base = analyse_case(c);
    const std::vector<cplx> p = all_p(c, base, a), q = all_p(c, base, reversed(a));
    EXPECT_GT(std::fabs(p.front().imag() - q.front().imag()), 1e-6);
    EXPECT_GT(largest_difference(p, q), 1e-4);
    Case mirrored = c;
    const int n = c.nblade;
    for (int r = 1; r <= n; ++r) {
        const int m = (2 * n - r - 1) % n;  // beta_{N-r}; r = N stays
        mirrored.cfa[r - 1] = c.cfa[m];
        mirrored.cma[r - 1] = c.cma[m];
        mirrored.cfq[r - 1] = c.cfq[m];
        mirrored.cmq[r - 1] = c.cmq[m];
    }
    const CaseResult mbase = analyse_case(mirrored);
    const std::vector<cplx> m = all_p(mirrored, mbase, a);
    EXPECT_LE(largest_difference(q, m), 16.0 * 2 * n * eps * eigenvalue_scale(q));
}

// Expected: the extremes over all (N-1)! arrangements, enumerated here by the
// plain route. The search is forced into its seeded mode (the test hook) and
// must reach the same best and worst value (rounding difference of the two
// routes: 1e3 N eps as above); for 6 to 8 blades (120 to 5040 arrangements)
// with its default restarts and steps.
TEST(Arrangement, SearchFindsTheEnumeratedOptimum)
{
    for (int n = 6; n <= 8; ++n) {
        Case c = cmeta_case(n);
        c.narr = 50;
        const CaseResult base = analyse_case(c);
        const std::pair<double, double> ex = enumerated_extremes(c);
        ArrangementOptions forced;
        forced.force_search = true;
        const ArrangementResult s = arrange_blades(c, base, 2, forced);
        EXPECT_FALSE(s.exhaustive);
        EXPECT_NEAR(s.best_score, ex.first, 1e3 * n * eps) << n;
        EXPECT_NEAR(s.worst_score, ex.second, 1e3 * n * eps) << n;
        // The enumeration of the program itself agrees and says it is proved.
        const ArrangementResult e = arrange_blades(c, base, 2);
        EXPECT_TRUE(e.exhaustive);
        EXPECT_NEAR(e.best_score, ex.first, 1e3 * n * eps) << n;
        EXPECT_NEAR(e.worst_score, ex.second, 1e3 * n * eps) << n;
        // The listed least stable mode of the best is the best score.
        EXPECT_NEAR(e.best_least.min_damping, e.best_score, 1e3 * n * eps) << n;
    }
}

// Expected: the search keeps the as-given arrangement among what it saw, so
// its best is at least the as-given score and its worst at most, even with a
// search too short to find anything (2 swaps), for several seeds; and its
// random sample lies between them.
TEST(Arrangement, BestNeverWorseThanAsGiven)
{
    for (long long seed : {1LL, 2LL, 99LL}) {
        Case c = with_circulant_support(cmeta_case(12));
        c.iseed = seed;
        c.narr = 20;
        const CaseResult base = analyse_case(c);
        ArrangementOptions brief;
        brief.steps = 2;
        brief.restarts = 1;
        const ArrangementResult a = arrange_blades(c, base, 1, brief);
        EXPECT_GE(a.best_score, a.given_score);
        EXPECT_LE(a.worst_score, a.given_score);
        for (double x : a.random_scores) {
            EXPECT_LE(x, a.best_score);
            EXPECT_GE(x, a.worst_score);
        }
    }
}

// Expected: every work item (sample, restart, branch) has its own stream and
// the results are combined in item order, so 1 and 2 threads give the same
// arrangements and the same bits.
TEST(Arrangement, IdenticalForOneAndTwoThreads)
{
    Case c = cmeta_case(12);
    c.narr = 40;
    const CaseResult base = analyse_case(c);
    ArrangementOptions o;
    o.steps = 100;
    const ArrangementResult one = arrange_blades(c, base, 1, o),
                            two = arrange_blades(c, base, 2, o);
    EXPECT_EQ(one.best, two.best);
    EXPECT_EQ(one.worst, two.worst);
    EXPECT_EQ(one.best_score, two.best_score);
    EXPECT_EQ(one.worst_score, two.worst_score);
    EXPECT_EQ(one.random_scores, two.random_scores);
    Case small = cmeta_case(7);
    small.narr = 10;
    const CaseResult sbase = analyse_case(small);
    EXPECT_EQ(arrange_blades(small, sbase, 1).best, arrange_blades(small, sbase, 2).best);
}

// Expected: a random arrangement is a permutation with blade 0 in slot 0, and
// the adopted case is the best arrangement with its recorded deck blades.
TEST(Arrangement, RandomArrangementsAndAdoption)
{
    for (long long s = 1; s <= 20; ++s) {
        Arrangement a = random_arrangement(1, s, 9);
        EXPECT_EQ(a[0], 0);
        std::sort(a.begin(), a.end());
        for (int k = 0; k < 9; ++k) EXPECT_EQ(a[k], k);
    }
    Case c = cmeta_case(7);
    c.narr = 10;
    CaseResult r = analyse_case(c);
    const ArrangementResult a = arrange_blades(c, r, 2);
    const Case deck = c;
    adopt_best_arrangement(a, c, r);
    for (int k = 0; k < 7; ++k) {
        EXPECT_EQ(c.arrangement[k], a.best[k] + 1);
        EXPECT_EQ(c.gamma[k], deck.gamma[a.best[k]]);
    }
    EXPECT_NEAR(least_stable(r).min_damping, a.best_score, 1e3 * 7 * eps);
}

// Expected: the GSCALE boundary is where the least damping of the pattern
// g gamma_k crosses zero; found here by 60 halvings of the sweep's bracketing
// pair with the plain route. The sweep brackets to 1e-6 in the swept
// variable, hence the tolerance. Without blade damping the tuned row (g = 0)
// flutters (min Im p = -1.0e-3) and g = 3 (gamma up to 0.06) is stable: one
// boundary.
TEST(Gscale, BoundaryEqualsOwnBisection)
{
    Case c = cmeta_case(12);
    std::fill(c.dpi.begin(), c.dpi.end(), 0.0);
    c.sweep = gscale_sweep;
    c.swfrom = 0.0;
    c.swto = 3.0;
    c.nsweep = 7;
    const CaseResult base = analyse_case(c);
    const SweepResult sw = sweep(c, base, 2);
    int grid = 0;
    for (const SweepPoint& p : sw.points) grid += p.kind == NodeKind::Grid;
    ASSERT_EQ(grid, 7);  // GSCALE moves no Eq. (4) phase: grid and halvings only
    ASSERT_EQ(sw.boundaries.size(), 1u);
    Arrangement same(c.nblade);
    std::iota(same.begin(), same.end(), 0);
    auto g = [&](double scale) {
        Case s = c;
        for (double& x : s.gamma) x *= scale;
        return own_least(s, same);
    };
    ASSERT_LT(g(0.0), 0.0);
    ASSERT_GT(g(3.0), 0.0);
    EXPECT_NEAR(sw.boundaries[0].value, mistflut_test::bisected_boundary(sw, g), 1e-6);
    EXPECT_EQ(sweep_value(c), 1.0);  // the deck's own pattern
}
