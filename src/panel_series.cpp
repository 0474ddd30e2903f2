// Chebyshev series on panels (panel_series.hpp; docs/theory.md §8.3).
#include "panel_series.hpp"

#include "failure.hpp"
#include "parallel.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace mistflut {

namespace {

// The inverse of the panel's map (panel_node) at q = (Omega - lo)/(hi - lo)
// clipped to [0, 1], and dOmega/dx
// there (x = 2 s - 1; 0 at a branch end, where the slope is infinite).
double panel_s(const ChebyshevSeries& p, double q, double& domega_dx)
{
    const double width = p.hi - p.lo;
    if (p.branch_lo && p.branch_hi) {
        const double s = 2.0 / pi * std::asin(std::sqrt(q));
        domega_dx = 0.25 * pi * width * std::sin(pi * s);
        return s;
    }
    if (p.branch_lo) {
        const double s = std::sqrt(q);
        domega_dx = width * s;
        return s;
    }
    if (p.branch_hi) {
        const double s = 1.0 - std::sqrt(1.0 - q);
        domega_dx = width * (1.0 - s);
        return s;
    }
    domega_dx = 0.5 * width;
    return q;
}

// The Chebyshev coefficients of the values f[i] at the n + 1 Lobatto nodes:
// a_j = (2/n) sum'' f_i cos(pi i j / n), a_0 and a_n halved.
ChebyshevSeries lobatto_series(double lo, double hi, const std::vector<std::vector<cplx>>& f)
{
    const int n = static_cast<int>(f.size()) - 1;
    const std::size_t size = f[0].size();
    ChebyshevSeries s;
    s.lo = lo;
    s.hi = hi;
    s.coef.assign(n + 1, std::vector<cplx>(size, cplx(0.0, 0.0)));
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
            const double w = (i == 0 || i == n ? 0.5 : 1.0) * std::cos(pi * i * j / n) * 2.0 / n;
            for (std::size_t e = 0; e < size; ++e) s.coef[j][e] += w * f[i][e];
        }
        if (j == 0 || j == n)
            for (cplx& v : s.coef[j]) v *= 0.5;
    }
    return s;
}

double largest(const std::vector<std::vector<cplx>>& f)
{
    double big = 0.0;
    for (const std::vector<cplx>& v : f)
        for (const cplx& x : v) big = std::max(big, std::abs(x));
    return big;
}

// Row-major D x D product a b.
std::vector<cplx> product(std::size_t d, const std::vector<cplx>& a, const std::vector<cplx>& b)
{
    std::vector<cplx> p(d * d, cplx(0.0, 0.0));
    for (std::size_t i = 0; i < d; ++i)
        for (std::size_t k = 0; k < d; ++k) {
            const cplx x = a[i * d + k];
            if (x == cplx(0.0, 0.0)) continue;
            for (std::size_t j = 0; j < d; ++j) p[i * d + j] += x * b[k * d + j];
        }
    return p;
}

// Adds panel s's value at omega (and its slope) to value (and slope); an empty
// value is taken as zeros.
void add_panel(const ChebyshevSeries& s, double omega, std::vector<cplx>& value,
               std::vector<cplx>* slope)
{
    const std::size_t n = s.coef.size(), size = s.coef[0].size();
    const double q = std::min(1.0, std::max(0.0, (omega - s.lo) / (s.hi - s.lo)));
    double domega_dx = 0.0;  // 0 at a branch end
    const double x = 2.0 * panel_s(s, q, domega_dx) - 1.0;
    // T_j(x) and T_j'(x) = j U_{j-1}(x) by their recurrences.
    std::vector<double> t(n), dt(n, 0.0), u(n + 1);
    t[0] = 1.0;
    u[0] = 1.0;
    if (n > 1) t[1] = x;
    u[1] = 2.0 * x;
    for (std::size_t j = 2; j < n; ++j) t[j] = 2.0 * x * t[j - 1] - t[j - 2];
    for (std::size_t j = 2; j <= n; ++j) u[j] = 2.0 * x * u[j - 1] - u[j - 2];
    if (domega_dx > 0.0)
        for (std::size_t j = 1; j < n; ++j) dt[j] = static_cast<double>(j) * u[j - 1] / domega_dx;
    if (value.empty()) value.assign(size, cplx(0.0, 0.0));
    if (slope && slope->empty()) slope->assign(size, cplx(0.0, 0.0));
    for (std::size_t j = 0; j < n; ++j)
        for (std::size_t e = 0; e < size; ++e) {
            value[e] += t[j] * s.coef[j][e];
            if (slope) (*slope)[e] += dt[j] * s.coef[j][e];
        }
}

}  // namespace

double panel_node(double lo, double hi, int i, int n, bool branch_lo, bool branch_hi)
{
    const double x = std::cos(pi * i / n), s = 0.5 * (1.0 + x);
    if (branch_lo && branch_hi) {
        const double sn = std::sin(0.25 * pi * (1.0 + x));
        return lo + (hi - lo) * sn * sn;
    }
    if (branch_lo) return lo + (hi - lo) * s * s;
    if (branch_hi) return hi - (hi - lo) * (1.0 - s) * (1.0 - s);
    return lo + (hi - lo) * s;
}

ChebyshevSeries lobatto_panel(double lo, double hi, const std::vector<std::vector<cplx>>& f,
                              bool branch_lo, bool branch_hi)
{
    ChebyshevSeries s = lobatto_series(lo, hi, f);
    s.branch_lo = branch_lo;
    s.branch_hi = branch_hi;
    return s;
}

void series_at(const PiecewiseSeries& p, double omega, std::vector<cplx>& value,
               std::vector<cplx>* slope)
{
    value.clear();
    if (slope) slope->clear();
    for (std::size_t first = 0, end = 0; first < p.panels.size(); first = end) {
        end = first + 1;  // the term's panels are [first, end)
        while (end < p.panels.size() && p.panels[end].term == p.panels[first].term) ++end;
        std::size_t at = first;
        while (at + 1 < end && omega > p.panels[at].hi) ++at;
        add_panel(p.panels[at], omega, value, slope);
    }
}

PiecewiseSeries series_times(const std::vector<cplx>& m, const PiecewiseSeries& s)
{
    if (m.empty()) return s;
    PiecewiseSeries out = s;
    const std::size_t d =
        static_cast<std::size_t>(std::llround(std::sqrt(static_cast<double>(m.size()))));
    for (ChebyshevSeries& panel : out.panels)
        for (std::vector<cplx>& c : panel.coef) c = product(d, m, c);
    return out;
}

namespace {

using LoadsAt = std::function<std::vector<cplx>(double)>;

// Level n (n + 1 nodes; rule.start first) checked at the n midpoints in
// angle, which are level 2n's new nodes: the error of level n there relative
// to the largest entry is the panel's bound, and the series kept is level
// 2n's (all nodes); doubled until the bound is at most rule.tolerance or n
// reaches rule.max_intervals.
ChebyshevSeries panel_series(const LoadsAt& loads, double lo, double hi, bool blo, bool bhi,
                             const SeriesRule& rule, int nthreads, TermLoads& out)
{
    auto node = [&](int i, int n) { return panel_node(lo, hi, i, n, blo, bhi); };
    int n = rule.start;
    std::vector<std::vector<cplx>> f(n + 1);
    parallel_for(n + 1, nthreads, [&](int i) { f[i] = loads(node(i, n)); });
    double err = 0.0, big = 0.0;
    for (;;) {
        const ChebyshevSeries level = lobatto_panel(lo, hi, f, blo, bhi);
        std::vector<std::vector<cplx>> fine(2 * n + 1);
        for (int i = 0; i <= n; ++i) fine[2 * i] = f[i];
        parallel_for(n, nthreads, [&](int i) { fine[2 * i + 1] = loads(node(2 * i + 1, 2 * n)); });
        big = std::max(largest(fine), 1e-300);
        err = 0.0;
        PiecewiseSeries one;
        one.panels.push_back(level);
        std::vector<cplx> v;
        for (int i = 0; i < n; ++i) {
            series_at(one, node(2 * i + 1, 2 * n), v);
            for (std::size_t e = 0; e < v.size(); ++e)
                err = std::max(err, std::abs(v[e] - fine[2 * i + 1][e]) / big);
        }
        f.swap(fine);
        n *= 2;
        if (err <= rule.tolerance || n >= rule.max_intervals) break;
    }
    for (const std::vector<cplx>& v : f)
        for (const cplx& x : v)
            if (!std::isfinite(x.real()) || !std::isfinite(x.imag()))
                throw NumericalFailure(
                    "IPK = 1: an interpolated load or coefficient is not finite");
    out.bound = std::max(out.bound, err);
    out.error = std::max(out.error, err * big);
    for (int i = n; i >= 0; --i)
        if (out.nodes.empty() || node(i, n) > out.nodes.back()) out.nodes.push_back(node(i, n));
    return lobatto_panel(lo, hi, f, blo, bhi);
}

}  // namespace

TermLoads term_series(const std::function<std::vector<cplx>(double)>& loads,
                      std::vector<double> crossings, int term, double lo, double hi,
                      const SeriesRule& rule, int nthreads, PiecewiseSeries& aload)
{
    TermLoads out;
    out.crossings = std::move(crossings);
    std::vector<double> ends{lo};
    ends.insert(ends.end(), out.crossings.begin(), out.crossings.end());
    ends.push_back(hi);
    for (std::size_t p = 0; p + 1 < ends.size(); ++p) {
        const bool blo = p > 0 || rule.branch_band_ends;
        const bool bhi = p + 2 < ends.size() || rule.branch_band_ends;
        aload.panels.push_back(
            panel_series(loads, ends[p], ends[p + 1], blo, bhi, rule, nthreads, out));
        aload.panels.back().term = term;
    }
    out.converged = out.bound <= rule.tolerance;
    return out;
}

}  // namespace mistflut
