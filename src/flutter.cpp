// The flutter eigenproblem (report Appendix A Eq. 21; docs/theory.md §6), solved with
// LAPACK zgeev.
#include "flutter.hpp"

#include "failure.hpp"
#include "lapack.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mistflut {

namespace {

// Magnitudes within this relative distance of the largest count as ties
// (roundoff-level differences, e.g. the equal amplitudes of a travelling wave):
// the lowest index among them is taken, so the choice does not depend on the
// last bits of the eigenvector.
constexpr double tie_tolerance = 1e-10;

// w[j] = exp(2 pi i j / N), j = 0..N-1: E_kr = w[(k r) mod N] without large arguments.
std::vector<cplx> roots_of_unity(int n)
{
    std::vector<cplx> w(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) {
        const double t = 2.0 * pi * j / n;
        w[j] = cplx(std::cos(t), std::sin(t));
    }
    return w;
}

std::string cplx_text(cplx z)
{
    std::ostringstream s;
    s.precision(17);
    s << "(" << z.real() << ", " << z.imag() << ")";
    return s.str();
}

// Index of the largest |v_i|, ties (tie_tolerance) to the lowest index.
int largest_index(const std::vector<double>& mag)
{
    double big = 0.0;
    for (double m : mag) big = std::max(big, m);
    for (std::size_t i = 0; i < mag.size(); ++i)
        if (mag[i] >= big * (1.0 - tie_tolerance)) return static_cast<int>(i);
    return 0;
}

// Sort key: Im p, then Re p, then the mode shape (Re, Im, component by
// component), then the zgeev order (stable sort).
bool less_mode(const FlutterMode& a, const FlutterMode& b)
{
    if (a.p.imag() != b.p.imag()) return a.p.imag() < b.p.imag();
    if (a.p.real() != b.p.real()) return a.p.real() < b.p.real();
    const std::size_t n = std::min(a.shape.size(), b.shape.size());
    for (std::size_t k = 0; k < n; ++k) {
        if (a.shape[k].real() != b.shape[k].real()) return a.shape[k].real() < b.shape[k].real();
        if (a.shape[k].imag() != b.shape[k].imag()) return a.shape[k].imag() < b.shape[k].imag();
    }
    return false;
}

void check_input(const FlutterInput& in)
{
    const std::size_t n = in.nblade > 0 ? static_cast<std::size_t>(in.nblade) : 0;
    const std::size_t m = in.nmode > 0 ? static_cast<std::size_t>(in.nmode) : 0;
    if (in.nblade < 1) throw std::invalid_argument("flutter_eigen: nblade < 1");
    if (in.nmode < 1) throw std::invalid_argument("flutter_eigen: nmode < 1");
    if (in.abar.size() != m * n * m * n)
        throw std::invalid_argument("flutter_eigen: abar is not MN x MN");
    if (in.nmode == 1) {
        if (in.jrat.size() != n) throw std::invalid_argument("flutter_eigen: jrat size != N");
        if (!in.cm.empty() && in.cm.size() != n)
            throw std::invalid_argument("flutter_eigen: cm size is neither 0 nor N");
    } else {
        if (in.mass.size() != n * m * m)
            throw std::invalid_argument("flutter_eigen: mass is not N blocks of M x M");
        if (!in.qaero.empty() && in.qaero.size() != m * m * n)
            throw std::invalid_argument("flutter_eigen: qaero size is neither 0 nor M^2 N");
    }
    if (in.vectors < 0 || in.vectors > 2)
        throw std::invalid_argument("flutter_eigen: vectors is not 0, 1 or 2");
}

}  // namespace

std::vector<double> family_shares(const std::vector<cplx>& y, int nmode)
{
    const std::size_t n = y.size() / static_cast<std::size_t>(nmode);
    std::vector<double> share(static_cast<std::size_t>(nmode), 0.0);
    double total = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        share[i / n] += std::norm(y[i]);
        total += std::norm(y[i]);
    }
    for (double& v : share) v /= total;
    return share;
}

double phase_degrees(cplx y)
{
    if (!(std::abs(y) > 0.0)) return 0.0;
    const double a = std::arg(y) * 180.0 / pi;
    return a < -180.0 + 1e-6 ? a + 360.0 : a;
}

double shape_overlap(const std::vector<cplx>& a, const std::vector<cplx>& b)
{
    if (a.empty() || a.size() != b.size()) return -1.0;
    cplx dot(0.0, 0.0);
    double na = 0.0, nb = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        dot += std::conj(a[i]) * b[i];
        na += std::norm(a[i]);
        nb += std::norm(b[i]);
    }
    return na > 0.0 && nb > 0.0 ? std::abs(dot) / std::sqrt(na * nb) : -1.0;
}

int signed_nodal_diameter(int r, int nblade)
{
    const int m = ((r % nblade) + nblade) % nblade;  // r = N is harmonic 0
    return 2 * m <= nblade ? m : m - nblade;
}

std::vector<cplx> aerodynamic_circulant(const std::vector<cplx>& cm)
{
    const int n = static_cast<int>(cm.size());
    std::vector<cplx> h(cm.size(), cplx(0.0, 0.0));
    if (n == 0) return h;
    const std::vector<cplx> w = roots_of_unity(n);
    for (int m = 0; m < n; ++m) {
        cplx sum(0.0, 0.0);
        for (int r = 1; r <= n; ++r) sum += cm[r - 1] * w[(static_cast<long long>(m) * r) % n];
        h[m] = sum / static_cast<double>(n);
    }
    return h;
}

std::vector<double> harmonic_strengths(const std::vector<cplx>& y)
{
    return harmonic_strengths(y, 1);
}

std::vector<double> harmonic_strengths(const std::vector<cplx>& y, int nmode)
{
    const int n = static_cast<int>(y.size()) / std::max(1, nmode);
    std::vector<double> s(static_cast<std::size_t>(n), 0.0);
    if (n == 0) return s;
    const std::vector<cplx> w = roots_of_unity(n);
    for (int r = 1; r <= n; ++r) {
        double sum = 0.0, one = 0.0;
        for (int i = 0; i < nmode; ++i) {
            cplx u(0.0, 0.0);
            for (int k = 1; k <= n; ++k)
                u += std::conj(w[(static_cast<long long>(k) * r) % n]) *
                    y[static_cast<std::size_t>(i) * n + k - 1];
            one = std::abs(u / static_cast<double>(n));
            sum += one * one;
        }
        s[r - 1] = nmode == 1 ? one : std::sqrt(sum);
    }
    double big = 0.0;
    for (double v : s) big = std::max(big, v);
    if (!(big > 0.0) || !std::isfinite(big))
        throw NumericalFailure("harmonic_strengths: mode shape is zero or not finite");
    for (double& v : s) v /= big;
    return s;
}

void set_mode_shape(const FlutterInput& in, const cplx* v, FlutterMode& m)
{
    const std::size_t nn = static_cast<std::size_t>(in.nblade) * in.nmode;
    std::vector<double> mag(nn);
    for (std::size_t k = 0; k < nn; ++k) mag[k] = std::abs(v[k]);
    const cplx pivot = v[largest_index(mag)];
    if (!(std::abs(pivot) > 0.0))
        throw NumericalFailure("flutter_eigen: zgeev returned a zero eigenvector");
    m.shape.resize(nn);
    for (std::size_t k = 0; k < nn; ++k) m.shape[k] = v[k] / pivot;
    m.shape[largest_index(mag)] = cplx(1.0, 0.0);
    m.harmonics = harmonic_strengths(m.shape, in.nmode);
    m.nd = signed_nodal_diameter(largest_index(m.harmonics) + 1, in.nblade);
    m.share = family_shares(m.shape, in.nmode);
}

FlutterMode flutter_mode_from_p(cplx p, double fref_hz)
{
    FlutterMode m;
    m.p = p;
    m.nu = -p / (1.0 + p);
    const cplx root = std::sqrt(1.0 + p);  // principal branch, Re >= 0
    m.freq_hz = fref_hz * root.real();
    m.logdec = 2.0 * pi * root.imag() / root.real();
    m.stable = p.imag() >= 0.0;
    if (p.imag() == 0.0 && 1.0 + p.real() <= 0.0)
        throw NumericalFailure(
            "eigenvalue p = " + cplx_text(p) +
            " has omega^2 = (1 + p) w0^2 <= 0: a static divergence, not a flutter mode, so it "
            "has no frequency or log decrement; with a support (IMECH > 0) the support's "
            "compliance is then negative, as just above a ring or support natural frequency: "
            "characterise it away from one (FRING)");
    if (!std::isfinite(m.nu.real()) || !std::isfinite(m.nu.imag()) || !std::isfinite(m.freq_hz) ||
        !std::isfinite(m.logdec))
        throw NumericalFailure("eigenvalue p = " + cplx_text(p) +
                               " gives no finite frequency and log decrement");
    return m;
}

// B = Mbar + (mu/lam^2) Abar, (MN)^2 row-major: block (i, j) holds the
// circulant of qaero_ij (entry (k, l) = h_ij((k - l) mod N)) plus, on its
// diagonal, blade k's mass entry (i, j).
static std::vector<cplx> inertia_and_loads(const FlutterInput& in)
{
    const int n = in.nblade, m = in.nmode;
    const std::size_t nn = static_cast<std::size_t>(n), dim = nn * m;
    std::vector<cplx> b(dim * dim, cplx(0.0, 0.0));
    const bool aero = m == 1 ? !in.cm.empty() : !in.qaero.empty();
    const double s = in.mu / (in.reduced_frequency * in.reduced_frequency);
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) {
            const std::size_t row0 = i * nn, col0 = j * nn;
            if (aero) {
                const std::vector<cplx> q = m == 1
                    ? in.cm
                    : std::vector<cplx>(in.qaero.begin() + (i * m + j) * n,
                                        in.qaero.begin() + (i * m + j + 1) * n);
                const std::vector<cplx> h = aerodynamic_circulant(q);
                for (int k = 0; k < n; ++k)
                    for (int l = 0; l < n; ++l)
                        b[(row0 + k) * dim + col0 + l] = s * h[((k - l) % n + n) % n];
            }
            for (int k = 0; k < n; ++k)
                b[(row0 + k) * dim + col0 + k] +=
                    m == 1 ? in.jrat[k] : in.mass[(static_cast<std::size_t>(k) * m + i) * m + j];
        }
    for (std::size_t i = 0; i < b.size(); ++i)
        if (!std::isfinite(b[i].real()) || !std::isfinite(b[i].imag()))
            throw NumericalFailure(
                "flutter_eigen: Mbar + (mu/lam^2) Abar entry (" + std::to_string(i / dim + 1) +
                ", " + std::to_string(i % dim + 1) + ") = " + cplx_text(b[i]) + " is not finite");
    return b;
}

std::vector<cplx> assemble_z(const FlutterInput& in)
{
    check_input(in);
    const std::size_t nn = static_cast<std::size_t>(in.nblade) * in.nmode;
    const std::vector<cplx> b = inertia_and_loads(in);
    // Z = abar B.
    std::vector<cplx> z(nn * nn, cplx(0.0, 0.0));
    for (std::size_t i = 0; i < nn; ++i)
        for (std::size_t k = 0; k < nn; ++k) {
            const cplx a = in.abar[i * nn + k];
            if (a == cplx(0.0, 0.0)) continue;
            for (std::size_t j = 0; j < nn; ++j) z[i * nn + j] += a * b[k * nn + j];
        }
    for (std::size_t i = 0; i < z.size(); ++i)
        if (!std::isfinite(z[i].real()) || !std::isfinite(z[i].imag()))
            throw NumericalFailure("flutter_eigen: Z(" + std::to_string(i / nn + 1) + ", " +
                                   std::to_string(i % nn + 1) + ") = " + cplx_text(z[i]) +
                                   " is not finite");
    return z;
}

void complex_eigen(int n, const std::vector<cplx>& a_rowmajor, bool want_vectors,
                   std::vector<cplx>& values, std::vector<cplx>& vectors_colmajor)
{
    const std::size_t nn = static_cast<std::size_t>(n);
    if (a_rowmajor.size() != nn * nn) throw std::invalid_argument("complex_eigen: size");
    std::vector<cplx> a(nn * nn);
    for (std::size_t i = 0; i < nn; ++i)
        for (std::size_t j = 0; j < nn; ++j) a[i + j * nn] = a_rowmajor[i * nn + j];
    values.assign(nn, cplx(0.0, 0.0));
    vectors_colmajor.assign(want_vectors ? nn * nn : 1, cplx(0.0, 0.0));
    const char jobvl = 'N';
    const char jobvr = want_vectors ? 'V' : 'N';
    const int lda = std::max(1, n);
    const int ldvl = 1;
    const int ldvr = want_vectors ? std::max(1, n) : 1;
    std::vector<double> rwork(2 * nn);
    cplx vl_dummy(0.0, 0.0);
    cplx query(0.0, 0.0);
    int lwork = -1;
    int info = 0;
    zgeev_(&jobvl, &jobvr, &n, a.data(), &lda, values.data(), &vl_dummy, &ldvl,
           vectors_colmajor.data(), &ldvr, &query, &lwork, rwork.data(), &info, 1, 1);
    if (info != 0)
        throw NumericalFailure("zgeev (workspace query): info = " + std::to_string(info));
    lwork = std::max(static_cast<int>(query.real()), std::max(1, 2 * n));
    std::vector<cplx> work(static_cast<std::size_t>(lwork));
    zgeev_(&jobvl, &jobvr, &n, a.data(), &lda, values.data(), &vl_dummy, &ldvl,
           vectors_colmajor.data(), &ldvr, work.data(), &lwork, rwork.data(), &info, 1, 1);
    if (info < 0)
        throw NumericalFailure("zgeev: argument " + std::to_string(-info) +
                               " illegal (info = " + std::to_string(info) + ")");
    if (info > 0)
        throw NumericalFailure("zgeev: QR algorithm failed, eigenvalues " +
                               std::to_string(info + 1) + ".." + std::to_string(n) +
                               " did not converge (info = " + std::to_string(info) + ")");
}

// Eigen driver (report Appendix A Eq. 21; docs/theory.md §6 and §8.1).
// Assembles Z = abar (Mbar + (mu/lam^2) Abar) [dimensionless] (nmode = 1:
// abar (Jbar + (mu/lam^2) E C E^-1)), each aerodynamic block the circulant
// whose first column is the inverse DFT of its per-phase load, and solves
// Z y = (1 + nu) y (MN unknowns) with zgeev. Per eigenvalue: p = -nu/(1+nu), frequency
// FREF Re sqrt(1+p) [Hz], log decrement 2 pi Im sqrt(1+p)/Re sqrt(1+p), and
// (vectors 1: least stable only, 2: all) the shape y with its largest component
// 1+0i, the harmonic strengths |u_r| of u = E^-1 y and the signed nodal
// diameter of the largest (families combined), and for nmode > 1 each
// family's share of |y|^2. Sorted by Im p, then Re p, then the shape.
// In:  FlutterInput (flutter.hpp).
// Fails: std::invalid_argument for inconsistent sizes; NumericalFailure for a
//        non-finite entry of Z (named), zgeev info != 0, or an eigenvalue with
//        no finite p, frequency or log decrement (1 + nu = 0, Re sqrt(1+p) = 0).
FlutterResult flutter_eigen(const FlutterInput& in) { return eigen_of(in, assemble_z(in)); }

void pk_pencil(const FlutterInput& in, double lam0, std::vector<cplx>& l, std::vector<cplx>& r)
{
    check_input(in);
    const std::size_t nn = static_cast<std::size_t>(in.nblade) * in.nmode;
    const std::vector<cplx> b = inertia_and_loads(in);  // Mbar + (mu/lam^2) Abar
    FlutterInput still = in;
    still.cm.clear();
    still.qaero.clear();
    const std::vector<cplx> m = inertia_and_loads(still);  // Mbar
    const double scale = (in.reduced_frequency * in.reduced_frequency) / (lam0 * lam0);
    l.assign(nn * nn, cplx(0.0, 0.0));
    r.assign(nn * nn, cplx(0.0, 0.0));
    for (std::size_t i = 0; i < nn; ++i)
        for (std::size_t k = 0; k < nn; ++k) {
            const cplx a = in.abar[i * nn + k];
            if (a == cplx(0.0, 0.0)) continue;
            for (std::size_t j = 0; j < nn; ++j) {
                l[i * nn + j] -= a * (scale * (b[k * nn + j] - m[k * nn + j]));
                r[i * nn + j] += a * m[k * nn + j];
            }
        }
    for (std::size_t i = 0; i < nn; ++i) l[i * nn + i] += 1.0;
}

std::vector<cplx> assemble_z_pk(const FlutterInput& in, double lam0)
{
    std::vector<cplx> l, r;
    pk_pencil(in, lam0, l, r);
    return pencil_z(l, r);
}

std::vector<cplx> pencil_z(const std::vector<cplx>& l, const std::vector<cplx>& r)
{
    const std::size_t nn =
        static_cast<std::size_t>(std::llround(std::sqrt(static_cast<double>(l.size()))));
    // Z = L^-1 R, column-major for LAPACK.
    std::vector<cplx> lc(nn * nn), rc(nn * nn);
    for (std::size_t i = 0; i < nn; ++i)
        for (std::size_t j = 0; j < nn; ++j) {
            lc[i + j * nn] = l[i * nn + j];
            rc[i + j * nn] = r[i * nn + j];
        }
    const int n = static_cast<int>(nn);
    LuFactors lu(n, std::move(lc));
    const std::string context = "p-k matrix I - abar (mu/lam0^2) Abar";
    lu.factor(context);
    lu.solve(rc.data(), n, context);
    std::vector<cplx> z(nn * nn);
    for (std::size_t i = 0; i < nn; ++i)
        for (std::size_t j = 0; j < nn; ++j) z[i * nn + j] = rc[i + j * nn];
    for (const cplx& v : z)
        if (!std::isfinite(v.real()) || !std::isfinite(v.imag()))
            throw NumericalFailure("p-k matrix: a non-finite entry");
    return z;
}

namespace {

// out = m y for the n x n row-major m, in real arithmetic: the operations, in
// the order, of std::complex's products and sums at the project's flags
// (-ffp-contract=off; a build that fuses them, as -march=native may, differs
// in the last bits), without their checks for infinite parts (a NaN or an
// infinity reaches the vector norm check of the next step).
void times_vector(std::size_t n, const std::vector<cplx>& m, const std::vector<cplx>& y,
                  std::vector<cplx>& out)
{
    const double* a = reinterpret_cast<const double*>(m.data());
    const double* v = reinterpret_cast<const double*>(y.data());
    for (std::size_t i = 0; i < n; ++i) {
        double re = 0.0, im = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
            const double ar = a[2 * (i * n + k)], ai = a[2 * (i * n + k) + 1];
            re += ar * v[2 * k] - ai * v[2 * k + 1];
            im += ar * v[2 * k + 1] + ai * v[2 * k];
        }
        out[i] = cplx(re, im);
    }
}

}  // namespace

// Rayleigh-quotient iteration on the pair (flutter.hpp); the screen's and the follow's.
cplx rayleigh_eigenvalue(int n, const std::vector<cplx>& r, const std::vector<cplx>& l,
                         std::vector<cplx>& y, double residual, int max_steps, bool* converged)
{
    if (converged) *converged = true;
    const std::size_t nn = static_cast<std::size_t>(n);
    double rf = 0.0;
    for (const cplx& v : r) rf += std::norm(v);
    rf = std::sqrt(rf);
    std::vector<cplx> ry(nn), ly(nn);
    LuFactors lu(n, std::vector<cplx>(nn * nn));
    double res_prev = 0.0;
    int factored = 0;
    for (int step = 0;; ++step) {
        double yy = 0.0;
        for (const cplx& v : y) yy += std::norm(v);
        const double ny = std::sqrt(yy);
        if (!(ny > 0.0) || !std::isfinite(ny))
            throw NumericalFailure("IPK = 1 screen: a mode's vector is zero or not finite");
        for (cplx& v : y) v /= ny;
        cplx q(0.0, 0.0);
        double lyy = 0.0;
        times_vector(nn, r, y, ry);
        times_vector(nn, l, y, ly);
        for (std::size_t i = 0; i < nn; ++i) {
            q += std::conj(ly[i]) * ry[i];
            lyy += std::norm(ly[i]);
        }
        const cplx rho = q / lyy;
        double res = 0.0;
        for (std::size_t i = 0; i < nn; ++i) res += std::norm(ry[i] - rho * ly[i]);
        res = std::sqrt(res);
        if (res <= residual * rf) return rho;
        const bool refactor = factored == 0 || res > 0.1 * res_prev;
        if ((refactor && factored == max_steps) || step == 4 * max_steps) {
            if (converged) *converged = false;
            return rho;
        }
        if (refactor) {
            for (std::size_t i = 0; i < nn; ++i)  // column-major R - rho L
                for (std::size_t k = 0; k < nn; ++k)
                    lu.a[i + k * nn] = r[i * nn + k] - rho * l[i * nn + k];
            ++factored;
            if (lu.factor("IPK = 1 screen R - rho L", Singular::report) > 0)
                return rho;  // R - rho L singular: rho is an eigenvalue
        }
        res_prev = res;
        y = ly;
        lu.solve(y.data(), 1, "IPK = 1 screen R - rho L");
    }
}

void sort_modes(std::vector<FlutterMode>& modes)
{
    std::stable_sort(modes.begin(), modes.end(), less_mode);
}

FlutterResult eigen_of(const FlutterInput& in, std::vector<cplx> z)
{
    FlutterResult out;
    out.z = std::move(z);
    const int n = in.nblade;
    const std::size_t nn = static_cast<std::size_t>(n) * in.nmode;  // unknowns
    const bool want = in.vectors > 0;
    std::vector<cplx> lam, vr;
    complex_eigen(static_cast<int>(nn), out.z, want, lam, vr);

    out.modes.reserve(nn);
    for (std::size_t j = 0; j < nn; ++j) {
        const cplx nu = lam[j] - 1.0;
        const cplx p = -nu / lam[j];
        if (!std::isfinite(p.real()) || !std::isfinite(p.imag()))
            throw NumericalFailure("flutter_eigen: eigenvalue 1 + nu = " + cplx_text(lam[j]) +
                                   " gives no finite p");
        FlutterMode m = flutter_mode_from_p(p, in.fref_hz);
        m.nu = nu;
        if (want) set_mode_shape(in, &vr[j * nn], m);
        out.modes.push_back(std::move(m));
    }
    std::stable_sort(out.modes.begin(), out.modes.end(), less_mode);
    if (in.vectors == 1)
        for (std::size_t j = 1; j < nn; ++j) {
            out.modes[j].shape.clear();
            out.modes[j].harmonics.clear();
            out.modes[j].nd = 0;
        }
    return out;
}

}  // namespace mistflut
