// Generic numerics of Smith's routine (docs/theory.md §4): the Riemann zeta
// function at the integers, Gauss-Legendre rules, first-kind Chebyshev interpolation with
// an adaptive nested fit, and a fast complex polynomial evaluation. Nothing here knows the
// cascade; tests/test_smith_numerics.cpp checks each against closed forms.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <vector>

#include "constants.hpp"

// The hot loops of the routine (table rows, transforms, LU eliminations) are also compiled for
// AVX2 and chosen at run time (GCC function multiversioning on x86-64 Linux): the same IEEE
// products and sums in the same order, only more of them per instruction (no FMA: the build's
// -ffp-contract=off holds in both clones), so the bits do not depend on the clone taken.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define MF_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MF_SIMD_CLONES
#endif

namespace mistflut {
namespace smith_detail {

// Riemann zeta at an integer n != 1: Euler-Maclaurin after 100 terms for n >= 2 (remainder
// below 1e-30), the functional equation zeta(1 - m) = 2 (2 pi)^-m cos(pi m/2) (m-1)! zeta(m)
// for n <= 0. zeta(1) (the pole) is returned as 0: callers skip it.
double riemann_zeta(int n);

// zeta(n) for Lo <= n <= Hi, tabulated once (a fixed array: it sits in inner loops).
template <int Lo, int Hi>
struct ZetaTable {
    std::array<double, Hi - Lo + 1> z{};
    ZetaTable()
    {
        for (int n = Lo; n <= Hi; ++n) z[size_t(n - Lo)] = riemann_zeta(n);
    }
    double operator()(int n) const { return z[size_t(n - Lo)]; }
};

// Gauss-Legendre nodes and weights on [0, 1] (Newton on P_n from the Tricomi guesses).
struct GaussRule {
    std::vector<double> x, w;
};
GaussRule gauss_legendre(int n);
// The same rule, built once per thread for 1 <= n <= kMaxGauss (throws std::logic_error beyond):
// 768 points integrate the 729-coefficient fits against 512 basis terms.
constexpr int kMaxGauss = 768;
const GaussRule& gauss_cached(int n);

// a b as the complex operator computes it for finite operands, without its NaN-recovery branch
// and library call (the same two products and sum per part, in the same order: the same bits).
inline std::complex<double> times(std::complex<double> a, std::complex<double> b)
{
    return std::complex<double>(a.real() * b.real() - a.imag() * b.imag(),
                                a.real() * b.imag() + a.imag() * b.real());
}
// a/b by b's conjugate and squared modulus, without the complex operator's scaling and
// special-value branches (a library call per division): for moduli well inside 1e-150 to
// 1e150, where squaring neither overflows nor underflows.
inline std::complex<double> over(std::complex<double> a, std::complex<double> b)
{
    const double d = b.real() * b.real() + b.imag() * b.imag();
    return std::complex<double>((a.real() * b.real() + a.imag() * b.imag()) / d,
                                (a.imag() * b.real() - a.real() * b.imag()) / d);
}
// e^z as polar(e^Re z, Im z): glibc's complex exp computes it so for finite z (the same bits;
// checked on 10^7 random arguments), without its dispatch over special values. Non-finite
// input gives non-finite output, which the callers' checks catch.
inline std::complex<double> exp_polar(std::complex<double> z)
{
    return std::polar(std::exp(z.real()), z.imag());
}

// Four doubles in one vector register (GCC/Clang vector type): the same IEEE operation on each
// lane, so that a loop over lanes is vectorised without depending on a compiler's vectoriser.
typedef double Lanes4 __attribute__((vector_size(32)));
// A complex polynomial's coefficients c_k, k < n, split into real and imaginary parts and
// zero-padded to a multiple of four (the lanes of poly_at).
struct SplitPoly {
    std::vector<double> re, im;
    SplitPoly() = default;
    explicit SplitPoly(const std::vector<std::complex<double>>& c)
        : re((c.size() + 3) / 4 * 4, 0.0), im(re.size(), 0.0)
    {
        for (size_t k = 0; k < c.size(); ++k) {
            re[k] = c[k].real();
            im[k] = c[k].imag();
        }
    }
};
// sum_{k<n} c_k x^k, by four interleaved Horner chains in x^4 (sum_r x^r P_r(x^4)), the four
// chains' real parts in one vector and their imaginary parts in another: a quarter of the
// latency of one chain (0 for n = 0). A padding coefficient is +0 and leaves a chain's value
// as if its top group had been shorter.
inline std::complex<double> poly_at(const SplitPoly& p, double x)
{
    const double x2 = x * x, x4 = x2 * x2;
    Lanes4 r = {}, i = {};
    for (size_t top = p.re.size(); top > 0;) {
        top -= 4;
        Lanes4 cr, ci;
        std::memcpy(&cr, &p.re[top], sizeof cr);
        std::memcpy(&ci, &p.im[top], sizeof ci);
        r = r * x4 + cr;
        i = i * x4 + ci;
    }
    return cplx((r[0] + x * r[1]) + x2 * (r[2] + x * r[3]),
                (i[0] + x * i[1]) + x2 * (i[2] + x * i[3]));
}
// The same for the coefficients of a vector (split on each call).
inline std::complex<double> poly_at(const std::vector<std::complex<double>>& c, double x)
{
    return poly_at(SplitPoly(c), x);
}

// cos(pi j/(2n)), j = 0..4n-1: every cosine of the n-point first-kind Chebyshev transform,
// cos(pi m (k + 1/2)/n) = tab[m (2k + 1) mod 4n], and its nodes, tab[2k + 1] (exact index
// arithmetic: no large arguments).
std::vector<double> quarter_cosines(int n);

// Chebyshev coefficients c[0..n) of the samples v[k] at the n first-kind points
// cos(pi (k + 1/2)/n), tab = quarter_cosines(n).
void chebyshev_transform(const cplx* v, int n, const std::vector<double>& tab, cplx* c);

// The adaptive fit's sizes n = 27 * 3^l, l < kFitLevels (27 to 729; 729 resolves a kernel
// whose nearest singularity is 0.02 chord off the blade, the closest neighbour the deck allows): quarter_cosines(n) and the transform
// as a matrix, mat[k * n + m] = tab[m (2k + 1) mod 4n] (the same numbers and order of summation
// as chebyshev_transform). Built once per process, immutable.
constexpr int kFitLevels = 4;
struct FitLevel {
    int n = 0;
    std::vector<double> tab, mat;
    explicit FitLevel(int n_);
    void transform(const cplx* v, cplx* c) const;
};
const FitLevel& fit_level(int l);

// Chebyshev series sum_k c_k T_k(t), t = (2x - lo - hi)/(hi - lo), on [lo, hi].
struct ChebSeries {
    double lo = -1.0, hi = 1.0;
    std::vector<cplx> c;
    // The same Clenshaw recurrence at n points, four at a time (independent chains in one
    // vector register of four lanes: the same IEEE operations per lane as one at a time, the
    // bits unchanged; a GCC/Clang vector type, so that no compiler's vectoriser has to find
    // the lanes), then one at a time.
    void eval(const double* x, int n, cplx* out) const
    {
        int p = 0;
        for (; p + 4 <= n; p += 4) eval4(x + p, out + p);
        for (; p < n; ++p) out[p] = (*this)(x[p]);
    }
    void eval4(const double* x, cplx* out) const
    {
        const Lanes4 xs = {x[0], x[1], x[2], x[3]};
        const Lanes4 t = (2.0 * xs - lo - hi) / (hi - lo), t2 = 2.0 * t;
        Lanes4 b1r = {}, b2r = {}, b1i = {}, b2i = {};
        for (size_t k = c.size() - 1; k >= 1; --k) {
            const Lanes4 r0 = t2 * b1r - b2r + c[k].real();
            const Lanes4 i0 = t2 * b1i - b2i + c[k].imag();
            b2r = b1r;
            b1r = r0;
            b2i = b1i;
            b1i = i0;
        }
        const Lanes4 re = t * b1r - b2r + c[0].real(), im = t * b1i - b2i + c[0].imag();
        for (int q = 0; q < 4; ++q) out[q] = cplx(re[q], im[q]);
    }
    cplx operator()(double x) const
    {
        const double t = (2.0 * x - lo - hi) / (hi - lo), t2 = 2.0 * t;
        cplx b1 = 0.0, b2 = 0.0;
        for (size_t k = c.size() - 1; k >= 1; --k) {
            const cplx b0 = t2 * b1 - b2 + c[k];
            b2 = b1;
            b1 = b0;
        }
        return t * b1 - b2 + c[0];
    }
};

// True when the series has resolved its function: its last sixth of coefficients is below
// tol times the largest, or has levelled off below 1e-10 times it (rounding noise of the
// samples, as at large s/c where thousands of modes are summed).
bool resolved(const ChebSeries& s, double tol);

// Drops trailing coefficients below tol times the largest.
void chop(ChebSeries& s, double tol);

// Fit tolerance of the kernel's interpolants: the last sixth of the Chebyshev coefficients
// below 1e-14 of the largest, i.e. about a hundred ulp of the kernel, far below any atol
// the routine is asked for and above the rounding of the modal sums.
constexpr double kFitTol = 1e-14;

// Point k of the fit's level l (n = 27 * 3^l first-kind points) on [lo, hi]: the one
// formula for every sampler of a fit, so that shared tabulations see the same x.
inline double fit_point(const FitLevel& level, double lo, double hi, int k)
{
    return 0.5 * (lo + hi) + 0.5 * (hi - lo) * level.tab[size_t(2 * k + 1)];
}
inline double fit_point(double lo, double hi, int l, int k)
{
    return fit_point(fit_level(l), lo, hi, k);
}

// Chebyshev interpolant of fn(x, l, k) (x = fit_point(lo, hi, l, k)) on [lo, hi] from
// n = 27, 81, 243, 729 first-kind points (nested: each level triples the last and reuses its
// samples, point k of level l being point 3k + 1 of level l + 1) until resolved(tol), then
// chopped at tol.
template <class Fn>
[[gnu::always_inline]] inline ChebSeries adaptive_fit_indexed(Fn fn, double lo, double hi,
                                                              double tol = kFitTol)
{
    std::vector<cplx> v;
    ChebSeries s;
    s.lo = lo;
    s.hi = hi;
    for (int n = 27, l = 0;; n *= 3, ++l) {
        const FitLevel& level = fit_level(l);
        std::vector<cplx> w(n);
        for (int k = 0; k < n; ++k) {
            if (n > 27 && k % 3 == 1) {
                w[k] = v[k / 3];
                continue;
            }
            w[k] = fn(fit_point(level, lo, hi, k), l, k);
        }
        v.swap(w);
        s.c.assign(n, 0.0);
        level.transform(v.data(), s.c.data());
        if (resolved(s, tol) || l + 1 >= kFitLevels) break;
    }
    chop(s, tol);
    return s;
}

// The same for fn(x).
template <class Fn>
ChebSeries adaptive_fit(Fn fn, double lo, double hi, double tol = kFitTol)
{
    return adaptive_fit_indexed([&](double x, int, int) { return fn(x); }, lo, hi, tol);
}

}  // namespace smith_detail
}  // namespace mistflut
