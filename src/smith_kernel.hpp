// The kernel of Smith's integral equation on the reference blade (docs/theory.md
// §4.2-§4.8): the flow constants and cascade modes (smith_flow.cpp),
// the modal tail summed by polylogarithms and the split Kr(x) = P(x) log|x| + R(x) with its
// Chebyshev fits (smith_kernel.cpp). c = U = rho = 1 throughout; x = X - X0 along the chord.
#pragma once

#include <memory>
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
// 5^-24 = 6e-17 relative: below rounding (48 points, 5^-32, cost a sixth more for nothing).
constexpr int kContour = 40;
// Terms of the expansion of Li_j(e^w) about w = 0 (radius 2 pi): |w| <= pi gives 2^-56.
constexpr int kLiTerms = 56;
// Explicit modes until h n1 >= kTailRatio times the singular radius of the tail expansion.
constexpr double kTailRatio = 5.0;
// Explicit modes with |gam| below kBorderGam min(1, h) are bordered (their near-divergent
// rank-one part becomes an extra unknown): 1/gam would amplify rounding otherwise.
constexpr double kBorderGam = 0.1;
// Lanes of the tail weights' Horner chains (weighted_tail): kTailOrder + 1 = 17 rounded up
// to a multiple of four (AVX2's width in doubles).
constexpr int kWeightLanes = 20;
// Within kLimitBeta rad of Eq. (4) the value is the limit (the double-root formulas): about
// an ulp of 2 pi, where beta cannot be told from Eq. (4)'s rounded phase. Outside it the
// ordinary formulas follow the square-root law C0 + a sqrt|d| to rounding (1e-12 rad
// checked); a wider window returns C0 where the answer is a sqrt|d| away from it (1e-6 rad
// gave 3e-3 at TP125, M 0.8, with an error estimate of 3e-10).
constexpr double kLimitBeta = 1e-15;
// Tail sums in double precision up to this n1, long double beyond: the partial sums over
// the explicit modes nearly cancel Li_j, losing about log10(n1^J) digits.
constexpr int kDoubleTail = 32;

// zeta(n) for every n the polylogarithm expansions use.
using KernelZeta = ZetaTable<-kLiTerms, kTailOrder + 1>;
const KernelZeta& zeta();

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
    double rs;                    // 1/s (the kernel's samples multiply by it)
    double hpow[kTailOrder + 1];  // h^-j, j = 0..kTailOrder, by repeated division by h
    cplx rv;                      // wake coefficient of e^{-i lam x}, x > 0
    int n1 = 2;                   // explicit modes |n| < n1
    int jt = kTailOrder;          // tail expansion order used
    std::vector<Mode> modes;
    // tail: [side][sigma] Taylor coefficients in v of A and of eps = |u| - gam
    cplx ta[2][2][kTailOrder + 1];
    cplx te[2][kTailOrder + 1];
    // F_j(y) = sum_d (fyr + i fyi)[side][sigma][d][j] y^d, the weight of Li_j in the tail, as
    // real and imaginary parts with j the last index (the lanes of weighted_tail), zero for
    // j < d and j > jt
    double fyr[2][2][kTailOrder + 1][kWeightLanes], fyi[2][2][kTailOrder + 1][kWeightLanes];
    std::vector<int> border;  // indices into modes
    bool near_resonance = false;
    // P's part of the tail on each side as a polynomial in x (tail_polynomials): y = yc x,
    // lpoly = -sum_{j>=1} F_j h^-j w^{j-1}/(j-1)! (w linear in x). The rest of the tail is
    // read from the phase-independent samples (tail_sample) weighted by F_j.
    double yc[2] = {0.0, 0.0};
    std::vector<cplx> lpoly[2][2];
    SplitPoly lsplit[2][2];  // lpoly for poly_at's lanes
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

// One direction (sigma) of the tail at a point x, as far as it does not depend on the phase:
// w = i sigma h (t + i sigma y), q = e^w and the sums s[j] = sum_{N >= n1} q^N / N^j,
// j = 0..jt (tail_sums: directly, or from the expansion of Li_j about w = 0 less the explicit
// modes' terms), with the pole -1/w of Li_0 apart (pole; 0 where not separate) and the log|x|
// part of the Li_j left in when log_kept. t, y and so q depend on the geometry (s, xi, M)
// alone, the sums also on n1 and jt: not on beta or lam. keep_direct_log: as kernel_regular's.
struct TailSample {
    cplx w, q, pole;
    bool log_kept = false;
    cplx s[kTailOrder + 1];
    // Also fixed by the geometry and x, kept for the kernel: the sums weighted by h^-j (hs[j] =
    // h^-j s[j], the factor the phases' weights F_j meet), the step e^{i h sx x/a2} of the
    // cut-off modes' phases from one mode to the next (cutoff_step) and log|x|.
    cplx hs[kTailOrder + 1];
    cplx step;
    double log_ax = 0.0;
};
// The coordinates of the blade point x in the modes' exponents: t = sx x/a2 and
// y = cx bm |x|/a2 (w = i sigma h (t + i sigma y)); the one formula for the tail samples,
// the kernel and P.
inline void mode_coordinates(const Flow& f, double x, double& t, double& y)
{
    t = f.sx * x / f.a2;
    y = f.cx * f.bm * std::abs(x) / f.a2;
}
// d(Re aX)/dn of the cut-off modes, h sx/a2: their phases' rate per mode.
inline double cutoff_rate(const Flow& f) { return f.h * f.sx / f.a2; }
// The step of the cut-off modes' phases at x (kernel_regular's explicit modes).
inline cplx cutoff_step(const Flow& f, double x) { return std::polar(1.0, cutoff_rate(f) * x); }
TailSample tail_sample(const Flow& f, double x, int si, bool keep_direct_log);
// The tail samples of the kernel fits' points, shared by the phases of one cascade: the key is
// (s, xi, M, n1, jt, keep_direct_log), the 32 most recently made kept. Without a table
// (kernel_regular's ts null) the kernel computes the same samples itself: the same bits, so
// whether a table exists never changes a result. shared_samples gives the two directions at
// point k of fit level l on side (0: [0, 1], 1: [-1, 0]), building that level on first use;
// a point the level shares with the one before (l > 0, k % 3 == 1), which the fit never
// samples, is a logic_error.
class SharedTail;
std::shared_ptr<SharedTail> shared_tail(const Flow& f, bool keep_direct_log);
const TailSample* shared_samples(SharedTail& t, const Flow& f, int l, int side, int k);

// P(x), the coefficient of log|x| in Kr(x), x != 0.
cplx log_coefficient(const Flow& f, double x);
// Kr(x) = K(x) - C0/x - P(x) log|x|, x != 0, without the rank-one parts of bordered modes;
// *logc_out gets P(x) as computed beside it (the same polynomials). keep_direct_log: the
// directly summed tail directions keep their log part (returned in Kr, left out of *logc_out),
// so that no large P log|x| is subtracted and added back.
// ts: the two directions' tail samples at x (shared_samples), or null to compute them here.
cplx kernel_regular(const Flow& f, double x, cplx* logc_out, bool keep_direct_log = false,
                    const TailSample* ts = nullptr);

// kernel_regular at ax > 0 and at -ax together (kr, logc: [0] at ax, [1] at -ax), with the
// samples of each; the parts the two share (fixed by |x| or changing sign with x) made once.
// The bits of two kernel_regular calls.
void kernel_regular_pair(const Flow& f, double ax, bool keep_direct_log, const TailSample* ts_plus,
                         const TailSample* ts_minus, cplx kr[2], cplx logc[2]);
// log_coefficient at ax > 0 and at -ax together (p[0], p[1]), the same bits.
void log_coefficient_pair(const Flow& f, double ax, cplx p[2]);

// The kernel on the blade, split: Kr(x) = P(x) log|x| + R(x), P on [-1, 1], R on each side.
struct KernelFit {
    ChebSeries logc;
    ChebSeries reg[2];  // [0]: 0 < x <= 1, [1]: -1 <= x < 0
};
// Fitted to tol (§4.8: kFitTol, 1e-14, unless a caller wants the coefficients only to
// about a looser relative accuracy, SmithOptions::fit_tol).
KernelFit fit_kernel(const Flow& f, double tol = kFitTol);

}  // namespace smith_detail
}  // namespace mistflut
