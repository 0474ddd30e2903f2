// Sweeps with flutter boundaries (sweep.hpp): grid, Eq. (4) resonance nodes,
// rounds of refinement, bracketing. Every node is an independent run of the
// eigen driver and each round decides only after all its nodes are in, so the
// nodes and the boundaries do not depend on the number of threads.
#include "sweep.hpp"

#include "parallel.hpp"
#include "progress.hpp"
#include "studies.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <set>
#include <stdexcept>

namespace mistflut {

bool aerodynamic_sweep(const std::string& v)
{
    return v == "RFREQ" || v == "MACH" || v == "SOVERC" || v == "STAGGR";
}

namespace {

// The cascade of c with the swept variable at x (the mapping of
// with_sweep_value and case_cascade, without copying the case).
Cascade cascade_at(const std::string& v, Cascade k, double x)
{
    if (v == "RFREQ")
        k.reduced_frequency = x;
    else if (v == "MACH")
        k.mach = x;
    else if (v == "SOVERC")
        k.gap_chord = x;
    else if (v == "STAGGR")
        k.stagger_xi = (90.0 - x) * rad_per_deg;
    return k;
}

// Roots of phase(x) = 2 pi j/N + offset for integers j on [lo, hi] by cells
// and bisection (the phase is continuous; a cell holds each target its end
// values straddle, lower end included).
template <class Phase>
void bracket_crossings(Phase phase, double lo, double hi, int n, double offset, int sign,
                       std::vector<ResonanceCrossing>& out)
{
    const int cells = 4096;
    const double step = 2.0 * pi / n;
    double xa = lo, pa = phase(lo);
    for (int i = 1; i <= cells; ++i) {
        const double xb = i == cells ? hi : lo + (hi - lo) * i / cells, pb = phase(xb);
        const double pmin = std::min(pa, pb), pmax = std::max(pa, pb);
        for (long long j = static_cast<long long>(std::ceil((pmin - offset) / step));
             offset + j * step < pmax || (i == cells && offset + j * step == pmax); ++j) {
            const double target = offset + j * step;
            double a = xa, b = xb;
            const bool rising = pb > pa;
            for (int it = 0; it < 200; ++it) {
                const double m = 0.5 * (a + b);
                if (m == a || m == b) break;
                ((phase(m) < target) == rising ? a : b) = m;
            }
            const double x = phase(a) == target ? a : 0.5 * (a + b);
            const int r = static_cast<int>(((j % n) + n) % n);
            out.push_back(ResonanceCrossing{x, r == 0 ? n : r, sign});
        }
        xa = xb;
        pa = pb;
    }
}

}  // namespace

LeastStable least_stable(const CaseResult& r)
{
    const FlutterMode& m = r.eigen.modes.front();
    return LeastStable{m.p.imag(), m.freq_hz, m.nd};
}

char node_letter(NodeKind k)
{
    switch (k) {
        case NodeKind::Grid: return 'G';
        case NodeKind::Crossing: return 'X';
        case NodeKind::Side: return 'N';
        case NodeKind::Refined: return 'A';
    }
    return '?';
}

const std::vector<double>& resonance_offsets()
{
    // 2.5e-4 * 2^k rad, k = 0..8 (0.014 to 3.7 deg). The flutter windows of
    // the 24-blade rotor of the issue swept in RFREQ (s/c 0.9, STAGGR 35,
    // M 0.7) hold their crossing or end within 0.05 rad of it and are 0.0025
    // to 0.03 rad wide in phase (RFREQ widths 0.0014 to 0.016 times
    // d beta+/d lam = 1.84). A ladder of ratio 2 puts a node into every window
    // on either side that is at least as wide as its distance from the
    // crossing (between 2.5e-4 and 0.064 rad): [a, 2a] holds a rung.
    static const std::vector<double> d = [] {
        std::vector<double> v;
        for (int k = 0; k <= 8; ++k) v.push_back(2.5e-4 * std::ldexp(1.0, k));
        return v;
    }();
    return d;
}

double resonance_phase(const Cascade& k, int sign)
{
    const double m = k.mach;
    const double cx = std::cos(k.stagger_xi), sx = std::sin(k.stagger_xi);
    const double root = std::sqrt(1.0 - m * m * cx * cx);
    return k.gap_chord * k.reduced_frequency * m / (1.0 - m * m) * (m * sx + sign * root);
}

std::vector<ResonanceCrossing> resonance_crossings(const Case& c, double from, double to,
                                                   double offset)
{
    std::vector<ResonanceCrossing> out;
    if (c.iaero != 1 || !aerodynamic_sweep(c.sweep)) return out;
    const Cascade base = case_cascade(c);
    const double lo = std::min(from, to), hi = std::max(from, to);
    const int n = c.nblade;
    for (int sign : {+1, -1}) {
        auto phase = [&](double x) { return resonance_phase(cascade_at(c.sweep, base, x), sign); };
        if (c.sweep == "RFREQ" || c.sweep == "SOVERC") {
            // phase = g x: x_j = (2 pi j/N + offset)/g.
            const double g = phase(1.0);
            if (g == 0.0) continue;
            const double step = 2.0 * pi / n;
            const double t1 = std::min(g * lo, g * hi), t2 = std::max(g * lo, g * hi);
            for (long long j = static_cast<long long>(std::ceil((t1 - offset) / step));
                 offset + j * step <= t2; ++j) {
                const double x = (offset + j * step) / g;
                const int r = static_cast<int>(((j % n) + n) % n);
                if (x >= lo && x <= hi) out.push_back(ResonanceCrossing{x, r == 0 ? n : r, sign});
            }
        } else {
            bracket_crossings(phase, lo, hi, n, offset, sign, out);
        }
    }
    const double dir = to >= from ? 1.0 : -1.0;
    std::stable_sort(out.begin(), out.end(),
                     [&](const ResonanceCrossing& a, const ResonanceCrossing& b) {
                         return dir * a.value < dir * b.value;
                     });
    return out;
}

Case with_sweep_value(const Case& c, double value)
{
    Case s = c;
    const std::string& v = c.sweep;
    if (v == "RFREQ")
        s.rfreq = value;
    else if (v == "MACH")
        s.mach = value;
    else if (v == "ETA")
        s.eta = value;
    else if (v == "AMU")
        s.amu = value;
    else if (v == "SOVERC")
        s.soverc = value;
    else if (v == "STAGGR")
        s.staggr_deg = value;
    else if (v == "SIGMAF")
        s.sigmaf = value;
    else if (v == gscale_sweep)  // the deck's pattern gamma_k scaled; the deck's own is 1
        for (std::size_t k = 0; k < s.gamma.size(); ++k) s.gamma[k] = value * c.gamma[k];
    else if (v == "FREF") {
        // FRING follows FREF when it was left to its default.
        if (c.fring_hz == c.fref_hz) s.fring_hz = value;
        s.fref_hz = value;
    } else {
        throw std::invalid_argument("SWEEP = '" + v + "' is not a sweepable variable");
    }
    return s;
}

double sweep_value(const Case& c)
{
    const std::string& v = c.sweep;
    if (v == "RFREQ") return c.rfreq;
    if (v == "MACH") return c.mach;
    if (v == "ETA") return c.eta;
    if (v == "AMU") return c.amu;
    if (v == "SOVERC") return c.soverc;
    if (v == "STAGGR") return c.staggr_deg;
    if (v == "SIGMAF") return c.sigmaf;
    if (v == "FREF") return c.fref_hz;
    if (v == gscale_sweep) return 1.0;
    throw std::invalid_argument("SWEEP = '" + v + "' is not a sweepable variable");
}

namespace {

// A sweep node's fields and its modes' fields in their byte order,
// f(fields...) (for distributed_for).
template <class P, class F>
void point_fields(P& p, F&& f)
{
    f(p.value, p.least, p.kind, p.flags);
}
template <class M, class F>
void mode_fields(M& m, F&& f)
{
    f(m.p, m.freq_hz, m.logdec, m.nd, m.shape);
}

void pack_point(const SweepPoint& p, Bytes& b)
{
    const auto put = [&](const auto&... v) { b.put_each(v...); };
    point_fields(p, put);
    b.put(p.modes.size());
    for (const SweepMode& m : p.modes) mode_fields(m, put);
}

void unpack_point(Bytes& b, SweepPoint& p)
{
    const auto get = [&](auto&... v) { b.get_each(v...); };
    point_fields(p, get);
    std::size_t n = 0;
    b.get(n);
    p.modes.resize(n);
    for (SweepMode& m : p.modes) mode_fields(m, get);
}

// One node of a sweep: the case rerun at value x (coefficients reused unless
// the variable changes them), its least stable mode, or the Monte Carlo mean.
class NodeEvaluator {
public:
    NodeEvaluator(const Case& c, const CaseResult& base, int nthreads)
        : c_(c),
          base_(base),
          with_mc_(c.nmc > 0),
          nthreads_(nthreads),
          aero_(aerodynamic_sweep(c.sweep))
    {}
    bool with_mc() const { return with_mc_; }

    SweepPoint operator()(double x, NodeKind kind, int threads) const
    {
        const Case s = with_sweep_value(c_, x);
        const CaseResult r = analyse_case(s, aero_ ? nullptr : &base_);
        SweepPoint p{x, {}, kind, "", {}};
        if (!with_mc_) {
            p.least = least_stable(r);
            p.flags = phase_flags(r, p.least.nd);
            p.modes = sweep_modes(c_, r);
            return p;
        }
        const MonteCarloResult mc = monte_carlo(s, r, threads);
        // The Monte Carlo mean least damping; frequency and nodal diameter of
        // the sample nearest to it.
        p.least = LeastStable{mc.mean, 0.0, 0};
        double gap = std::numeric_limits<double>::infinity();
        for (const LeastStable& y : mc.samples)
            if (std::fabs(y.min_damping - mc.mean) < gap) {
                gap = std::fabs(y.min_damping - mc.mean);
                p.least.freq_hz = y.freq_hz;
                p.least.nd = y.nd;
            }
        return p;
    }

    // The nodes at xs, in parallel: over the nodes, or (Monte Carlo) over the
    // samples of each node in turn.
    std::vector<SweepPoint> batch(const std::vector<double>& xs,
                                  const std::vector<NodeKind>& kinds) const
    {
        std::vector<SweepPoint> out(xs.size());
        const int inner = with_mc_ ? nthreads_ : 1;
        distributed_for(
            static_cast<int>(xs.size()), with_mc_ ? 1 : nthreads_,
            [&](int i) {
                out[i] = (*this)(xs[i], kinds[i], inner);
                // open: refinement rounds may follow this batch
                progress_step("sweep nodes", static_cast<long>(xs.size()), true);
            },
            [&](int i, Bytes& b) { pack_point(out[i], b); },
            [&](int i, Bytes& b) { unpack_point(b, out[i]); },
            DistributedOptions{"sweep nodes", false, true});
        return out;
    }

    int inner_threads() const { return with_mc_ ? nthreads_ : 1; }
    int outer_threads() const { return with_mc_ ? 1 : nthreads_; }

private:
    std::string phase_flags(const CaseResult& r, int nd) const
    {
        const int n = c_.nblade;
        const int k = ((nd % n) + n) % n;
        const std::size_t at = static_cast<std::size_t>(k == 0 ? n : k) - 1;
        if (!r.have_resonance || at >= r.phases.size()) return "";
        std::string f;
        if (r.phases[at].subresonant) f += 'S';
        if (r.phases[at].near_resonance) f += 'R';
        return f;
    }

    const Case& c_;
    const CaseResult& base_;
    bool with_mc_;
    int nthreads_;
    bool aero_;
};

// Sweep order: along SWFROM -> SWTO.
void sort_nodes(const Case& c, std::vector<SweepPoint>& nodes)
{
    const double dir = c.swto >= c.swfrom ? 1.0 : -1.0;
    std::stable_sort(nodes.begin(), nodes.end(), [&](const SweepPoint& a, const SweepPoint& b) {
        return dir * a.value < dir * b.value;
    });
}

// Steps 1 and 2: grid, crossing and side values, in sweep order. Grid values
// closer than 1e-12 of the range to an earlier one are dropped; a crossing or
// side value is kept only when it is at least the least interval
// (SWTO - SWFROM) * refine_min_width from every value kept before it
// (crossings first, then the side rungs from the nearest to the farthest),
// which bounds the values to NSWEEP + 1/refine_min_width + 1 however dense
// the crossings are (a MACH sweep towards 1).
void initial_nodes(const Case& c, std::vector<double>& xs, std::vector<NodeKind>& kinds)
{
    std::vector<std::pair<double, NodeKind>> all;
    const int np = c.nsweep;
    const double tol = 1e-12 *
        std::max({std::fabs(c.swto - c.swfrom), std::fabs(c.swfrom), std::fabs(c.swto)});
    std::set<double> kept;
    for (int i = 0; i < np; ++i) {
        const double x = i == np - 1 ? c.swto : c.swfrom + (c.swto - c.swfrom) * i / (np - 1);
        if (kept.empty() || std::fabs(x - *kept.rbegin()) > tol) {
            kept.insert(x);
            all.emplace_back(x, NodeKind::Grid);
        }
    }
    const double floor = std::max(tol, std::fabs(c.swto - c.swfrom) * refine_min_width);
    auto add = [&](double x, NodeKind kind) {
        const auto above = kept.lower_bound(x);
        if (above != kept.end() && *above - x < floor) return;
        if (above != kept.begin() && x - *std::prev(above) < floor) return;
        kept.insert(x);
        all.emplace_back(x, kind);
    };
    for (const ResonanceCrossing& x : resonance_crossings(c, c.swfrom, c.swto, 0.0))
        add(x.value, NodeKind::Crossing);
    for (double d : resonance_offsets())
        for (double off : {-d, d})
            for (const ResonanceCrossing& x : resonance_crossings(c, c.swfrom, c.swto, off))
                add(x.value, NodeKind::Side);
    const double dir = c.swto >= c.swfrom ? 1.0 : -1.0;
    std::stable_sort(all.begin(), all.end(),
                     [&](const auto& a, const auto& b) { return dir * a.first < dir * b.first; });
    for (const auto& x : all) {
        xs.push_back(x.first);
        kinds.push_back(x.second);
    }
}

// Step 3's rule for the interval between neighbours a and b.
bool needs_refinement(const SweepPoint& a, const SweepPoint& b, double threshold, double min_width,
                      bool use_nd)
{
    if (!(std::fabs(b.value - a.value) > min_width)) return false;
    if (use_nd && a.least.nd != b.least.nd) return true;
    return std::fabs(b.least.min_damping - a.least.min_damping) > threshold;
}

// Step 3: rounds of halving until no interval needs it (at most 64 rounds;
// the minimum width ends it long before).
int refine(const Case& c, const NodeEvaluator& eval, std::vector<SweepPoint>& nodes)
{
    const double min_width = std::fabs(c.swto - c.swfrom) * refine_min_width;
    int rounds = 0;
    for (int round = 0; round < 64; ++round) {
        double dmin = std::numeric_limits<double>::infinity(), dmax = -dmin;
        for (const SweepPoint& p : nodes) {
            dmin = std::min(dmin, p.least.min_damping);
            dmax = std::max(dmax, p.least.min_damping);
        }
        const double threshold = refine_fraction * (dmax - dmin);
        std::vector<double> xs;
        for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
            if (needs_refinement(nodes[i], nodes[i + 1], threshold, min_width, !eval.with_mc()))
                xs.push_back(0.5 * (nodes[i].value + nodes[i + 1].value));
        if (xs.empty()) break;
        const std::vector<SweepPoint> added =
            eval.batch(xs, std::vector<NodeKind>(xs.size(), NodeKind::Refined));
        nodes.insert(nodes.end(), added.begin(), added.end());
        sort_nodes(c, nodes);
        ++rounds;
    }
    return rounds;
}

// Step 4 for one bracket (fa, fb of opposite signs, neither zero): Illinois
// regula falsi, which keeps a bracket and converges superlinearly, to
// boundary_tolerance.
Boundary bracket_boundary(const NodeEvaluator& eval, double a, double fa, double b, double fb)
{
    const int threads = eval.inner_threads();
    int side = 0;
    double da = fa, db = fb;  // the least damping at a and b (fa, fb get halved)
    for (int it = 0; it < 200 && std::fabs(b - a) > boundary_tolerance * 0.5; ++it) {
        double x = (a * fb - b * fa) / (fb - fa);
        if (!(x > std::min(a, b) && x < std::max(a, b))) x = 0.5 * (a + b);
        const double fx = eval(x, NodeKind::Refined, threads).least.min_damping;
        if (fx == 0.0) {
            a = b = x;
            da = db = 0.0;
            break;
        }
        if ((fx < 0.0) == (fb < 0.0)) {
            b = x;
            fb = db = fx;
            if (side == -1) fa *= 0.5;
            side = -1;
        } else {
            a = x;
            fa = da = fx;
            if (side == 1) fb *= 0.5;
            side = 1;
        }
    }
    const double root = 0.5 * (a + b);
    const SweepPoint at = eval(root, NodeKind::Refined, threads);
    const bool up = a < b;
    return Boundary{root, at.least.freq_hz, at.least.nd, up ? da : db, up ? db : da};
}

// Step 4: a boundary at every node where the least damping is exactly zero
// (once per run of zeros) and in every interval where it changes sign.
std::vector<Boundary> boundaries(const NodeEvaluator& eval, const std::vector<SweepPoint>& nodes)
{
    struct Slot {
        bool exact = false;
        std::size_t i = 0;
    };
    std::vector<Slot> slots;
    for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
        const double fa = nodes[i].least.min_damping, fb = nodes[i + 1].least.min_damping;
        if (fa == 0.0) {
            if (i == 0 || nodes[i - 1].least.min_damping != 0.0) slots.push_back({true, i});
            continue;
        }
        if ((fa < 0.0) != (fb < 0.0) && fb != 0.0) slots.push_back({false, i});
    }
    std::vector<Boundary> out(slots.size());
    distributed_for(
        static_cast<int>(slots.size()), eval.outer_threads(),
        [&](int k) {
            const SweepPoint& a = nodes[slots[k].i];
            const SweepPoint& b = nodes[slots[k].i + 1];
            out[k] = slots[k].exact ? Boundary{a.value, a.least.freq_hz, a.least.nd}
                                    : bracket_boundary(eval, a.value, a.least.min_damping, b.value,
                                                       b.least.min_damping);
            progress_step("sweep boundaries", static_cast<long>(slots.size()));
        },
        [&](int k, Bytes& b) { b.put(out[k]); }, [&](int k, Bytes& b) { b.get(out[k]); },
        DistributedOptions{"sweep boundaries"});
    return out;
}

}  // namespace

SweepResult sweep(const Case& c, const CaseResult& base, int nthreads)
{
    const NodeEvaluator eval(c, base, nthreads);
    SweepResult res;
    std::vector<double> xs;
    std::vector<NodeKind> kinds;
    initial_nodes(c, xs, kinds);
    res.points = eval.batch(xs, kinds);
    sort_nodes(c, res.points);
    res.rounds = refine(c, eval, res.points);
    res.boundaries = boundaries(eval, res.points);
    res.crossings = resonance_crossings(c, c.swfrom, c.swto, 0.0);
    res.at_deck_value = unstable_count(base);
    return res;
}

}  // namespace mistflut
