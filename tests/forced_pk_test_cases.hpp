// The six mistuned torsion blades of the held-speed forced-response tests
// (test_forced_pk.cpp, test_forced_pk_bands.cpp) on TP125's cascade.
#pragma once

#include "analysis.hpp"
#include "deck.hpp"
#include "tp125_deck.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace {

using mistflut::Case;
using mistflut::CaseResult;

Case one_case(const std::string& text)
{
    const std::vector<Case> cases = mistflut::read_deck(text, "test.nml", 1);
    EXPECT_EQ(cases.size(), 1u);
    return cases.at(0);
}

// Six mistuned torsion blades, IPK = 1, forced by engine order 2.
Case torsion_case(const std::string& extra = "")
{
    std::ostringstream g;
    g.precision(17);
    for (int k = 1; k <= 6; ++k)
        g << " GAMMA(" << k << ") = " << 0.03 * std::sin(2.1 * k) << ", DPI(" << k
          << ") = " << 0.004 + 0.0003 * k << ",";
    return one_case("PK\n&CASE NBLADE = 6, FREF = 1000.," + std::string(tp125_deck::cascade) +
                    g.str() + " IPK = 1, IFORCE = 1, EO = 2, FEXCA = (0.8,0.3)," + extra + " /\n");
}

// The rotor of the forced_held_speed reference case: the six blades with a
// quarter of the mistuning, no mechanical damping, ETA 0.53 (a lightly damped
// ND -1 family), forced by EO 3 over FRFROM..FRTO (Hz).
Case neutral_rotor(double frfrom, double frto)
{
    std::ostringstream band;
    band << " FRFROM = " << frfrom << ", FRTO = " << frto << ",";
    Case c = torsion_case(band.str());
    c.eta = 0.53;
    c.eo = 3;
    std::fill(c.dpi.begin(), c.dpi.end(), 0.0);
    for (double& g : c.gamma) g *= 0.25;
    return c;
}

// The report form's analysis of a case (its phases at RFREQ, its support):
// what the forced response takes from the flutter run; the p-k modes of a
// nearly tuned six-blade row at this cascade need not settle (a phase at a
// resonance crossing), and the forced response does not use them.
CaseResult report_base(Case c)
{
    c.ipk = 0;
    return mistflut::analyse_case(c);
}

}  // namespace
