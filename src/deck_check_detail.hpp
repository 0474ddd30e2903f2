// Internals of the case builder (deck_check.cpp) kept in deck_values.cpp:
// check A of each value on its own (type, finite, inside the table's range),
// the names and positions its messages use, and the reading of the table's
// required-if rules.
#pragma once

#include "deck.hpp"

#include <string>
#include <vector>

namespace mistflut {
namespace deck_detail {

// True when a comes before b in the deck (line, then column).
bool before(const nml::Pos& a, const nml::Pos& b);

// "LINE:COL".
std::string pos_text(const nml::Pos& p);

// An integer or real value as a double.
double number(const nml::Value& v);

// "GAMMA(3)", "ASUP(2,5)", "MACH".
std::string element_name(const DeckVariable& dv, int k, int l);

// "NAME = value" as the deck gave it (a string without its card field's blanks).
std::string said(const DeckVariable& dv, const GivenValue& g);

// The violations found so far, each with its position.
struct Violations {
    std::vector<nml::Error> list;
    void add(const nml::Pos& pos, const std::string& message) { list.emplace_back(pos, message); }
};

// Check A for one value; false when it is rejected (the violation added to bad).
bool check_value(const GivenValue& g, Violations& bad);

// Check A for the run of values from given[i] that repeat it (the next
// elements of one array with the same value at the same place: a repeat
// count, DPI = 38*-0.01), its end in e: false when rejected, the run one
// violation naming its elements ("DPI(1..38) = -0.01 is out of range").
bool check_run(const std::vector<GivenValue>& given, std::size_t i, std::size_t& e,
               Violations& bad);

// Whether the table's rule "required if ON=v", "ON>v" or "ON in a,b" holds
// for ON = value.
bool required_now(const char* rule, const std::string& on, long long value);

// Whether the condition "ON=v", "ON>v" or "ON in a,b" holds for ON = value.
bool condition_holds(const std::string& condition, const std::string& on, long long value);

// The condition on IAERO or IMECH under which dv does something (its `used`,
// else its rule's "required if IAERO..." or "IMECH..."); null when none.
const char* used_when(const DeckVariable& dv);

// "IMECH in 1,2" -> "IMECH = 1 or 2", "IAERO>0" -> "IAERO > 0".
std::string condition_text(const std::string& condition);

}  // namespace deck_detail
}  // namespace mistflut
