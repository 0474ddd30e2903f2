// The frequency-consistent form (IPK = 1, the p-k method; docs/theory.md
// §8.1): the flow speed is held at U/c = w0/RFREQ and each of the NPK least
// stable modes takes the coefficients at its own frequency, lam = RFREQ Re
// sqrt(1+p), iterated until lam changes by less than 1e-10 relative, the mode
// followed by its eigenvector (largest |y_old^H y_new|).
#pragma once

#include "analysis.hpp"

namespace mistflut {

// Relative change of lam at which a mode counts as consistent, and the most
// iterations allowed (NumericalFailure beyond).
constexpr double pk_tolerance = 1e-10;
constexpr int pk_max_iterations = 100;
// A phase whose harmonic in the followed mode is at most this (largest 1)
// keeps the report form's coefficients (consistent_mode).
constexpr double pk_phase_floor = 1e-10;

// Replaces the NPK least stable modes of r.eigen (the report form; 0: all)
// by their frequency-consistent versions (pk_iterations, rfreq_mode set),
// sorted among themselves and kept first, so the table's first mode is the
// least stable consistent one (what SUMMARY, sweeps and Monte Carlo use). support: the compliance K0 a^s the case used.
// Throws NumericalFailure when a mode does not settle.
// damping_frequency_ratio as flutter_input (ITERF passes its frequency).
void make_frequency_consistent(const Case& c, const std::vector<double>& support, CaseResult& r,
                               double damping_frequency_ratio = 1.0);

// One mode: start from report-form mode `start` and iterate (the secant on
// lam, the report form its first point, safeguarded by the fixed-point step
// and an Illinois bracket; NumericalFailure when g jumps across the root);
// with reuse (the report form's phases), only the phases present in the mode
// are recomputed. Exposed for tests.
FlutterMode consistent_mode(const Case& c, const std::vector<double>& support,
                            const FlutterMode& start, double damping_frequency_ratio = 1.0,
                            const std::vector<PhaseResult>* reuse = nullptr);

}  // namespace mistflut
