// Helpers of the independent checks of Smith's routine (test_smith_checks.cpp,
// test_smith_resonance.cpp): cascades, the routine's options, the routine with
// its exceptions turned into test failures, and the distance from Eq. (4)
// (Cascade, kPi and reduce_phase from vortex_lattice.hpp).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <exception>

#include "checks.hpp"
#include "vortex_lattice.hpp"
#include "smith.hpp"

namespace smith_checks {

using namespace reference;
using mistflut::SmithOptions;

// =============================================================================================
// The routine against the references.
// =============================================================================================

inline Cascade make_cascade(double gap, double xi, double mach, double lam)
{
    Cascade c;
    c.gap_chord = gap;
    c.stagger_xi = xi;
    c.mach = mach;
    c.reduced_frequency = lam;
    return c;
}

inline SmithOptions converged_options()
{
    SmithOptions o;
    o.converged = true;
    return o;
}

inline SmithOptions legacy_options() { return SmithOptions(); }

// The routine, with any exception turned into a test failure naming the inputs, so that one
// failing case does not hide the others.
inline bool run_smith(const Cascade& c, double beta, const SmithOptions& opt,
                      mistflut::SmithResult* out)
{
    try {
        *out = mistflut::smith_coefficients(c, beta, opt);
        return true;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "smith_coefficients threw for s/c=" << c.gap_chord
                      << " xi=" << c.stagger_xi << " M=" << c.mach << " lam=" << c.reduced_frequency
                      << " beta=" << beta << (opt.converged ? " (converged)" : " (legacy)") << ": "
                      << e.what();
        return false;
    }
}

// Distance [rad] of beta from the nearer acoustic resonance of Eq. (4) (docs/theory.md), written
// out here so that the test cases can be kept clear of it without asking the routine.
inline double resonance_distance(const Cascade& c, double beta)
{
    const double m = c.mach;
    const double root = std::sqrt(1.0 - m * m * std::cos(c.stagger_xi) * std::cos(c.stagger_xi));
    double d = 1e300;
    for (double sign : {1.0, -1.0}) {
        const double bar = reduce_phase(c.gap_chord * c.reduced_frequency * m / (1.0 - m * m) *
                                        (m * std::sin(c.stagger_xi) + sign * root));
        const double diff = std::abs(reduce_phase(beta) - bar);
        d = std::min({d, diff, 2.0 * kPi - diff});
    }
    return d;
}

inline const double kXi45 = 0.7853981633974483;
inline const double kXi30 = 0.5235987755982988;
inline const double kXiTP125 = (90.0 - 29.75) * kPi / 180.0;  // docs/theory.md: xi = 90 deg - theta

// Expected: Theodorsen closed form (above), isolated aerofoil, M = 0. At s/c = 100 the cascade
// interference is ~0.5/(lam s^2) relative (measured with the lattice, ReferenceLattice.
// LargeGapCascadeNearTheodorsen: up to 5e-5 at lam = 1, 3.5e-4 at lam = 0.2), hence 1e-4 at
// lam = 1 and 2 and 1e-3 at lam = 0.2. Converged solution (the legacy 5-point one is an

}  // namespace smith_checks
