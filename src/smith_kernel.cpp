// Smith's kernel on the blade: the modal tail's polylogarithm sums, the kernel Kr(x) =
// K(x) - C0/x with its log coefficient P(x), and the per-phase Chebyshev fits of P and of
// R = Kr - P log|x| (see smith_kernel.hpp and docs/theory.md §4.7-§4.8).
//
// On each side sigma of the mode sum, sum_{N >= n1} q^N/N^j (q = e^{i sigma h (t + i sigma y)})
// is the tail of the polylogarithm Li_j(q). It is evaluated directly when |q| < 1/4, else from
// the expansion of Li_j(e^w) about w = 0 (Li_0 has the pole -1/w, Li_j the w^{j-1} log(-w)),
// with the explicit modes' partial sums subtracted. The pole part sums to the Cauchy kernel
// C0/x, C0 = -bm/(2 pi), removed analytically. The log(-w) parts give P(x) log|x|: log(-w) =
// log|x| + a constant on each side, so P(x) = -(1/s) sum_sigma e^{i psi} sum_{j>=1} F_j h^-j
// w^{j-1}/(j-1)!, a polynomial in x on each side (Flow::lpoly). P is entire on each side and
// the two sides' P agree to O(x^jt) (the same Possio-type log coefficient); R is analytic on
// each closed side, its nearest singularities being the blade images at complex x.
#include "smith_kernel.hpp"

#include "failure.hpp"

namespace mistflut {
namespace smith_detail {

namespace {

// The tail's pole coefficient must equal C0 to 1e-9 relative (squared here): a check that
// the contour coefficients and the explicit modes are consistent.
constexpr double kPoleCheck = 1e-18;
// Cut-off modes' phases go by products of one step, recomputed exactly every kPhaseRestart
// modes (rounding stays at a few ulp).
constexpr int kPhaseRestart = 16;
// Cut-off modes (gam real) have Re aX = kap sx/a2 + M^2 cx^2 lam/a2 on both sides, linear in
// n (kap = kc + u* + h n): their phases e^{i Re aX x} by products outward from n = 0, exact
// every kPhaseRestart-th, only the decay e^{-Im aX x} by exp. phase[n1 - 1 + n], |n| < n1.
// step = cutoff_step(f, x), from the tail sample (the geometry's, shared by the phases).
[[gnu::always_inline]] inline void cutoff_phases(const Flow& f, double x, cplx step, cplx* phase)
{
    const int c = f.n1 - 1;
    const double rate0 = ((f.kc + f.ustar) * f.sx + f.M * f.M * f.cx * f.cx * f.lam) / f.a2;
    const double rate1 = f.h * f.sx / f.a2;
    const cplx back = std::conj(step);
    for (int k = 0; k <= c; ++k) {
        if (k == 0) {
            phase[c] = std::polar(1.0, rate0 * x);
        } else if (k % kPhaseRestart == 0) {
            phase[c + k] = std::polar(1.0, (rate0 + k * rate1) * x);
            phase[c - k] = std::polar(1.0, (rate0 - k * rate1) * x);
        } else {
            phase[c + k] = times(phase[c + k - 1], step);
            phase[c - k] = times(phase[c - k + 1], back);
        }
    }
}

// The explicit modes' part of Kr(x) on side (0: x > 0, 1: x < 0).
[[gnu::always_inline]] inline cplx explicit_sum(const Flow& f, double x, int side, cplx step)
{
    // one buffer per thread, grown to the largest mode count seen (not zeroed per sample:
    // cutoff_phases writes every entry)
    static thread_local std::vector<cplx> buffer;
    if (buffer.size() < f.modes.size()) buffer.resize(f.modes.size());
    cplx* phase = buffer.data();
    cutoff_phases(f, x, step, phase);
    cplx sum = 0.0;
    for (size_t i = 0; i < f.modes.size(); ++i) {
        const Mode& m = f.modes[i];
        if (m.limit) {
            // gam = 0: [f(k+-) - f(k0)]/(k+ - k-) -> +-f'(k0)/2; the rank-one part is
            // bordered, or zero (k = 0 double root at M = 0)
            cplx v0, d0;
            fk(f, m.kap, m.k0, x, v0, d0);
            sum += (side == 0 ? 0.5 : -0.5) * d0 / f.s;
            continue;
        }
        if (m.bordered) {
            cplx vk, dk, v0, d0;
            fk(f, m.kap, side == 0 ? m.kp : m.km, x, vk, dk);
            fk(f, m.kap, m.k0, x, v0, d0);
            sum += (vk - v0) / ((m.kp - m.km) * f.s);
            continue;
        }
        const cplx z = m.iax[side] * x;
        if (m.gam.imag() == 0.0)
            sum += times(m.amp[side], std::exp(z.real()) * phase[i]);
        else
            sum += m.amp[side] * std::polar(std::exp(z.real()), z.imag());
    }
    return sum;
}

// Horner steps d = dhi down to 4 G0 of the tail weights' chains (weighted_tail) on the
// vectors G0 and up: chain j has degree j, so the lanes below G0's have not started at these
// powers. Constant bounds: the loops unroll and the vectors stay in registers.
constexpr int kWeightVectors = kWeightLanes / 4;
using WeightRows = double[kTailOrder + 1][kWeightLanes];
template <int G0>
[[gnu::always_inline]] inline void horner_steps(const WeightRows& cr, const WeightRows& ci, int dhi,
                                                double y, Lanes4* fr, Lanes4* fi)
{
    for (int d = dhi; d >= 4 * G0; --d)
        for (int g = G0; g < kWeightVectors; ++g) {
            Lanes4 c_re, c_im;
            std::memcpy(&c_re, &cr[d][4 * g], sizeof c_re);
            std::memcpy(&c_im, &ci[d][4 * g], sizeof c_im);
            fr[g] = fr[g] * y + c_re;
            fi[g] = fi[g] * y + c_im;
        }
}

// sum_j F_j(y) h^-j S_j, the tail of direction si weighted by the phase's own F_j(y) =
// sum_k a_k e_{j-k}(y) (e_n the coefficients of exp(y eps(v)) in v): the jt + 1 Horner chains
// in y side by side, four lanes to a vector (Flow::fyr/fyi, zero for d > j and j > jt). A lane
// not yet started holds +0 and would stay +0 if stepped (0 y + 0), so skipping it keeps the
// bits of stepping every lane at every power.
[[gnu::always_inline]] inline cplx weighted_tail(const Flow& f, int side, int si, double y,
                                                 const cplx S[])
{
    static_assert(kTailOrder / 4 == 4 && kWeightVectors == 5, "horner blocks below");
    Lanes4 fr[kWeightVectors] = {}, fi[kWeightVectors] = {};
    const WeightRows& cr = f.fyr[side][si];
    const WeightRows& ci = f.fyi[side][si];
    switch (f.jt / 4) {  // the top block first, then each block below it
        case 4: horner_steps<4>(cr, ci, f.jt, y, fr, fi); [[fallthrough]];
        case 3: horner_steps<3>(cr, ci, std::min(f.jt, 15), y, fr, fi); [[fallthrough]];
        case 2: horner_steps<2>(cr, ci, std::min(f.jt, 11), y, fr, fi); [[fallthrough]];
        case 1: horner_steps<1>(cr, ci, std::min(f.jt, 7), y, fr, fi); [[fallthrough]];
        default: horner_steps<0>(cr, ci, std::min(f.jt, 3), y, fr, fi);
    }
    double wr[kWeightLanes], wi[kWeightLanes];
    std::memcpy(wr, fr, sizeof wr);
    std::memcpy(wi, fi, sizeof wi);
    cplx acc = 0.0;
    for (int j = 0; j <= f.jt; ++j) acc += times(cplx(wr[j], wi[j]), f.hpow[j] * S[j]);
    return acc;
}

// The tail's sum over N >= n1 in direction si at x (without the factor e^{i psi}/s) from the
// direction's sample ts (tail_sample): its pole part -1/w in *pole when separate (0
// otherwise), *log_kept whether its log|x| part stayed in.
[[gnu::always_inline]] inline cplx tail_direction(const Flow& f, int side, int si,
                                                  const TailSample& ts, double y, cplx* pole,
                                                  bool* log_kept)
{
    *pole = ts.pole;
    *log_kept = ts.log_kept;
    return weighted_tail(f, side, si, y, ts.s);
}

}  // namespace

// P(x), the coefficient of log|x| in K(x), x != 0: the log(-w) parts
// -w^{j-1}/(j-1)! of Li_j in the tail, with its weights.
MF_SIMD_CLONES cplx log_coefficient(const Flow& f, double x)
{
    const int side = x > 0.0 ? 0 : 1;
    const double t = f.sx * x / f.a2, y = f.cx * f.bm * std::abs(x) / f.a2;
    // e^{i u* zeta_sigma} = e^{-sigma u* y} e^{i u* t}: one angle for both directions
    const double ut = f.ustar * t, cu = std::cos(ut), su = std::sin(ut);
    cplx sum = 0.0;
    for (int si = 0; si < 2; ++si) {
        const double sigma = si == 0 ? 1.0 : -1.0;
        const double r = std::exp(-(f.ustar * (sigma * y)));
        sum += cplx(r * cu, r * su) * poly_at(f.lsplit[side][si], x);
    }
    return exp_polar(kI * (f.phi * x)) * sum / f.s;
}

// kernel_regular for a fixed keep_direct_log (the common case compiles without the flag).
template <bool Keep>
[[gnu::always_inline]] inline cplx kernel_regular_fixed(const Flow& f, double x, cplx* logc_out,
                                                        const TailSample* ts)
{
    const int side = x > 0.0 ? 0 : 1;
    const double t = f.sx * x / f.a2, y = f.cx * f.bm * std::abs(x) / f.a2;
    cplx sum = explicit_sum(f, x, side, ts[0].step);
    cplx polecoef = 0.0;
    cplx polereg = 0.0;
    cplx logc = 0.0;
    // psi = phi x + u* zeta_sigma: Re psi is the same in both directions, Im psi = sigma u* y,
    // so e^{i psi/2} = e^{-Im psi/2} e^{i a} and sin(psi/2) = sin a cosh b + i cos a sinh b
    // (a = Re psi/2, b = Im psi/2) share one sine and cosine of a (the products glibc's complex
    // exp and sin form from them)
    const double a = 0.5 * (f.phi * x + f.ustar * t), ca = std::cos(a), sa = std::sin(a);
    for (int si = 0; si < 2; ++si) {
        const double sigma = si == 0 ? 1.0 : -1.0;
        cplx pole;
        bool log_kept;
        const cplx acc = tail_direction(f, side, si, ts[si], y, &pole, &log_kept);
        const double b = 0.5 * (f.ustar * (sigma * y)), r = std::exp(-b);
        const cplx ehalf(r * ca, r * sa);
        const cplx epsi = times(ehalf, ehalf);
        sum += times(epsi, acc) / f.s;
        if (!log_kept) logc += times(epsi, poly_at(f.lsplit[side][si], x)) / f.s;
        if (pole != 0.0) {
            // (1/s) e^{i psi} F0 (-1/w) = p/x e^{i psi}, p = -(1/s) F0 x/w (constant)
            const cplx p = f.ta[side][si][0] * pole * x / f.s;
            polecoef += p;
            polereg += p * ehalf * 2.0 * kI * cplx(std::cosh(b) * sa, std::sinh(b) * ca) / x;
        }
    }
    if (polecoef != 0.0) {
        if (std::norm(polecoef - f.c0) > kPoleCheck * std::norm(f.c0))
            throw NumericalFailure("smith: Cauchy coefficient of the modal tail is inconsistent");
        sum += polereg;
    } else {
        sum -= f.c0 / x;
    }
    if (x > 0.0) sum += f.rv * exp_polar(-kI * (f.lam * x));
    *logc_out = logc;
    return sum;
}

// kernel_regular without a table: the two directions' samples made here (the same bits).
[[gnu::noinline]] cplx kernel_regular_own(const Flow& f, double x, cplx* logc_out, bool keep)
{
    TailSample own[2];
    for (int si = 0; si < 2; ++si) own[si] = tail_sample(f, x, si, keep);
    return keep ? kernel_regular_fixed<true>(f, x, logc_out, own)
                : kernel_regular_fixed<false>(f, x, logc_out, own);
}

MF_SIMD_CLONES cplx kernel_regular(const Flow& f, double x, cplx* logc_out, bool keep_direct_log,
                                   const TailSample* ts)
{
    if (!ts) return kernel_regular_own(f, x, logc_out, keep_direct_log);
    return keep_direct_log ? kernel_regular_fixed<true>(f, x, logc_out, ts)
                           : kernel_regular_fixed<false>(f, x, logc_out, ts);
}

namespace {

// Taylor coefficients p_0..p_m of the side-0 log coefficient P(x) = (1/s) e^{i phi x}
// sum_sigma e^{i u* zeta_sigma(x)} lpoly_sigma(x), zeta_sigma = x (sx/a2 + i sigma yc): each
// exponential's series times the polynomial, exactly.
std::vector<cplx> log_taylor(const Flow& f, int m)
{
    std::vector<cplx> p(size_t(m + 1), 0.0);
    for (int si = 0; si < 2; ++si) {
        const double sigma = si == 0 ? 1.0 : -1.0;
        const cplx rate = kI * (f.phi + f.ustar * cplx(f.sx / f.a2, sigma * f.yc[0]));
        const std::vector<cplx>& L = f.lpoly[0][si];
        std::vector<cplx> e(size_t(m + 1));
        e[0] = 1.0;
        for (int k = 1; k <= m; ++k) e[size_t(k)] = e[size_t(k - 1)] * rate / double(k);
        for (int k = 0; k <= m; ++k)
            for (int j = 0; j <= k && j < int(L.size()); ++j)
                p[size_t(k)] += e[size_t(k - j)] * L[size_t(j)] / f.s;
    }
    return p;
}

// max over [-1, 1] of |sum_k c_k T_k| bounded by sum (|Re c_k| + |Im c_k|).
double series_bound(const ChebSeries& s)
{
    double b = 0.0;
    for (const cplx& z : s.c) b += std::abs(z.real()) + std::abs(z.imag());
    return b;
}

// The log coefficient used in the split. The exact P(x) grows like e^{(rad + u*) |x|} (rad the
// tail's singular radius, up to about pi/s, or del at high M lam), while Kr stays moderate;
// where that growth exceeds kLogGrowth the split P log|x| + R would cancel digits (R = Kr -
// P log|x| to rounding of |P log|x||). Then P is replaced by its Taylor polynomial P_m about 0
// of the largest degree m >= kMinLogDegree whose coefficient sum stays below kLogGrowth |P(0)|
// (so at most 3 digits are lost): R = Kr - P_m log|x| differs from a smooth function by
// (P - P_m) log|x| = O(x^{m+1} log|x|) at the end x = 0 of each side, whose Chebyshev
// coefficients and Gauss errors fall like n^-(2m+2) (endpoint singularity); m = 1 already gives
// n^-4 times p_2 / (2n)^2 ... the fits resolve it with 81-243 points.
constexpr double kLogGrowth = 1e3;
constexpr int kMinLogDegree = 1;
ChebSeries split_log_coefficient(const Flow& f, bool* truncated)
{
    ChebSeries full = adaptive_fit([&](double x) { return log_coefficient(f, x); }, -1.0, 1.0);
    const double p0 = std::abs((f.lpoly[0][0][0] + f.lpoly[0][1][0]) / f.s);  // P(0)
    *truncated = false;
    if (series_bound(full) <= kLogGrowth * p0 || !(p0 > 0.0)) return full;
    *truncated = true;
    const std::vector<cplx> p = log_taylor(f, f.jt - 1);
    int m = kMinLogDegree;
    double sum = 0.0;
    for (int k = 0; k < int(p.size()); ++k) {
        sum += std::abs(p[size_t(k)]);
        if (sum > kLogGrowth * p0) break;
        m = std::max(m, k);
    }
    const std::vector<cplx> pm(p.begin(), p.begin() + std::min<size_t>(p.size(), size_t(m + 1)));
    const SplitPoly split(pm);
    return adaptive_fit([&](double x) { return poly_at(split, x); }, -1.0, 1.0);
}

}  // namespace

MF_SIMD_CLONES KernelFit fit_kernel(const Flow& f)
{
    KernelFit k;
    bool truncated = false;
    k.logc = split_log_coefficient(f, &truncated);
    const std::shared_ptr<SharedTail> tail = shared_tail(f, truncated);
    for (int side = 0; side < 2; ++side) {
        const double lo = side == 0 ? 0.0 : -1.0;
        k.reg[side] = adaptive_fit_indexed(
            [&](double x, int l, int i) {
                const TailSample* ts = shared_samples(*tail, f, l, side, i);
                // with a truncated P the direct sums keep their (large) log part: it is not
                // subtracted here only to be added back
                cplx lc;
                const cplx r = kernel_regular(f, x, &lc, truncated, ts);
                return r + (lc - k.logc(x)) * ts->log_ax;
            },
            lo, lo + 1.0);
    }
    return k;
}

}  // namespace smith_detail
}  // namespace mistflut
