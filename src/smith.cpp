// Smith's subsonic cascade theory: the unsteady leading-edge coefficients of a flat-plate
// cascade (the report's "Calculation procedure"), their transfer to the elastic axis
// (Appendix A, Eq. 13), acoustic resonance (Eq. 4) and incipient flutter (Eq. 3).
// docs/theory.md states the equations (§2-§3) and the numerical method in full (§4).
//
// How a coefficient is computed (c = U = rho = 1):
//  1. The integral equation on the reference blade, v(X) = PV int_0^1 K(X - X0) J(X0) dX0,
//     has a kernel that is a sum over the cascade modes kap_m = (beta + 2 pi m)/s plus the
//     wakes (smith_flow.cpp). Modes near the origin are summed explicitly; the rest, the
//     "tail", is expanded in 1/m and summed in closed form by polylogarithms Li_j
//     (smith_kernel.cpp). The tail's pole part is the Cauchy kernel C0/x, C0 = -sqrt(1-M^2)/(2 pi),
//     taken out analytically; what is left splits as Kr(x) = P(x) log|x| + R(x) with P and R
//     smooth, both fitted per phase by Chebyshev interpolants (smith_numerics.cpp).
//  2. The pressure jump is a Glauert series of N terms (Kutta condition and the leading-edge
//     singularity built in), collocated at N points (smith_collocation.cpp). The Cauchy part
//     and the log part are integrated exactly, R by Gauss-Legendre; an explicit mode that is
//     nearly acoustically resonant is bordered (an extra unknown), so that the value is finite
//     and continuous at Eq. (4).
//  3. Legacy solution: N = NCOLL as in the 1980 program, with its own accuracy report: the
//     NCOLL + 2 solution on the same kernel as a cheap indicator and, when that exceeds
//     kLegacySuspect or it is asked for, the difference to the converged solution.
//     Converged solution: N grows through kLevels on the same fitted kernel until two
//     successive levels' LE coefficients agree to atol; the last difference is the error
//     estimate. Where the exact log coefficient P grows exponentially along the chord (small
//     s/c, high M lam) it is replaced by its Taylor polynomial (smith_kernel.cpp), so that R
//     carries no cancellation noise and the series converges to atol there too.
// smith_pressure_jump solves its upwash beside the pitch and translation ones and stops by
// the same test, so it is the same solution (Eq. 13 holds to rounding).
#include "smith.hpp"

#include <algorithm>
#include <iterator>
#include <limits>
#include <sstream>
#include <cmath>
#include <stdexcept>
#include <string>

#include "failure.hpp"
#include "smith_collocation.hpp"

namespace mistflut {

using namespace smith_detail;

namespace {

void validate(const Cascade& c, double beta)
{
    if (!std::isfinite(c.mach) || c.mach < 0.0 || c.mach >= 1.0)
        throw std::invalid_argument("smith: Mach number must satisfy 0 <= M < 1 (subsonic theory)");
    if (!std::isfinite(c.reduced_frequency) || c.reduced_frequency <= 0.0)
        throw std::invalid_argument("smith: reduced frequency lam must be > 0");
    if (!std::isfinite(c.gap_chord) || c.gap_chord <= 0.0)
        throw std::invalid_argument("smith: gap/chord s/c must be > 0");
    if (!std::isfinite(c.stagger_xi) || std::abs(c.stagger_xi) >= 0.5 * pi)
        throw std::invalid_argument("smith: stagger |xi| must be below 90 deg");
    if (!std::isfinite(beta)) throw std::invalid_argument("smith: interblade phase must be finite");
}

cplx force_of(const cplx* c, int N) { return 0.5 * c[0] + (N > 1 ? 0.25 * c[1] : 0.0); }
cplx moment_of(const cplx* c, int N)
{
    return 0.125 * (c[0] + (N > 1 ? c[1] : 0.0)) - (N > 2 ? 0.0625 * c[2] : 0.0);
}

LeCoefficients coefficients_from(const std::vector<cplx>& coef, int N)
{
    LeCoefficients c;
    c.cfa = force_of(&coef[0], N);
    c.cma = moment_of(&coef[0], N);
    c.cfq = force_of(&coef[N], N);
    c.cmq = moment_of(&coef[N], N);
    return c;
}

void check_finite(const LeCoefficients& c, double beta, const char* what)
{
    for (cplx z : {c.cfa, c.cma, c.cfq, c.cmq})
        if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
            throw NumericalFailure(std::string("smith_coefficients: non-finite ") + what + " at " +
                                   phase_text(beta));
}

// The converged sequence's series lengths: steps of 4 while the tables serve (N <= 40), then
// about 1.2 times per level, so the level difference estimates the error of the last level
// without wasting solves; 512 terms reach the tightest cascades of the domain (s/c 0.2,
// STAGGR 10, M 0.95: the neighbour 0.011 chord off the blade in the Prandtl-Glauert plane
// needs 448).
const int kLevels[] = {12, 16,  20,  24,  28,  32,  40,  48,  56,  64,  80,
                       96, 112, 128, 160, 192, 224, 256, 320, 384, 448, 512};

double max_difference(const LeCoefficients& a, const LeCoefficients& b)
{
    return std::max({std::abs(a.cfa - b.cfa), std::abs(a.cma - b.cma), std::abs(a.cfq - b.cfq),
                     std::abs(a.cmq - b.cmq)});
}

// The fitted kernel of one phase and the upwashes solved on it.
struct Problem {
    const Flow& f;
    KernelFit kf;
    LogTransform lt;
    cplx v0[3], v1[3];
    int nrhs;
};

// Why a converged series may stop, and what it reaches (measured over the grid of
// bench_smith's BM_DomainGrid and the corners of test_smith's SmithDomain test).
std::string reach_text(const Flow& f)
{
    std::ostringstream o;
    o.precision(3);
    o << "the pressure has " << f.phi << " rad of acoustic phase per chord (lam M^2/(1 - M^2)) and "
      << "the neighbour's leading edge is " << f.s * f.cx * f.bm
      << " chord off the blade in the Prandtl-Glauert plane (s cos(xi) sqrt(1 - M^2)); "
         "converged solutions are reached for M <= 0.95, lam <= 20 (up to 185 rad) and down to "
         "0.011 chord";
    return o.str();
}

// The converged series: the first level of kLevels whose LE coefficients agree with the
// previous level's to atol; *err gets that difference. Throws when the last level does not.
std::vector<cplx> converge(const Problem& p, double atol, int* terms, LeCoefficients* le,
                           LeCoefficients* err, const char* who)
{
    LeCoefficients prev;
    bool have = false;
    for (int N : kLevels) {
        std::vector<cplx> coef = solve_fitted(p.f, p.kf, p.lt, N, p.v0, p.v1, p.nrhs);
        const LeCoefficients c = coefficients_from(coef, N);
        check_finite(c, p.f.beta, "converged coefficient");
        if (have) {
            LeCoefficients e;
            e.cfa = std::abs(c.cfa - prev.cfa);
            e.cma = std::abs(c.cma - prev.cma);
            e.cfq = std::abs(c.cfq - prev.cfq);
            e.cmq = std::abs(c.cmq - prev.cmq);
            const double emax = std::max({e.cfa.real(), e.cma.real(), e.cfq.real(), e.cmq.real()});
            if (emax < atol) {
                *terms = N;
                *le = c;
                if (err) *err = e;
                return coef;
            }
        }
        prev = c;
        have = true;
    }
    throw NumericalFailure(std::string(who) + ": no convergence to atol with " +
                           std::to_string(kLevels[std::size(kLevels) - 1]) + " terms at " +
                           phase_text(p.f.beta) + "; " + reach_text(p.f));
}

// The legacy solution's indicator (NCOLL against NCOLL + 2) and, when asked or when the
// indicator exceeds kLegacySuspect, its difference to the converged solution.
void legacy_accuracy(const Problem& p, const SmithOptions& options, const LeCoefficients& legacy,
                     SmithResult* res)
{
    const int N2 = options.ncoll + 2;
    try {
        const std::vector<cplx> coef2 = solve_fitted(p.f, p.kf, p.lt, N2, p.v0, p.v1, 2);
        res->legacy_indicator = max_difference(legacy, coefficients_from(coef2, N2));
    } catch (const NumericalFailure&) {
        res->legacy_indicator = std::numeric_limits<double>::infinity();
    }
    if (!options.legacy_error && !(res->legacy_indicator > kLegacySuspect)) return;
    int terms = 0;
    try {
        converge(p, options.atol, &terms, &res->converged_c, nullptr, "smith_coefficients");
        res->legacy_difference = max_difference(legacy, res->converged_c);
    } catch (const NumericalFailure&) {
        res->legacy_difference = -1.0;
    }
}

// The series for the pitch and translation upwashes (and, if extra_v0/v1 are given, one more),
// for NCOLL terms (legacy) or converged (converge). With res (smith_coefficients, legacy),
// also the legacy accuracy.
std::vector<cplx> solve_case(const Flow& f, const SmithOptions& options, const cplx* extra_v0,
                             const cplx* extra_v1, int* terms, LeCoefficients* le,
                             LeCoefficients* err, const char* who, SmithResult* res = nullptr)
{
    const double fit_tol = options.fit_tol > 0.0 ? options.fit_tol : kFitTol;
    Problem p{f, fit_kernel(f, fit_tol), {}, {1.0, 1.0, 0.0}, {kI * f.lam, 0.0, 0.0}, 2};
    p.lt = log_transform(p.kf);
    if (extra_v0) {
        p.v0[2] = *extra_v0;
        p.v1[2] = *extra_v1;
        p.nrhs = 3;
    }
    if (options.converged) return converge(p, options.atol, terms, le, err, who);
    const int N = options.ncoll;
    std::vector<cplx> coef = solve_fitted(f, p.kf, p.lt, N, p.v0, p.v1, p.nrhs);
    *terms = N;
    *le = coefficients_from(coef, N);
    check_finite(*le, f.beta, "legacy coefficient");
    if (res) legacy_accuracy(p, options, *le, res);
    return coef;
}

}  // namespace

SmithResult smith_coefficients(const Cascade& cascade, double interblade_phase,
                               const SmithOptions& options)
{
    validate(cascade, interblade_phase);
    if (options.ncoll < kNcollMin || options.ncoll > kNcollMax)
        throw std::invalid_argument("smith: NCOLL must be between " + std::to_string(kNcollMin) +
                                    " and " + std::to_string(kNcollMax));
    if (options.converged && !(options.atol > 0.0))
        throw std::invalid_argument("smith: atol must be > 0");
    const Flow f = make_flow(cascade, interblade_phase);
    SmithResult res;
    res.modes = f.n1 - 1;
    res.near_resonance = f.near_resonance;
    solve_case(f, options, nullptr, nullptr, &res.terms, &res.c, &res.error, "smith_coefficients",
               &res);
    return res;
}

// Solved together with the pitch and translation upwashes and stopped by the same test as
// smith_coefficients, so that it is the same solution (same N): linear in v exactly.
std::vector<cplx> smith_pressure_jump(const Cascade& cascade, double interblade_phase,
                                      const SmithOptions& options, cplx v0, cplx v1,
                                      const std::vector<double>& x, cplx* force, cplx* moment_le)
{
    validate(cascade, interblade_phase);
    if (options.ncoll < kNcollMin || options.ncoll > kNcollMax)
        throw std::invalid_argument("smith: NCOLL must be between " + std::to_string(kNcollMin) +
                                    " and " + std::to_string(kNcollMax));
    if (options.converged && !(options.atol > 0.0))
        throw std::invalid_argument("smith: atol must be > 0");
    for (double xx : x)
        if (!(xx > 0.0 && xx <= 1.0))
            throw std::invalid_argument("smith_pressure_jump: points must lie in 0 < x <= 1");
    const Flow f = make_flow(cascade, interblade_phase);
    int N = 0;
    LeCoefficients le;
    const std::vector<cplx> all =
        solve_case(f, options, &v0, &v1, &N, &le, nullptr, "smith_pressure_jump");
    const cplx* coef = &all[size_t(2) * N];
    if (force) *force = force_of(coef, N);
    if (moment_le) *moment_le = moment_of(coef, N);
    std::vector<cplx> out;
    out.reserve(x.size());
    for (double xx : x) {
        const double th = std::acos(1.0 - 2.0 * xx);
        cplx jv = coef[0] * (std::sin(th) > 0.0 ? (1.0 + std::cos(th)) / std::sin(th) : 0.0);
        for (int j = 1; j < N; ++j) jv += coef[j] * std::sin(j * th);
        out.push_back(jv);
    }
    return out;
}

namespace smith_detail {

std::vector<double> log_moments(int N, int i, int count)
{
    if (N < 1 || i < 1 || i > N || count < 1)
        throw std::invalid_argument("log_moments: need 1 <= i <= N and count >= 1");
    std::vector<double> out(size_t(count), 0.0);
    fill_log_moments(collocation_cosines(N), i, count, out.data());
    return out;
}

}  // namespace smith_detail

cplx moment_about_axis(const LeCoefficients& c, double eta, double lam)
{
    return c.cma - eta * c.cfa - kI * lam * eta * c.cmq + kI * lam * eta * eta * c.cfq;
}

Resonance acoustic_resonance(const Cascade& c)
{
    validate(c, 0.0);
    const double M = c.mach, lam = c.reduced_frequency;
    const double sx = std::sin(c.stagger_xi), cx = std::cos(c.stagger_xi);
    const double root = std::sqrt(1.0 - M * M * cx * cx);
    const double f = c.gap_chord * lam * M / (1.0 - M * M);
    Resonance r;
    r.beta_plus = reduce_2pi(f * (M * sx + root));
    r.beta_minus = reduce_2pi(f * (M * sx - root));
    return r;
}

bool subresonant(const Cascade& c, double interblade_phase)
{
    validate(c, interblade_phase);
    const Flow f = flow_constants(c, interblade_phase);
    return std::abs(f.ustar) > f.del;
}

std::vector<double> incipient_flutter_axes(const LeCoefficients& c, double lam)
{
    // lam Re(C_Fq) eta^2 - (Im C_Fa + lam Re C_Mq) eta + Im C_Ma = 0
    const double qa = lam * c.cfq.real();
    const double qb = -(c.cfa.imag() + lam * c.cmq.real());
    const double qc = c.cma.imag();
    std::vector<double> roots;
    const double scale = std::abs(qa) + std::abs(qb) + std::abs(qc);
    if (!(scale > 0.0)) return roots;
    if (std::abs(qa) <= 1e-14 * scale) {
        if (std::abs(qb) > 1e-14 * scale) roots.push_back(-qc / qb);
    } else {
        const double disc = qb * qb - 4.0 * qa * qc;
        if (disc >= 0.0) {
            const double sq = std::sqrt(disc);
            const double qq = -0.5 * (qb + (qb >= 0.0 ? sq : -sq));
            roots.push_back(qq / qa);
            if (qq != 0.0) roots.push_back(qc / qq);
        }
    }
    std::vector<double> out;
    for (double r : roots)
        if (r >= 0.0 && r <= 1.0) out.push_back(r);
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace mistflut
