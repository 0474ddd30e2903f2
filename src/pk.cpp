// The frequency-consistent (p-k) form, IPK = 1 (pk.hpp; docs/theory.md §8.1).
#include "pk.hpp"

#include "failure.hpp"
#include "fixed_point.hpp"
#include "forced_pk.hpp"
#include "lapack.hpp"
#include "strips.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace mistflut {

namespace {

// The root search on f(lam) = g(lam) - lam (fixed_point.hpp).
using PkRoot = FixedPointSearch;

// The next lam of the search (fixed_point_next, to pk_tolerance); a jump of g
// (no fixed point) is a numerical failure naming the bracket.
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

// In:  the case, its support compliance, the lam of the coefficients
//      (IBLADE = 3: the frequency ratio of every strip's), with reuse and
//      fresh the phases to keep (fresh[r - 1] = 0) and those to recompute.
// Out: the eigenproblem input at lam with the flow speed held (its Z is
//      assemble_z_pk(in, lam0), lam0 = RFREQ; IBLADE = 3: 1).
FlutterInput pk_input(const Case& c, const std::vector<double>& support, double lam,
                      double damping_frequency_ratio, const std::vector<PhaseResult>* reuse,
                      const std::vector<char>& fresh)
{
    if (c.iblade == 3)
        return strip_flutter_input(c, strip_aerodynamics(c, lam, 1), lam, damping_frequency_ratio);
    Case s = c;
    s.rfreq = lam;
    return flutter_input(s, reuse ? case_phases(s, *reuse, fresh) : case_phases(s), support,
                         damping_frequency_ratio);
}

// The report form's phases may stand in for the phases a mode lacks (IBLADE
// 1, 2 with the case's own N phases and a mode whose harmonics are known).
bool can_reuse(const Case& c, const FlutterMode& m, const std::vector<PhaseResult>* reuse)
{
    return c.iblade != 3 && reuse && reuse->size() == static_cast<std::size_t>(c.nblade) &&
        m.harmonics.size() == reuse->size();
}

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

// One stage of consistent_mode: passes from lam (the search rf so far, the
// shape to match; by_frequency: the first pass matches by frequency within
// the start's nodal diameter instead) until lam settles to pk_tolerance;
// returns the mode with pk_iterations the passes, rf.slope then the slope of
// f through its last two evaluations (0 with one). The passes that match by
// shape take the mode by Rayleigh-quotient iteration (followed_by_rayleigh),
// the consistent one too (its residual pk_follow_residual |R|_F). With
// guide, the phases having a series take its coefficients at lam (no
// coefficient computed).
FlutterMode follow_stage(const Case& c, const std::vector<double>& support,
                         const FlutterMode& start, double damping_frequency_ratio,
                         const std::vector<PhaseResult>* reuse, const ScreenCoefficients* guide,
                         double& lam, std::vector<cplx>& shape, PkRoot& rf, bool by_frequency)
{
    const bool strips = c.iblade == 3;
    const bool skip = can_reuse(c, start, reuse);
    std::vector<double> weight = start.harmonics;
    const double lam0 = strips ? 1.0 : c.rfreq;
    for (int it = 1; it <= pk_max_iterations; ++it) {
        std::vector<char> fresh(c.nblade, 1);
        for (std::size_t r = 0; skip && r < weight.size(); ++r)
            fresh[r] = weight[r] > pk_phase_floor;
        std::vector<PhaseResult> guided;
        if (guide) {
            guided = screen_phases(*guide, *reuse, lam, lam0);
            for (int r = 0; r < c.nblade; ++r)
                fresh[r] = fresh[r] && guide->phase[r].panels.empty();
        }
        const FlutterInput in = pk_input(c, support, lam, damping_frequency_ratio,
                                         guide      ? &guided
                                             : skip ? reuse
                                                    : nullptr,
                                         fresh);
        std::vector<cplx> l, rm;  // the pair behind Z; Z only for a full eigensolve
        pk_pencil(in, lam0, l, rm);
        const bool first = it == 1 && by_frequency;
        FlutterMode m;
        const bool quick = !first && followed_by_rayleigh(in, l, rm, shape, m);
        if (!quick)
            m = matched_mode(eigen_of(in, pencil_z(l, rm)), start, shape, first, lam / lam0);
        const double next = lam0 * std::sqrt(1.0 + m.p).real();
        if (!std::isfinite(next) || !(next > 0.0))
            throw NumericalFailure("IPK = 1: a mode's frequency is not positive");
        shape = m.shape;
        if (skip && m.harmonics.size() == weight.size())
            for (std::size_t r = 0; r < weight.size(); ++r)
                weight[r] = std::max(start.harmonics[r], m.harmonics[r]);
        if (std::fabs(next - lam) <= pk_tolerance * lam) {
            rf.slope = rf.evaluated && lam != rf.lam_prev
                ? (next - lam - rf.f_prev) / (lam - rf.lam_prev)
                : 0.0;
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
            const FlutterMode x =
                follow_stage(c, support, found, dfr, reuse, nullptr, lam, shape, rf, false);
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
            follow_stage(c, support, start, damping_frequency_ratio, reuse, guide, lg, sg, rg,
                         true);
            lam = lg;
            shape = sg;
            rf = PkRoot();
            rf.lam_prev = lam;
            rf.slope = rg.slope;
            by_frequency = false;
        } catch (const NumericalFailure&) {}
    }
    const FlutterMode found = follow_stage(c, support, start, damping_frequency_ratio, reuse,
                                           nullptr, lam, shape, rf, by_frequency);
    return least_stable_on_branch(c, support, start, damping_frequency_ratio, reuse, found);
}

LeCoefficients screen_node(const Case& c, double beta, double lam)
{
    Cascade cascade = case_cascade(c);
    cascade.reduced_frequency = lam;
    SmithOptions options = case_smith_options(c);
    options.atol = std::max(c.atol, pk_screen_atol);
    options.fit_tol = pk_screen_fit;
    try {
        return smith_coefficients(cascade, beta, options).c;
    } catch (const NumericalFailure&) {
        options.fit_tol = 0.0;
        return smith_coefficients(cascade, beta, options).c;
    }
}

ScreenCoefficients screen_coefficients(const Case& c, const std::vector<FlutterMode>& modes,
                                       const std::vector<PhaseResult>& phases)
{
    const double lam0 = c.rfreq;
    std::vector<double> lo(c.nblade, 1.0), hi(c.nblade, 1.0);  // in w
    std::vector<int> present(c.nblade, 0);
    for (const FlutterMode& m : modes) {
        const double w = std::sqrt(1.0 + m.p).real();
        for (int r = 0; r < c.nblade; ++r)
            if (!can_reuse(c, m, &phases) || m.harmonics[r] > pk_phase_floor) {
                lo[r] = std::min(lo[r], w);
                hi[r] = std::max(hi[r], w);
                ++present[r];
            }
    }
    ScreenCoefficients out;
    out.phase.resize(c.nblade);
    // The crossings on the bands and on their mirror images about w = 1.
    const double low = (1.0 - pk_screen_margin) * *std::min_element(lo.begin(), lo.end());
    const double high = (1.0 + pk_screen_margin) * *std::max_element(hi.begin(), hi.end());
    const double floor = std::max(0.5 * low, std::min(low, 2.0 - high));
    const std::vector<std::vector<double>> crossings =
        phase_resonance_crossings(c, floor, std::max(high, 2.0 - low));
    SeriesRule rule;
    rule.start = pk_screen_start;
    rule.tolerance = pk_screen_tolerance;
    rule.max_intervals = pk_screen_max_intervals;
    rule.branch_band_ends = false;
    for (int r = 0; r < c.nblade; ++r) {
        if (present[r] <= pk_screen_exact_modes || !(hi[r] > lo[r])) continue;
        const double width = hi[r] - lo[r];
        if (lo[r] < 1.0) lo[r] -= pk_screen_margin * width;
        if (hi[r] > 1.0) hi[r] += pk_screen_margin * width;
        std::vector<double> inner;
        for (double w : crossings[r])
            if (w > lo[r] * (1.0 + 1e-9) && w < hi[r] * (1.0 - 1e-9)) inner.push_back(w);
        if (inner.empty() && lo[r] < 1.0 && hi[r] > 1.0) {
            // One panel: centred on w = 1 if no crossing enters it, so that
            // the report form's coefficients are every level's middle node.
            const double d = std::max(1.0 - lo[r], hi[r] - 1.0);
            bool clear = 1.0 - d >= floor;
            for (double w : crossings[r]) clear = clear && !(w > 1.0 - d && w < 1.0 + d);
            if (clear) {
                lo[r] = 1.0 - d;
                hi[r] = 1.0 + d;
            }
        }
        // The phase's sets so far, w = 1 the report form's: a crossing between
        // two panels is a node of both (the same w to the bit: panel_node).
        std::vector<std::pair<double, LeCoefficients>> done{{1.0, phases[r].smith.c}};
        auto coefficients = [&](double w) {
            auto known =
                std::find_if(done.begin(), done.end(), [w](const auto& d) { return d.first == w; });
            if (known == done.end()) {
                done.emplace_back(w, screen_node(c, phases[r].beta, w * lam0));
                ++out.smith_phases;
                known = done.end() - 1;
            }
            const LeCoefficients& le = known->second;
            return std::vector<cplx>{le.cfa, le.cma, le.cfq, le.cmq};
        };
        const TermLoads t =
            term_series(coefficients, inner, r, lo[r], hi[r], rule, 1, out.phase[r]);
        out.bound = std::max(out.bound, t.bound);
    }
    return out;
}

std::vector<PhaseResult> screen_phases(const ScreenCoefficients& s,
                                       const std::vector<PhaseResult>& phases, double lam,
                                       double lam0)
{
    std::vector<PhaseResult> out = phases;
    std::vector<cplx> v;
    for (std::size_t r = 0; r < out.size(); ++r) {
        if (s.phase[r].panels.empty()) continue;
        series_at(s.phase[r], lam / lam0, v);
        out[r].smith.c = LeCoefficients{v[0], v[1], v[2], v[3]};
    }
    return out;
}

namespace {

// A mode in the screen: its next lam, its vector, its secant search (the
// last evaluation, for the group correction), its estimate of p.
struct ScreenTrack {
    double lam = 0.0;
    std::vector<cplx> y;
    PkRoot root;
    cplx p;
    bool open = true;
};

// One screen pass over the open modes (order: ascending lam): the groups' Z,
// each mode's eigenvalue by Rayleigh-quotient iteration from its vector,
// carried from the group's lam to its own along the secant through its last
// evaluation (lam_prev, p_prev); then its next lam (pk_next_lam) or, within
// pk_screen_settle, closed.
void screen_pass(const Case& c, const std::vector<double>& support,
                 const std::vector<FlutterMode>& modes, const std::vector<PhaseResult>& phases,
                 const ScreenCoefficients& coefficients, double damping_frequency_ratio,
                 double width, std::vector<std::size_t>& order, std::vector<ScreenTrack>& t,
                 int& passes)
{
    const double lam0 = c.iblade == 3 ? 1.0 : c.rfreq;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return t[a].lam < t[b].lam; });
    for (std::size_t g = 0; g < order.size();) {
        std::size_t e = g + 1;
        while (e < order.size() && t[order[e]].lam <= t[order[g]].lam * (1.0 + width)) ++e;
        bool reuse = true;
        std::vector<char> fresh(c.nblade, 0);
        for (std::size_t k = g; k < e; ++k) {
            const FlutterMode& m = modes[order[k]];
            reuse = reuse && can_reuse(c, m, &phases);
            for (std::size_t r = 0; reuse && r < fresh.size(); ++r)
                fresh[r] = fresh[r] || m.harmonics[r] > pk_phase_floor;
        }
        const double at = 0.5 * (t[order[g]].lam + t[order[e - 1]].lam);
        const bool series = !coefficients.phase.empty();
        if (series)  // the interpolated phases are not recomputed
            for (int r = 0; r < c.nblade; ++r)
                fresh[r] = coefficients.phase[r].panels.empty() && (!reuse || fresh[r]);
        const std::vector<PhaseResult> at_lam =
            series ? screen_phases(coefficients, phases, at, lam0) : std::vector<PhaseResult>();
        const FlutterInput in = pk_input(c, support, at, damping_frequency_ratio,
                                         series      ? &at_lam
                                             : reuse ? &phases
                                                     : nullptr,
                                         fresh);
        std::vector<cplx> l, rm;  // the pair behind Z; Z itself is not formed
        pk_pencil(in, lam0, l, rm);
        ++passes;
        for (std::size_t k = g; k < e; ++k) {
            ScreenTrack& m = t[order[k]];
            const cplx rho = rayleigh_eigenvalue(static_cast<int>(m.y.size()), rm, l, m.y,
                                                 pk_screen_residual, pk_screen_steps);
            const cplx pg = 1.0 / rho - 1.0;  // Z y = y / Omega^2, 1 + p = Omega^2
            const double d = m.lam - at, span = at - m.root.lam_prev;
            m.p = d == 0.0 || span == 0.0 ? pg : pg + d * (pg - m.p) / span;
            const double next = lam0 * std::sqrt(1.0 + m.p).real();
            if (!std::isfinite(next) || !(next > 0.0))
                throw NumericalFailure("IPK = 1 screen: a mode's frequency is not positive");
            if (std::fabs(next - m.lam) <= pk_screen_settle * m.lam) {
                m.open = false;
                continue;
            }
            try {
                m.lam = pk_next_lam(m.root, m.lam, next - m.lam);
            } catch (const NumericalFailure&) {
                m.open = false;  // its lam jumps: no fixed point; the estimate stays
            }
        }
        g = e;
    }
    order.erase(
        std::remove_if(order.begin(), order.end(), [&](std::size_t j) { return !t[j].open; }),
        order.end());
}

}  // namespace

// In:  the case, its support, the report form's modes (with shapes and
//      harmonics) and phases (reuse, may be empty).
// Out: every mode's p after a loose p-k iteration (screen_pass): at most
//      pk_screen_passes passes, a mode closed once its lam moves by at most
//      pk_screen_settle relative.
PkScreen screen_modes(const Case& c, const std::vector<double>& support,
                      const std::vector<FlutterMode>& modes, const std::vector<PhaseResult>& phases,
                      double damping_frequency_ratio, double width, bool interpolate,
                      const ScreenCoefficients* given)
{
    const double lam0 = c.iblade == 3 ? 1.0 : c.rfreq;
    const std::size_t n = modes.size();
    std::vector<ScreenTrack> t(n);
    std::vector<std::size_t> order(n);
    for (std::size_t j = 0; j < n; ++j) {
        t[j].lam = lam0 * std::sqrt(1.0 + modes[j].p).real();
        if (!std::isfinite(t[j].lam) || !(t[j].lam > 0.0) || modes[j].shape.size() != n)
            throw NumericalFailure(
                "IPK = 1 screen: a mode's frequency is not positive or its "
                "vector is missing");
        t[j].y = modes[j].shape;
        t[j].p = modes[j].p;
        t[j].root.lam_prev = lam0;
        t[j].root.f_prev = t[j].lam - lam0;
        order[j] = j;
    }
    PkScreen out;
    ScreenCoefficients coefficients;
    if (given)
        coefficients = *given;
    else if (interpolate && c.iblade != 3 && phases.size() == static_cast<std::size_t>(c.nblade))
        coefficients = screen_coefficients(c, modes, phases);
    out.smith_phases = coefficients.smith_phases;
    out.bound = coefficients.bound;
    for (int pass = 0; pass < pk_screen_passes && !order.empty(); ++pass)
        screen_pass(c, support, modes, phases, coefficients, damping_frequency_ratio, width, order,
                    t, out.passes);
    out.p.resize(n);
    for (std::size_t j = 0; j < n; ++j) out.p[j] = t[j].p;
    return out;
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
