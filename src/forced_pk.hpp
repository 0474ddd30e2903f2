// The forced response with the flow speed held (IPK = 1; docs/theory.md §8.3).
// At a frequency ratio Omega the loads take Smith's coefficients at lam =
// Omega lam0 (IBLADE = 3: every strip's at Omega lam_j0) while the speed stays
// U/c = w0/lam0, so the dynamic matrix of the rotor is
//     H(Omega) = I - Omega^2 abar Mbar - abar Aload(Omega),
//     Aload(Omega) = (mu/lam0^2) Abar(Omega lam0),
// equal to the report form's I - Omega^2 Z at Omega = 1. Aload is interpolated
// in Omega (Chebyshev series on nested Lobatto nodes, doubled until the error
// measured at the next level's nodes is at most held_speed_tolerance of the
// largest load; IBLADE = 3 every strip's share on its own panels, the strips'
// series summed) and the response is a direct solve H y = abar f at every
// frequency (LU, zgetrf/zgetrs).
#pragma once

#include "analysis.hpp"
#include "deck.hpp"
#include "panel_series.hpp"

#include <memory>
#include <vector>

namespace mistflut {

struct BladePeak;

// Aload(Omega) of a case computed directly (Smith's coefficients at Omega lam0,
// IBLADE = 3 every strip's; (MN)^2 row-major, the blades' compliance left out).
std::vector<cplx> held_speed_loads(const Case& c, double omega, int nthreads = 1);

// IBLADE = 3: strip j's share of Aload(Omega) (its N phases only); the shares
// of all strips sum to held_speed_loads (to rounding).
std::vector<cplx> strip_held_speed_loads(const Case& c, int j, double omega);

// The frequency ratios in (lo, hi) at which a phase beta_r crosses an acoustic
// resonance (Eq. 4, beta+ or beta-) of the cascade (IBLADE = 3: of any strip),
// located by bisection to 1e-15 relative; ascending.
std::vector<double> resonance_crossings(const Case& c, double lo, double hi);

// The same for strip j's cascade alone (IBLADE = 3).
std::vector<double> strip_resonance_crossings(const Case& c, int j, double lo, double hi);

// The same for each phase beta_r = 2 pi r / N of the case's cascade alone
// (IBLADE 1, 2; element r - 1).
std::vector<std::vector<double>> phase_resonance_crossings(const Case& c, double lo, double hi);

// Aload interpolated over [lo, hi]: IBLADE 1, 2 and one strip one term, whose
// bound it states; several strips one term each (own crossings, own panels,
// own doubling), the stated bound the sum of the terms' absolute errors over
// the largest |entry| of the summed series at the evaluated frequencies (the
// triangle inequality: the strips' errors may add, their loads may cancel).
struct FrequencyLoads {
    PiecewiseSeries aload;
    std::vector<TermLoads> terms;
    std::vector<double> nodes;      // every term's, merged, ascending
    std::vector<double> crossings;  // every term's, merged, ascending
    double bound = 0.0;
    bool converged = true;  // every term's bound <= held_speed_tolerance
    int smith_phases = 0;   // coefficient sets computed: sum of nodes x phases
};
FrequencyLoads interpolate_loads(const Case& c, double lo, double hi, int nthreads = 1);

// One rotor's held-speed system (nblade = 1: the tuned travelling wave).
struct HeldSpeedSystem {
    int nblade = 0, nmode = 1;
    std::vector<cplx> rm;  // abar Mbar, D x D row-major
    PiecewiseSeries load;  // abar Aload(Omega)
    std::vector<cplx> g;   // abar f
};

// y = H(Omega)^-1 g (size D, mode-major) and, with dy, dy/dOmega =
// H^-1 (2 Omega abar Mbar + d(abar Aload)/dOmega) y. Throws NumericalFailure on
// zgetrf/zgetrs info != 0 or a non-finite response.
void held_speed_solve(const HeldSpeedSystem& s, double omega, std::vector<cplx>& y,
                      std::vector<cplx>* dy = nullptr);

// The system of a flutter input's rotor: rm = abar Mbar, load = abar Aload, g.
HeldSpeedSystem held_speed_system(const FlutterInput& in, const FrequencyLoads& loads,
                                  const std::vector<cplx>& g);

// The poles' estimates in [lo, hi]: frozen loads at 7 anchors (Chebyshev
// points of the band), Z_a = abar (Mbar + Aload(a)/a^2), each anchor's poles
// Omega = sqrt(1/lambda) kept in its own cell (nearer to it than to any other
// anchor). Re Omega and |Im Omega|.
std::vector<cplx> held_speed_poles(const HeldSpeedSystem& s, double lo, double hi);

// The frequency-consistent pole of a held-speed system nearest a frequency
// ratio (docs/theory.md §8.3): Omega with Re Omega = a for the loads frozen at
// a, the p-k eigenproblem of §8.1, Z_a = (I - abar Aload(a))^-1 abar Mbar,
// Omega = 1/sqrt(lambda) (Re Omega > 0),
// the pole the one nearest `near` at a = near, followed from anchor to anchor
// by nearness; a solved for Re Omega = a by the p-k iteration's safeguarded
// secant (fixed_point_next: the fixed-point step, the secant, an Illinois
// bracket once Re Omega - a changed sign), to 1e-10 relative
// (a clipped to the loads' domain). damping = Im Omega^2, the listing's Im p;
// settled false when 60 steps did not reach the tolerance, a left the domain
// or Re Omega - a changed sign by a jump.
struct ConsistentPole {
    cplx omega;
    double damping = 0.0;
    bool settled = false;
};
ConsistentPole consistent_pole(const HeldSpeedSystem& s, double near);

// Every blade's largest amplitude in [lo, hi], located as rotor_peaks does
// (samples at the estimated poles, their half-power points and 25 uniform
// points; each local maximum within sqrt 2 of the largest refined by the slope's
// sign change or golden section), with direct solves.
std::vector<BladePeak> held_speed_peaks(const HeldSpeedSystem& s, double lo, double hi);

}  // namespace mistflut
