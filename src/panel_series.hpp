// Chebyshev series on panels between acoustic resonance crossings: the
// interpolation in frequency of the held-speed forced response (forced_pk.hpp,
// docs/theory.md §8.3) and of the p-k screen's coefficients (pk.hpp, §8.1).
#pragma once

#include "constants.hpp"

#include <functional>
#include <vector>

namespace mistflut {

// Relative interpolation error aimed at, and the most Lobatto intervals.
constexpr double held_speed_tolerance = 1e-6;
constexpr int held_speed_max_intervals = 64;

// A Chebyshev series of vectors on the panel [lo, hi]: v(Omega) = sum_j
// coef[j] T_j(2 s - 1), Omega = lo + (hi - lo) sin^2(pi s / 2) when both ends
// are square-root branch points (acoustic resonance crossings: analytic in
// s), lo + (hi - lo) s^2 or hi - (hi - lo) (1 - s)^2 when only lo or only hi
// is, lo + (hi - lo) s when neither is (panel_node); panels side by side.
struct ChebyshevSeries {
    double lo = 0.0, hi = 0.0;
    std::vector<std::vector<cplx>> coef;
    int term = 0;  // the strip whose share it carries (IBLADE = 3; else 0)
    bool branch_lo = true, branch_hi = true;
};

// Lobatto node i of n intervals, x = cos(pi i / n), s = (1 + x)/2, on the
// panel [lo, hi] through the map of ChebyshevSeries (i = 0: hi, i = n: lo).
double panel_node(double lo, double hi, int i, int n, bool branch_lo = true, bool branch_hi = true);

// The series of a panel from the values f[i] at its n + 1 nodes panel_node(.., i, n, ..).
ChebyshevSeries lobatto_panel(double lo, double hi, const std::vector<std::vector<cplx>>& f,
                              bool branch_lo = true, bool branch_hi = true);
// A sum of terms, each a row of panels: a term's panels are consecutive,
// ascending and adjoining, and every term spans [lo(), hi()].
struct PiecewiseSeries {
    std::vector<ChebyshevSeries> panels;
    double lo() const { return panels.front().lo; }
    double hi() const { return panels.back().hi; }
};

// The series' value at omega (the sum over the terms of each term's panel
// holding omega) and, with slope, its derivative d/dOmega (a term's 0 at its
// panel's end, where an acoustic resonance makes it infinite).
void series_at(const PiecewiseSeries& s, double omega, std::vector<cplx>& value,
               std::vector<cplx>* slope = nullptr);

// The series of M v_j: every coefficient (size D^2, row-major) times the D x D
// row-major matrix m from the left (m empty: the identity).
PiecewiseSeries series_times(const std::vector<cplx>& m, const PiecewiseSeries& s);

// One term's interpolation (IBLADE = 3: one strip's share; else all loads):
// one panel between consecutive resonance crossings of its cascade(s).
struct TermLoads {
    std::vector<double> nodes;      // its evaluated frequency ratios, ascending
    std::vector<double> crossings;  // its panels' inner ends
    double bound = 0.0;     // largest panel error at its last check nodes / panel's max |entry|
    double error = 0.0;     // largest panel error at its last check nodes, absolute
    bool converged = true;  // bound <= held_speed_tolerance
};

// How a term is interpolated: the first level (Lobatto intervals a panel),
// the bound aimed at and the most intervals (panel_series doubles the level
// until its error at the next level's nodes is at most tolerance of the
// panel's largest entry); band_ends_branch: the ends lo, hi of the band are
// mapped as branch points too (else only the crossings are).
struct SeriesRule {
    int start = 4;
    double tolerance = held_speed_tolerance;
    int max_intervals = held_speed_max_intervals;
    bool branch_band_ends = true;
};

// One term's series on [lo, hi] (f of the frequency ratio, a vector): one
// panel between consecutive crossings, each by the rule; appended to series.
TermLoads term_series(const std::function<std::vector<cplx>(double)>& f,
                      std::vector<double> crossings, int term, double lo, double hi,
                      const SeriesRule& rule, int nthreads, PiecewiseSeries& series);

}  // namespace mistflut
