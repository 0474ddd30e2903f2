// Listing lines of the arrangement search (IARR = 1, arrangement.hpp;
// docs/theory.md §8.4). Each returns "" when the case does not search, so
// other listings are unchanged.
#pragma once

#include "arrangement.hpp"
#include "deck.hpp"

#include <string>

namespace mistflut {

// INPUT lines of IARR and NARR (after ITERF), when IARR = 1.
std::string arrangement_echo(const Case& c);

// Under the case's title when c is a best arrangement (c.arrangement set):
// its blades, eigenvalues and modes are that arrangement's.
std::string arrangement_note(const Case& c);

// The section ARRANGEMENT; c is the case in its best arrangement.
std::string arrangement_section(const Case& c, const ArrangementResult& a);

}  // namespace mistflut
