// The frequency-consistent (p-k) form, IPK = 1 (pk.hpp; docs/theory.md §8.1).
#include "pk.hpp"

#include "failure.hpp"
#include "strips.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mistflut {

// In:  the case (RFREQ = lam0), its support compliance, a report-form mode
//      with its shape.
// Out: the mode of (Kbar - (mu/lam0^2) Abar(lam)) y = Omega^2 Mbar y with
//      lam = lam0 Re sqrt(1+p) to pk_tolerance, nearest in shape to the start.
// The root of f(lam) = g(lam) - lam, g(lam) = lam0 Re sqrt(1+p(lam)), by the
// secant through the last two evaluations, the report form being the first
// (f(lam0) = g(lam0) - lam0 from the start mode, no coefficients needed); a
// secant step that is not finite and positive or is more than twice the
// fixed-point step g(lam) - lam (|g'| > 1/2: not a gentle contraction) is
// replaced by the fixed-point step lam <- g(lam).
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
    double lam_prev = lam0, f_prev = lam - lam0;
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
        const double f = next - lam;
        double step = f;
        if (f != f_prev) {
            const double secant = -f * (lam - lam_prev) / (f - f_prev);
            if (std::isfinite(secant) && lam + secant > 0.0 &&
                std::fabs(secant) <= 2.0 * std::fabs(f))
                step = secant;
        }
        lam_prev = lam;
        f_prev = f;
        lam += step;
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
