// The frequency-consistent (p-k) form, IPK = 1 (pk.hpp; docs/theory.md §8.1).
#include "pk.hpp"
#include "pk_detail.hpp"

#include "failure.hpp"
#include "fixed_point.hpp"
#include "forced_pk.hpp"
#include "lapack.hpp"
#include "strips.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

namespace mistflut {

namespace pk_detail {

// pk_detail.hpp's contracts.
double pk_next_lam(PkRoot& r, double lam, double f)
{
    const double next = fixed_point_next(r, lam, f, pk_tolerance);
    if (r.jump) {
        std::ostringstream msg;
        msg.precision(12);
        msg << "IPK = 1: no fixed point: lam0 Re sqrt(1+p(lam)) - lam changes sign by a jump "
               "between lam = "
            << r.a << " and lam = " << r.b
            << " (the followed mode's frequency jumps there, an acoustic resonance crossing)";
        throw NumericalFailure(msg.str());
    }
    return next;
}

FlutterInput pk_input(const Case& c, const std::vector<double>& support, double lam,
                      double damping_frequency_ratio, const std::vector<PhaseResult>* reuse,
                      const std::vector<char>& fresh, std::vector<PhaseResult>* used)
{
    if (c.iblade == 3)
        return strip_flutter_input(c, strip_aerodynamics(c, lam, 1), lam, damping_frequency_ratio);
    Case s = c;
    s.rfreq = lam;
    std::vector<PhaseResult> phases = reuse ? case_phases(s, *reuse, fresh) : case_phases(s);
    const FlutterInput in = flutter_input(s, phases, support, damping_frequency_ratio);
    if (used) *used = std::move(phases);
    return in;
}

bool can_reuse(const Case& c, const FlutterMode& m, const std::vector<PhaseResult>* reuse)
{
    return c.iblade != 3 && reuse && reuse->size() == static_cast<std::size_t>(c.nblade) &&
        m.harmonics.size() == reuse->size();
}

}  // namespace pk_detail

namespace {

using namespace pk_detail;

// A pass that matches by shape (follow_stage): the followed mode m by
// Rayleigh-quotient iteration from the last shape instead of a full
// eigensolve; false (the eigensolve decides) when it does not reach its
// residual or its vector's overlap |y_old^H y| is below pk_follow_overlap.
// m as eigen_of's: the shape's largest component 1, its harmonics, nodal
// diameter and family shares.
bool followed_by_rayleigh(const FlutterInput& in, const std::vector<cplx>& l,
                          const std::vector<cplx>& r, const std::vector<cplx>& shape,
                          FlutterMode& m)
{
    std::vector<cplx> y = shape;
    bool converged = false;
    const cplx rho = rayleigh_eigenvalue(static_cast<int>(y.size()), r, l, y, pk_follow_residual,
                                         pk_screen_steps, &converged);
    if (!converged || shape_overlap(shape, y) < pk_follow_overlap) return false;
    m = flutter_mode_from_p(1.0 / rho - 1.0, in.fref_hz);  // Z y = y / Omega^2
    m.nu = rho - 1.0;
    set_mode_shape(in, y.data(), m);
    return true;
}

// The followed mode among a full eigensolve's: first pass by_frequency, among
// the modes of the start's nodal diameter the one most nearly consistent (its
// frequency nearest lam/lam0; the report form's shapes of two branches near
// coalescence are alike); else by shape (largest |y_old^H y_new|).
FlutterMode matched_mode(const FlutterResult& res, const FlutterMode& start,
                         const std::vector<cplx>& shape, bool by_frequency, double ratio)
{
    std::size_t best = 0;
    double best_score = -1e300;
    bool any_nd = false;
    for (const FlutterMode& x : res.modes) any_nd = any_nd || x.nd == start.nd;
    for (std::size_t j = 0; j < res.modes.size(); ++j) {
        const FlutterMode& x = res.modes[j];
        double score = shape_overlap(shape, x.shape);
        if (by_frequency) {
            if (any_nd && x.nd != start.nd) continue;
            score = -std::fabs(std::sqrt(1.0 + x.p).real() - ratio);
        }
        if (score > best_score) {
            best_score = score;
            best = j;
        }
    }
    return res.modes[best];
}

// The exact passes' carry (follow_stage with the screen's series): for each
// phase the last coefficients computed exactly and their lam (0: none yet).
struct ExactPhases {
    std::vector<PhaseResult> at;
    std::vector<double> lam;
};

// Whether phase r's series may carry its coefficients from w_from to w_to:
// both in one panel and neither within 1e-6 of its width of a branch end (an
// acoustic resonance crossing, where the coefficients have a square root).
bool carriable(const PiecewiseSeries& s, double w_from, double w_to)
{
    for (const ChebyshevSeries& p : s.panels) {
        const double near = 1e-6 * (p.hi - p.lo);
        auto inside = [&](double w) {
            return w >= p.lo + (p.branch_lo ? near : 0.0) && w <= p.hi - (p.branch_hi ? near : 0.0);
        };
        if (inside(w_from) && inside(w_to)) return true;
    }
    return false;
}

// The phases of an exact pass at lam with the series: a phase that fresh asks
// for, whose harmonic (weight) is at most pk_carry_harmonic and whose series
// is carriable from its last exact lam to lam, takes those coefficients plus
// the series' change between the two, S(lam) - S(lam_last), instead of a new
// set (held[r] = 1, fresh[r] cleared); the others as base and fresh give.
std::vector<PhaseResult> carried_phases(const ScreenCoefficients& series, const ExactPhases& last,
                                        const std::vector<PhaseResult>& base,
                                        const std::vector<double>& weight, double lam, double lam0,
                                        std::vector<char>& fresh, std::vector<char>& held)
{
    std::vector<PhaseResult> out = base;
    held.assign(fresh.size(), 0);
    std::vector<cplx> from, to;
    for (std::size_t r = 0; r < fresh.size(); ++r) {
        if (!fresh[r] || weight[r] > pk_carry_harmonic || !(last.lam[r] > 0.0) ||
            !carriable(series.phase[r], last.lam[r] / lam0, lam / lam0))
            continue;
        held[r] = 1;
        fresh[r] = 0;
        out[r] = last.at[r];
        series_at(series.phase[r], last.lam[r] / lam0, from);
        series_at(series.phase[r], lam / lam0, to);
        LeCoefficients& c = out[r].smith.c;
        c = LeCoefficients{c.cfa + (to[0] - from[0]), c.cma + (to[1] - from[1]),
                           c.cfq + (to[2] - from[2]), c.cmq + (to[3] - from[3])};
    }
    return out;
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
namespace {

// The followed mode of one pass at lam (follow_stage): the eigenproblem of
// the phases base (fresh: those computed anew; used: the phases it took), the
// mode by Rayleigh-quotient iteration from shape (followed_by_rayleigh), or
// from a full eigensolve: by frequency on the first pass, else by shape.
FlutterMode pass_mode(const Case& c, const std::vector<double>& support, const FlutterMode& start,
                      double dfr, double lam, double lam0, const std::vector<PhaseResult>* base,
                      const std::vector<char>& fresh, const std::vector<cplx>& shape, bool first,
                      std::vector<PhaseResult>* used)
{
    const FlutterInput in = pk_input(c, support, lam, dfr, base, fresh, used);
    std::vector<cplx> l, rm;  // the pair behind Z; Z only for a full eigensolve
    pk_pencil(in, lam0, l, rm);
    FlutterMode m;
    if (first || !followed_by_rayleigh(in, l, rm, shape, m))
        m = matched_mode(eigen_of(in, pencil_z(l, rm)), start, shape, first, lam / lam0);
    return m;
}

// The carry's check: how far the held phases' carried change (the series'
// change since their last exact lam) moves sqrt(1 + p) of the pass's mode m,
// times lam0: the mode again with those phases not moved at all (infinite
// when that mode cannot be found). The carry errs by the change of the
// series' error over the same step, far less than the change itself where
// the series follows Smith's coefficients: an estimate, not a bound (mistuned
// TP125: 2.8e-12, the carry's error in p 8.0e-15).
double carry_check(const Case& c, const std::vector<double>& support, const FlutterMode& start,
                   double dfr, double lam, std::vector<PhaseResult> used, const ExactPhases& last,
                   const std::vector<char>& held, const FlutterMode& m)
{
    for (std::size_t r = 0; r < held.size(); ++r)
        if (held[r]) used[r] = last.at[r];
    try {
        const FlutterMode h = pass_mode(c, support, start, dfr, lam, c.rfreq, &used,
                                        std::vector<char>(c.nblade, 0), m.shape, false, nullptr);
        return c.rfreq * std::abs(std::sqrt(1.0 + h.p) - std::sqrt(1.0 + m.p));
    } catch (const NumericalFailure&) {
        return std::numeric_limits<double>::infinity();
    }
}

// One stage of consistent_mode: passes from lam (the search rf so far, the
// shape to match; by_frequency: the first pass matches by frequency within
// the start's nodal diameter instead) until lam settles to pk_tolerance;
// returns the mode with pk_iterations the passes, rf.slope then the slope of
// f through its last two evaluations (0 with one). The passes that match by
// shape take the mode by Rayleigh-quotient iteration (followed_by_rayleigh),
// the consistent one too (its residual pk_follow_residual |R|_F). With
// guide, the phases having a series take its coefficients at lam (no
// coefficient computed). With series (the exact stage after a guided one),
// a pass after the first carries the phases carried_phases allows; one that
// settles so must pass carry_check within the tolerance left, else it is made
// again at the same lam with those phases computed (a pass more; the mode's
// pk_carried counts the sets carried and kept).
FlutterMode follow_stage(const Case& c, const std::vector<double>& support,
                         const FlutterMode& start, double damping_frequency_ratio,
                         const std::vector<PhaseResult>* reuse, const ScreenCoefficients* guide,
                         const ScreenCoefficients* series, double& lam, std::vector<cplx>& shape,
                         PkRoot& rf, bool by_frequency)
{
    const bool strips = c.iblade == 3;
    const bool skip = can_reuse(c, start, reuse);
    std::vector<double> weight = start.harmonics;
    const double lam0 = strips ? 1.0 : c.rfreq;
    if (guide || !skip) series = nullptr;
    ExactPhases last;
    if (series) last = ExactPhases{*reuse, std::vector<double>(c.nblade, 0.0)};
    std::vector<PhaseResult> redo;  // a carried pass's phases, its held ones to compute
    std::vector<char> held(c.nblade, 0);
    int carried_sets = 0;
    for (int it = 1; it <= pk_max_iterations; ++it) {
        std::vector<char> fresh(c.nblade, 1);
        for (std::size_t r = 0; skip && r < weight.size(); ++r)
            fresh[r] = weight[r] > pk_phase_floor;
        std::vector<PhaseResult> base = std::move(redo), used;
        redo.clear();
        if (!base.empty()) {
            fresh = held;  // the carried pass again: only its held phases computed
            held.assign(c.nblade, 0);
        } else if (guide) {
            base = screen_phases(*guide, *reuse, lam, lam0);
            for (int r = 0; r < c.nblade; ++r)
                fresh[r] = fresh[r] && guide->phase[r].panels.empty();
        } else if (series && it < pk_max_iterations) {
            base = carried_phases(*series, last, *reuse, weight, lam, lam0, fresh, held);
        }
        const std::vector<PhaseResult>* from = !base.empty() ? &base : skip ? reuse : nullptr;
        FlutterMode m = pass_mode(c, support, start, damping_frequency_ratio, lam, lam0, from,
                                  fresh, shape, it == 1 && by_frequency, &used);
        const double next = lam0 * std::sqrt(1.0 + m.p).real();
        if (!std::isfinite(next) || !(next > 0.0))
            throw NumericalFailure("IPK = 1: a mode's frequency is not positive");
        for (int r = 0; series && r < c.nblade; ++r)
            if (fresh[r]) {
                last.at[r] = used[r];
                last.lam[r] = lam;
            }
        shape = m.shape;
        if (skip && m.harmonics.size() == weight.size())
            for (std::size_t r = 0; r < weight.size(); ++r)
                weight[r] = std::max(start.harmonics[r], m.harmonics[r]);
        const int now = static_cast<int>(std::count(held.begin(), held.end(), 1));
        const bool settled = std::fabs(next - lam) <= pk_tolerance * lam;
        if (settled && now > 0 &&
            std::fabs(next - lam) +
                    carry_check(c, support, start, damping_frequency_ratio, lam, used, last, held,
                                m) >
                pk_tolerance * lam) {
            redo = std::move(used);
            continue;
        }
        carried_sets += now;
        if (settled) {
            rf.slope = rf.evaluated && lam != rf.lam_prev
                ? (next - lam - rf.f_prev) / (lam - rf.lam_prev)
                : 0.0;
            m.pk_iterations = it;
            m.pk_carried = carried_sets;
            m.rfreq_mode = strips ? lam * c.rfreq : lam;  // IBLADE = 3: the reference strip's
            return m;
        }
        held.assign(c.nblade, 0);
        lam = pk_next_lam(rf, lam, next - lam);
    }
    std::ostringstream msg;
    msg << "IPK = 1: the mode starting at p = " << start.p << " did not settle to " << pk_tolerance
        << " in " << pk_max_iterations << " iterations (last lam " << lam << ")";
    throw NumericalFailure(msg.str());
}

// In:  a tuned row's mode (at most two phases present, their coefficients
//      exact: no guide), its start and the fixed point found from it.
// Out: the least stable fixed point of its branch within lam0 +- twice the
//      larger of the start's report-form and the found root's distance from
//      lam0: f = g - lam at those ends and at the present phases' resonance
//      crossings between (g has a square-root cusp there and the search may
//      pass a root); each interval where f changes sign and that does not
//      hold the root found is searched within its bracket (a jump there, no
//      fixed point, is passed over).
FlutterMode least_stable_on_branch(const Case& c, const std::vector<double>& support,
                                   const FlutterMode& start, double dfr,
                                   const std::vector<PhaseResult>* reuse, const FlutterMode& found)
{
    std::vector<char> fresh(c.nblade, 0);
    int present = 0;
    for (int r = 0; can_reuse(c, start, reuse) && r < c.nblade; ++r) {
        fresh[r] = std::max(start.harmonics[r], found.harmonics[r]) > pk_phase_floor;
        present += fresh[r];
    }
    if (present == 0 || present > 2 || c.iaero != 1) return found;
    const double lam0 = c.rfreq, root = found.rfreq_mode;
    std::vector<std::pair<double, double>> at{
        {lam0, lam0 * std::sqrt(1.0 + start.p).real() - lam0}};
    const double reach = 2.0 * std::max(std::fabs(at[0].second), std::fabs(root - lam0));
    const double lo = std::max(0.5 * lam0, lam0 - reach), hi = lam0 + reach;
    const std::vector<std::vector<double>> cross =
        phase_resonance_crossings(c, lo / lam0, hi / lam0);
    std::vector<double> lams{lo, hi, root};
    for (int r = 0; r < c.nblade; ++r)
        for (double w : cross[r])
            if (fresh[r] && w * lam0 > lo && w * lam0 < hi) lams.push_back(w * lam0);
    std::sort(lams.begin(), lams.end());
    lams.erase(std::unique(lams.begin(), lams.end()), lams.end());
    for (double lam : lams) {  // f at each (the report form's at lam0, 0 at the root)
        if (lam == lam0 || lam == root) {
            if (lam == root) at.emplace_back(root, 0.0);
            continue;
        }
        const FlutterInput in = pk_input(c, support, lam, dfr, reuse, fresh);
        std::vector<cplx> l, rm;
        pk_pencil(in, lam0, l, rm);
        FlutterMode m;
        if (!followed_by_rayleigh(in, l, rm, found.shape, m))
            m = matched_mode(eigen_of(in, pencil_z(l, rm)), found, found.shape, false, 1.0);
        at.emplace_back(lam, lam0 * std::sqrt(1.0 + m.p).real() - lam);
    }
    std::sort(at.begin(), at.end());
    FlutterMode best = found;
    for (std::size_t k = 0; k + 1 < at.size(); ++k) {
        const auto [a, fa] = at[k];
        const auto [b, fb] = at[k + 1];
        if (a == root || b == root || fa == 0.0 || fb == 0.0 || (fa > 0.0) == (fb > 0.0)) continue;
        PkRoot rf;
        rf.bracket = rf.evaluated = true;
        rf.a = rf.lam_prev = a;
        rf.fa = rf.f_prev = fa;
        rf.b = b;
        rf.fb = fb;
        double lam = a - fa * (b - a) / (fb - fa);
        std::vector<cplx> shape = found.shape;
        try {
            const FlutterMode x = follow_stage(c, support, found, dfr, reuse, nullptr, nullptr, lam,
                                               shape, rf, false);
            if (x.p.imag() < best.p.imag()) best = x;
        } catch (const NumericalFailure&) {}  // a jump across the crossing: no fixed point
    }
    return best;
}

}  // namespace

FlutterMode consistent_mode(const Case& c, const std::vector<double>& support,
                            const FlutterMode& start, double damping_frequency_ratio,
                            const std::vector<PhaseResult>* reuse, const ScreenCoefficients* guide)
{
    // IBLADE = 3: lam is the frequency ratio w/w0 of every strip's
    // coefficients (lam_j = ratio lam_j0), lam0 = 1 (docs/theory.md §8.2).
    const double lam0 = c.iblade == 3 ? 1.0 : c.rfreq;
    std::vector<cplx> shape = start.shape;
    double lam = lam0 * std::sqrt(1.0 + start.p).real();
    PkRoot rf;
    rf.lam_prev = lam0;
    rf.f_prev = lam - lam0;
    bool by_frequency = true;
    bool guided = false;
    if (guide && c.iblade != 3 && reuse && reuse->size() == static_cast<std::size_t>(c.nblade))
        for (const PiecewiseSeries& s : guide->phase) guided = guided || !s.panels.empty();
    if (guided) {
        // The same search on the interpolated coefficients first; the exact
        // one then starts at its end (no earlier point: its first step is
        // Newton's with the slope of f on the interpolant, or the fixed-point
        // step without one) and matches by shape. If it fails, the exact
        // search from the report form as without a guide.
        double lg = lam;
        std::vector<cplx> sg = shape;
        PkRoot rg = rf;
        try {
            follow_stage(c, support, start, damping_frequency_ratio, reuse, guide, nullptr, lg, sg,
                         rg, true);
            lam = lg;
            shape = sg;
            rf = PkRoot();
            rf.lam_prev = lam;
            rf.slope = rg.slope;
            by_frequency = false;
        } catch (const NumericalFailure&) {}
    }
    const FlutterMode found = follow_stage(c, support, start, damping_frequency_ratio, reuse,
                                           nullptr, guided ? guide : nullptr, lam, shape, rf,
                                           by_frequency);
    return least_stable_on_branch(c, support, start, damping_frequency_ratio, reuse, found);
}

bool pk_follows_every_mode(const Case& c)
{
    const int dof = c.iblade == 2 ? 2 : c.iblade == 3 ? c.nmode : 1;
    return c.npk == 0 || c.npk >= c.nblade * dof;
}

// NPK = 0 (or at least every mode): every mode followed from the report
// form. Else the screen (screen_modes, up to pk_screen_passes passes) ranks
// the modes by their estimated damping (Im p, then Re p, then the report
// form's order) and the NPK first of that
// ranking are followed from the report form, as NPK = 0 follows them (so each
// settles where NPK = 0's does).
void make_frequency_consistent(const Case& c, const std::vector<double>& support, CaseResult& r,
                               double damping_frequency_ratio)
{
    std::vector<FlutterMode>& modes = r.eigen.modes;
    const std::size_t n = modes.size();
    std::vector<std::size_t> follow(n);
    for (std::size_t j = 0; j < n; ++j) follow[j] = j;
    ScreenCoefficients guide;
    if (c.iblade != 3 && r.phases.size() == static_cast<std::size_t>(c.nblade))
        guide = screen_coefficients(c, modes, r.phases);
    if (!pk_follows_every_mode(c) && static_cast<std::size_t>(c.npk) < n) {
        const PkScreen screen = screen_modes(c, support, modes, r.phases, damping_frequency_ratio,
                                             pk_screen_width, true, &guide);
        std::stable_sort(follow.begin(), follow.end(), [&](std::size_t a, std::size_t b) {
            const cplx pa = screen.p[a], pb = screen.p[b];
            if (pa.imag() != pb.imag()) return pa.imag() < pb.imag();
            return pa.real() < pb.real();
        });
        follow.resize(c.npk);
        // A tuned row (no phase interpolated: every follow a few exact sets)
        // also follows the report form's NPK least stable (modes is in its
        // order): the screen can settle on another fixed point of a branch
        // than its least stable one (tuned TP125 at RFREQ 1.878: ND -5's
        // screen estimate Im p 0.021, its consistent mode -0.0021).
        bool tuned = c.iblade != 3 && guide.phase.size() == n;
        for (const PiecewiseSeries& p : guide.phase) tuned = tuned && p.panels.empty();
        for (std::size_t j = 0; tuned && j < static_cast<std::size_t>(c.npk); ++j)
            if (std::find(follow.begin(), follow.end(), j) == follow.end()) follow.push_back(j);
    }
    std::vector<char> followed(n, 0);
    std::vector<FlutterMode> out;
    out.reserve(n);
    for (std::size_t j : follow) {
        out.push_back(
            consistent_mode(c, support, modes[j], damping_frequency_ratio, &r.phases, &guide));
        followed[j] = 1;
    }
    // The consistent modes first, sorted among themselves; the rest keep
    // the report form's order.
    sort_modes(out);
    for (std::size_t j = 0; j < n; ++j)
        if (!followed[j]) out.push_back(modes[j]);
    modes = std::move(out);
}

}  // namespace mistflut
