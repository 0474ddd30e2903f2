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

#include <stdexcept>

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
    const double rate1 = cutoff_rate(f);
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

// The parts of Kr at x that are fixed by |x| or change sign with x, made at |x| for a point,
// or once for a point and its mirror -x (kernel_regular_pair): at -x the even ones are the
// same and the odd ones the negation or the conjugate of their values at |x|, bit for bit (the
// angles at -x are exact negations, glibc's sin is odd and cos even, y and so e^{-b}, cosh b
// and sinh b do not change, and conjugation commutes with the products).
struct MirrorParts {
    const cplx* phase = nullptr;    // cut-off modes' phases e^{i Re aX |x|} (cutoff_phases)
    const double* decay = nullptr;  // e^{Re(i aX+) |x|} of the ordinary cut-off modes
    double y = 0.0;                 // y(|x|), even
    double ca = 0.0, sa = 0.0;      // cos a, sin a at |x|, a = (phi x + u* t)/2 odd
    double b[2] = {};               // b_sigma = u* sigma y/2 = Im psi/2, even
    double r[2] = {};               // e^{-b_sigma}
    double ch[2] = {}, sh[2] = {};  // cosh, sinh of b_sigma once a pole asks (have_hyp)
    bool have_hyp[2] = {};
};

// MirrorParts at ax = |x| > 0, step = cutoff_step(f, ax). The buffers are the thread's, valid
// until its next call.
[[gnu::always_inline]] inline void mirror_parts(const Flow& f, double ax, cplx step,
                                                MirrorParts& mp)
{
    // one buffer each per thread, grown to the largest mode count seen (not zeroed per sample:
    // cutoff_phases writes every entry, and decay is read only where written)
    static thread_local std::vector<cplx> phase;
    static thread_local std::vector<double> decay;
    if (phase.size() < f.modes.size()) {
        phase.resize(f.modes.size());
        decay.resize(f.modes.size());
    }
    cutoff_phases(f, ax, step, phase.data());
    for (size_t i = 0; i < f.modes.size(); ++i) {
        const Mode& m = f.modes[i];
        if (!m.limit && !m.bordered && m.gam.imag() == 0.0)
            decay[i] = std::exp((m.iax[0] * ax).real());
    }
    mp.phase = phase.data();
    mp.decay = decay.data();
    double t;
    mode_coordinates(f, ax, t, mp.y);
    const double a = 0.5 * (f.phi * ax + f.ustar * t);
    mp.ca = std::cos(a);
    mp.sa = std::sin(a);
    for (int si = 0; si < 2; ++si) {
        const double sigma = si == 0 ? 1.0 : -1.0;
        mp.b[si] = 0.5 * (f.ustar * (sigma * mp.y));
        mp.r[si] = std::exp(-mp.b[si]);
    }
}

// The explicit modes' part of Kr(x) on side (0: x > 0, 1: x < 0): the cut-off modes from the
// mirror parts (their decay the same on both sides, their phase conjugated at x < 0), the
// others (propagating, bordered, at the limit) at x itself.
[[gnu::always_inline]] inline cplx explicit_sum(const Flow& f, double x, int side,
                                                const MirrorParts& mp)
{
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
        if (m.gam.imag() == 0.0) {
            const cplx ph = side == 0 ? mp.phase[i] : std::conj(mp.phase[i]);
            sum += times(m.amp[side], mp.decay[i] * ph);
        } else {
            const cplx z = m.iax[side] * x;
            sum += m.amp[side] * std::polar(std::exp(z.real()), z.imag());
        }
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
                                                 const cplx hs[])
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
    for (int j = 0; j <= f.jt; ++j) acc += times(cplx(wr[j], wi[j]), hs[j]);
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
    return weighted_tail(f, side, si, y, ts.hs);
}

// Kr(x) on x's side from its mirror parts mp (made at |x|) and tail samples ts, for a fixed
// keep_direct_log (the common case compiles without the flag).
template <bool Keep>
[[gnu::always_inline]] inline cplx kernel_regular_fixed(const Flow& f, double x, cplx* logc_out,
                                                        const TailSample* ts, MirrorParts& mp)
{
    const int side = x > 0.0 ? 0 : 1;
    cplx sum = explicit_sum(f, x, side, mp);
    cplx polecoef = 0.0;
    cplx polereg = 0.0;
    cplx tail = 0.0, logc = 0.0;  // both directions, then times 1/s
    const double rx = 1.0 / x;
    // psi = phi x + u* zeta_sigma: Re psi is the same in both directions, Im psi = sigma u* y,
    // so e^{i psi/2} = e^{-Im psi/2} e^{i a} and sin(psi/2) = sin a cosh b + i cos a sinh b
    // (a = Re psi/2, b = Im psi/2) share one sine and cosine of a (the products glibc's complex
    // exp and sin form from them)
    const double ca = mp.ca, sa = side == 0 ? mp.sa : -mp.sa;
    for (int si = 0; si < 2; ++si) {
        cplx pole;
        bool log_kept;
        const cplx acc = tail_direction(f, side, si, ts[si], mp.y, &pole, &log_kept);
        const cplx ehalf(mp.r[si] * ca, mp.r[si] * sa);
        const cplx epsi = times(ehalf, ehalf);
        tail += times(epsi, acc);
        if (!log_kept) logc += times(epsi, poly_at(f.lsplit[side][si], x));
        if (pole != 0.0) {
            // (1/s) e^{i psi} F0 (-1/w) = p/x e^{i psi}, p = -(1/s) F0 x/w (constant)
            const cplx p = f.ta[side][si][0] * pole * (x * f.rs);
            polecoef += p;
            if (!mp.have_hyp[si]) {
                mp.ch[si] = std::cosh(mp.b[si]);
                mp.sh[si] = std::sinh(mp.b[si]);
                mp.have_hyp[si] = true;
            }
            polereg += p * ehalf * 2.0 * kI * cplx(mp.ch[si] * sa, mp.sh[si] * ca) * rx;
        }
    }
    sum += tail * f.rs;
    logc *= f.rs;
    if (polecoef != 0.0) {
        if (std::norm(polecoef - f.c0) > kPoleCheck * std::norm(f.c0))
            throw NumericalFailure("smith: Cauchy coefficient of the modal tail is inconsistent");
        sum += polereg;
    } else {
        sum -= f.c0 * rx;
    }
    if (x > 0.0) sum += f.rv * exp_polar(-kI * (f.lam * x));
    *logc_out = logc;
    return sum;
}

// Kr at x from the samples ts at x (step: ts[0].step is the step at x, conjugated to |x|).
[[gnu::always_inline]] inline cplx kernel_regular_at(const Flow& f, double x, cplx* logc_out,
                                                     bool keep, const TailSample* ts)
{
    MirrorParts mp;
    const cplx step = x > 0.0 ? ts[0].step : std::conj(ts[0].step);
    mirror_parts(f, std::abs(x), step, mp);
    return keep ? kernel_regular_fixed<true>(f, x, logc_out, ts, mp)
                : kernel_regular_fixed<false>(f, x, logc_out, ts, mp);
}

// kernel_regular without a table: the two directions' samples made here (the same bits).
[[gnu::noinline]] cplx kernel_regular_own(const Flow& f, double x, cplx* logc_out, bool keep)
{
    TailSample own[2];
    for (int si = 0; si < 2; ++si) own[si] = tail_sample(f, x, si, keep);
    return kernel_regular_at(f, x, logc_out, keep, own);
}

// P at x on side from the mirror-even parts at |x|: cos and sin of u* t and of phi x at |x|
// (the sines change sign with x) and e^{-sigma u* y}.
[[gnu::always_inline]] inline cplx log_coefficient_side(const Flow& f, double x, int side,
                                                        const double cs[4], const double r[2])
{
    const double sg = side == 0 ? 1.0 : -1.0;
    cplx sum = 0.0;
    for (int si = 0; si < 2; ++si)
        sum += cplx(r[si] * cs[0], r[si] * (sg * cs[1])) * poly_at(f.lsplit[side][si], x);
    return cplx(cs[2], sg * cs[3]) * sum * f.rs;
}

// The parts of P at ax = |x| shared by x and -x (see MirrorParts).
[[gnu::always_inline]] inline void log_coefficient_parts(const Flow& f, double ax, double cs[4],
                                                         double r[2])
{
    double t, y;
    mode_coordinates(f, ax, t, y);
    // e^{i u* zeta_sigma} = e^{-sigma u* y} e^{i u* t}: one angle for both directions
    const double ut = f.ustar * t;
    cs[0] = std::cos(ut);
    cs[1] = std::sin(ut);
    // e^{i phi x} as exp_polar(i phi x): polar(e^0, phi x)
    const cplx iphx = kI * (f.phi * ax);
    const cplx e = exp_polar(iphx);
    cs[2] = e.real();
    cs[3] = e.imag();
    for (int si = 0; si < 2; ++si) {
        const double sigma = si == 0 ? 1.0 : -1.0;
        r[si] = std::exp(-(f.ustar * (sigma * y)));
    }
}

}  // namespace

// P(x), the coefficient of log|x| in K(x), x != 0: the log(-w) parts
// -w^{j-1}/(j-1)! of Li_j in the tail, with its weights.
MF_SIMD_CLONES cplx log_coefficient(const Flow& f, double x)
{
    double cs[4], r[2];
    log_coefficient_parts(f, std::abs(x), cs, r);
    return log_coefficient_side(f, x, x > 0.0 ? 0 : 1, cs, r);
}

MF_SIMD_CLONES void log_coefficient_pair(const Flow& f, double ax, cplx p[2])
{
    double cs[4], r[2];
    log_coefficient_parts(f, ax, cs, r);
    p[0] = log_coefficient_side(f, ax, 0, cs, r);
    p[1] = log_coefficient_side(f, -ax, 1, cs, r);
}

MF_SIMD_CLONES cplx kernel_regular(const Flow& f, double x, cplx* logc_out, bool keep_direct_log,
                                   const TailSample* ts)
{
    if (!ts) return kernel_regular_own(f, x, logc_out, keep_direct_log);
    return kernel_regular_at(f, x, logc_out, keep_direct_log, ts);
}

MF_SIMD_CLONES void kernel_regular_pair(const Flow& f, double ax, bool keep_direct_log,
                                        const TailSample* ts_plus, const TailSample* ts_minus,
                                        cplx kr[2], cplx logc[2])
{
    MirrorParts mp;
    mirror_parts(f, ax, ts_plus[0].step, mp);
    if (keep_direct_log) {
        kr[0] = kernel_regular_fixed<true>(f, ax, &logc[0], ts_plus, mp);
        kr[1] = kernel_regular_fixed<true>(f, -ax, &logc[1], ts_minus, mp);
    } else {
        kr[0] = kernel_regular_fixed<false>(f, ax, &logc[0], ts_plus, mp);
        kr[1] = kernel_regular_fixed<false>(f, -ax, &logc[1], ts_minus, mp);
    }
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
ChebSeries split_log_coefficient(const Flow& f, bool* truncated, double tol)
{
    // point n - 1 - k of a level is point k mirrored: both made together (log_coefficient_pair)
    std::vector<cplx> mirrored[kFitLevels];
    ChebSeries full = adaptive_fit_indexed(
        [&](double x, int l, int k) {
            const int n = fit_level(l).n;
            if (2 * k + 1 == n) return log_coefficient(f, x);  // x = 0, its own mirror
            if (2 * k + 1 > n) return mirrored[l][size_t(k)];
            cplx p[2];
            log_coefficient_pair(f, x, p);
            mirrored[l].resize(size_t(n));
            mirrored[l][size_t(n - 1 - k)] = p[1];
            return p[0];
        },
        -1.0, 1.0, tol);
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
    return adaptive_fit([&](double x) { return poly_at(split, x); }, -1.0, 1.0, tol);
}

}  // namespace

MF_SIMD_CLONES KernelFit fit_kernel(const Flow& f, double tol)
{
    KernelFit k;
    bool truncated = false;
    k.logc = split_log_coefficient(f, &truncated, tol);
    const std::shared_ptr<SharedTail> tail = shared_tail(f, truncated);
    // R = Kr - (fitted P) log|x| at x from kernel_regular's Kr and P. With a truncated P the
    // direct sums keep their (large) log part: it is not subtracted here only to be added back.
    auto regular = [&](double x, cplx kr, cplx lc, const TailSample* ts) {
        return kr + (lc - k.logc(x)) * ts->log_ax;
    };
    // R's samples, at[l][side][k] for point k of the side's level l. Side 1's point n - 1 - k is
    // side 0's point k mirrored: a level side 0 asks for is made on both sides together
    // (kernel_regular_pair); one only side 1 asks for, on side 1 alone.
    std::vector<cplx> at[kFitLevels][2];
    auto make_level = [&](int l, bool both) {
        const FitLevel& level = fit_level(l);
        const int n = level.n;
        for (int sd = 0; sd < 2; ++sd) at[l][sd].assign(size_t(n), 0.0);
        for (int q = 0; q < n; ++q) {
            if (l > 0 && q % 3 == 1) continue;  // the level before's point
            const int m = n - 1 - q;            // side 1's mirror of side 0's point q
            const double xm = fit_point(level, -1.0, 0.0, m);
            const TailSample* t1 = shared_samples(*tail, f, l, 1, m);
            cplx kr[2], lc[2];
            if (both) {
                const double x = fit_point(level, 0.0, 1.0, q);
                if (xm != -x) throw std::logic_error("fit_kernel: fit points not mirrored");
                const TailSample* t0 = shared_samples(*tail, f, l, 0, q);
                kernel_regular_pair(f, x, truncated, t0, t1, kr, lc);
                at[l][0][size_t(q)] = regular(x, kr[0], lc[0], t0);
            } else {
                kr[1] = kernel_regular(f, xm, &lc[1], truncated, t1);
            }
            at[l][1][size_t(m)] = regular(xm, kr[1], lc[1], t1);
        }
    };
    for (int side = 0; side < 2; ++side) {
        const double lo = side == 0 ? 0.0 : -1.0;
        k.reg[side] = adaptive_fit_indexed(
            [&](double, int l, int i) {
                if (at[l][side].empty()) make_level(l, side == 0);
                return at[l][side][size_t(i)];
            },
            lo, lo + 1.0, tol);
    }
    return k;
}

}  // namespace smith_detail
}  // namespace mistflut
