// The report's TP125 cascade (Table 2: s/c 0.8134, stagger 29.75 deg, M 0.795,
// lam 1.79, eta 0.44, mu 0.76) as deck text, for the tests that build decks on
// it, and on a Case (assign_cascade): the torsion blade's assignments, and one strip carrying the same cascade
// (chord 1 m, width 1 m, density AMU/pi, so that pi rho c^4 / J0 = AMU with
// J0 = 1 kg m^2; test_strips.cpp), which gives the torsion blade's numbers.
#pragma once

#include "constants.hpp"
#include "deck.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace tp125_deck {

inline const char* const cascade =
    " SOVERC = 0.8134, STAGGR = 29.75, MACH = 0.795, RFREQ = 1.79, ETA = 0.44, AMU = 0.76,";

inline std::string strip()
{
    std::ostringstream s;
    s.precision(17);
    s << " SDR = 1., SCHORD = 1., SRHO = " << 0.76 / mistflut::pi
      << ", SSOVERC = 0.8134, SSTAGGR = 29.75, SMACH = 0.795, SRFREQ = 1.79, SETA = 0.44,";
    return s.str();
}

// A torsion-blade deck on the cascade, n blades mistuned (GAMMA(k) = 0.02 sin(2.1 k), DPI(k)
// = dpi0 + 0.0002 k), and its twin: one strip, one pure twist mode (FMODE = FREF = 1000 Hz,
// GMASS = J0 = 1, AMODE = 1) with GAMMAM, DPIM the same and FEXCM(1) = FEXCA = (0.8, 0.3);
// tail (the study's variables) in both.
struct TwistTwins {
    std::string torsion, strip;
};
inline TwistTwins twist_twins(int n, double dpi0, const std::string& tail)
{
    std::ostringstream g1, g3;
    g1.precision(17);
    g3.precision(17);
    for (int k = 1; k <= n; ++k) {
        const double gamma = 0.02 * std::sin(2.1 * k), dpi = dpi0 + 0.0002 * k;
        g1 << " GAMMA(" << k << ") = " << gamma << ", DPI(" << k << ") = " << dpi << ",";
        g3 << " GAMMAM(" << k << ",1) = " << gamma << ", DPIM(" << k << ",1) = " << dpi << ",";
    }
    const std::string head = "&CASE NBLADE = " + std::to_string(n) + ", FREF = 1000.,";
    return {"TORSION\n" + head + cascade + g1.str() + tail + " FEXCA = (0.8,0.3) /\n",
            "STRIP\n" + head +
                " IBLADE = 3, NSTRIP = 1, NMODE = 1, FMODE = 1000., GMASS = 1., AMODE(1,1) = 1.," +
                strip() + g3.str() + tail + " FEXCM(1) = (0.8,0.3) /\n"};
}

// The same cascade on a Case built in a test (Smith's theory, IAERO = 1).
inline void assign_cascade(mistflut::Case& c)
{
    c.iaero = 1;
    c.soverc = 0.8134;
    c.staggr_deg = 29.75;
    c.mach = 0.795;
    c.rfreq = 1.79;
    c.eta = 0.44;
    c.amu = 0.76;
}

}  // namespace tp125_deck
