// The FORCED RESPONSE listing sections and their CSV tables (IFORCE = 1;
// docs/theory.md §8.3), called by studies_listing (listing.cpp) and
// study_tables (tables.cpp) with one line each.
#pragma once

#include "forced_study.hpp"
#include "studies.hpp"

#include <map>
#include <string>

namespace mistflut {

// The INPUT echo lines of the forced-response variables ("" when IFORCE = 0).
std::string forced_echo(const Case& c);

// FORCED RESPONSE (per blade: peak amplitude, frequency, phase; tuned peak;
// AF; Whitehead's bound), then its Monte Carlo and worst-case sections as
// asked. Throws NumericalFailure on a value that is not finite.
// flutter_mc: the case's flutter Monte Carlo (the same streams as the forced
// one), whose fluttering samples the forced section counts; or null.
std::string forced_listing(const Case& c, const ForcedStudy& st,
                           const MonteCarloResult* flutter_mc = nullptr);

// caseNN_forced.csv (freq_hz,blade,amp,phase_deg; NFRF frequencies per blade,
// blade 0 the tuned rotor's travelling wave) and caseNN_amplification.csv
// (sample,af,blade,freq_hz; sample 0 the deck's blades, then 1..NMC).
std::map<std::string, std::string> forced_tables(const Case& c, const ForcedStudy& st);

}  // namespace mistflut
