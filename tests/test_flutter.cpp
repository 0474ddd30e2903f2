// Tests of the eigen driver (report Appendix A Eq. 21; docs/theory.md §6); one
// mode's frequency and damping are tested in test_flutter_mode.cpp.
// LAPACK TESTING style: each test states the formula it checks, where the
// expected value comes from, and why its threshold is that size.
//
// Random inputs come from std::mt19937_64 (its output sequence is fixed by the
// C++ standard) mapped to [0, 1) as (x >> 11) * 2^-53, so every platform sees
// the same numbers (std::uniform_real_distribution is not portable).
#include "failure.hpp"
#include "flutter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

using mistflut::cplx;
using mistflut::FlutterInput;
using mistflut::FlutterMode;
using mistflut::FlutterResult;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double eps = DBL_EPSILON;  // LAPACK's ulp, dlamch('P') = 2^-52
constexpr double thresh = 30.0;      // LAPACK TESTING's THRESH

class Uniform {
public:
    explicit Uniform(std::uint64_t seed) : gen_(seed) {}
    double operator()(double lo, double hi)
    {
        const double u = static_cast<double>(gen_() >> 11) * 0x1p-53;
        return lo + (hi - lo) * u;
    }
    cplx disc(double radius) { return cplx((*this)(-radius, radius), (*this)(-radius, radius)); }

private:
    std::mt19937_64 gen_;
};

// docs/theory.md §5.1 blade compliance, written out here independently of ring.cpp:
// 1 / ((J_k/J0)(1+gamma_k)(1 + i g_k / sqrt(1+gamma_k))).
cplx blade(double gamma, double jrat, double g)
{
    return 1.0 / (jrat * (1.0 + gamma) * cplx(1.0, g / std::sqrt(1.0 + gamma)));
}

struct Wheel {
    std::vector<double> gamma, jrat, g;
    std::vector<double>
        support_first_column;  // symmetric circulant K0 a^s, h(m) = h(N-m); empty: none
    std::vector<cplx> cm;
    double mu = 0.0, lam = 1.0;
};

FlutterInput make_input(const Wheel& w, int vectors)
{
    const int n = static_cast<int>(w.gamma.size());
    FlutterInput in;
    in.nblade = n;
    in.abar.assign(static_cast<std::size_t>(n) * n, cplx(0.0, 0.0));
    for (int k = 0; k < n; ++k) {
        in.abar[k * n + k] = blade(w.gamma[k], w.jrat[k], w.g[k]);
        if (!w.support_first_column.empty())
            for (int l = 0; l < n; ++l)
                in.abar[k * n + l] += w.support_first_column[((k - l) % n + n) % n];
    }
    in.jrat = w.jrat;
    in.cm = w.cm;
    in.mu = w.mu;
    in.reduced_frequency = w.lam;
    in.fref_hz = 1098.0;
    in.vectors = vectors;
    return in;
}

// A random wheel: gamma in [-0.05, 0.05], J/J0 in [0.95, 1.05], g in [0, 0.01],
// C_M in the square |Re|, |Im| <= 1, mu = 0.2, lam = 1.79 (TP125's lam), and a
// symmetric circulant support of size 0.02 when asked.
Wheel random_wheel(int n, std::uint64_t seed, bool support)
{
    Uniform u(seed);
    Wheel w;
    for (int k = 0; k < n; ++k) {
        w.gamma.push_back(u(-0.05, 0.05));
        w.jrat.push_back(u(0.95, 1.05));
        w.g.push_back(u(0.0, 0.01));
        w.cm.push_back(u.disc(1.0));
    }
    if (support) {
        w.support_first_column.assign(n, 0.0);
        for (int m = 0; 2 * m <= n; ++m) {
            const double v = u(-0.02, 0.02);
            w.support_first_column[m] = v;
            w.support_first_column[(n - m) % n] = v;
        }
    }
    w.mu = 0.2;
    w.lam = 1.79;
    return w;
}

double norm1(const std::vector<cplx>& a, int n)  // max column sum
{
    double best = 0.0;
    for (int j = 0; j < n; ++j) {
        double s = 0.0;
        for (int i = 0; i < n; ++i) s += std::abs(a[i * n + j]);
        best = std::max(best, s);
    }
    return best;
}

// Pairs each expected value with a distinct nearest computed one; returns the
// largest distance (infinity if a computed value would be used twice).
double match(const std::vector<cplx>& expected, const std::vector<cplx>& computed)
{
    std::vector<bool> used(computed.size(), false);
    double worst = 0.0;
    for (cplx e : expected) {
        std::size_t best = computed.size();
        double d = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < computed.size(); ++j)
            if (!used[j] && std::abs(computed[j] - e) < d) {
                d = std::abs(computed[j] - e);
                best = j;
            }
        if (best == computed.size()) return std::numeric_limits<double>::infinity();
        used[best] = true;
        worst = std::max(worst, d);
    }
    return worst;
}

std::vector<cplx> eigenvalues(const FlutterResult& r)  // 1 + nu
{
    std::vector<cplx> v;
    for (const FlutterMode& m : r.modes) v.push_back(1.0 + m.nu);
    return v;
}

cplx unit(double angle) { return cplx(std::cos(angle), std::sin(angle)); }

}  // namespace

// Formula: (E C E^-1)_kl = (1/N) sum_r exp(i k beta_r) cm_r exp(-i l beta_r),
// the plain triple product with E_kr = exp(i k beta_r), E^-1 = E^H / N,
// computed here in O(N^3) with exp of the full argument. It must equal the
// O(N^2) circulant h((k - l) mod N). Threshold: each entry is a sum of N
// terms of size max|cm|/N, so rounding is below N eps max|cm|; 30x that.
TEST(AerodynamicCirculant, EqualsTripleProduct)
{
    for (int n : {1, 2, 12, 13, 38}) {
        Uniform u(20240101 + n);
        std::vector<cplx> cm(n);
        for (cplx& c : cm) c = u.disc(1.0);
        std::vector<cplx> e(n * n), einv(n * n);
        for (int k = 1; k <= n; ++k)
            for (int r = 1; r <= n; ++r) {
                e[(k - 1) * n + (r - 1)] = std::exp(cplx(0.0, k * 2.0 * pi * r / n));
                einv[(r - 1) * n + (k - 1)] = std::conj(e[(k - 1) * n + (r - 1)]) / double(n);
            }
        // E^-1 E = I confirms E^-1 = E^H / N (same rounding argument).
        double ident = 0.0, big = 0.0, diff = 0.0;
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                cplx s(0.0, 0.0);
                for (int k = 0; k < n; ++k) s += einv[i * n + k] * e[k * n + j];
                ident = std::max(ident, std::abs(s - (i == j ? 1.0 : 0.0)));
            }
        EXPECT_LT(ident / (n * eps), thresh) << "N = " << n;
        const std::vector<cplx> h = mistflut::aerodynamic_circulant(cm);
        for (cplx c : cm) big = std::max(big, std::abs(c));
        for (int k = 0; k < n; ++k)
            for (int l = 0; l < n; ++l) {
                cplx s(0.0, 0.0);
                for (int r = 0; r < n; ++r) s += e[k * n + r] * cm[r] * einv[r * n + l];
                diff = std::max(diff, std::abs(s - h[((k - l) % n + n) % n]));
            }
        EXPECT_LT(diff / (n * eps * big), thresh) << "N = " << n;
    }
}

// Formula: |Z y - (1+nu) y|_1 / (N |Z|_1 |y|_1 eps) < 30 for every computed
// pair (LAPACK TESTING, zget22's eigenvector residual per vector). Expected
// 0 up to the backward error of zgeev. Random wheels with support and
// aerodynamics (random_wheel), N = 12 (report's check case) and 38 (TP125).
TEST(FlutterEigen, ResidualOfEveryPair)
{
    for (int n : {12, 38}) {
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            const FlutterInput in = make_input(random_wheel(n, 1000 * n + seed, true), 2);
            const FlutterResult r = mistflut::flutter_eigen(in);
            ASSERT_EQ(static_cast<int>(r.modes.size()), n);
            const double znorm = norm1(r.z, n);
            double worst = 0.0;
            for (const FlutterMode& m : r.modes) {
                ASSERT_EQ(static_cast<int>(m.shape.size()), n);
                const cplx lam = 1.0 + m.nu;
                double res = 0.0, ynorm = 0.0;
                for (int i = 0; i < n; ++i) {
                    cplx s(0.0, 0.0);
                    for (int j = 0; j < n; ++j) s += r.z[i * n + j] * m.shape[j];
                    res += std::abs(s - lam * m.shape[i]);
                    ynorm += std::abs(m.shape[i]);
                }
                worst = std::max(worst, res / (n * znorm * ynorm * eps));
            }
            EXPECT_LT(worst, thresh) << "N = " << n << " seed " << seed;
            RecordProperty("residual_N" + std::to_string(n) + "_seed" + std::to_string(seed),
                           std::to_string(worst));
        }
    }
}

// Formula (docs/theory.md §6.5): tuned blades, no support, abar = I, Jbar = I, so
// Z = I + (mu/lam^2) E C E^-1 = E (I + (mu/lam^2) C) E^-1: nu_r = (mu/lam^2) C_M(beta_r)
// with eigenvector the travelling wave y_k = exp(i k beta_r). Threshold 1e-12
// (|nu| <= 0.1 here, so about 500 eps). The shape: consecutive blades differ by
// exp(i beta_r), all of modulus 1; harmonic r alone (others < 1e-12).
TEST(FlutterEigen, TunedAerodynamicsOnlyGivesTravellingWaves)
{
    for (int n : {12, 38}) {
        Wheel w = random_wheel(n, 77 + n, false);
        std::fill(w.gamma.begin(), w.gamma.end(), 0.0);
        std::fill(w.jrat.begin(), w.jrat.end(), 1.0);
        std::fill(w.g.begin(), w.g.end(), 0.0);
        const double s = w.mu / (w.lam * w.lam);
        const FlutterResult r = mistflut::flutter_eigen(make_input(w, 2));
        for (int rr = 1; rr <= n; ++rr) {
            const cplx expected = s * w.cm[rr - 1];
            const FlutterMode* found = nullptr;
            for (const FlutterMode& m : r.modes)
                if (std::abs(m.nu - expected) < 1e-12) found = &m;
            ASSERT_NE(found, nullptr) << "N = " << n << " r = " << rr;
            const double beta = 2.0 * pi * rr / n;
            for (int k = 0; k < n; ++k) {
                EXPECT_NEAR(std::abs(found->shape[k]), 1.0, 1e-12);
                EXPECT_LT(std::abs(found->shape[(k + 1) % n] - unit(beta) * found->shape[k]), 1e-12)
                    << "N = " << n << " r = " << rr << " blade " << k + 1;
            }
            for (int h = 1; h <= n; ++h)
                EXPECT_NEAR(found->harmonics[h - 1], h == rr ? 1.0 : 0.0, 1e-12);
            EXPECT_EQ(found->nd, mistflut::signed_nodal_diameter(rr, n));
        }
    }
}

// Formula (docs/theory.md §6.5): no aerodynamics, no support: Z = diag(abar_k J_k),
// 1 + nu_k = 1/((1+gamma_k)(1 + i g_k/sqrt(1+gamma_k))), so
// p_k = gamma_k + i g_k sqrt(1+gamma_k). Threshold 1e-13: a few roundings of O(1) numbers.
TEST(FlutterEigen, NoCouplingGivesBladeFrequenciesAndDamping)
{
    const int n = 38;
    Wheel w = random_wheel(n, 4242, false);
    w.cm.clear();
    const FlutterResult r = mistflut::flutter_eigen(make_input(w, 2));
    std::vector<cplx> expected, computed;
    for (int k = 0; k < n; ++k)
        expected.push_back(cplx(w.gamma[k], w.g[k] * std::sqrt(1.0 + w.gamma[k])));
    for (const FlutterMode& m : r.modes) computed.push_back(m.p);
    EXPECT_LT(match(expected, computed), 1e-13);
    // Each mode is one blade alone.
    for (const FlutterMode& m : r.modes) {
        int nonzero = 0;
        for (cplx y : m.shape) nonzero += std::abs(y) > 0.0;
        EXPECT_EQ(nonzero, 1);
    }
}

// Report, Fig. 3 discussion: with all aerodynamic coupling removed "the
// magnitude of the imaginary part of the eigenvalue (i.e., 0.0044) is delta/pi
// so that delta = 0.0137 which agrees with the logarithmic decrement input".
// Input DPI = g = 0.0044 (the printed delta/pi, 0.0137/pi = 0.00436), gamma = 0,
// 12 blades: Im p = g exactly (1e-15), printed to 4 decimals 0.0044; the log
// decrement is 2 pi Im sqrt(1+ig)/Re sqrt(1+ig) = pi g / a^2, a^2 = (1+sqrt(1+g^2))/2.
TEST(FlutterEigen, ReportFig3DampingWithoutAerodynamics)
{
    const int n = 12;
    const double g = 0.0044;
    EXPECT_DOUBLE_EQ(std::round(0.0137 / pi * 1e4) / 1e4, 0.0044);
    Wheel w;
    w.gamma.assign(n, 0.0);
    w.jrat.assign(n, 1.0);
    w.g.assign(n, g);
    const FlutterResult r = mistflut::flutter_eigen(make_input(w, 0));
    ASSERT_EQ(static_cast<int>(r.modes.size()), n);
    for (const FlutterMode& m : r.modes) {
        EXPECT_NEAR(m.p.imag(), g, 1e-15);
        EXPECT_NEAR(m.p.real(), 0.0, 1e-15);
        EXPECT_DOUBLE_EQ(std::round(m.p.imag() * 1e4) / 1e4, 0.0044);
        EXPECT_NEAR(m.logdec, pi * g / ((1.0 + std::sqrt(1.0 + g * g)) / 2.0), 1e-15);
        EXPECT_TRUE(m.stable);
        EXPECT_TRUE(m.shape.empty());
    }
}

// Alternate mistuning, gamma_k = +D for odd k, -D for even k (N even), no
// support, J = 1, uniform g. Derivation: abar = abar_m I + d S with
// abar_m = (a_odd + a_even)/2, d = (a_odd - a_even)/2, S = diag(+1 odd, -1 even)
// = -diag(exp(i k beta_{N/2})). Since (E^-1 diag(exp(i k beta_m)) E)_rs = 1 when
// r = s + m (mod N), E^-1 S E = -P with P swapping harmonics r and r + N/2.
// Hence E^-1 Z E = (abar_m I - d P)(I + s C), s = mu/lam^2, which is block
// diagonal: for the pair (r, r' = r + N/2), x = 1 + s c_r, x' = 1 + s c_r',
//     [ abar_m x   -d x'     ]
//     [ -d x       abar_m x' ]
// trace T = abar_m (x + x'), det D2 = (abar_m^2 - d^2) x x' = a_odd a_even x x',
// lambda = (T +- sqrt(T^2 - 4 D2)) / 2. Threshold: 30 N eps |Z|_1 (zgeev's
// backward error; the 2x2 blocks are well conditioned here). The mode shapes
// hold only harmonics r and r + N/2 (others < 1e-10).
TEST(FlutterEigen, AlternateMistuningCouplesPhasesHalfAWheelApart)
{
    for (int n : {12, 38}) {
        const double delta = 0.03, g = 0.004;
        Wheel w = random_wheel(n, 555 + n, false);
        for (int k = 1; k <= n; ++k) {
            w.gamma[k - 1] = k % 2 == 1 ? delta : -delta;
            w.jrat[k - 1] = 1.0;
            w.g[k - 1] = g;
        }
        const FlutterResult r = mistflut::flutter_eigen(make_input(w, 2));
        const cplx ao = blade(delta, 1.0, g), ae = blade(-delta, 1.0, g);
        const cplx am = (ao + ae) / 2.0;
        const double s = w.mu / (w.lam * w.lam);
        std::vector<cplx> expected;
        for (int rr = 1; rr <= n / 2; ++rr) {
            const cplx x = 1.0 + s * w.cm[rr - 1], xp = 1.0 + s * w.cm[rr + n / 2 - 1];
            const cplx t = am * (x + xp), d2 = ao * ae * x * xp;
            const cplx root = std::sqrt(t * t - 4.0 * d2);
            expected.push_back((t + root) / 2.0);
            expected.push_back((t - root) / 2.0);
        }
        const double ratio = match(expected, eigenvalues(r)) / (n * norm1(r.z, n) * eps);
        EXPECT_LT(ratio, thresh) << "N = " << n;
        RecordProperty("alternate_N" + std::to_string(n), std::to_string(ratio));
        double weakest_partner = 1.0;
        for (const FlutterMode& m : r.modes) {
            int top = 0;
            for (int h = 0; h < n; ++h)
                if (m.harmonics[h] == 1.0) top = h;
            const int partner = (top + n / 2) % n;
            weakest_partner = std::min(weakest_partner, m.harmonics[partner]);
            for (int h = 0; h < n; ++h) {
                if (h != top && h != partner) {
                    EXPECT_LT(m.harmonics[h], 1e-10) << "N = " << n;
                }
            }
        }
        // The coupling is real: every mode holds its partner harmonic visibly.
        EXPECT_GT(weakest_partner, 1e-3) << "N = " << n;
    }
}

// One blade (j) mistuned on a tuned wheel with a symmetric circulant support S
// and aerodynamics, J = 1. Derivation: abar = a0 I + S + delta e_j e_j^T,
// delta = a_j - a0, so Z = Z0 + delta e_j w^T, Z0 = (a0 I + S)(I + s H)
// circulant with eigenvalues z_r = (a0 + sigma_r)(1 + s c_r), sigma_r =
// sum_m S(m) exp(-i m beta_r), and w^T = e_j^T (I + s H). By Sherman-Morrison,
// det(Z - lambda I) = det(Z0 - lambda I) (1 + delta w^T (Z0 - lambda I)^-1 e_j);
// with (Z0 - lambda I)^-1 = E diag(1/(z_r - lambda)) E^-1, w^T E = row j of
// E (I + s C) and E^-1 e_j = exp(-i j beta_r)/N, every eigenvalue not equal to
// some z_r is a root of
//     f(lambda) = 1 + (delta/N) sum_r (1 + s c_r)/(z_r - lambda) = 0,
// independent of j. Measure: |f(lambda)| min_r|z_r - lambda| / (D N |Z|_1 eps)
// with D = 1 + (|delta|/N) sum_r |1 + s c_r|/|z_r - lambda|, i.e. the residual
// divided by its first-order sensitivity |f'| <= D/min|z_r - lambda| times
// zgeev's eigenvalue error N |Z| eps. Threshold 30.
TEST(FlutterEigen, OneBladeMistunedSatisfiesSecularEquation)
{
    for (int n : {12, 38}) {
        const int j = 5;
        Wheel w = random_wheel(n, 9090 + n, true);
        std::fill(w.gamma.begin(), w.gamma.end(), 0.01);
        std::fill(w.jrat.begin(), w.jrat.end(), 1.0);
        std::fill(w.g.begin(), w.g.end(), 0.002);
        w.gamma[j - 1] = 0.04;
        w.g[j - 1] = 0.005;
        const FlutterResult r = mistflut::flutter_eigen(make_input(w, 0));
        const cplx a0 = blade(0.01, 1.0, 0.002);
        const cplx delta = blade(0.04, 1.0, 0.005) - a0;
        const double s = w.mu / (w.lam * w.lam);
        std::vector<cplx> z(n);
        for (int rr = 1; rr <= n; ++rr) {
            cplx sigma(0.0, 0.0);
            for (int m = 0; m < n; ++m)
                sigma += w.support_first_column[m] * unit(-2.0 * pi * m * rr / n);
            z[rr - 1] = (a0 + sigma) * (1.0 + s * w.cm[rr - 1]);
        }
        const double znorm = norm1(r.z, n);
        double worst = 0.0;
        for (cplx lam : eigenvalues(r)) {
            cplx f(1.0, 0.0);
            double d = 1.0, gap = std::numeric_limits<double>::infinity();
            for (int rr = 0; rr < n; ++rr) {
                const cplx x = 1.0 + s * w.cm[rr];
                f += delta / double(n) * x / (z[rr] - lam);
                d += std::abs(delta) / n * std::abs(x) / std::abs(z[rr] - lam);
                gap = std::min(gap, std::abs(z[rr] - lam));
            }
            worst = std::max(worst, std::abs(f) * gap / (d * n * znorm * eps));
        }
        EXPECT_LT(worst, thresh) << "N = " << n;
        RecordProperty("secular_N" + std::to_string(n), std::to_string(worst));
    }
}

// Formula: without support abar is diagonal, so trace Z = sum_k abar_k (J_k + s h0),
// h0 = mean(cm) the circulant's diagonal: a sum over blades, unchanged when the
// blades are moved round the wheel (docs/theory.md §6.5). Checked (a) permuting gamma
// alone with uniform J and g, (b) permuting whole blades; and sum of the
// eigenvalues = trace. Thresholds: the traces are N-term sums, so 30 N eps sum|Z_kk|;
// the eigenvalue sum carries N eigenvalue errors of N |Z|_1 eps each.
TEST(FlutterEigen, TraceIndependentOfBladeOrder)
{
    const int n = 38;
    for (bool whole_blades : {false, true}) {
        Wheel w = random_wheel(n, 31337, false);
        if (!whole_blades) {
            std::fill(w.jrat.begin(), w.jrat.end(), 1.0);
            std::fill(w.g.begin(), w.g.end(), 0.003);
        }
        Wheel v = w;
        std::mt19937_64 gen(7);
        for (int k = n - 1; k > 0; --k) {  // Fisher-Yates with a portable index
            const int i = static_cast<int>(gen() % static_cast<std::uint64_t>(k + 1));
            std::swap(v.gamma[k], v.gamma[i]);
            if (whole_blades) {
                std::swap(v.jrat[k], v.jrat[i]);
                std::swap(v.g[k], v.g[i]);
            }
        }
        const FlutterResult a = mistflut::flutter_eigen(make_input(w, 0));
        const FlutterResult b = mistflut::flutter_eigen(make_input(v, 0));
        cplx ta(0.0, 0.0), tb(0.0, 0.0), closed(0.0, 0.0), h0(0.0, 0.0), sum(0.0, 0.0);
        double scale = 0.0;
        for (int k = 0; k < n; ++k) {
            ta += a.z[k * n + k];
            tb += b.z[k * n + k];
            scale += std::abs(a.z[k * n + k]);
            h0 += w.cm[k] / double(n);
        }
        const double s = w.mu / (w.lam * w.lam);
        for (int k = 0; k < n; ++k)
            closed += blade(w.gamma[k], w.jrat[k], w.g[k]) * (w.jrat[k] + s * h0);
        for (cplx l : eigenvalues(a)) sum += l;
        EXPECT_LT(std::abs(ta - tb) / (n * eps * scale), thresh);
        EXPECT_LT(std::abs(ta - closed) / (n * eps * scale), thresh);
        EXPECT_LT(std::abs(sum - ta) / (n * n * norm1(a.z, n) * eps), thresh);
        // The eigenvalues themselves do depend on the arrangement.
        EXPECT_GT(match(eigenvalues(a), eigenvalues(b)), 1e-6);
    }
}

// Contract of flutter.hpp: modes sorted by Im p then Re p; identical input gives
// bit-identical output; vectors 0 and 1 give the eigenvalues of vectors 2
// (zgeev computes them with or without the Schur vectors: 30 N eps |Z|_1), and
// vectors 1 gives exactly the least stable shape of vectors 2. Shapes: the
// largest component is exactly 1+0i, none above 1 + 1e-10 (the tie tolerance);
// harmonics: largest exactly 1, and nd labels it.
TEST(FlutterEigen, SortingNormalisationAndDeterminism)
{
    const int n = 38;
    const FlutterInput in2 = make_input(random_wheel(n, 2718, true), 2);
    const FlutterResult a = mistflut::flutter_eigen(in2);
    const FlutterResult b = mistflut::flutter_eigen(in2);
    for (int i = 0; i < n; ++i) {
        EXPECT_EQ(a.modes[i].p, b.modes[i].p);
        EXPECT_EQ(a.modes[i].shape, b.modes[i].shape);
        if (i > 0) {
            const cplx p0 = a.modes[i - 1].p, p1 = a.modes[i].p;
            EXPECT_TRUE(p0.imag() < p1.imag() ||
                        (p0.imag() == p1.imag() && p0.real() <= p1.real()));
        }
        const FlutterMode& m = a.modes[i];
        double big = 0.0, hbig = 0.0;
        bool unit_found = false;
        for (cplx y : m.shape) {
            big = std::max(big, std::abs(y));
            unit_found = unit_found || y == cplx(1.0, 0.0);
        }
        EXPECT_TRUE(unit_found);
        EXPECT_LE(big, 1.0 + 1e-10);
        int top = -1;
        for (int h = 0; h < n; ++h) {
            hbig = std::max(hbig, m.harmonics[h]);
            if (top < 0 && m.harmonics[h] == 1.0) top = h;
        }
        EXPECT_EQ(hbig, 1.0);
        EXPECT_EQ(m.nd, mistflut::signed_nodal_diameter(top + 1, n));
        EXPECT_EQ(m.stable, m.p.imag() >= 0.0);
    }
    FlutterInput in0 = in2, in1 = in2;
    in0.vectors = 0;
    in1.vectors = 1;
    const FlutterResult r0 = mistflut::flutter_eigen(in0);
    const FlutterResult r1 = mistflut::flutter_eigen(in1);
    EXPECT_LT(match(eigenvalues(a), eigenvalues(r0)) / (n * norm1(a.z, n) * eps), thresh);
    for (const FlutterMode& m : r0.modes) EXPECT_TRUE(m.shape.empty() && m.harmonics.empty());
    EXPECT_EQ(r1.modes[0].p, a.modes[0].p);
    EXPECT_EQ(r1.modes[0].shape, a.modes[0].shape);
    EXPECT_EQ(r1.modes[0].nd, a.modes[0].nd);
    for (int i = 1; i < n; ++i) EXPECT_TRUE(r1.modes[i].shape.empty());
}

// Failure path (STYLE: fail loudly on NaN): a NaN coefficient, a NaN
// compliance, or lam = 0 with aerodynamics make Z non-finite; flutter_eigen
// must throw NumericalFailure naming the entry, never return NaN.
TEST(FlutterEigen, NonFiniteInputIsANumericalFailure)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    FlutterInput in = make_input(random_wheel(12, 99, true), 2);
    in.cm[3] = cplx(nan, 0.0);
    try {
        mistflut::flutter_eigen(in);
        FAIL() << "no exception";
    } catch (const mistflut::NumericalFailure& e) {
        EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
    }
    in = make_input(random_wheel(12, 99, true), 0);
    in.abar[2 * 12 + 7] = cplx(0.0, nan);
    try {
        mistflut::flutter_eigen(in);
        FAIL() << "no exception";
    } catch (const mistflut::NumericalFailure& e) {
        EXPECT_NE(std::string(e.what()).find("Z(3, "), std::string::npos) << e.what();
    }
    in = make_input(random_wheel(12, 99, true), 0);
    in.reduced_frequency = 0.0;
    EXPECT_THROW(mistflut::flutter_eigen(in), mistflut::NumericalFailure);
    in = make_input(random_wheel(12, 99, true), 0);
    in.jrat[0] = std::numeric_limits<double>::infinity();
    EXPECT_THROW(mistflut::flutter_eigen(in), mistflut::NumericalFailure);
    // Inconsistent sizes are a programming error, not a numerical one.
    in = make_input(random_wheel(12, 99, true), 0);
    in.cm.pop_back();
    EXPECT_THROW(mistflut::flutter_eigen(in), std::invalid_argument);
}
