// The benchmarks' one stand-in rotor: TP125's 38 blades at its reduced
// frequency and mass ratio, with supplied C_M (IAERO = 2, a smooth function
// of the phase) so that Smith's routine is not what is timed; NMC samples
// of SIGMAF = 0.01 when a Monte Carlo is asked.
#pragma once

#include "deck.hpp"

#include <cmath>

namespace mistflut_bench {

inline mistflut::Case tp125_like(int nmc)
{
    constexpr double pi = 3.14159265358979323846;
    mistflut::Case c;
    c.number = 1;
    c.nblade = 38;
    c.fref_hz = 1098.0;
    c.iaero = 2;
    c.rfreq = 1.79;
    c.amu = 0.76;
    c.gamma.assign(38, 0.0);
    c.dpi.assign(38, 0.002);
    c.jrat.assign(38, 1.0);
    for (int r = 1; r <= 38; ++r) {
        const double b = 2.0 * pi * r / 38;
        c.cmeta.push_back(mistflut::cplx(-0.2 + 0.1 * std::cos(b), -0.15 + 0.1 * std::sin(b)));
    }
    c.nmc = nmc;
    c.sigmaf = 0.01;
    return c;
}

}  // namespace mistflut_bench
