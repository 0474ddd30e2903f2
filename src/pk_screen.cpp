// The p-k screen (pk.hpp; docs/theory.md §8.1): every report-form mode's
// estimate near its own frequency, on Smith's coefficients interpolated in lam.
#include "failure.hpp"
#include "forced_pk.hpp"
#include "lapack.hpp"
#include "pk.hpp"
#include "pk_detail.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace mistflut {

using namespace pk_detail;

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

}  // namespace mistflut
