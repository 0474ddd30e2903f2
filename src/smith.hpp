// Smith's subsonic cascade theory (report "Calculation procedure"; docs/theory.md):
// unsteady leading-edge coefficients of a flat-plate cascade, the transfer to
// the elastic axis (report Appendix A Eq. 13), acoustic resonance (Eq. 4) and
// incipient flutter (Eq. 3).
#pragma once

#include "constants.hpp"

#include <complex>
#include <vector>

namespace mistflut {

struct Cascade {
    double gap_chord = 1.0;          // s/c
    double stagger_xi = 0.0;         // xi [rad], chord to axial direction (= 90 deg - STAGGR)
    double mach = 0.0;               // relative Mach number, 0 <= M < 1
    double reduced_frequency = 1.0;  // lam = w c / U, full chord, > 0
};

// Leading-edge coefficients, docs/theory.md conventions (per unit span, divided
// by pi rho U^2 c (alpha or qdot/U) for forces, c^2 for moments).
struct LeCoefficients {
    cplx cfa, cma, cfq, cmq;
};

// The legacy solution's collocation points, NCOLL, as the routine accepts
// them: 2..50, the range the deck has always allowed and the tests cover
// (past 50 the converged solution is the tool; NCOLL + 2, the accuracy
// indicator's solve, stays well inside the routine's tables). The deck
// table's NCOLL row and --ncoll use these: one source for the range.
constexpr int kNcollMin = 2;
constexpr int kNcollMax = 50;

struct SmithOptions {
    int ncoll = 5;           // legacy: collocation points
    bool converged = false;  // true: solve to atol with an error estimate
    double atol = 1e-8;
    // Legacy only: also solve to atol beside it and report the difference (--legacy-error).
    // Without it the converged solution is still computed when the cheap indicator fires.
    bool legacy_error = false;
    // The kernel fit's tolerance (0: the routine's own, 1e-14 of the largest Chebyshev
    // coefficient). Looser only for coefficients wanted to about 1e-6 (the p-k screen's
    // series nodes): the error estimate of the converged solution then leaves out the
    // fit's error.
    double fit_tol = 0.0;
};

// Difference of the legacy coefficients to the converged ones above which the listing warns.
constexpr double kLegacyWarn = 1e-2;

struct SmithResult {
    LeCoefficients c;
    LeCoefficients error;  // estimated absolute error of each (converged solution; 0 for legacy)
    int terms = 0;         // pressure series length used
    int modes = 0;         // cascade modes summed explicitly (each side of m = 0)
    bool near_resonance = false;  // within 1e-15 rad of Eq. (4): value is the limit
    // Legacy solution's accuracy (legacy only). legacy_indicator: max |C(NCOLL) - C(NCOLL+2)|
    // over the four coefficients on the same kernel (cheap); when it exceeds kLegacySuspect or
    // legacy_error was asked, the converged solution is computed beside it and
    // legacy_difference = max |C(NCOLL) - C(converged)| (else -1; also -1 if the converged
    // solution failed), converged_c holds it.
    double legacy_indicator = 0.0;
    double legacy_difference = -1.0;
    LeCoefficients converged_c{};
};
// The indicator level at which the converged solution is computed beside the legacy one:
// a tenth of kLegacyWarn (the NCOLL+2 step may understate the legacy error several times).
constexpr double kLegacySuspect = 1e-3;

// Coefficients for interblade phase beta [rad] (any real; reduced mod 2 pi).
// Throws std::invalid_argument for inputs outside the theory (M >= 1, lam <= 0,
// s/c <= 0, |xi| >= 90 deg) and NumericalFailure if the solution does not
// converge or is not finite.
SmithResult smith_coefficients(const Cascade& cascade, double interblade_phase,
                               const SmithOptions& options);

// The same solution for any linear upwash v(X) = v0 + v1 X on 0 < X < 1
// (c = U = rho = 1; pitch about the LE: v0 = 1, v1 = i lam; translation with
// qdot/U = 1: v0 = 1, v1 = 0; pitch about eta: v0 = 1 - i lam eta, v1 = i lam).
// Returns the pressure jump J(X) = p(X,0-) - p(X,0+) at the points x, and
// through force/moment_le (if not null) F = int J and M_LE = int X J, each / pi.
std::vector<cplx> smith_pressure_jump(const Cascade& cascade, double interblade_phase,
                                      const SmithOptions& options, cplx v0, cplx v1,
                                      const std::vector<double>& x, cplx* force, cplx* moment_le);

// Eq. (13): C_M(eta) = C_Ma - eta C_Fa - i lam eta C_Mq + i lam eta^2 C_Fq.
cplx moment_about_axis(const LeCoefficients& c, double eta, double reduced_frequency);

// Eq. (4) in xi: the two acoustic-resonance phases, each reduced to [0, 2 pi).
// beta_plus uses +sqrt, beta_minus -sqrt.
struct Resonance {
    double beta_plus = 0.0;
    double beta_minus = 0.0;
};
Resonance acoustic_resonance(const Cascade& cascade);

// True when beta lies on the subresonant arc (no acoustic mode propagates).
bool subresonant(const Cascade& cascade, double interblade_phase);

// Eq. (3): real roots eta in [0, 1] of Im C_M(eta) = 0, ascending.
std::vector<double> incipient_flutter_axes(const LeCoefficients& c, double reduced_frequency);

// Internals exposed for their unit tests only.
namespace smith_detail {
// The closed-form log integral of the matrix assembly: Lam_m = int_0^pi log|X - X0| cos(m th) dth
// for m = 0..count-1, X - X0 = (cos th - cos th_i)/2, th_i = 2 i pi/(2N + 1) (collocation point
// i of N): -2 pi log 2 (m = 0), -pi cos(m th_i)/m (m >= 1). Needs 1 <= i <= N, count >= 1.
std::vector<double> log_moments(int N, int i, int count);
}  // namespace smith_detail

}  // namespace mistflut
