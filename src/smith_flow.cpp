// Flow constants, explicit cascade modes and the modal tail's coefficients of Smith's kernel
// (see smith_kernel.hpp and docs/theory.md §4.3-§4.5).
//
// For each cascade mode kap_m = (beta + 2 pi m)/s write u = kap - kc; the modes are split at
// u = u* + h n (h = 2 pi/s, |u*| <= h/2) into explicit ones, |n| < n1, with exact amplitudes,
// and the tail |n| >= n1, whose amplitude times the decay e^{-(gam - |u|) y} is expanded in
// powers of v = 1/(h N) (Taylor coefficients by a Cauchy contour integral in v). The weight
// F_j(y) of v^j is a polynomial in y; the tail's sum over N is then sum_j F_j h^-j S_j with
// S_j a polylogarithm tail (smith_tail.cpp, shared by the phases of a cascade). On each side
// of x = 0, t, y and w are linear in x, so P's part of the tail is a polynomial in x, built
// here.
#include "smith_kernel.hpp"

#include <sstream>

namespace mistflut {
namespace smith_detail {

namespace {

// Tail order and start (tail_start). The expansion about u* converges within the singular
// radius rad (the branch points u = +-del, the poles of 1/(lam + aX)); its truncation after
// v^J is (rad/(h n1))^(J+1). When rad/h exceeds kWideRadius the order is lowered so that the
// long-double cancellation of the tail against the explicit modes, eps_ld (rad/h)^J, stays
// below kTailTarget, and n1 raised so the truncation is 10^-kTruncDigits.
constexpr double kWideRadius = 1.25;
constexpr double kTailTarget = 1e-11;
constexpr double kLongDoubleEps = 1.1e-19;  // 2^-63, rounded up
constexpr double kTruncDigits = 12.0;
constexpr int kMinTailOrder = 6;
// A mode is taken at the limit (gam = 0) when beta is within kLimitBeta of Eq. (4) and
// ||u| - del| < kLimitMode h (it is the resonant mode, not a neighbour).
constexpr double kLimitMode = 1e-3;
// A bordered mode whose rank-one amplitude G0 is below kNullG0 (1 + kap^2) carries nothing
// (aY = 0): it is left ordinary.
constexpr double kNullG0 = 1e-12;

// The contour points z_p = e^{2 pi i (p + 1/2)/kContour} and z_p^-k, k <= kTailOrder (by
// products, as the Taylor coefficients need them). Built once per process, immutable.
struct ContourTable {
    cplx z[kContour];
    double zr[kContour][kTailOrder + 1], zi[kContour][kTailOrder + 1];
    ContourTable()
    {
        for (int p = 0; p < kContour; ++p) {
            z[p] = std::polar(1.0, 2.0 * pi * (p + 0.5) / kContour);
            cplx zk = 1.0;
            const cplx zinv = std::conj(z[p]);
            for (int k = 0; k <= kTailOrder; ++k) {
                zr[p][k] = zk.real();
                zi[p][k] = zk.imag();
                zk *= zinv;
            }
        }
    }
};
const ContourTable& contour_table()
{
    static const ContourTable t;
    return t;
}

// Tail amplitude at complex v for side (0: x > 0, 1: x < 0) and sigma. The contour has
// 1e-5 < |v| < 10 (1/(h n1), h = 2 pi/s, 0.2 <= s <= 100), the amplitudes' denominators are of
// the order of the modes' wavenumbers: the plain quotients (over) are safe.
MF_SIMD_CLONES void tail_point(const Flow& f, cplx v, double sigma, cplx amp[2], cplx& eps)
{
    const cplx iv = over(1.0, v);
    const cplx absu = sigma * f.ustar + iv;  // continuation of |u|
    const cplx d2 = over(f.del * f.del, times(absu, absu));
    const cplx sq = std::sqrt(1.0 - d2);
    const cplx gam = times(absu, sq);
    eps = over(times(absu, d2), 1.0 + sq);
    const cplx kap = f.kc + f.ustar + sigma * iv;  // sigma = +-1: the bits of sigma / v
    cplx kp, km;
    roots(f, kap, gam, kp, km);
    for (int side = 0; side < 2; ++side) {
        const cplx k = side == 0 ? kp : km;
        const cplx ax = kap * f.sx + k * f.cx, ay = kap * f.cx - k * f.sx;
        amp[side] = over(times(ay, ay), times(2.0 * kI * f.bm * gam, f.lam + ax));
    }
}

// f.jt and f.n1 from the singular radius of the tail expansion in u about u*.
void tail_start(Flow& f)
{
    const cplx up1 = cplx(-f.lam * f.sx - f.kc, f.lam * f.cx);
    const cplx up2 = cplx(-f.lam * f.sx - f.kc, -f.lam * f.cx);
    double rad = std::max({std::abs(f.del - f.ustar), std::abs(-f.del - f.ustar), std::abs(f.ustar),
                           std::abs(up1 - f.ustar), std::abs(up2 - f.ustar)});
    const double rh = rad / f.h;
    double ratio = kTailRatio;
    if (rh > kWideRadius) {
        const double lr = std::log(rh);
        f.jt = std::max(kMinTailOrder,
                        std::min(kTailOrder, int(std::log(kTailTarget / kLongDoubleEps) / lr)));
        ratio = std::max(kTailRatio, std::pow(10.0, kTruncDigits / (f.jt + 1)));
    }
    f.n1 = std::max(2, int(std::ceil(ratio * rh)));
}

// Explicit mode n (u = u* + h n): roots, and either its amplitudes, or bordering, or the limit.
Mode explicit_mode(Flow& f, int n, bool at_limit)
{
    Mode m;
    m.u = f.ustar + f.h * n;
    m.kap = f.kc + m.u;
    m.gam = causal_gamma(f, m.u, m.kap);
    if (at_limit && std::abs(std::abs(m.u) - f.del) < kLimitMode * f.h) {
        m.limit = true;
        m.gam = 0.0;
        f.near_resonance = true;
    }
    roots(f, m.kap, m.gam, m.kp, m.km);
    if (std::abs(m.gam) < kBorderGam * std::min(1.0, f.h)) {
        m.k0 = 0.5 * (m.kp + m.km);
        m.ax0 = m.kap * f.sx + m.k0 * f.cx;
        const cplx ay0 = m.kap * f.cx - m.k0 * f.sx;
        m.g0 = ay0 * ay0 / (f.a2 * (f.lam + m.ax0));
        if (std::abs(m.g0) > kNullG0 * (1.0 + m.kap * m.kap)) {
            m.bordered = true;
            f.border.push_back(int(f.modes.size()));
        }
    }
    if (std::abs(m.gam) == 0.0) {
        // a double root k+ = k-: Eq. (4), or k = 0 at M = 0 (kap = 0)
        m.limit = true;
        m.k0 = 0.5 * (m.kp + m.km);
    }
    if (!m.limit && !m.bordered)
        for (int side = 0; side < 2; ++side) {
            const cplx k = side == 0 ? m.kp : m.km;
            const cplx ax = m.kap * f.sx + k * f.cx, ay = m.kap * f.cx - k * f.sx;
            m.amp[side] = ay * ay / (f.a2 * (f.lam + ax) * (m.kp - m.km) * f.s);
            m.iax[side] = kI * ax;
        }
    return m;
}

// f.modes, f.border, f.near_resonance: the explicit modes |n| < n1.
void explicit_modes(Flow& f)
{
    const double b_plus = reduce_2pi(f.s * (f.kc + f.del)),
                 b_minus = reduce_2pi(f.s * (f.kc - f.del));
    auto dist = [](double a1, double b1) {
        const double d = std::abs(reduce_2pi(a1 - b1));
        return std::min(d, 2.0 * pi - d);
    };
    const bool at_limit = f.M > 0.0 &&
        (dist(f.beta, b_plus) < kLimitBeta || dist(f.beta, b_minus) < kLimitBeta);
    for (int n = -(f.n1 - 1); n <= f.n1 - 1; ++n) f.modes.push_back(explicit_mode(f, n, at_limit));
}

// f.ta, f.te, f.fy for tail direction sigma (si = 0: +, 1: -): the Taylor coefficients of the
// amplitudes and of eps from a Cauchy contour of radius 1/(h n1), then the weights F_j(y).
MF_SIMD_CLONES void tail_coefficients(Flow& f, int si)
{
    const double rho = 1.0 / (f.h * f.n1);
    const ContourTable& ct = contour_table();
    const double sigma = si == 0 ? 1.0 : -1.0;
    double sr[3][kTailOrder + 1] = {}, sim[3][kTailOrder + 1] = {};  // amp[0], amp[1], eps
    for (int p = 0; p < kContour; ++p) {
        cplx v[3];
        tail_point(f, rho * ct.z[p], sigma, v, v[2]);
        for (int q = 0; q < 3; ++q) {
            const double vr = v[q].real(), vi = v[q].imag();
            for (int k = 0; k <= kTailOrder; ++k) {
                sr[q][k] += vr * ct.zr[p][k] - vi * ct.zi[p][k];
                sim[q][k] += vr * ct.zi[p][k] + vi * ct.zr[p][k];
            }
        }
    }
    cplx acc_a[2][kTailOrder + 1], acc_e[kTailOrder + 1];
    for (int k = 0; k <= kTailOrder; ++k) {
        acc_a[0][k] = cplx(sr[0][k], sim[0][k]);
        acc_a[1][k] = cplx(sr[1][k], sim[1][k]);
        acc_e[k] = cplx(sr[2][k], sim[2][k]);
    }
    double rk = 1.0;
    for (int k = 0; k <= kTailOrder; ++k) {
        for (int side = 0; side < 2; ++side) f.ta[side][si][k] = acc_a[side][k] / (kContour * rk);
        f.te[si][k] = acc_e[k] / (kContour * rk);
        rk *= rho;
    }
    f.te[si][0] = 0.0;
    // e_n(y), the coefficients of exp(y eps(v)) in v, as polynomials in y:
    // e_n = (y/n) sum_k k eps_k e_{n-k}; then F_j = sum_k a_k e_{j-k}
    cplx E[kTailOrder + 1][kTailOrder + 1] = {};
    E[0][0] = 1.0;
    for (int n = 1; n <= f.jt; ++n) {
        for (int k = 1; k <= n; ++k)
            for (int d = 1; d <= n - k + 1; ++d)
                E[n][d] += times(double(k) * f.te[si][k], E[n - k][d - 1]);
        for (int d = 1; d <= n; ++d) E[n][d] /= double(n);
    }
    for (int side = 0; side < 2; ++side)
        for (int d = 0; d <= kTailOrder; ++d)
            for (int j = 0; j < kWeightLanes; ++j) {
                cplx acc = 0.0;  // zero where no term: d > j or j > jt
                if (j <= f.jt && d <= j)
                    for (int k = 0; k <= j - d; ++k) acc += times(f.ta[side][si][k], E[j - k][d]);
                f.fyr[side][si][d][j] = acc.real();
                f.fyi[side][si][d][j] = acc.imag();
            }
}

// One side and sigma of the tail as polynomials in x: a[j][d] = F_j's coefficient d yc^d (the
// coefficients of F_j in x) and wk[k] = wc^k/k!, w = wc x.
struct TailInX {
    cplx a[kTailOrder + 1][kTailOrder + 1];
    cplx wk[kTailOrder + 1];
};

[[gnu::always_inline]] inline void tail_in_x(const Flow& f, int side, int si, TailInX& t)
{
    const double sigma = si == 0 ? 1.0 : -1.0;
    const cplx wc = kI * sigma * f.h * cplx(f.sx / f.a2, sigma * f.yc[side]);
    for (int j = 0; j <= f.jt; ++j) {
        double yd = 1.0;
        for (int d = 0; d <= j; ++d) {
            t.a[j][d] = cplx(f.fyr[side][si][d][j], f.fyi[side][si][d][j]) * yd;
            yd *= f.yc[side];
        }
    }
    t.wk[0] = 1.0;
    for (int k = 1; k <= f.jt; ++k) t.wk[k] = t.wk[k - 1] * wc / double(k);
}

// lpoly: P's part -sum_{j>=1} F_j h^-j w^{j-1}/(j-1)!.
[[gnu::always_inline]] inline void log_polynomial(const Flow& f, const TailInX& t,
                                                  std::vector<cplx>& L)
{
    const int J = f.jt;
    L.assign(size_t(2 * J), 0.0);
    for (int j = 1; j <= J; ++j)
        for (int d = 0; d <= j; ++d) L[size_t(d + j - 1)] -= t.a[j][d] * (f.hpow[j] * t.wk[j - 1]);
}

// Flow::yc and lpoly from the tail weights fy. On side 0 (x > 0) w = i sigma h t - h y, on
// side 1 (x < 0) |x| = -x, both linear in x.
MF_SIMD_CLONES void tail_polynomials(Flow& f)
{
    TailInX t;
    for (int side = 0; side < 2; ++side) {
        const double sg = side == 0 ? 1.0 : -1.0;
        f.yc[side] = sg * f.cx * f.bm / f.a2;
        for (int si = 0; si < 2; ++si) {
            tail_in_x(f, side, si, t);
            log_polynomial(f, t, f.lpoly[side][si]);
            f.lsplit[side][si] = SplitPoly(f.lpoly[side][si]);
        }
    }
}

}  // namespace

const KernelZeta& zeta()
{
    static const KernelZeta t;
    return t;
}

std::string phase_text(double beta)
{
    std::ostringstream o;
    o.precision(10);
    o << "beta = " << beta << " rad (" << beta * 180.0 / pi << " deg)";
    return o.str();
}

double reduce_2pi(double b)
{
    double r = std::fmod(b, 2.0 * pi);
    if (r < 0.0) r += 2.0 * pi;
    return r;
}

cplx causal_gamma(const Flow& f, double u, double kap)
{
    const double g2 = u * u - f.del * f.del;
    if (g2 >= 0.0) return std::sqrt(g2);
    const double sg = (f.lam + kap * f.sx) >= 0.0 ? 1.0 : -1.0;
    return kI * (std::sqrt(-g2) * sg);
}

void roots(const Flow& f, cplx kap, cplx gam, cplx& kp, cplx& km)
{
    const cplx mid = f.M * f.M * f.cx * (f.lam + kap * f.sx) / f.a2;
    const cplx d = kI * f.bm * gam / f.a2;
    kp = mid + d;
    km = mid - d;
}

void fk(const Flow& f, cplx kap, cplx k, double x, cplx& val, cplx& der)
{
    const cplx ax = kap * f.sx + k * f.cx, ay = kap * f.cx - k * f.sx;
    const cplx den = f.a2 * (f.lam + ax);
    const cplx e = std::exp(kI * ax * x);
    val = ay * ay * e / den;
    der = (-2.0 * f.sx * ay + ay * ay * (kI * f.cx * x - f.cx / (f.lam + ax))) * e / den;
}

Flow flow_constants(const Cascade& c, double beta_in)
{
    Flow f;
    f.s = c.gap_chord;
    f.sx = std::sin(c.stagger_xi);
    f.cx = std::cos(c.stagger_xi);
    f.M = c.mach;
    f.lam = c.reduced_frequency;
    f.beta = reduce_2pi(beta_in);
    f.a2 = 1.0 - f.M * f.M * f.cx * f.cx;
    f.bm = std::sqrt(1.0 - f.M * f.M);
    f.kc = f.M * f.M * f.lam * f.sx / (f.bm * f.bm);
    f.del = f.M * f.lam * std::sqrt(f.a2) / (f.bm * f.bm);
    f.phi = f.M * f.M * f.lam / (f.bm * f.bm);
    f.h = 2.0 * pi / f.s;
    f.rs = 1.0 / f.s;
    f.hpow[0] = 1.0;
    for (int j = 1; j <= kTailOrder; ++j) f.hpow[j] = f.hpow[j - 1] / f.h;
    f.c0 = -f.bm / (2.0 * pi);
    // u* = residue of u_m = (beta + 2 pi m)/s - kc nearest zero
    double r = std::fmod(f.beta - f.kc * f.s, 2.0 * pi);
    if (r > pi) r -= 2.0 * pi;
    if (r <= -pi) r += 2.0 * pi;
    f.ustar = r / f.s;
    // wakes
    const double a = f.s * f.lam * f.cx, ea = std::exp(-a);
    const double cb = std::cos(f.beta + f.s * f.lam * f.sx);
    f.rv = -0.5 * f.lam * (1.0 - ea * ea) / (1.0 + ea * ea - 2.0 * ea * cb);
    return f;
}

Flow make_flow(const Cascade& c, double beta)
{
    Flow f = flow_constants(c, beta);
    tail_start(f);
    explicit_modes(f);
    for (int si = 0; si < 2; ++si) tail_coefficients(f, si);
    tail_polynomials(f);
    return f;
}

}  // namespace smith_detail
}  // namespace mistflut
