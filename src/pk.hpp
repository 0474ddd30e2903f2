// The frequency-consistent form (IPK = 1, the p-k method; docs/theory.md
// §8.1): the flow speed is held at U/c = w0/RFREQ and each of the NPK least
// stable modes takes the coefficients at its own frequency, lam = RFREQ Re
// sqrt(1+p), iterated until lam changes by less than 1e-10 relative, the mode
// followed by its eigenvector (largest |y_old^H y_new|); with NPK > 0 the
// modes followed are the least stable of a loose p-k iteration of all.
#pragma once

#include "analysis.hpp"
#include "panel_series.hpp"

namespace mistflut {

// Relative change of lam at which a mode counts as consistent, and the most
// iterations allowed (NumericalFailure beyond).
constexpr double pk_tolerance = 1e-10;
constexpr int pk_max_iterations = 100;
// A phase whose harmonic in the followed mode is at most this (largest 1)
// keeps the report form's coefficients (consistent_mode).
constexpr double pk_phase_floor = 1e-10;
// The passes of consistent_mode that match by shape take the followed mode
// by Rayleigh-quotient iteration from its last shape (rayleigh_eigenvalue on
// the pair, as the screen, stopped at pk_follow_residual |R|_F) when that
// vector's overlap with the shape is at least pk_follow_overlap; else by a
// full eigensolve (the consistent mode is the last pass's, by either).
constexpr double pk_follow_overlap = 0.9;
constexpr double pk_follow_residual = 1e-12;
// The exact passes of a follow with the screen's series after the first: a
// phase whose harmonic in the followed mode is at most pk_carry_harmonic
// takes its last exact coefficients plus the series' change since, instead
// of a new set, when the carry's check keeps the settled mode within
// pk_tolerance (else the pass is made again with those phases computed).
constexpr double pk_carry_harmonic = 0.02;

// The screen of NPK > 0 (screen_modes): a loose p-k iteration of every mode,
// closed once a pass moves its lam by at most pk_screen_settle (relative), at
// most pk_screen_passes passes; modes whose lam lie within pk_screen_width
// (relative) of each other share one matrix; each mode's eigenvalue by
// Rayleigh-quotient iteration on the pair behind Z (R y = rho L y,
// pk_pencil), stopped at a residual |R y - rho L y| of pk_screen_residual
// |R|_F or after pk_screen_steps factorisations of R - rho L.
constexpr double pk_screen_settle = 1e-3;
constexpr int pk_screen_passes = 10;
constexpr double pk_screen_width = 3e-3;
constexpr double pk_screen_residual = 1e-5;
constexpr int pk_screen_steps = 8;
// The screen's coefficients (IBLADE 1, 2; screen_modes): the Smith
// coefficients of a phase present in more than pk_screen_exact_modes modes
// interpolated in lam (term_series: pk_screen_start Lobatto intervals a panel
// first, doubled until the error at the next level's nodes is at most
// pk_screen_tolerance of the panel's largest coefficient, at most
// pk_screen_max_intervals), the range widened by pk_screen_margin of its width.
constexpr int pk_screen_exact_modes = 2;
constexpr int pk_screen_start = 1;
constexpr double pk_screen_tolerance = 2e-2;
constexpr int pk_screen_max_intervals = 16;
constexpr double pk_screen_margin = 0.1;
// The series' nodes are Smith's converged coefficients to this ATOL (or the
// deck's, if looser; ICONV = 1) on a kernel fitted to pk_screen_fit of its
// largest Chebyshev coefficient instead of 1e-14 (at TP125 a 27-point fit
// where the full one takes 81). Their error, about pk_screen_fit of the
// largest coefficient at worst (4e-7 of it at TP125), stays below the
// series' own (its bound pk_screen_tolerance; the kept level's error 1e-7 to
// 1e-4) and the screen's pk_screen_settle. The follow's exact passes take the
// deck's ATOL and the full fit.
constexpr double pk_screen_atol = 1e-6;
constexpr double pk_screen_fit = 1e-5;

// A node of the screen's series: Smith's coefficients of phase beta at lam
// (the case's cascade) to the ATOL and fit above; where that does not
// converge, on the full fit.
LeCoefficients screen_node(const Case& c, double beta, double lam);

// The screen (docs/theory.md §8.1): every report-form mode's eigenvalue near
// its own frequency; interpolate false: every phase computed exactly at each
// group's lam (the check of the interpolation).
struct PkScreen {
    std::vector<cplx> p;   // p[j]: report-form mode j's estimate
    int passes = 0;        // matrices assembled (groups, over all passes)
    int smith_phases = 0;  // coefficient sets computed for the interpolation
    double bound = 0.0;    // ScreenCoefficients::bound
};

// The screen's coefficients (IBLADE 1, 2): phase r's Smith coefficients
// (cfa, cma, cfq, cmq) as a series in the frequency ratio w = lam/lam0
// (phase[r - 1]; no panels: computed exactly at each group's lam) when the
// phase is present (harmonic above pk_phase_floor) in more than
// pk_screen_exact_modes modes; on the hull of 1 and those modes' report-form
// w, widened by pk_screen_margin of its width on each side but w = 1's (and,
// holding no crossing, centred on w = 1 if no crossing enters the wider band);
// panels split at the phase's own resonance crossings (branch ends), each by
// the rule of pk_screen_start (the report form's coefficients where a node is
// w = 1).
struct ScreenCoefficients {
    std::vector<PiecewiseSeries> phase;
    double bound = 0.0;    // largest panel bound (relative, at its check nodes)
    int smith_phases = 0;  // coefficient sets computed for the nodes
};
ScreenCoefficients screen_coefficients(const Case& c, const std::vector<FlutterMode>& modes,
                                       const std::vector<PhaseResult>& phases);

// The report form's phases (at lam0) with the coefficients of the series at
// lam (outside a phase's range those of its nearer end).
std::vector<PhaseResult> screen_phases(const ScreenCoefficients& s,
                                       const std::vector<PhaseResult>& phases, double lam,
                                       double lam0);

// The screen; given: these coefficients instead of screen_coefficients'.
PkScreen screen_modes(const Case& c, const std::vector<double>& support,
                      const std::vector<FlutterMode>& modes, const std::vector<PhaseResult>& phases,
                      double damping_frequency_ratio = 1.0, double width = pk_screen_width,
                      bool interpolate = true, const ScreenCoefficients* given = nullptr);

// NPK = 0, or NPK at least the case's number of modes (NBLADE times the
// blade's degrees of freedom): every mode is followed, no screen.
bool pk_follows_every_mode(const Case& c);

// Makes NPK modes of r.eigen (the report form) frequency-consistent
// (pk_iterations, rfreq_mode set): NPK = 0 every mode; else the NPK least
// stable of the screen (screen_modes: each mode's damping near its own
// frequency, a loose p-k iteration), each followed from its report-form start as NPK = 0
// follows it. They are sorted among themselves and kept first, so the
// table's first mode is the least stable consistent one (what SUMMARY, sweeps
// and Monte Carlo use); the rest keep the report form's order. support: the
// compliance K0 a^s the case used. Throws NumericalFailure when a mode does
// not settle. damping_frequency_ratio as flutter_input (ITERF passes its
// frequency).
void make_frequency_consistent(const Case& c, const std::vector<double>& support, CaseResult& r,
                               double damping_frequency_ratio = 1.0);

// One mode: start from report-form mode `start` and iterate (the secant on
// lam, the report form its first point, safeguarded by the fixed-point step
// and an Illinois bracket; NumericalFailure when g jumps across the root);
// with reuse (the report form's phases), only the phases present in the mode
// are recomputed. Exposed for tests.
FlutterMode consistent_mode(const Case& c, const std::vector<double>& support,
                            const FlutterMode& start, double damping_frequency_ratio = 1.0,
                            const std::vector<PhaseResult>* reuse = nullptr,
                            const ScreenCoefficients* guide = nullptr);

}  // namespace mistflut
