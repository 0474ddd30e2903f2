// The report's TP125 cascade (Table 2: s/c 0.8134, stagger 29.75 deg, M 0.795,
// lam 1.79, eta 0.44, mu 0.76) as deck text, for the tests that build decks on
// it, and on a Case (assign_cascade): the torsion blade's assignments, and one strip carrying the same cascade
// (chord 1 m, width 1 m, density AMU/pi, so that pi rho c^4 / J0 = AMU with
// J0 = 1 kg m^2; test_strips.cpp), which gives the torsion blade's numbers.
#pragma once

#include "constants.hpp"
#include "deck.hpp"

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
