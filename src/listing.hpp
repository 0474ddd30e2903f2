// The printed listing: a line-printer report, at most 132 columns, with no
// dates, timings or file names in it, so that two runs (and the NAMELIST and
// card forms of one case) diff clean. Fixed format per quantity.
#pragma once

#include "analysis.hpp"
#include "deck.hpp"
#include "studies.hpp"

#include <string>
#include <vector>

namespace mistflut {

// Banner printed once at the top of a listing; its AERODYNAMICS and SUPPORT
// name the IAERO and IMECH of the cases (each once, in the table's words:
// SMITH'S CASCADE THEORY, NO MECHANICAL COUPLING, ...).
std::string listing_banner(const std::string& version, const std::vector<Case>& cases);

// The whole listing section of one case. Throws NumericalFailure if a value
// to be printed is not finite.
std::string case_listing(const Case& c, const CaseResult& r);

// The sections of the studies a case asked for (Monte Carlo, sweep, ITERF),
// printed right after the case's own sections; empty when none. A swept
// case's VERDICT (at the deck's own value, with the number of boundaries the
// sweep found) needs the sweep: case_listing leaves it out and this prints it
// first, so that it ends the SUMMARY.
std::string studies_listing(const Case& c, const Studies& st);

// Fortran Fw.d / 1PEw.d edit of v: right-justified in w columns, asterisks
// when it does not fit. Values that round to zero print without a sign.
std::string fortran_f(double v, int w, int d);
std::string fortran_e(double v, int w, int d);

// A spread of n samples (std dev, std error of the mean) as fortran_f, or
// "UNDEFINED" right-justified in the w columns when n < 2 leaves it undefined.
std::string spread_f(double v, std::size_t n, int w, int d);

// "1 SAMPLE", "400 SAMPLES".
std::string samples_text(long long n);

// " (1 SAMPLE)" after a line whose spreads spread_f left UNDEFINED; else "".
std::string undefined_note(std::size_t n);

}  // namespace mistflut
