// The card reader of one case (src/deck_cards.cpp, src/deck_cards_strips.cpp):
// the reading state shared by the fixed cards and the IBLADE = 3 strip, mode
// and supplied-coefficient cards. Internal to the deck layer.
#pragma once

#include "cards.hpp"
#include "deck.hpp"

#include <map>
#include <string>
#include <vector>

namespace mistflut {
namespace card_detail {

// What an index field is checked against: "NSTRIP" = 5, set on the
// strip-model card at line 6.
struct Bound {
    std::string count;
    long long value = 0;
    std::string card;
    int line = 0;
};

// A leading integer field of a card kind: name, lo..hi, and the count hi is.
struct IndexField {
    std::string name;
    long long lo = 1, hi = 1;
    Bound bound;
};

// One group of cards in the order of the case: "mode card", its format, its
// index fields, how many cards it has, the count that says so and what a
// message allows ("one mode card per mode M = 1..2").
struct CardKind {
    std::string what;
    const char* format = "";
    std::vector<IndexField> indices;
    long long count = 0;
    Bound total;
    std::string allowed;
};

// The integer of an index field, 1..b.value: "J = 7 is beyond NSTRIP = 5
// (strip-model card, line 6); allowed 1 <= J <= 5".
// An integer field that the card form itself needs (counts, indices):
// "NMODE = 11 is out of range; allowed 1 <= NMODE <= 10"; bound: what hi is.
long long card_integer(const cards::FieldValue& f, const std::string& name, long long lo,
                       long long hi, const std::string& bound, bool blank_ok);

long long bounded_index(const cards::FieldValue& f, const std::string& name, const Bound& b);

class CardReader {
public:
    CardReader(const std::vector<std::string>& lines, std::size_t control, const std::string& file,
               int number, const std::string& title)
        : lines_(lines),
          file_(file),
          next_(control),
          case_name_("case " + std::to_string(number) + " ('" + title + "')")
    {}

    // Reads every card of the case into in (given, absent_at, warnings).
    void read_all(CaseInput& in);
    std::size_t next() const { return next_; }
    const std::vector<nml::Warning>& warnings() const { return warnings_; }
    // The message with the case and the card of its line in front.
    nml::Error on_card(const nml::Error& e) const;

private:
    const std::vector<std::string>& lines_;
    const std::string& file_;
    std::size_t next_;
    std::string case_name_;
    std::map<int, std::string> card_at_;  // line (from 1) -> "cascade card"
    std::vector<nml::Warning> warnings_;
    CaseInput* in_ = nullptr;
    int n_ = 0, iaero_ = 1, imech_ = 0, iblade_ = 1, ipk_ = 0, iforce_ = 0, iarr_ = 0;
    bool ifreq_ = false;
    long long nkcard_ = 0, nacard_ = 0;
    int nstrip_ = 0, nmode_ = 0;
    int control_line_ = 0, model_line_ = 0;  // lines of the control and strip-model cards
    std::vector<CardKind> plan_;             // the card groups from the strip cards on
    std::vector<std::size_t> starts_;        // the line (from 0) each group began at

    std::vector<cards::FieldValue> read(const char* format, const std::string& what);
    void take(const std::string& name, const cards::FieldValue& f, int k = 0, int l = 0);
    void take_complex(const std::string& name, const cards::FieldValue& re,
                      const cards::FieldValue& im, int r, int l = 0);
    void read_control();
    void read_fixed_cards();
    void read_bending_card();
    void read_pk_card();
    void read_forced_cards();
    void read_arrangement_card();
    void read_blade_cards();
    void read_coefficient_cards();
    void read_asup_cards();
    void read_fnd_cards();
    // IBLADE = 3 (deck_cards_strips.cpp).
    void read_strip_cards();
    void plan_strip_groups(long long nscard, long long nmcard);
    void read_indexed(std::size_t group, const std::vector<std::string>& names,
                      bool complex_values);
    void read_strip_coefficient_cards();
    void read_strip_block(int j, int b, std::size_t group);
    Bound nblade_bound() const;
    bool reads_as(const std::string& line, const CardKind& k, std::string* indices) const;
    std::string found_at(std::size_t line, std::size_t group) const;
    void expect_card(std::size_t group, long long c, const std::string& which);
    std::string absorbed(std::size_t group) const;
    std::size_t strip_run(int j, std::size_t from) const;
};

}  // namespace card_detail
}  // namespace mistflut
