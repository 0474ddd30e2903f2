// The collocation of Smith's integral equation (docs/theory.md §4.9-§4.12,
// Glauert series and collocation): the rows of the N-term system for a fitted kernel, exact in the log part,
// tabulated per (N, fit sizes) for N <= kTableMaxN, and its LU solve.
//
// Pressure series (Glauert, Kutta condition and LE singularity built in), X = (1 - cos th)/2:
//     J = a0 cot(th/2) + sum_{n=1}^{N-1} a_n sin(n th),
// collocated at th_i = 2 i pi/(2N + 1), i = 1..N. dX0 times the basis is b_j(th)/2 dth,
// b_0 = 1 + cos th, b_j = sin(j th) sin th, both cosine polynomials. Row i, with
// x = X_i - X0 = (cos th - cos th_i)/2:
//  * C0/x: Glauert principal values, pi for cot(th/2), -pi cos(n th_i) for sin n th;
//  * P log|x|: exact, from the cosine coefficients g_m of P((cos th - cos th_i)/2) against
//    int_0^pi log|x| cos(m th) dth = -2 pi log 2 (m = 0), -pi cos(m th_i)/m (m >= 1);
//  * R: Gauss-Legendre in th on [0, th_i] (R_+) and [th_i, pi] (R_-), smooth integrands.
// Bordered modes add an unknown L and the constraint int e^{-i aX0 X0} J = (k+ - k-) L.
#pragma once

#include <vector>

#include "smith_kernel.hpp"

namespace mistflut {
namespace smith_detail {

// cos(2 pi q/(2N + 1)), q = 0..2N: every cos(m th_i) at the collocation points of N terms
// (built once per thread and N).
const std::vector<double>& collocation_cosines(int N);

// Lam_m = int_0^pi log|X - X0| cos(m th) dth, m < count, X - X0 = (cos th - cos th_i)/2 at
// th_i = 2 i pi/(2N + 1), ct = collocation_cosines(N) (Chebyshev: log|cos th - cos th_i| =
// -log 2 - 2 sum_n cos(n th) cos(n th_i)/n).
void fill_log_moments(const std::vector<double>& ct, int i, int count, double* out);

// Glauert basis times sin(th)/2 at one th (c = cos th, s = sin th): b_0 = 1 + c,
// b_j = sin(j th) sin th (j < N), sin(j th) by the Chebyshev recurrence.
inline void basis_values(double c, double s, int N, double* b)
{
    b[0] = 1.0 + c;
    double sm = 0.0, sj = s;  // sin((j-1) th), sin(j th)
    for (int j = 1; j < N; ++j) {
        b[j] = sj * s;
        const double sn = 2.0 * c * sj - sm;
        sm = sj;
        sj = sn;
    }
}

// Complex LU with partial pivoting of the n x n row-major a, solving the nrhs right-hand
// sides b[i * nrhs + r] in place. Throws NumericalFailure (naming beta) on a zero or
// non-finite pivot.
void lu_solve(std::vector<cplx>& a, int n, std::vector<cplx>& b, int nrhs, double beta);

// The log moments against the Glauert basis: int_0^pi cos(m th) b_j(th)/2 log|X - X0| dth,
// from lam (m >= 0; b_0/2 = (1 + cos th)/2, b_j/2 = (cos (j-1)th - cos (j+1)th)/4).
inline double log_weight(const double* lam, int m, int j)
{
    auto L = [&](int q) { return lam[q < 0 ? -q : q]; };
    return j == 0 ? 0.5 * L(m) + 0.25 * (L(m + 1) + L(m - 1))
                  : 0.125 * (L(m + j - 1) + L(m - j + 1) - L(m + j + 1) - L(m - j - 1));
}

// Gauss-Legendre points for R on a side of length len (in th), nr fit coefficients, N terms.
int regular_points(int nr, int N, double len);

// Per-call tables of the log part: the M-point cosine transform of P((cos th - cos th_i)/2).
struct LogTransform {
    int M = 0;
    std::vector<double> tab;    // quarter_cosines(M)
    std::vector<double> nodes;  // cos(pi (l + 1/2)/M)
};
LogTransform log_transform(const KernelFit& kf);

// Flow-independent integrals of the kernel's part of the rows for N terms, so that row i
// of it is a sum over the fit coefficients (P: p_k, R on side sd: r_k):
//     sum_k p_k qlog[i][k][j] + sum_sd sum_k r_k qreg[sd][i][k][j],
//     qlog = int_0^pi T_k(x) log|x| b_j/2 dth  (exact: T_k(x) is a cosine polynomial of degree
//            k, its coefficients by T_{k+1} = 2 x T_k - T_{k-1}, x = (cos th - cos th_i)/2),
//     qreg = int_side T_k(t(x)) b_j/2 dth      (Gauss-Legendre as kernel_rows_direct, with the
//            points for capR coefficients, so at least as many).
// For fits of up to capP (P) and capR (R) coefficients (capacity_class).
struct LevelTable {
    int N = 0, capP = 0, capR = 0;
    std::vector<double> qlog, qreg[2];  // [(i * cap + k) * N + j]
};

// The kernel's part of every row, a (leading dimension lda), from the table: the sums over
// the fit coefficients of P, R_+ and R_- (smith_rows.cpp, an AVX2 clone of its own).
void kernel_rows_tabulated(const KernelFit& kf, const LevelTable& t, cplx* a, int lda);
// The same rows integrated directly, for N beyond the tables (smith_rows.cpp, an AVX2 clone).
void kernel_rows_direct(const KernelFit& kf, const LogTransform& lt, int N, cplx* a, int lda);

// Solves the collocation system with N terms for the upwashes v0[r] + v1[r] X, r < nrhs.
// Returns the series coefficients, N per rhs (rhs r at [r * N]).
std::vector<cplx> solve_fitted(const Flow& f, const KernelFit& kf, const LogTransform& lt, int N,
                               const cplx* v0, const cplx* v1, int nrhs);

}  // namespace smith_detail
}  // namespace mistflut
