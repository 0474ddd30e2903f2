// The collocation rows from the flow-independent tables (smith_collocation.hpp): the sums
// over the kernel fits' coefficients that dominate a tabulated solve (docs/theory.md §4.11,
// §4.14).
#include "smith_collocation.hpp"

#include <algorithm>

namespace mistflut {
namespace smith_detail {

namespace {

// Columns j0 .. j0 + W - 1 of one row of the kernel's part: the sum over the fit coefficients
// of P, R_+ and R_- (in that order, k ascending: the same order for any W) times the table
// rows base[set] (stride N), W real and W imaginary accumulators in registers.
template <int W>
inline void tabulated_columns(const std::vector<cplx>* const coef[3], const double* const base[3],
                              int N, int j0, cplx* row)
{
    double rr[W] = {}, ri[W] = {};
    for (int set = 0; set < 3; ++set) {
        const std::vector<cplx>& c = *coef[set];
        const double* q = base[set] + j0;
        for (size_t k = 0; k < c.size(); ++k, q += N) {
            const double cr = c[k].real(), ci = c[k].imag();
            for (int jj = 0; jj < W; ++jj) {
                rr[jj] += cr * q[jj];
                ri[jj] += ci * q[jj];
            }
        }
    }
    for (int jj = 0; jj < W; ++jj) row[j0 + jj] += cplx(rr[jj], ri[jj]);
}

}  // namespace

// A whole row at a time for the first converged levels, else eight columns at a time (the
// table's k rows are read once per eight columns, one cache line), then four, then one.
// Compiled for the baseline and AVX2 (MF_SIMD_CLONES): the W accumulators are independent
// lanes, the same products and sums in the same order in both clones, so the bits do not
// depend on the processor. The rows live in this file, apart from the matrix's assembly and
// LU in smith_collocation.cpp, where cloning them had changed how the compiler vectorised
// the rest (docs/theory.md §4.14).
MF_SIMD_CLONES void kernel_rows_tabulated(const KernelFit& kf, const LevelTable& t, cplx* a,
                                          int lda)
{
    const int N = t.N;
    const std::vector<cplx>* const coef[3] = {&kf.logc.c, &kf.reg[0].c, &kf.reg[1].c};
    for (int i = 0; i < N; ++i) {
        const double* const base[3] = {&t.qlog[size_t(i) * t.capP * N],
                                       &t.qreg[0][size_t(i) * t.capR * N],
                                       &t.qreg[1][size_t(i) * t.capR * N]};
        cplx* row = a + size_t(i) * lda;
        // the converged sequence's first levels: the whole row in registers (the fit
        // coefficients read once per row); the same sums per column as in blocks
        switch (N) {
            case 12: tabulated_columns<12>(coef, base, N, 0, row); continue;
            case 16: tabulated_columns<16>(coef, base, N, 0, row); continue;
            case 20: tabulated_columns<20>(coef, base, N, 0, row); continue;
            case 24: tabulated_columns<24>(coef, base, N, 0, row); continue;
            default: break;
        }
        int j0 = 0;
        for (; j0 + 8 <= N; j0 += 8) tabulated_columns<8>(coef, base, N, j0, row);
        for (; j0 + 4 <= N; j0 += 4) tabulated_columns<4>(coef, base, N, j0, row);
        for (; j0 < N; ++j0) tabulated_columns<1>(coef, base, N, j0, row);
    }
}

// The kernel's part of the collocation rows, integrated directly: the Cauchy principal
// values, P log|x| through the cosine transform and the exact moments, R by Gauss-Legendre on
// each side of th_i. Row i starts at a[i * lda]. An AVX2 clone like the tabulated rows: the
// fits' Clenshaw chains and the basis products are independent lanes (the same bits).
MF_SIMD_CLONES void kernel_rows_direct(const KernelFit& kf, const LogTransform& lt, int N, cplx* a,
                                       int lda)
{
    const int M = lt.M;
    const int nr = int(std::max(kf.reg[0].c.size(), kf.reg[1].c.size()));
    const int period = 2 * N + 1;  // th_i = 2 pi i/period
    const std::vector<double>& ct = collocation_cosines(N);
    const int maxpts = std::max(M, kMaxGauss);
    std::vector<double> xs(maxpts), bas(size_t(N) * kMaxGauss), lam(M + N + 2);
    std::vector<cplx> pv(maxpts), g(M);
    for (int i = 0; i < N; ++i) {
        const int ii = i + 1;
        const double th0 = 2.0 * ii * pi / period;
        const double c0 = ct[ii];
        const double X = 0.5 * (1.0 - c0);
        cplx* row = a + size_t(i) * lda;
        // log part: cosine coefficients g_m of P((cos th - cos th0)/2), then the exact moments
        for (int l = 0; l < M; ++l) xs[l] = 0.5 * (lt.nodes[l] - c0);
        kf.logc.eval(xs.data(), M, pv.data());
        chebyshev_transform(pv.data(), M, lt.tab, g.data());
        fill_log_moments(ct, ii, M + N + 2, lam.data());
        for (int m = 0; m < M; ++m)
            for (int j = 0; j < N; ++j) row[j] += g[m] * log_weight(lam.data(), m, j);
        // regular part: Gauss-Legendre on each side of th0
        for (int sd = 0; sd < 2; ++sd) {
            const double len = sd == 0 ? th0 : pi - th0;
            const GaussRule& gq = gauss_cached(regular_points(nr, N, len));
            const int np = int(gq.x.size());
            for (int k = 0; k < np; ++k) {
                const double th = sd == 0 ? th0 * gq.x[k] : th0 + len * gq.x[k];
                const double c = std::cos(th), s = std::sin(th);
                xs[k] = X - 0.5 * (1.0 - c);
                basis_values(c, s, N, &bas[size_t(k) * N]);
            }
            kf.reg[sd].eval(xs.data(), np, pv.data());
            for (int k = 0; k < np; ++k) {
                const cplx kr = pv[k] * (0.5 * gq.w[k] * len);
                const double* bk = &bas[size_t(k) * N];
                for (int j = 0; j < N; ++j) row[j] += kr * bk[j];
            }
        }
    }
}

}  // namespace smith_detail
}  // namespace mistflut
