// The held-speed forced response, IPK = 1: interpolated loads, direct solves
// and located peaks (forced_pk.hpp; docs/theory.md §8.3).
#include "forced_pk.hpp"

#include "failure.hpp"
#include "fixed_point.hpp"
#include "forced.hpp"
#include "lapack.hpp"
#include "parallel.hpp"
#include "strips.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <utility>

namespace mistflut {

namespace {

constexpr int anchors = 7;  // frozen-load decompositions of held_speed_poles
// consistent_pole: |Re Omega - a| <= tolerance a, in at most that many steps.
constexpr double consistent_pole_tolerance = 1e-10;
constexpr int consistent_pole_steps = 60;

// The crossings in (lo, hi) of the cascades (functions of the frequency ratio)
// of an N-blade row, each with its phase r: a sign change of beta+- - beta_r
// on a grid of 400 intervals (the resonance once per grid point), located by
// bisection to 1e-15 relative; unsorted.
std::vector<std::pair<double, int>> phase_crossings_of(
    const std::vector<std::function<Cascade(double)>>& cascades, int nblade, double lo, double hi)
{
    std::vector<std::pair<double, int>> out;
    const int grid = 400;
    for (const auto& cascade : cascades) {
        std::vector<Resonance> at(grid + 1);
        for (int i = 0; i <= grid; ++i)
            at[i] = acoustic_resonance(cascade(i == 0 ? lo : lo + (hi - lo) * i / grid));
        for (int branch = 0; branch < 2; ++branch)
            for (int r = 1; r <= nblade; ++r) {
                const double beta = 2.0 * pi * r / nblade;
                auto miss_of = [&](const Resonance& res) {
                    return std::remainder((branch == 0 ? res.beta_plus : res.beta_minus) - beta,
                                          2.0 * pi);
                };
                auto miss = [&](double w) { return miss_of(acoustic_resonance(cascade(w))); };
                double a = lo, fa = miss_of(at[0]);
                for (int i = 1; i <= grid; ++i) {
                    double b = lo + (hi - lo) * i / grid, fb = miss_of(at[i]);
                    const double next = b, fnext = fb;
                    if ((fa < 0.0) != (fb < 0.0) && std::fabs(fa) < 0.5 * pi &&
                        std::fabs(fb) < 0.5 * pi) {
                        for (int it = 0; it < 100 && b - a > 1e-15 * b; ++it) {
                            const double m = 0.5 * (a + b), fm = miss(m);
                            if ((fm < 0.0) == (fa < 0.0)) {
                                a = m;
                                fa = fm;
                            } else {
                                b = m;
                            }
                        }
                        out.emplace_back(0.5 * (a + b), r);
                    }
                    a = next;
                    fa = fnext;
                }
            }
    }
    return out;
}

// The crossings in (lo, hi), ascending, those closer than 1e-9 relative one.
std::vector<double> kept_crossings(std::vector<double> out, double lo, double hi)
{
    std::sort(out.begin(), out.end());
    std::vector<double> kept;
    for (double w : out)
        if (w > lo * (1.0 + 1e-9) && w < hi * (1.0 - 1e-9) &&
            (kept.empty() || w - kept.back() > 1e-9 * w))
            kept.push_back(w);
    return kept;
}

// Every phase's crossings together (phase_crossings_of, kept_crossings).
std::vector<double> crossings_of(const std::vector<std::function<Cascade(double)>>& cascades,
                                 int nblade, double lo, double hi)
{
    std::vector<double> out;
    for (const auto& x : phase_crossings_of(cascades, nblade, lo, hi)) out.push_back(x.first);
    return kept_crossings(out, lo, hi);
}

// The cascade of a case (IBLADE 1, 2) at frequency ratio w.
std::function<Cascade(double)> case_cascade_at(const Case& c)
{
    return [&c](double w) {
        Case s = c;
        s.rfreq = w * c.rfreq;
        return case_cascade(s);
    };
}

}  // namespace

std::vector<double> resonance_crossings(const Case& c, double lo, double hi)
{
    std::vector<std::function<Cascade(double)>> cascades;
    if (c.iblade == 3) {
        for (int j = 0; j < c.nstrip; ++j)
            cascades.push_back([&c, j](double w) { return strip_cascade(c, j, w); });
    } else {
        cascades.push_back(case_cascade_at(c));
    }
    return crossings_of(cascades, c.nblade, lo, hi);
}

std::vector<double> strip_resonance_crossings(const Case& c, int j, double lo, double hi)
{
    return crossings_of({[&c, j](double w) { return strip_cascade(c, j, w); }}, c.nblade, lo, hi);
}

std::vector<std::vector<double>> phase_resonance_crossings(const Case& c, double lo, double hi)
{
    std::vector<std::vector<double>> by_phase(c.nblade);
    for (const auto& x : phase_crossings_of({case_cascade_at(c)}, c.nblade, lo, hi))
        by_phase[x.second - 1].push_back(x.first);
    for (std::vector<double>& w : by_phase) w = kept_crossings(w, lo, hi);
    return by_phase;
}
namespace {

// scale (assemble_z(in) - the same without loads) with abar = I: the loads.
std::vector<cplx> unit_compliance_loads(FlutterInput& in, double scale)
{
    const std::size_t d = static_cast<std::size_t>(in.nblade) * in.nmode;
    in.abar.assign(d * d, cplx(0.0, 0.0));
    for (std::size_t k = 0; k < d; ++k) in.abar[k * d + k] = 1.0;
    std::vector<cplx> a = assemble_z(in);
    in.cm.clear();
    in.qaero.clear();
    const std::vector<cplx> m = assemble_z(in);
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = scale * (a[i] - m[i]);
    return a;
}

}  // namespace

// In:  the case (RFREQ = lam0; IBLADE = 3 the strips' SRFREQ), Omega.
// Out: (mu/lam0^2) Abar(Omega lam0), the loads of flutter_input (IBLADE 1, 2:
//      mu/lam^2 at lam = Omega lam0, times Omega^2) or strip_flutter_input
//      (IBLADE = 3: weights at lam_j0 already), as assemble_z with abar = I
//      minus the same without loads.
std::vector<cplx> held_speed_loads(const Case& c, double omega, int nthreads)
{
    FlutterInput in;
    double scale = 1.0;
    if (c.iblade == 3) {
        in = strip_flutter_input(c, strip_aerodynamics(c, omega, nthreads), omega, 1.0);
    } else {
        Case s = c;
        s.rfreq = omega * c.rfreq;
        in = flutter_input(s, case_phases(s), {}, 1.0);
        scale = omega * omega;
    }
    return unit_compliance_loads(in, scale);
}

// In:  the case (IBLADE = 3), strip j (0-based), Omega.
// Out: strip j's share: strip_flutter_input's loads of that strip alone (its
//      weight and shapes, its N phases at Omega lam_j0), as held_speed_loads.
std::vector<cplx> strip_held_speed_loads(const Case& c, int j, double omega)
{
    Case dry = c;
    dry.iaero = 0;
    FlutterInput in = strip_flutter_input(dry, {}, omega, 1.0);
    const std::vector<PhaseResult> phases = strip_phases(c, j, omega);
    in.qaero = generalised_loads({strip_modes(c, omega)[j]}, {&phases});
    if (in.nmode == 1) in.cm = in.qaero;
    return unit_compliance_loads(in, 1.0);
}

namespace {

// a and b merged, ascending, equal values once.
std::vector<double> merged(std::vector<double> a, const std::vector<double>& b)
{
    a.insert(a.end(), b.begin(), b.end());
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    return a;
}

// Several terms: the sum of their absolute errors over the largest |entry| of
// the summed series at the evaluated frequencies (each a parallel slot).
double summed_bound(const FrequencyLoads& l, int nthreads)
{
    std::vector<double> big(l.nodes.size(), 0.0);
    parallel_for(static_cast<int>(l.nodes.size()), nthreads, [&](int i) {
        std::vector<cplx> v;
        series_at(l.aload, l.nodes[i], v);
        for (const cplx& x : v) big[i] = std::max(big[i], std::abs(x));
    });
    double error = 0.0;
    for (const TermLoads& t : l.terms) error += t.error;
    return error / std::max(*std::max_element(big.begin(), big.end()), 1e-300);
}

}  // namespace

FrequencyLoads interpolate_loads(const Case& c, double lo, double hi, int nthreads)
{
    if (!(lo > 0.0 && hi > lo))
        throw std::invalid_argument("interpolate_loads: the band is not 0 < lo < hi");
    FrequencyLoads out;
    if (c.iblade == 3) {
        for (int j = 0; j < c.nstrip; ++j)
            out.terms.push_back(
                term_series([&c, j](double w) { return strip_held_speed_loads(c, j, w); },
                            strip_resonance_crossings(c, j, lo, hi), j, lo, hi, SeriesRule(),
                            nthreads, out.aload));
    } else {
        out.terms.push_back(term_series([&c](double w) { return held_speed_loads(c, w); },
                                        resonance_crossings(c, lo, hi), 0, lo, hi, SeriesRule(),
                                        nthreads, out.aload));
    }
    for (const TermLoads& t : out.terms) {
        out.nodes = merged(out.nodes, t.nodes);
        out.crossings = merged(out.crossings, t.crossings);
        out.converged = out.converged && t.converged;
        out.smith_phases += static_cast<int>(t.nodes.size()) * c.nblade;
    }
    out.bound = out.terms.size() == 1 ? out.terms[0].bound : summed_bound(out, nthreads);
    return out;
}

void held_speed_solve(const HeldSpeedSystem& s, double omega, std::vector<cplx>& y,
                      std::vector<cplx>* dy)
{
    const int n = static_cast<int>(s.g.size());
    const std::size_t d = s.g.size();
    std::vector<cplx> l, dl;
    series_at(s.load, omega, l, dy ? &dl : nullptr);
    std::vector<cplx> h(d * d);  // column-major
    for (std::size_t i = 0; i < d; ++i)
        for (std::size_t j = 0; j < d; ++j)
            h[i + j * d] = (i == j ? 1.0 : 0.0) - omega * omega * s.rm[i * d + j] - l[i * d + j];
    LuFactors lu(n, std::move(h));
    const std::string context = "IPK = 1 forced response at Omega = " + std::to_string(omega);
    lu.factor(context);
    y = s.g;
    lu.solve(y.data(), 1, context);
    for (const cplx& v : y)
        if (!std::isfinite(v.real()) || !std::isfinite(v.imag()))
            throw NumericalFailure("IPK = 1 forced response: the response is not finite");
    if (!dy) return;
    dy->assign(d, cplx(0.0, 0.0));
    for (std::size_t i = 0; i < d; ++i)
        for (std::size_t j = 0; j < d; ++j)
            (*dy)[i] += (2.0 * omega * s.rm[i * d + j] + dl[i * d + j]) * y[j];
    lu.solve(dy->data(), 1, context);
}

HeldSpeedSystem held_speed_system(const FlutterInput& in, const FrequencyLoads& loads,
                                  const std::vector<cplx>& g)
{
    HeldSpeedSystem s;
    s.nblade = in.nblade;
    s.nmode = in.nmode;
    FlutterInput still = in;
    still.cm.clear();
    still.qaero.clear();
    s.rm = assemble_z(still);
    s.load = series_times(in.abar, loads.aload);
    s.g = g;
    return s;
}

std::vector<cplx> held_speed_poles(const HeldSpeedSystem& s, double lo, double hi)
{
    const std::size_t d = s.g.size();
    std::vector<double> at(anchors);
    for (int i = 0; i < anchors; ++i)
        at[i] = 0.5 * (lo + hi) - 0.5 * (hi - lo) * std::cos(pi * (i + 0.5) / anchors);
    std::vector<cplx> poles, l, values, vectors;
    for (int i = 0; i < anchors; ++i) {
        series_at(s.load, at[i], l);
        std::vector<cplx> z(d * d);
        for (std::size_t e = 0; e < z.size(); ++e) z[e] = s.rm[e] + l[e] / (at[i] * at[i]);
        complex_eigen(static_cast<int>(d), z, false, values, vectors);
        const double from = i == 0 ? -1e300 : 0.5 * (at[i - 1] + at[i]);
        const double to = i + 1 == anchors ? 1e300 : 0.5 * (at[i] + at[i + 1]);
        for (const cplx& v : values) {
            const cplx p = std::sqrt(1.0 / v);
            const double w = std::fabs(p.real());
            if (w >= from && w < to) poles.push_back(cplx(w, std::fabs(p.imag())));
        }
    }
    return poles;
}

namespace {

// The p-k eigenproblem of docs/theory.md §8.1 with the loads frozen at a:
// Z = (I - abar Aload(a))^-1 abar Mbar (zgetrf/zgetrs, info checked), its
// eigenvalues 1 + nu = 1/Omega^2; the poles Omega (Re Omega >= 0).
std::vector<cplx> frozen_poles(const HeldSpeedSystem& s, double a)
{
    const int n = static_cast<int>(s.g.size());
    const std::size_t d = s.g.size();
    std::vector<cplx> l, values, vectors;
    series_at(s.load, a, l);
    std::vector<cplx> m(d * d), z(d * d);  // column-major
    for (std::size_t i = 0; i < d; ++i)
        for (std::size_t j = 0; j < d; ++j) {
            m[i + j * d] = (i == j ? 1.0 : 0.0) - l[i * d + j];
            z[i + j * d] = s.rm[i * d + j];
        }
    LuFactors lu(n, std::move(m));
    lu.factor("IPK = 1 consistent pole");
    lu.solve(z.data(), n, "IPK = 1 consistent pole");
    std::vector<cplx> zr(d * d);  // row-major
    for (std::size_t i = 0; i < d; ++i)
        for (std::size_t j = 0; j < d; ++j) zr[i * d + j] = z[i + j * d];
    complex_eigen(n, zr, false, values, vectors);
    for (cplx& v : values) {
        v = std::sqrt(1.0 / v);
        if (v.real() < 0.0) v = -v;
    }
    return values;
}

cplx nearest(const std::vector<cplx>& poles, cplx to)
{
    cplx best = poles.front();
    for (const cplx& p : poles)
        if (std::abs(p - to) < std::abs(best - to)) best = p;
    return best;
}

}  // namespace

ConsistentPole consistent_pole(const HeldSpeedSystem& s, double near)
{
    const double lo = s.load.lo(), hi = s.load.hi();
    ConsistentPole out;
    double a = std::min(hi, std::max(lo, near));
    out.omega = nearest(frozen_poles(s, a), cplx(near, 0.0));
    double f = out.omega.real() - a;
    FixedPointSearch root;
    for (int it = 0; it < consistent_pole_steps && std::fabs(f) > consistent_pole_tolerance * a;
         ++it) {
        const double next = fixed_point_next(root, a, f, consistent_pole_tolerance);
        if (!std::isfinite(next) || next < lo || next > hi) return out;  // a jump or off the domain
        a = next;
        out.omega = nearest(frozen_poles(s, a), out.omega);
        f = out.omega.real() - a;
    }
    out.settled = std::fabs(f) <= consistent_pole_tolerance * a;
    out.damping = (out.omega * out.omega).imag();
    return out;
}

std::vector<BladePeak> held_speed_peaks(const HeldSpeedSystem& s, double lo, double hi)
{
    std::vector<double> x;
    for (int i = 0; i <= 24; ++i) x.push_back(lo + (hi - lo) * i / 24.0);
    for (const cplx& p : held_speed_poles(s, lo, hi))
        for (double v : {p.real() - p.imag(), p.real(), p.real() + p.imag()})
            if (v > lo && v < hi) x.push_back(v);
    std::sort(x.begin(), x.end());
    x.erase(std::unique(x.begin(), x.end()), x.end());
    const std::size_t nx = x.size();
    const int nb = s.nblade, nm = s.nmode;
    std::vector<double> amp2(nx * nb, 0.0);
    std::vector<cplx> y;
    for (std::size_t i = 0; i < nx; ++i) {
        held_speed_solve(s, x[i], y);
        for (int m = 0; m < nm; ++m)
            for (int k = 0; k < nb; ++k) amp2[i * nb + k] += std::norm(y[m * nb + k]);
    }
    return located_peaks(x, amp2, nb, [&s, nb, nm](int k, double w, double& a2, double& slope) {
        std::vector<cplx> yy, dy;
        held_speed_solve(s, w, yy, &dy);
        a2 = slope = 0.0;
        for (int m = 0; m < nm; ++m) {
            const cplx v = yy[m * nb + k];
            a2 += std::norm(v);
            slope += 2.0 * (std::conj(v) * dy[m * nb + k]).real();
        }
    });
}

}  // namespace mistflut
