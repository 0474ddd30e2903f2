// The frequency-consistent (p-k) form, IPK = 1 (pk.hpp; docs/theory.md §8.1).
#include "pk.hpp"

#include "failure.hpp"
#include "strips.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace mistflut {

namespace {

// The root search on f(lam) = g(lam) - lam: the last point, the bracket (once
// f has changed sign: f(lo) > 0 > f(hi) or the reverse), the Illinois halving
// flags. The report form's point (lam0, f0) is the first secant point but
// never a bracket end: its mode is the start, not yet the followed one (the
// first pass may pick another branch of the nodal diameter).
struct PkRoot {
    double lam_prev = 0.0, f_prev = 0.0;
    bool evaluated = false;  // (lam_prev, f_prev) is an evaluation of the followed mode
    bool bracket = false;
    double a = 0.0, fa = 0.0, b = 0.0, fb = 0.0;
    int side = 0;  // which end was kept last (Illinois: -1 a, +1 b)
};

// Adds the evaluation (lam, f) to the bracket.
void pk_record(PkRoot& r, double lam, double f)
{
    if (!r.bracket) {
        if (r.evaluated && r.f_prev != 0.0 && (f > 0.0) != (r.f_prev > 0.0)) {
            r.bracket = true;
            r.a = std::min(lam, r.lam_prev);
            r.fa = lam < r.lam_prev ? f : r.f_prev;
            r.b = std::max(lam, r.lam_prev);
            r.fb = lam < r.lam_prev ? r.f_prev : f;
        }
        return;
    }
    if ((f > 0.0) == (r.fa > 0.0)) {
        r.a = lam;
        r.fa = f;
        if (r.side == -1) r.fb *= 0.5;  // Illinois: b kept twice, halve its weight
        r.side = -1;
    } else {
        r.b = lam;
        r.fb = f;
        if (r.side == 1) r.fa *= 0.5;
        r.side = 1;
    }
}

// In:  the search so far, the evaluation (lam, f) just made (|f| above the
//      tolerance).
// Out: the next lam. The secant through the last two points; without a
//      bracket it is replaced by the fixed-point step lam + f when it is not
//      finite and positive, longer than 2|f| (|g'| > 1/2), or the residual
//      did not halve (the secant cycling across a kink of g); with a bracket
//      by the Illinois step when the secant leaves the bracket or the
//      residual did not halve. A bracket narrower than the tolerance with f
//      of one sign at each end is a jump of g: no fixed point (throws).
double pk_next_lam(PkRoot& r, double lam, double f)
{
    const bool shrank = std::fabs(f) <= 0.5 * std::fabs(r.f_prev);
    double secant = std::numeric_limits<double>::quiet_NaN();
    if (f != r.f_prev) secant = lam - f * (lam - r.lam_prev) / (f - r.f_prev);
    const bool was_bracketed = r.bracket;
    pk_record(r, lam, f);
    r.evaluated = true;
    r.f_prev = f;
    r.lam_prev = lam;
    if (!r.bracket) {
        if (std::isfinite(secant) && secant > 0.0 &&
            std::fabs(secant - lam) <= 2.0 * std::fabs(f) && shrank)
            return secant;
        return lam + f;
    }
    if (r.b - r.a <= pk_tolerance * r.b) {
        std::ostringstream msg;
        msg.precision(12);
        msg << "IPK = 1: no fixed point: lam0 Re sqrt(1+p(lam)) - lam changes sign by a jump "
               "between lam = "
            << r.a << " and lam = " << r.b
            << " (the followed mode's frequency jumps there, an acoustic resonance crossing)";
        throw NumericalFailure(msg.str());
    }
    if (was_bracketed && shrank && std::isfinite(secant) && secant > r.a && secant < r.b)
        return secant;
    const double x = r.a - r.fa * (r.b - r.a) / (r.fb - r.fa);
    return x > r.a && x < r.b ? x : 0.5 * (r.a + r.b);
}

}  // namespace

// In:  the case (RFREQ = lam0), its support compliance, a report-form mode
//      with its shape.
// Out: the mode of (Kbar - (mu/lam0^2) Abar(lam)) y = Omega^2 Mbar y with
//      lam = lam0 Re sqrt(1+p) to pk_tolerance, nearest in shape to the start.
// The root of f(lam) = g(lam) - lam, g(lam) = lam0 Re sqrt(1+p(lam)), by the
// secant through the last two evaluations (the report form the first, f(lam0)
// from the start mode, no coefficients needed), safeguarded (pk_next_lam):
// the fixed-point step lam <- g(lam) until f changes sign, then Illinois on
// the bracket, wherever the secant would leave it or not halve |f| (g has a
// square-root kink or a jump at each acoustic resonance crossing, on which
// the plain secant can cycle).
// With reuse (the report form's N phases), a phase whose harmonic in the
// followed mode (the larger of the start's and the last iteration's |u_r|,
// largest 1) is at most pk_phase_floor keeps its coefficients at lam0: it
// moves the followed eigenvalue by about |u_r| times its change, far below
// the tolerance (in a tuned row every phase but the mode's own).
FlutterMode consistent_mode(const Case& c, const std::vector<double>& support,
                            const FlutterMode& start, double damping_frequency_ratio,
                            const std::vector<PhaseResult>* reuse)
{
    // IBLADE = 3: lam is the frequency ratio w/w0 of every strip's
    // coefficients (lam_j = ratio lam_j0), lam0 = 1 (docs/theory.md §8.2).
    const bool strips = c.iblade == 3;
    const bool skip = !strips && reuse && reuse->size() == static_cast<std::size_t>(c.nblade) &&
        start.harmonics.size() == reuse->size();
    std::vector<double> weight = start.harmonics;
    const double lam0 = strips ? 1.0 : c.rfreq;
    std::vector<cplx> shape = start.shape;
    double lam = lam0 * std::sqrt(1.0 + start.p).real();
    PkRoot rf;
    rf.lam_prev = lam0;
    rf.f_prev = lam - lam0;
    for (int it = 1; it <= pk_max_iterations; ++it) {
        Case s = c;
        if (!strips) s.rfreq = lam;
        std::vector<char> fresh(weight.size());
        for (std::size_t r = 0; r < weight.size(); ++r) fresh[r] = weight[r] > pk_phase_floor;
        const FlutterInput in = strips
            ? strip_flutter_input(c, strip_aerodynamics(c, lam, 1), lam, damping_frequency_ratio)
            : flutter_input(s, skip ? case_phases(s, *reuse, fresh) : case_phases(s), support,
                            damping_frequency_ratio);
        const FlutterResult res = eigen_of(in, assemble_z_pk(in, lam0));
        // First pass: among the modes of the start's nodal diameter, the one
        // most nearly consistent (its frequency nearest lam/lam0); the report
        // form's shapes of two branches near coalescence are alike. Then the
        // shape decides (largest |y_old^H y_new|).
        std::size_t best = 0;
        double best_score = -1e300;
        bool any_nd = false;
        for (const FlutterMode& x : res.modes) any_nd = any_nd || x.nd == start.nd;
        for (std::size_t j = 0; j < res.modes.size(); ++j) {
            const FlutterMode& x = res.modes[j];
            double score = shape_overlap(shape, x.shape);
            if (it == 1) {
                if (any_nd && x.nd != start.nd) continue;
                score = -std::fabs(std::sqrt(1.0 + x.p).real() - lam / lam0);
            }
            if (score > best_score) {
                best_score = score;
                best = j;
            }
        }
        FlutterMode m = res.modes[best];
        const double next = lam0 * std::sqrt(1.0 + m.p).real();
        if (!std::isfinite(next) || !(next > 0.0))
            throw NumericalFailure("IPK = 1: a mode's frequency is not positive");
        shape = m.shape;
        if (skip && m.harmonics.size() == weight.size())
            for (std::size_t r = 0; r < weight.size(); ++r)
                weight[r] = std::max(start.harmonics[r], m.harmonics[r]);
        if (std::fabs(next - lam) <= pk_tolerance * lam) {
            m.pk_iterations = it;
            m.rfreq_mode = strips ? lam * c.rfreq : lam;  // IBLADE = 3: the reference strip's
            return m;
        }
        lam = pk_next_lam(rf, lam, next - lam);
    }
    std::ostringstream msg;
    msg << "IPK = 1: the mode starting at p = " << start.p << " did not settle to " << pk_tolerance
        << " in " << pk_max_iterations << " iterations (last lam " << lam << ")";
    throw NumericalFailure(msg.str());
}

void make_frequency_consistent(const Case& c, const std::vector<double>& support, CaseResult& r,
                               double damping_frequency_ratio)
{
    std::vector<FlutterMode>& modes = r.eigen.modes;
    const std::size_t count = c.npk == 0 ? modes.size()
                                         : std::min<std::size_t>(modes.size(), c.npk);
    for (std::size_t j = 0; j < count; ++j)
        modes[j] = consistent_mode(c, support, modes[j], damping_frequency_ratio, &r.phases);
    // The consistent modes first, sorted among themselves; the rest keep
    // the report form's order.
    std::vector<FlutterMode> consistent(modes.begin(), modes.begin() + count);
    sort_modes(consistent);
    std::copy(consistent.begin(), consistent.end(), modes.begin());
}

}  // namespace mistflut
