// Helpers of the deck tests (test_deck.cpp, test_deck_catalogue.cpp): one case
// read from deck text, the error message a deck gives, and card fields written
// as a Fortran program writes them.
#pragma once

#include "deck.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace deck_test {

inline mistflut::Case one(const std::string& deck)
{
    std::vector<mistflut::Case> cases = mistflut::read_deck(deck, "t.deck", 1);
    EXPECT_EQ(cases.size(), 1u);
    return cases.at(0);
}

// The error message read_deck gives for a deck ("" when it reads).
inline std::string error_of(const std::string& deck, const std::string& file = "t.deck")
{
    try {
        mistflut::read_deck(deck, file, 1);
    } catch (const nml::Error& e) {
        return e.what();
    }
    return "";
}

// Card fields, right-justified as a Fortran program would write them.
inline std::string i5(long long v)
{
    std::string s = std::to_string(v);
    return std::string(5 - s.size(), ' ') + s;
}
inline std::string f(const std::string& text, int w = 10)
{
    return std::string(w - text.size(), ' ') + text;
}
inline std::string blank(int w) { return std::string(w, ' '); }

}  // namespace deck_test
