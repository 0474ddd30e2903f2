// Sweeps and flutter boundaries (SWEEP, SWFROM, SWTO, NSWEEP; docs/theory.md
// §7.2). SWEEP may also be GSCALE, a factor on every gamma_k of the case (no
// deck variable; the coefficients are reused and it has no crossing nodes). The answer must not depend on NSWEEP: near an acoustic resonance
// (Eq. 4) a cascade has flutter windows far narrower than any sensible grid,
// so the search puts nodes where they are:
//   1. NSWEEP equally spaced grid nodes from SWFROM to SWTO;
//   2. for RFREQ, MACH, SOVERC and STAGGR, every value of the swept variable
//      where beta+ or beta- of Eq. (4) equals a blade phase 2 pi r/N (a
//      crossing node), and nodes either side of it where the Eq. (4) phase is
//      2 pi r/N +- d for the phase offsets d of resonance_offsets(); a
//      crossing or side node nearer than the least interval
//      (SWTO - SWFROM) * refine_min_width to a node kept before it is
//      dropped, which bounds them however dense the crossings (MACH -> 1);
//   3. rounds of refinement: every interval between neighbouring nodes where
//      the least stable mode's nodal diameter differs, or the least damping
//      differs by more than refine_fraction of its range over the nodes, is
//      halved, down to the width (SWTO - SWFROM) * refine_min_width; each round
//      evaluates its new nodes in parallel and then decides, so the nodes are
//      the same for any thread count;
//   4. every sign change of the least damping between neighbouring nodes is
//      bracketed (Illinois regula falsi) to boundary_tolerance = 1e-6 in the
//      swept variable.
#pragma once

#include "analysis.hpp"
#include "deck.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace mistflut {

// The least stable eigenvalue of one run: min Im p, its frequency and the
// dominant signed nodal diameter.
struct LeastStable {
    double min_damping = 0.0;
    double freq_hz = 0.0;
    int nd = 0;
};
LeastStable least_stable(const CaseResult& r);

// One eigenvalue of a sweep node, kept for the V-g / V-f picture
// (vg_plots.hpp): p, its frequency, log decrement, nodal diameter and shape
// (y, for following the mode from node to node; empty when not computed).
struct SweepMode {
    cplx p;
    double freq_hz = 0.0, logdec = 0.0;
    int nd = 0;
    std::vector<cplx> shape;
};

// How a sweep node came to be.
enum class NodeKind { Grid, Crossing, Side, Refined };
char node_letter(NodeKind k);  // G, X, N, A as printed in the listing

struct SweepPoint {
    double value = 0.0;
    LeastStable least;
    NodeKind kind = NodeKind::Grid;
    // Flags of the least stable mode's phase beta_r (r from its nodal
    // diameter) at this value: S subresonant arc, R within 1 deg of an Eq. (4)
    // phase, as the coefficient table (IAERO = 1; otherwise empty). Empty with
    // NMC > 0 (the point is a mean over samples).
    std::string flags;
    // The vg_kept least stable eigenvalues, least stable first (sweep_modes;
    // empty with NMC > 0: a mean is no mode).
    std::vector<SweepMode> modes;
};
struct Boundary {
    double value = 0.0;  // where the least damping is zero, to 1e-6
    double freq_hz = 0.0;
    int nd = 0;
    // The least damping at the ends of the closed bracket (0 at an exact zero
    // node). Both above jump_damping in size: the sign changes by a jump (the
    // least stable fixed point ends or changes mode there, IPK = 1 near a
    // resonance crossing), not through a zero of one mode's damping.
    double below = 0.0, above = 0.0;
    bool jump() const;
};
// A least damping that is continuous with a slope S has |Im p| <= S w at the
// ends of a bracket of width w (5e-7 of the value) round its zero: 1e-4 there
// is a slope of 200, where the damping moves by O(0.1) over the swept ranges.
constexpr double jump_damping = 1e-4;
inline bool Boundary::jump() const
{
    return std::fabs(below) > jump_damping && std::fabs(above) > jump_damping;
}

// A value of the swept variable where an Eq. (4) phase equals a blade phase:
// beta_sign(value) = 2 pi j/N + offset (unreduced beta; r = j mod N).
struct ResonanceCrossing {
    double value = 0.0;
    int r = 0;      // blade phase index 1..N
    int sign = +1;  // +1: beta+, -1: beta-
};

struct SweepResult {
    std::vector<SweepPoint> points;            // every node, in sweep order
    std::vector<Boundary> boundaries;          // in sweep order
    std::vector<ResonanceCrossing> crossings;  // offset 0, in sweep order
    int rounds = 0;                            // refinement rounds that added nodes
    // The verdict at the deck's own value of the swept variable (the case's
    // own run): eigenvalues with Im p < 0, of how many, how many consistent.
    UnstableCount at_deck_value;
};

// How many of a node's least stable eigenvalues the V-g picture draws: the
// least stable and the three next to it, enough for the TP125 tuned row's
// three subresonant phases and the nearest phase beside them, few enough that
// the curves stay legible. A node keeps twice as many (vg_kept), so that a
// drawn mode is followed on while it is 5th to 8th least stable instead of
// breaking off whenever another mode overtakes it.
constexpr int vg_modes = 4;
constexpr int vg_kept = 2 * vg_modes;

// The kept modes of a node's result (SweepPoint::modes): the vg_kept least
// stable of r.eigen; with IPK = 1 only among its frequency-consistent modes
// (the first NPK; report-form eigenvalues are not drawn beside them).
std::vector<SweepMode> sweep_modes(const Case& c, const CaseResult& r);

// Search constants (documented above and printed in the listing).
const std::vector<double>& resonance_offsets();  // phase offsets d [rad], > 0
constexpr double refine_fraction = 1.0 / 16.0;
constexpr double refine_min_width = 1.0 / 16384.0;
// Boundaries are bracketed to half this (absolute, in the swept variable);
// the bracket's middle, printed to six decimals, is then within it.
constexpr double boundary_tolerance = 1e-6;

// The unreduced Eq. (4) phase, sign +1 (beta+) or -1 (beta-):
// (s/c)(lam M/(1 - M^2))(M sin xi +- sqrt(1 - M^2 cos^2 xi)) [rad].
double resonance_phase(const Cascade& cascade, int sign);

// Every value x between from and to (either order) where the swept variable
// SWEEP of c (RFREQ, MACH, SOVERC or STAGGR; none for the others) gives
// resonance_phase(sign) = 2 pi j/N + offset for an integer j, both signs, in
// sweep order. RFREQ and SOVERC: closed form (the phase is proportional to
// them); MACH and STAGGR: 4096 cells and bisection to rounding.
std::vector<ResonanceCrossing> resonance_crossings(const Case& c, double from, double to,
                                                   double offset);

// The sweep of the case (the least damping is the Monte Carlo mean with
// NMC > 0, and the nodal-diameter rule of step 3 is then off: the nd of a
// mean is no mode's). base is the case's own result.
SweepResult sweep(const Case& c, const CaseResult& base, int nthreads);

// True for the swept variables that change the coefficients (and Eq. 4):
// RFREQ, MACH, SOVERC, STAGGR.
bool aerodynamic_sweep(const std::string& v);

// The case with the swept variable set to value (SWEEP names the variable),
// and the deck's own value of that variable.
Case with_sweep_value(const Case& c, double value);
double sweep_value(const Case& c);

}  // namespace mistflut
