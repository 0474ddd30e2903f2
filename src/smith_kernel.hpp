// The kernel of Smith's integral equation on the reference blade (docs/theory.md
// §4.2-§4.8): the flow constants and cascade modes (smith_flow.cpp),
// the modal tail summed by polylogarithms and the split Kr(x) = P(x) log|x| + R(x) with its
// Chebyshev fits (smith_kernel.cpp). c = U = rho = 1 throughout; x = X - X0 along the chord.
#pragma once

#include <string>
#include <vector>

#include "smith.hpp"
#include "smith_numerics.hpp"

namespace mistflut {
namespace smith_detail {

const cplx kI(0.0, 1.0);

// Tuning constants of the modal sum (each with its reason):
// Highest power J of v = 1/(h N) in the tail expansion: with h n1 >= kTailRatio times the
// singular radius the truncation is 5^-(J+1) ~ 1e-12 at J = 16.
constexpr int kTailOrder = 16;
// Points on the Cauchy contour |v| = 1/(h n1) for the tail's Taylor coefficients: the
// trapezoidal rule aliases coefficient k with k + kContour, (1/kTailRatio)^(kContour - J) =
// 5^-32 relative: far below rounding.
constexpr int kContour = 48;
// Terms of the expansion of Li_j(e^w) about w = 0 (radius 2 pi): |w| <= pi gives 2^-56.
constexpr int kLiTerms = 56;
// Explicit modes until h n1 >= kTailRatio times the singular radius of the tail expansion.
constexpr double kTailRatio = 5.0;
// Explicit modes with |gam| below kBorderGam min(1, h) are bordered (their near-divergent
// rank-one part becomes an extra unknown): 1/gam would amplify rounding otherwise.
constexpr double kBorderGam = 0.1;
// Within kLimitBeta rad of Eq. (4) the value is the limit (the double-root formulas): the
// secant through the square-root branch point loses half the digits closer than that.
constexpr double kLimitBeta = 1e-6;
// Tail sums in double precision up to this n1, long double beyond: the partial sums over
// the explicit modes nearly cancel Li_j, losing about log10(n1^J) digits.
constexpr int kDoubleTail = 32;

// zeta(n) for every n the polylogarithm expansions use.
using KernelZeta = ZetaTable<-kLiTerms, kTailOrder + 1>;
const KernelZeta& zeta();

// The polynomials G_N, N < count(), in one array: G_N's coefficients are c[at[N] .. at[N + 1])
// (one allocation per side and direction instead of one per N).
struct TailSums {
    std::vector<cplx> c;
    std::vector<size_t> at;
    size_t count() const { return at.empty() ? 0 : at.size() - 1; }
    cplx operator()(size_t N, double x) const { return poly_at(&c[at[N]], at[N + 1] - at[N], x); }
};

// One explicit mode: roots and the two-sided amplitude.
struct Mode {
    double u = 0.0, kap = 0.0;
    cplx gam, kp, km;
    bool bordered = false;  // rank-one part carried by an extra unknown
    bool limit = false;     // exactly at Eq. (4): k+ = k-
    cplx k0, ax0, g0;       // double root, aX there, G0 = aY^2/(a2 (lam + aX)) there
    // ordinary mode, per side (0: k+, 1: k-): its term amp e^{iax x} of Kr, from fk
    cplx amp[2], iax[2];
};

// Everything the kernel needs for one cascade and phase: the flow constants (set by
// flow_constants), the explicit modes and the tail (completed by make_flow).
struct Flow {
    double s, sx, cx, M, lam, beta;
    double a2, bm, kc, del, phi, h, ustar, c0;
    cplx rv;              // wake coefficient of e^{-i lam x}, x > 0
    int n1 = 2;           // explicit modes |n| < n1
    int jt = kTailOrder;  // tail expansion order used
    std::vector<Mode> modes;
    // tail: [side][sigma] Taylor coefficients in v of A and of eps = |u| - gam
    cplx ta[2][2][kTailOrder + 1];
    cplx te[2][kTailOrder + 1];
    // F_j(y) = sum_d fy[side][sigma][j][d] y^d, the weight of Li_j in the tail (tail_weights)
    cplx fy[2][2][kTailOrder + 1][kTailOrder + 1];
    std::vector<int> border;  // indices into modes
    bool near_resonance = false;
    // The tail as polynomials in x on each side (tail_polynomials): w = wc x, y = yc x,
    // lpoly: P's part -sum_{j>=1} F_j h^-j w^{j-1}/(j-1)!; gpoly[N]: G_N = sum_j F_j (hN)^-j
    // (degree jt, N < gpoly size); zpoly: sum_j F_j h^-j times Li_j(e^w) without its log|x|
    // and pole parts (the expansion about w = 0, kLiTerms terms). The last two only for
    // n1 <= kDoubleTail.
    cplx wc[2][2];
    double yc[2] = {0.0, 0.0};
    std::vector<cplx> lpoly[2][2], zpoly[2][2];
    TailSums gpoly[2][2];
};

// "beta = ... rad (... deg)" for the messages.
std::string phase_text(double beta);
// b reduced to [0, 2 pi).
double reduce_2pi(double b);

// The flow constants alone (cheap: no modes, no tail); enough for subresonant().
Flow flow_constants(const Cascade& c, double beta);
// The whole kernel description for one phase (flow_constants, modes, tail).
Flow make_flow(const Cascade& c, double beta);

// Causal gam = sqrt(u^2 - del^2) (i sqrt(del^2 - u^2) sgn(lam + kap sx) when propagating).
cplx causal_gamma(const Flow& f, double u, double kap);
// The two roots k+, k- of a mode.
void roots(const Flow& f, cplx kap, cplx gam, cplx& kp, cplx& km);
// f(k; x) = aY^2 e^{i aX x}/(a2 (lam + aX)) and its k-derivative.
void fk(const Flow& f, cplx kap, cplx k, double x, cplx& val, cplx& der);

// P(x), the coefficient of log|x| in Kr(x), x != 0.
cplx log_coefficient(const Flow& f, double x);
// Kr(x) = K(x) - C0/x - P(x) log|x|, x != 0, without the rank-one parts of bordered modes;
// *logc_out gets P(x) as computed beside it (the same polynomials). keep_direct_log: the
// directly summed tail directions keep their log part (returned in Kr, left out of *logc_out),
// so that no large P log|x| is subtracted and added back.
cplx kernel_regular(const Flow& f, double x, cplx* logc_out, bool keep_direct_log = false);

// The kernel on the blade, split: Kr(x) = P(x) log|x| + R(x), P on [-1, 1], R on each side.
struct KernelFit {
    ChebSeries logc;
    ChebSeries reg[2];  // [0]: 0 < x <= 1, [1]: -1 <= x < 0
};
KernelFit fit_kernel(const Flow& f);

}  // namespace smith_detail
}  // namespace mistflut
