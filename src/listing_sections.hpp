// Internals of the listing shared by listing.cpp (case_listing, studies_listing,
// the formatting helpers) and listing_sections.cpp (the case's sections): the
// page width, the printf-style formatting, and the section writers.
#pragma once

#include "analysis.hpp"
#include "constants.hpp"
#include "deck.hpp"

#include <string>

namespace mistflut {
namespace listing_detail {

constexpr int page_width = 132;

// How far a phase's legacy coefficients are off the converged ones (the
// difference to the converged solution, else its cheap indicator); the
// listing warns above kLegacyWarn.
double legacy_offset(const PhaseResult& ph);

// printf into a string (at most 511 characters).
std::string printf_string(const char* format, ...);

// Throws NumericalFailure "listing: WHAT is not finite" unless v is finite.
void check_finite(double v, const char* what);

// Right-justify s in w columns, asterisks when it does not fit (Fortran).
std::string fit(const std::string& s, int w);

// A full-width line of c, with its line end.
std::string rule(char c);

// A section heading: the title, underlined, after an empty line.
std::string heading(const std::string& title);

// A complex value as two Fw.d fields.
std::string cf(cplx z, int w, int d);

// The signed nodal diameter of phase index r of n blades (flutter.hpp).
int signed_nd(int r, int n);

// The case's sections, in the order case_listing prints them.
std::string input_echo(const Case& c);        // INPUT: the deck's values as the case uses them
std::string warnings_section(const Case& c);  // what the reader doubts; "" when nothing
std::string blade_table(const Case& c);       // per blade: GAMMA, frequency, DPI, JRAT
std::string coefficient_tables(const Case& c, const CaseResult& r);  // Eqs. 3, 4, 13 per phase
std::string ring_section(const Case& c, const CaseResult& r);        // the support (IMECH > 0)
std::string eigen_section(const Case& c, const CaseResult& r);       // eigenvalues, mode shapes

}  // namespace listing_detail
}  // namespace mistflut
