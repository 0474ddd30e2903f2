// Forced response from one eigen-decomposition, located peaks, the tuned
// travelling wave and the amplification factor (forced.hpp; docs/theory.md §8.3).
#include "forced.hpp"

#include "failure.hpp"
#include "lapack.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace mistflut {

namespace {

bool finite(cplx v) { return std::isfinite(v.real()) && std::isfinite(v.imag()); }

// y += b d in real arithmetic (std::complex's operator* calls the C99
// Annex G routine for infinities and NaNs, several times slower; the values
// here are finite, checked where they are made).
inline void mac(cplx& y, cplx b, cplx d)
{
    y = cplx(y.real() + b.real() * d.real() - b.imag() * d.imag(),
             y.imag() + b.real() * d.imag() + b.imag() * d.real());
}

// 1/(1 - x lambda) as conj(t)/|t|^2 (t never zero or huge here: Im lambda != 0
// near a real x, and the compiler's general division guards against both).
cplx pole_factor(double x, cplx lambda)
{
    const double re = 1.0 - x * lambda.real(), im = -x * lambda.imag();
    const double n = re * re + im * im;
    return cplx(re / n, -im / n);
}

// zgeev with left and right vectors of a row-major D x D matrix; vl, vr
// column-major (vector j at j D).
void eigen_left_right(int n, const std::vector<cplx>& a_rowmajor, std::vector<cplx>& values,
                      std::vector<cplx>& vl, std::vector<cplx>& vr)
{
    const std::size_t nn = static_cast<std::size_t>(n);
    std::vector<cplx> a(nn * nn);
    for (std::size_t i = 0; i < nn; ++i)
        for (std::size_t j = 0; j < nn; ++j) a[i + j * nn] = a_rowmajor[i * nn + j];
    values.assign(nn, cplx(0.0, 0.0));
    vl.assign(nn * nn, cplx(0.0, 0.0));
    vr.assign(nn * nn, cplx(0.0, 0.0));
    std::vector<double> rwork(2 * nn);
    int lwork = -1, info = 0;
    cplx query(0.0, 0.0);
    zgeev_("V", "V", &n, a.data(), &n, values.data(), vl.data(), &n, vr.data(), &n, &query, &lwork,
           rwork.data(), &info, 1, 1);
    if (info != 0)
        throw NumericalFailure("forced response: zgeev workspace query info = " +
                               std::to_string(info));
    lwork = std::max(static_cast<int>(query.real()), 2 * n);
    std::vector<cplx> work(static_cast<std::size_t>(lwork));
    zgeev_("V", "V", &n, a.data(), &n, values.data(), vl.data(), &n, vr.data(), &n, work.data(),
           &lwork, rwork.data(), &info, 1, 1);
    if (info != 0) throw NumericalFailure("forced response: zgeev info = " + std::to_string(info));
}

// Solves the m x m system a x = b in place (row-major a) by Gaussian
// elimination with partial pivoting. Throws NumericalFailure when singular.
void solve_small(int m, std::vector<cplx>& a, std::vector<cplx>& b)
{
    for (int col = 0; col < m; ++col) {
        int piv = col;
        for (int i = col + 1; i < m; ++i)
            if (std::abs(a[i * m + col]) > std::abs(a[piv * m + col])) piv = i;
        if (!(std::abs(a[piv * m + col]) > 0.0))
            throw NumericalFailure(
                "forced response: left and right eigenvectors of a cluster "
                "are not independent (defective Z)");
        if (piv != col) {
            for (int j = 0; j < m; ++j) std::swap(a[col * m + j], a[piv * m + j]);
            std::swap(b[col], b[piv]);
        }
        for (int i = col + 1; i < m; ++i) {
            const cplx f = a[i * m + col] / a[col * m + col];
            for (int j = col; j < m; ++j) a[i * m + j] -= f * a[col * m + j];
            b[i] -= f * b[col];
        }
    }
    for (int i = m - 1; i >= 0; --i) {
        cplx s = b[i];
        for (int j = i + 1; j < m; ++j) s -= a[i * m + j] * b[j];
        b[i] = s / a[i * m + i];
    }
}

// c = V^-1 g cluster by cluster: c_G = (W_G^H V_G)^-1 W_G^H g.
std::vector<cplx> modal_coefficients(int n, const std::vector<cplx>& values,
                                     const std::vector<cplx>& vl, const std::vector<cplx>& vr,
                                     const std::vector<cplx>& g)
{
    double big = 0.0;
    for (const cplx& v : values) big = std::max(big, std::abs(v));
    const double tol = 1e-6 * big;
    std::vector<int> cluster(n, -1);
    std::vector<cplx> c(n);
    for (int j = 0; j < n; ++j) {
        if (cluster[j] >= 0) continue;
        std::vector<int> members;
        for (int i = j; i < n; ++i)
            if (cluster[i] < 0 && std::abs(values[i] - values[j]) <= tol) {
                cluster[i] = j;
                members.push_back(i);
            }
        const int m = static_cast<int>(members.size());
        std::vector<cplx> a(static_cast<std::size_t>(m) * m), rhs(m);
        for (int p = 0; p < m; ++p) {
            const cplx* w = &vl[static_cast<std::size_t>(members[p]) * n];
            for (int k = 0; k < n; ++k) rhs[p] += std::conj(w[k]) * g[k];
            for (int q = 0; q < m; ++q) {
                const cplx* v = &vr[static_cast<std::size_t>(members[q]) * n];
                cplx s(0.0, 0.0);
                for (int k = 0; k < n; ++k) s += std::conj(w[k]) * v[k];
                a[static_cast<std::size_t>(p) * m + q] = s;
            }
        }
        solve_small(m, a, rhs);
        for (int p = 0; p < m; ++p) c[members[p]] = rhs[p];
    }
    return c;
}

// 1/(1 - Omega^2 lambda_j) for every j.
std::vector<cplx> resolvent(const ModalResponse& r, double omega)
{
    std::vector<cplx> d(r.lambda.size());
    for (std::size_t j = 0; j < d.size(); ++j) d[j] = pole_factor(omega * omega, r.lambda[j]);
    return d;
}

// |y_k|^2 and its derivative with respect to Omega.
void amplitude2_and_slope(const ModalResponse& r, int k, double omega, double& a2, double& slope)
{
    const std::size_t dim = r.lambda.size();
    a2 = slope = 0.0;
    for (int m = 0; m < r.nmode; ++m) {
        const cplx* b = &r.b[(static_cast<std::size_t>(k) * r.nmode + m) * dim];
        cplx y(0.0, 0.0), dy(0.0, 0.0);
        for (std::size_t j = 0; j < dim; ++j) {
            const cplx d = pole_factor(omega * omega, r.lambda[j]);
            cplx bd(0.0, 0.0), dd(0.0, 0.0);
            mac(y, b[j], d);
            mac(bd, b[j], d);  // b_j d_j, then times 2 Omega lambda_j d_j
            mac(dd, 2.0 * omega * r.lambda[j], d);
            mac(dy, bd, dd);
        }
        a2 += std::norm(y);
        slope += 2.0 * (std::conj(y) * dy).real();
    }
}

double amplitude2(const ModalResponse& r, int k, double omega)
{
    double a2 = 0.0, slope = 0.0;
    amplitude2_and_slope(r, k, omega, a2, slope);
    return a2;
}

// The sample frequencies of rotor_peaks, ascending, in [lo, hi].
std::vector<double> peak_grid(const ModalResponse& r, double lo, double hi)
{
    std::vector<double> x;
    for (int i = 0; i <= 24; ++i) x.push_back(lo + (hi - lo) * i / 24.0);
    for (const cplx& l : r.lambda) {
        const cplx pole = std::sqrt(1.0 / l);  // Omega of the pole, Re > 0
        const double w = std::fabs(pole.real()), half = std::fabs(pole.imag());
        for (double v : {w - half, w, w + half})
            if (v > lo && v < hi) x.push_back(v);
    }
    std::sort(x.begin(), x.end());
    x.erase(std::unique(x.begin(), x.end()), x.end());
    return x;
}

// The maximum of |y_k| in [a, b] around a sampled local maximum. When the
// slope d|y_k|^2/dOmega is positive at a and negative at b, regula falsi
// (Illinois) on it to 1e-12 relative (it converges to a sign change from + to
// -, a local maximum); otherwise golden section to 1e-9 relative, then the better of it
// and the ends (a maximum at an end of the band).
BladePeak refine_peak(const AmplitudeSlope& f, int k, double a, double b)
{
    auto amplitude2 = [&](int blade, double x) {
        double a2 = 0.0, slope = 0.0;
        f(blade, x, a2, slope);
        return a2;
    };
    double fa = 0.0, sa = 0.0, fb = 0.0, sb = 0.0;
    f(k, a, fa, sa);
    f(k, b, fb, sb);
    if (sa > 0.0 && sb < 0.0) {
        // Illinois (regula falsi halving the retained end's slope): superlinear,
        // and the bracket [a, b] keeps slope + at a, - at b throughout.
        int side = 0;
        for (int it = 0; it < 200 && b - a > 1e-12 * b; ++it) {
            double x = b - sb * (b - a) / (sb - sa);
            if (!(x > a && x < b)) x = 0.5 * (a + b);
            double fx = 0.0, sx = 0.0;
            f(k, x, fx, sx);
            if (sx == 0.0) return BladePeak{x, std::sqrt(fx)};
            if (sx > 0.0) {
                a = x;
                sa = sx;
                if (side == 1) sb *= 0.5;
                side = 1;
            } else {
                b = x;
                sb = sx;
                if (side == -1) sa *= 0.5;
                side = -1;
            }
        }
        const double x = 0.5 * (a + b);
        return BladePeak{x, std::sqrt(amplitude2(k, x))};
    }
    const double lo = a, hi = b, g = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = amplitude2(k, x1), f2 = amplitude2(k, x2);
    while (b - a > 1e-9 * b) {
        if (f1 >= f2) {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = amplitude2(k, x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = amplitude2(k, x2);
        }
    }
    double x = f1 >= f2 ? x1 : x2, fx = std::max(f1, f2);
    if (fa > fx || fb > fx) x = fa >= fb ? lo : hi;  // the maximum is at an end
    return BladePeak{x, std::sqrt(amplitude2(k, x))};
}

}  // namespace

ModalResponse modal_response(int nblade, int nmode, const std::vector<cplx>& z,
                             const std::vector<cplx>& g, const std::vector<cplx>& fshape)
{
    const int n = nblade * nmode;
    if (z.size() != static_cast<std::size_t>(n) * n || g.size() != static_cast<std::size_t>(n))
        throw std::invalid_argument("modal_response: sizes");
    ModalResponse r;
    r.nblade = nblade;
    r.nmode = nmode;
    r.fshape = fshape;
    std::vector<cplx> vl, vr;
    eigen_left_right(n, z, r.lambda, vl, vr);
    const std::vector<cplx> c = modal_coefficients(n, r.lambda, vl, vr, g);
    r.b.resize(static_cast<std::size_t>(n) * n);
    for (int k = 0; k < nblade; ++k)
        for (int m = 0; m < nmode; ++m)
            for (int j = 0; j < n; ++j) {
                const cplx v = vr[static_cast<std::size_t>(j) * n + m * nblade + k] * c[j];
                if (!finite(v))
                    throw NumericalFailure("forced response: modal coefficient not finite");
                r.b[(static_cast<std::size_t>(k) * nmode + m) * n + j] = v;
            }
    return r;
}

std::vector<cplx> blade_response(const ModalResponse& r, int k, double omega)
{
    if (r.held) {  // IPK = 1: the direct solve
        std::vector<cplx> y, yk(r.nmode);
        held_speed_solve(*r.held, omega, y);
        for (int m = 0; m < r.nmode; ++m) yk[m] = y[static_cast<std::size_t>(m) * r.nblade + k];
        return yk;
    }
    const std::vector<cplx> d = resolvent(r, omega);
    std::vector<cplx> y(r.nmode);
    for (int m = 0; m < r.nmode; ++m) {
        const cplx* b = &r.b[(static_cast<std::size_t>(k) * r.nmode + m) * d.size()];
        for (std::size_t j = 0; j < d.size(); ++j) mac(y[m], b[j], d[j]);
    }
    return y;
}

double blade_amplitude(const ModalResponse& r, int k, double omega)
{
    if (r.held) {
        double a2 = 0.0;
        for (const cplx& y : blade_response(r, k, omega)) a2 += std::norm(y);
        return std::sqrt(a2);
    }
    return std::sqrt(amplitude2(r, k, omega));
}

double blade_phase_deg(const ModalResponse& r, int k, double omega)
{
    const std::vector<cplx> y = blade_response(r, k, omega);
    cplx s(0.0, 0.0);
    for (int m = 0; m < r.nmode; ++m) s += std::conj(r.fshape[m]) * y[m];
    return phase_degrees(s);
}

std::vector<BladePeak> rotor_peaks(const ModalResponse& r, double lo, double hi)
{
    const std::vector<double> x = peak_grid(r, lo, hi);
    const std::size_t nx = x.size(), dim = r.lambda.size();
    std::vector<double> amp2(nx * r.nblade, 0.0);  // amp2[i N + k]
    for (std::size_t i = 0; i < nx; ++i) {
        const std::vector<cplx> d = resolvent(r, x[i]);
        for (int k = 0; k < r.nblade; ++k)
            for (int m = 0; m < r.nmode; ++m) {
                const cplx* b = &r.b[(static_cast<std::size_t>(k) * r.nmode + m) * dim];
                cplx y(0.0, 0.0);
                for (std::size_t j = 0; j < dim; ++j) mac(y, b[j], d[j]);
                amp2[i * r.nblade + k] += std::norm(y);
            }
    }
    return located_peaks(x, amp2, r.nblade, [&r](int k, double w, double& a2, double& slope) {
        amplitude2_and_slope(r, k, w, a2, slope);
    });
}

std::vector<BladePeak> located_peaks(const std::vector<double>& x, const std::vector<double>& amp2,
                                     int nblade, const AmplitudeSlope& f)
{
    const std::size_t nx = x.size();
    std::vector<BladePeak> peaks(nblade);
    for (int k = 0; k < nblade; ++k) {
        auto at = [&](std::size_t i) { return amp2[i * nblade + k]; };
        double top = 0.0;
        for (std::size_t i = 0; i < nx; ++i) top = std::max(top, at(i));
        if (!std::isfinite(top)) throw NumericalFailure("forced response: amplitude not finite");
        for (std::size_t i = 0; i < nx; ++i) {
            const bool up = i == 0 || at(i) >= at(i - 1), down = i + 1 == nx || at(i) >= at(i + 1);
            if (!up || !down || at(i) < 0.5 * top) continue;  // |y| within sqrt 2
            const BladePeak p =
                refine_peak(f, k, x[i == 0 ? 0 : i - 1], x[std::min(i + 1, nx - 1)]);
            if (p.amp > peaks[k].amp) peaks[k] = p;
        }
    }
    return peaks;
}

std::vector<cplx> force_shape(const Case& c, int nmode)
{
    if (c.iblade == 1) return {c.fexca};
    if (c.iblade == 2) return {c.fexch, c.fexca};
    if (static_cast<int>(c.fexcm.size()) != nmode)
        throw std::invalid_argument("forced response: FEXCM needs one force per blade mode");
    return c.fexcm;
}

std::vector<cplx> engine_order_force(int nblade, int eo, const std::vector<cplx>& fshape)
{
    const int nmode = static_cast<int>(fshape.size());
    std::vector<cplx> f(static_cast<std::size_t>(nmode) * nblade);
    for (int k = 1; k <= nblade; ++k) {
        // exp(i k beta_EO) with the phase reduced mod N exactly.
        const double beta = 2.0 * pi *
            static_cast<double>((static_cast<long long>(k) * eo) % nblade) / nblade;
        const cplx e(std::cos(beta), std::sin(beta));
        for (int m = 0; m < nmode; ++m)
            f[static_cast<std::size_t>(m) * nblade + k - 1] = e * fshape[m];
    }
    return f;
}

std::vector<cplx> compliance_times(const std::vector<cplx>& abar, const std::vector<cplx>& f)
{
    const std::size_t n = f.size();
    std::vector<cplx> g(n);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) g[i] += abar[i * n + j] * f[j];
    return g;
}

Band forced_band(const Case& c, const std::vector<cplx>& lambda)
{
    double lo = 0.0, hi = 0.0;
    for (std::size_t j = 0; j < lambda.size(); ++j) {
        const double w = std::fabs(std::sqrt(1.0 / lambda[j]).real());
        lo = j == 0 ? w : std::min(lo, w);
        hi = j == 0 ? w : std::max(hi, w);
    }
    Band b{0.95 * lo, 1.05 * hi};
    if (c.frfrom_hz > 0.0) b.lo = c.frfrom_hz / c.fref_hz;
    if (c.frto_hz > 0.0) b.hi = c.frto_hz / c.fref_hz;
    return b;
}

Case tuned_case(const Case& c)
{
    Case t = c;
    auto mean = [](const std::vector<double>& v) {
        double s = 0.0;
        for (double x : v) s += x;
        return v.empty() ? 0.0 : s / static_cast<double>(v.size());
    };
    std::fill(t.gamma.begin(), t.gamma.end(), 0.0);
    std::fill(t.jrat.begin(), t.jrat.end(), 1.0);
    std::fill(t.dpi.begin(), t.dpi.end(), mean(c.dpi));
    std::fill(t.gammab.begin(), t.gammab.end(), 0.0);
    std::fill(t.dpib.begin(), t.dpib.end(), mean(c.dpib));
    std::fill(t.gammam.begin(), t.gammam.end(), 0.0);  // IBLADE = 3: per mode, mode-major
    const std::size_t n = static_cast<std::size_t>(c.nblade);
    for (std::size_t m = 0; n > 0 && m < c.dpim.size() / n; ++m) {
        const std::vector<double> mode(c.dpim.begin() + m * n, c.dpim.begin() + (m + 1) * n);
        std::fill(t.dpim.begin() + m * n, t.dpim.begin() + (m + 1) * n, mean(mode));
    }
    return t;
}

double whitehead_bound(int nblade) { return 0.5 * (1.0 + std::sqrt(static_cast<double>(nblade))); }

Amplification amplification(const std::vector<BladePeak>& peaks, double tuned_amp, double fref_hz)
{
    Amplification a;
    for (std::size_t k = 0; k < peaks.size(); ++k)
        if (k == 0 || peaks[k].amp > peaks[a.blade - 1].amp) a.blade = static_cast<int>(k) + 1;
    a.af = peaks[a.blade - 1].amp / tuned_amp;
    a.freq_hz = peaks[a.blade - 1].omega * fref_hz;
    if (!std::isfinite(a.af)) throw NumericalFailure("forced response: AF not finite");
    return a;
}

}  // namespace mistflut
