// Generic numerics of Smith's routine: see smith_numerics.hpp.
#include "smith_numerics.hpp"

#include <stdexcept>

namespace mistflut {
namespace smith_detail {

namespace {

// zeta(n), n >= 2: sum_{k<100} k^-n plus the Euler-Maclaurin remainder to the k^-(n+3) term.
double zeta_positive(int n)
{
    const int K = 100;
    double s = 0.0;
    for (int k = K - 1; k >= 1; --k) s += std::pow(double(k), -n);
    const double Kd = K;
    s += std::pow(Kd, 1 - n) / (n - 1) + 0.5 * std::pow(Kd, -n) + n * std::pow(Kd, -n - 1) / 12.0 -
        double(n) * (n + 1) * (n + 2) * std::pow(Kd, -n - 3) / 720.0;
    return s;
}

}  // namespace

double riemann_zeta(int n)
{
    if (n == 1) return 0.0;  // the pole: never used
    if (n == 0) return -0.5;
    if (n >= 2) return zeta_positive(n);
    const int m = 1 - n;  // zeta(1 - m) = 2 (2 pi)^-m cos(pi m/2) (m-1)! zeta(m)
    if (m % 2 == 1) return 0.0;
    double f = 2.0 * ((m / 2) % 2 == 0 ? 1.0 : -1.0) * zeta_positive(m);
    for (int k = 1; k <= m - 1; ++k) f *= k / (2.0 * pi);
    return f / (2.0 * pi);
}

GaussRule gauss_legendre(int n)
{
    GaussRule g;
    g.x.resize(n);
    g.w.resize(n);
    for (int i = 0; i < n; ++i) {
        double z = std::cos(pi * (i + 0.75) / (n + 0.5)), dp = 0.0;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1.0, p1 = z;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            if (n == 1) {
                p1 = z;
                p0 = 1.0;
            }
            dp = n * (z * p1 - p0) / (z * z - 1.0);
            const double dz = p1 / dp;
            z -= dz;
            if (std::abs(dz) < 1e-16) break;
        }
        g.x[i] = 0.5 * (1.0 - z);
        g.w[i] = 1.0 / ((1.0 - z * z) * dp * dp);
    }
    return g;
}

const GaussRule& gauss_cached(int n)
{
    static thread_local std::vector<GaussRule> cache(kMaxGauss + 1);
    if (n < 1 || n > kMaxGauss) throw std::logic_error("smith: Gauss order out of range");
    if (cache[n].x.empty()) cache[n] = gauss_legendre(n);
    return cache[n];
}

std::vector<double> quarter_cosines(int n)
{
    std::vector<double> tab(size_t(4) * n);
    for (int j = 0; j <= n; ++j) {
        const double c = std::cos(pi * j / (2.0 * n));
        tab[j] = c;
        tab[2 * n - j] = -c;
        if (j > 0) tab[2 * n + j] = -c;
        if (j > 0 && j < n) tab[4 * n - j] = c;
    }
    tab[n] = tab[3 * n] = 0.0;
    return tab;
}

void chebyshev_transform(const cplx* v, int n, const std::vector<double>& tab, cplx* c)
{
    const int period = 4 * n;
    for (int m = 0; m < n; ++m) {
        cplx acc = 0.0;
        const int step = (2 * m) % period;
        for (int k = 0, idx = m % period; k < n; ++k) {
            acc += v[k] * tab[idx];
            idx += step;
            if (idx >= period) idx -= period;
        }
        c[m] = acc * (m == 0 ? 1.0 / n : 2.0 / n);
    }
}

FitLevel::FitLevel(int n_) : n(n_), tab(quarter_cosines(n_)), mat(size_t(n_) * n_)
{
    for (int m = 0; m < n; ++m)
        for (int k = 0; k < n; ++k) mat[size_t(k) * n + m] = tab[size_t(m) * (2 * k + 1) % (4 * n)];
}

namespace {

// Coefficients m0 .. m0 + W - 1: W sums over k ascending side by side (one lane each, the
// same order as one at a time), which the AVX2 clone runs four at a time.
template <int W>
[[gnu::always_inline]] inline void transform_block(const FitLevel& L, const cplx* v, int m0,
                                                   cplx* c)
{
    double ar[W] = {}, ai[W] = {};
    for (int k = 0; k < L.n; ++k) {
        const double vr = v[k].real(), vi = v[k].imag();
        const double* row = &L.mat[size_t(k) * L.n + m0];
        for (int w = 0; w < W; ++w) {
            ar[w] += vr * row[w];
            ai[w] += vi * row[w];
        }
    }
    for (int w = 0; w < W; ++w)
        c[m0 + w] = cplx(ar[w], ai[w]) * (m0 + w == 0 ? 1.0 / L.n : 2.0 / L.n);
}

}  // namespace

MF_SIMD_CLONES void FitLevel::transform(const cplx* v, cplx* c) const
{
    int m = 0;
    for (; m + 8 <= n; m += 8) transform_block<8>(*this, v, m, c);
    for (; m + 4 <= n; m += 4) transform_block<4>(*this, v, m, c);
    for (; m < n; ++m) transform_block<1>(*this, v, m, c);
}

const FitLevel& fit_level(int l)
{
    static const FitLevel levels[3] = {FitLevel(27), FitLevel(81), FitLevel(243)};
    if (l < 3) return levels[l];
    static const FitLevel fine(729);  // built at the first fit that needs it (4 MB)
    return fine;
}

// Both compare squared moduli (x^2 + y^2, no hypot per coefficient): |a| <= t |b| as
// |a|^2 <= t^2 |b|^2, the same test up to the last bit of the moduli.
bool resolved(const ChebSeries& s, double tol)
{
    const size_t n = s.c.size(), q = std::max<size_t>(3, n / 6);
    double big = 0.0, prev = 0.0, tail = 0.0;
    for (size_t k = 0; k < n; ++k) {
        const double a = std::norm(s.c[k]);
        big = std::max(big, a);
        if (k + q >= n)
            tail = std::max(tail, a);
        else if (k + 2 * q >= n)
            prev = std::max(prev, a);
    }
    return tail <= tol * tol * big || (tail <= 1e-20 * big && tail >= 0.09 * prev);
}

void chop(ChebSeries& s, double tol)
{
    double big = 0.0;
    for (const cplx& z : s.c) big = std::max(big, std::norm(z));
    size_t n = s.c.size();
    while (n > 2 && std::norm(s.c[n - 1]) <= tol * tol * big) --n;
    s.c.resize(n);
}

}  // namespace smith_detail
}  // namespace mistflut
