// The modes a sweep keeps per node for the V-g / V-f picture, how they are
// followed from node to node, and their table (vg_plots.hpp).
#include "vg_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mistflut {

std::vector<SweepMode> sweep_modes(const Case& c, const CaseResult& r)
{
    const std::vector<FlutterMode>& modes = r.eigen.modes;
    std::size_t count = modes.size();
    if (c.ipk == 1 && c.npk > 0) count = std::min<std::size_t>(count, c.npk);
    count = std::min<std::size_t>(count, vg_kept);
    std::vector<SweepMode> out;
    for (std::size_t j = 0; j < count; ++j) {
        const FlutterMode& m = modes[j];
        out.push_back(SweepMode{m.p, m.freq_hz, m.logdec, m.nd, m.shape});
    }
    return out;
}

namespace {

// The match of mode a of `from` in `to` by the rule of track_sweep_modes,
// -1 when there is none. Scores are "higher is better": the overlap, or minus
// the eigenvalue distance.
int best_match(const std::vector<SweepMode>& from, const std::vector<SweepMode>& to, std::size_t a)
{
    const std::size_t na = from.size(), nb = to.size();
    bool by_shape = true;
    for (const SweepMode& m : from) by_shape = by_shape && !m.shape.empty();
    for (const SweepMode& m : to) by_shape = by_shape && !m.shape.empty();
    auto score = [&](std::size_t i, std::size_t j) {
        return by_shape ? shape_overlap(from[i].shape, to[j].shape)
                        : -std::abs(from[i].p - to[j].p);
    };
    // Best and runner-up of a row or a column.
    auto best_two = [&](bool row, std::size_t k, std::size_t& arg, double& s1, double& s2) {
        s1 = s2 = -std::numeric_limits<double>::infinity();
        const std::size_t n = row ? nb : na;
        for (std::size_t l = 0; l < n; ++l) {
            const double s = row ? score(k, l) : score(l, k);
            if (s > s1) {
                s2 = s1;
                s1 = s;
                arg = l;
            } else if (s > s2) {
                s2 = s;
            }
        }
    };
    std::size_t b = 0, back = 0;
    double r1, r2, c1, c2;
    best_two(true, a, b, r1, r2);
    if (nb == 0) return -1;
    best_two(false, b, back, c1, c2);
    if (back != a) return -1;  // not mutual
    if (by_shape) {
        const double runner = std::max(r2, c2);
        if (r1 < track_min_overlap || r1 - runner < track_min_margin) return -1;
    } else {
        // -r2 and -c2 are the second-nearest distances (infinite if none).
        if (-r1 > track_max_ratio * std::min(-r2, -c2)) return -1;
    }
    return static_cast<int>(b);
}

}  // namespace

std::vector<std::vector<int>> track_sweep_modes(const std::vector<SweepPoint>& points)
{
    std::vector<std::vector<int>> curve(points.size());
    int next = 1;
    for (std::size_t i = 0; i < points.size(); ++i) {
        curve[i].assign(points[i].modes.size(), 0);
        if (i > 0)
            for (std::size_t a = 0; a < points[i - 1].modes.size(); ++a) {
                const int b = best_match(points[i - 1].modes, points[i].modes, a);
                if (b >= 0) curve[i][static_cast<std::size_t>(b)] = curve[i - 1][a];
            }
        for (int& k : curve[i])
            if (k == 0) k = next++;
    }
    return curve;
}

std::vector<std::vector<int>> drawn_curves(const std::vector<SweepPoint>& points, int* ncurve)
{
    std::vector<std::vector<int>> curve = track_sweep_modes(points);
    // The curves that are among the vg_modes least stable somewhere, renumbered.
    std::vector<int> renumber;
    for (std::size_t i = 0; i < curve.size(); ++i)
        for (std::size_t j = 0; j < curve[i].size(); ++j) {
            const std::size_t k = static_cast<std::size_t>(curve[i][j]);
            if (renumber.size() <= k) renumber.resize(k + 1, 0);
            if (static_cast<int>(j) < vg_modes) renumber[k] = 1;
        }
    int next = 0;
    for (int& r : renumber)
        if (r != 0) r = ++next;
    for (std::vector<int>& row : curve)
        for (int& k : row) k = renumber[static_cast<std::size_t>(k)];
    if (ncurve) *ncurve = next;
    return curve;
}

std::string sweep_modes_table(const SweepResult& sw)
{
    int ncurve = 0;
    const std::vector<std::vector<int>> curve = drawn_curves(sw.points, &ncurve);
    if (ncurve == 0) return "";
    // Rows grouped by curve, so that a plot of one curve joins neighbours.
    std::vector<std::string> rows(static_cast<std::size_t>(ncurve));
    for (std::size_t i = 0; i < sw.points.size(); ++i)
        for (std::size_t j = 0; j < sw.points[i].modes.size(); ++j) {
            if (curve[i][j] == 0) continue;
            const SweepMode& m = sw.points[i].modes[j];
            char line[320];
            std::snprintf(line, sizeof line, "%.10g,%d,%.10g,%.10g,%.10g,%.10g,%d,%d\n",
                          sw.points[i].value, static_cast<int>(j + 1), m.p.real(), m.p.imag(),
                          m.freq_hz, m.logdec, m.nd, curve[i][j]);
            rows[static_cast<std::size_t>(curve[i][j] - 1)] += line;
        }
    std::string s = "value,rank,p_re,p_im,freq_hz,logdec,nd,curve\n";
    for (const std::string& r : rows) s += r;
    return s;
}

}  // namespace mistflut
