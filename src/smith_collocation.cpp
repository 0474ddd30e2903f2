// The collocation rows and their solve: see smith_collocation.hpp.
#include "smith_collocation.hpp"

#include <array>
#include <map>
#include <memory>
#include <mutex>

#include "failure.hpp"

namespace mistflut {
namespace smith_detail {

// The pivot is the largest |a_ik|^2 (the same choice as the largest modulus, without a hypot
// per candidate); the multipliers by the pivot's reciprocal (one complex division per column,
// as LAPACK's zgetf2 scales by it); the eliminations in real arithmetic, the same products and
// sums as the complex operators (no NaN recovery branch per product: a non-finite pivot stops
// the solve).
MF_SIMD_CLONES void lu_solve(std::vector<cplx>& a, int n, std::vector<cplx>& b, int nrhs,
                             double beta)
{
    for (int k = 0; k < n; ++k) {
        int p = k;
        double best = std::norm(a[size_t(k) * n + k]);
        for (int i = k + 1; i < n; ++i) {
            const double m = std::norm(a[size_t(i) * n + k]);
            if (m > best) {
                best = m;
                p = i;
            }
        }
        if (!(best > 0.0) || !std::isfinite(best))
            throw NumericalFailure("smith_coefficients: singular collocation matrix at " +
                                   phase_text(beta));
        if (p != k) {
            for (int j = 0; j < n; ++j) std::swap(a[size_t(k) * n + j], a[size_t(p) * n + j]);
            for (int r = 0; r < nrhs; ++r) std::swap(b[k * nrhs + r], b[p * nrhs + r]);
        }
        const cplx* ak = &a[size_t(k) * n];
        const cplx inv = 1.0 / ak[k];  // the multipliers by the pivot's reciprocal, as zgetf2
        for (int i = k + 1; i < n; ++i) {
            cplx* ai = &a[size_t(i) * n];
            const cplx l = times(ai[k], inv);
            ai[k] = l;
            const double lr = l.real(), li = l.imag();
            for (int j = k + 1; j < n; ++j) {
                const double ur = ak[j].real(), ui = ak[j].imag();
                ai[j] =
                    cplx(ai[j].real() - (lr * ur - li * ui), ai[j].imag() - (lr * ui + li * ur));
            }
            for (int r = 0; r < nrhs; ++r) b[i * nrhs + r] -= times(l, b[k * nrhs + r]);
        }
    }
    for (int k = n - 1; k >= 0; --k)
        for (int r = 0; r < nrhs; ++r) {
            cplx s = b[k * nrhs + r];
            for (int j = k + 1; j < n; ++j) s -= times(a[size_t(k) * n + j], b[j * nrhs + r]);
            b[k * nrhs + r] = s / a[size_t(k) * n + k];
        }
}

const std::vector<double>& collocation_cosines(int N)
{
    static thread_local std::map<int, std::vector<double>> tables;  // references stay valid
    std::vector<double>& ct = tables[N];
    if (ct.empty()) {
        const int period = 2 * N + 1;
        ct.resize(size_t(period));
        for (int q = 0; q < period; ++q) ct[size_t(q)] = std::cos(2.0 * pi * q / period);
    }
    return ct;
}

void fill_log_moments(const std::vector<double>& ct, int i, int count, double* out)
{
    const int period = int(ct.size());
    out[0] = -2.0 * pi * std::log(2.0);
    for (int m = 1, idx = i % period; m < count; ++m) {
        out[m] = -pi * ct[idx] / m;
        idx += i;
        if (idx >= period) idx -= period;
    }
}

LogTransform log_transform(const KernelFit& kf)
{
    LogTransform t;
    t.M = int(kf.logc.c.size()) + 1;  // exact for the degree np - 1 of P in cos th
    t.tab = quarter_cosines(t.M);
    t.nodes.resize(size_t(t.M));
    for (int l = 0; l < t.M; ++l) t.nodes[l] = t.tab[2 * l + 1];
    return t;
}

// Gauss-Legendre points for R on a side of length len (in th) with nr coefficients, N terms:
// in proportion to the side's length. The integrand R(x(th)) b_j(th) has about nr/2 + N/2
// cosine harmonics per pi of th (R's Chebyshev degree in x = (cos th - cos th_i)/2, the basis
// degree N); a Gauss rule of n points is exact to degree 2n - 1, and kRegularExtra points
// more cover the non-polynomial rest of R.
constexpr int kRegularExtra = 8;
constexpr int kMinRegular = 8;
int regular_points(int nr, int N, double len)
{
    return std::min(
        kMaxGauss,
        std::max(kMinRegular, int(std::ceil((0.5 * nr + 0.5 * N + kRegularExtra) * len / pi))));
}

namespace {

LevelTable build_level_table(int N, int capP, int capR)
{
    LevelTable t;
    t.N = N;
    t.capP = capP;
    t.capR = capR;
    t.qlog.assign(size_t(N) * capP * N, 0.0);
    for (int sd = 0; sd < 2; ++sd) t.qreg[sd].assign(size_t(N) * capR * N, 0.0);
    const int period = 2 * N + 1;
    const std::vector<double>& ct = collocation_cosines(N);
    std::vector<double> lam(capP + N + 2), e0(capP + 1), e1(capP + 1), e2(capP + 1), bas(N),
        tk(capR);
    std::vector<double> wlog(size_t(capP) * N);
    for (int i = 0; i < N; ++i) {
        const int ii = i + 1;
        const double th0 = 2.0 * ii * pi / period;
        const double c0 = ct[ii];
        const double X = 0.5 * (1.0 - c0);
        fill_log_moments(ct, ii, capP + N + 2, lam.data());
        // e1 = T_k(x), e0 = T_{k-1}(x) as cosine coefficients (degree k)
        std::fill(e0.begin(), e0.end(), 0.0);
        std::fill(e1.begin(), e1.end(), 0.0);
        e1[0] = 1.0;
        for (int m = 0; m < capP; ++m)
            for (int j = 0; j < N; ++j) wlog[size_t(m) * N + j] = log_weight(lam.data(), m, j);
        for (int k = 0; k < capP; ++k) {
            double* q = &t.qlog[(size_t(i) * capP + k) * N];
            for (int m = 0; m <= k; ++m) {
                const double* w = &wlog[size_t(m) * N];
                for (int j = 0; j < N; ++j) q[j] += e1[m] * w[j];
            }
            if (k + 1 == capP) break;
            // e2 = 2 x e1 - e0 = (cos th - c0) e1 - e0 (k = 0: x e1), with
            // cos th cos m th = (cos (m+1) th + cos (m-1) th)/2
            std::fill(e2.begin(), e2.end(), 0.0);
            const double f2 = k == 0 ? 0.5 : 1.0;
            for (int m = 0; m <= k; ++m) {
                const double v = f2 * e1[m];
                e2[m] -= c0 * v;
                e2[m + 1] += (m == 0 ? 1.0 : 0.5) * v;
                if (m >= 1) e2[m - 1] += 0.5 * v;
            }
            if (k > 0)
                for (int m = 0; m <= k; ++m) e2[m] -= e0[m];
            e0.swap(e1);
            e1.swap(e2);
        }
        for (int sd = 0; sd < 2; ++sd) {
            const double len = sd == 0 ? th0 : pi - th0;
            const GaussRule& gq = gauss_cached(regular_points(capR, N, len));
            for (size_t p = 0; p < gq.x.size(); ++p) {
                const double th = sd == 0 ? th0 * gq.x[p] : th0 + len * gq.x[p];
                const double c = std::cos(th), s = std::sin(th);
                const double x = X - 0.5 * (1.0 - c);
                const double tt = sd == 0 ? 2.0 * x - 1.0 : 2.0 * x + 1.0;  // t(x) of reg[sd]
                basis_values(c, s, N, bas.data());
                const double w = 0.5 * gq.w[p] * len;
                tk[0] = w;
                if (capR > 1) tk[1] = w * tt;
                for (int k = 2; k < capR; ++k) tk[k] = 2.0 * tt * tk[k - 1] - tk[k - 2];
                for (int k = 0; k < capR; ++k) {
                    double* q = &t.qreg[sd][(size_t(i) * capR + k) * N];
                    for (int j = 0; j < N; ++j) q[j] += tk[k] * bas[j];
                }
            }
        }
    }
    return t;
}

const int kTableMaxN = 40;                    // levels tabulated (larger N: kernel_rows_direct)
const size_t kTableBytes = size_t(64) << 20;  // bound on all cached tables

// Capacity class of a fit of n coefficients: coarse, so that the phases of one cascade share
// their tables (TP125: P 25-34 -> 48, R 63-65 -> 96), and a function of n alone, so that the
// result never depends on which tables exist (thread-count invariance).
int capacity_class(int n)
{
    for (int c : {24, 48, 96, 160})
        if (n <= c) return c;
    return 256;  // up to 243 coefficients; beyond, no table (kernel_rows_direct)
}

// The table for N terms and fits of np (P) and nr (R) coefficients, in their capacity
// classes; built once per process and never changed (guarded by a mutex). Null when N is
// beyond kTableMaxN or a fit beyond 256 coefficients: a function of (N, np, nr) alone. When
// the cache is full the table is built for this call only and not kept, so that whether a
// row is tabulated never depends on which phases ran before (thread-count invariance).
std::shared_ptr<const LevelTable> level_table(int N, int np, int nr)
{
    if (N > kTableMaxN || np > 256 || nr > 256) return nullptr;
    const int capP = capacity_class(np), capR = capacity_class(nr);
    static std::mutex mutex;
    static std::map<std::array<int, 3>, std::shared_ptr<const LevelTable>> cache;
    static size_t bytes = 0;
    const std::array<int, 3> key = {N, capP, capR};
    const size_t size = sizeof(double) * size_t(N) * N * (capP + 2 * capR);
    {
        std::lock_guard<std::mutex> lock(mutex);
        const auto it = cache.find(key);
        if (it != cache.end()) return it->second;
        if (bytes + size <= kTableBytes) {
            auto t = std::make_shared<const LevelTable>(build_level_table(N, capP, capR));
            bytes += size;
            return cache.emplace(key, std::move(t)).first->second;
        }
    }
    return std::make_shared<const LevelTable>(build_level_table(N, capP, capR));
}

// Gauss points of a bordered mode's constraint int e^{-i aX0 X0} J dX0 beyond 2N: the
// exponential's own harmonics (|aX0| up to a few tens per chord).
constexpr int kConstraintExtra = 48;

}  // namespace

std::vector<cplx> solve_fitted(const Flow& f, const KernelFit& kf, const LogTransform& lt, int N,
                               const cplx* v0, const cplx* v1, int nrhs)
{
    const int nb = int(f.border.size());
    const int n = N + nb;
    std::vector<cplx> a(size_t(n) * n, 0.0), b(size_t(n) * nrhs, 0.0);
    const std::vector<double>& ct = collocation_cosines(N);
    for (int i = 0; i < N; ++i) {
        const int ii = i + 1;
        const double X = 0.5 * (1.0 - ct[ii]);
        cplx* row = &a[size_t(i) * n];
        // C0/x: Glauert principal values
        row[0] += f.c0 * pi;
        for (int j = 1, idx = ii; j < N; ++j) {
            row[j] += -f.c0 * pi * ct[idx];
            idx += ii;
            if (idx >= 2 * N + 1) idx -= 2 * N + 1;
        }
        for (int r = 0; r < nb; ++r) {
            const Mode& m = f.modes[f.border[r]];
            row[N + r] = m.g0 * std::exp(kI * m.ax0 * X) / f.s;
        }
        for (int r = 0; r < nrhs; ++r) b[size_t(i) * nrhs + r] = v0[r] + v1[r] * X;
    }
    const int nr = int(std::max(kf.reg[0].c.size(), kf.reg[1].c.size()));
    const std::shared_ptr<const LevelTable> table = level_table(N, int(kf.logc.c.size()), nr);
    if (table)
        kernel_rows_tabulated(kf, *table, a.data(), n);
    else
        kernel_rows_direct(kf, lt, N, a.data(), n);
    std::vector<double> bas(N);
    // constraints of bordered modes: int e^{-i aX0 X0} J dX0 - (k+ - k-) L = 0
    if (nb > 0) {
        const GaussRule& gc = gauss_cached(std::min(kMaxGauss, 2 * N + kConstraintExtra));
        for (int r = 0; r < nb; ++r) {
            const Mode& m = f.modes[f.border[r]];
            cplx* row = &a[size_t(N + r) * n];
            for (int k = 0; k < int(gc.x.size()); ++k) {
                const double th = pi * gc.x[k];
                const double X0 = 0.5 * (1.0 - std::cos(th));
                const cplx e = std::exp(-kI * m.ax0 * X0) * (0.5 * pi * gc.w[k]);
                basis_values(std::cos(th), std::sin(th), N, bas.data());
                for (int j = 0; j < N; ++j) row[j] += e * bas[j];
            }
            row[N + r] = m.limit ? cplx(0.0) : -(m.kp - m.km);
        }
    }
    for (const cplx& z : a)
        if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
            throw NumericalFailure("smith_coefficients: non-finite kernel integral at " +
                                   phase_text(f.beta));
    lu_solve(a, n, b, nrhs, f.beta);
    std::vector<cplx> out(size_t(N) * nrhs);
    for (int j = 0; j < N; ++j)
        for (int r = 0; r < nrhs; ++r) out[size_t(r) * N + j] = b[size_t(j) * nrhs + r];
    return out;
}

}  // namespace smith_detail
}  // namespace mistflut
