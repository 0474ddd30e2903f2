// The card form's IBLADE = 3 cards (namelist/README.md): the strip-model card,
// then the strip, mode, modal-force, shape and blade-mode cards and the
// supplied strip coefficient cards (IAERO = 3). Each index is checked against
// the count that bounds it, named with the card and line that set it; a card
// missing from a group (the line where it should stand reads as the next
// group's card, the next case's title, or the deck has ended) is reported as
// missing, not as whatever the next card makes of it.
#include "cards.hpp"
#include "deck_card_reader.hpp"

#include <set>
#include <utility>

namespace mistflut {
namespace card_detail {

namespace {

// "NSTRIP = 5 (strip-model card, line 6)"; in_list: "NSTRIP = 5, strip-model card, line 6".
std::string bound_text(const Bound& b, bool in_list = false)
{
    return b.count + " = " + std::to_string(b.value) + (in_list ? ", " : " (") + b.card +
        ", line " + std::to_string(b.line) + (in_list ? "" : ")");
}

bool blank_line(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }

// "a mode card", "an SCFA/SCMA card".
std::string with_article(const std::string& what)
{
    const bool an = std::string("AEFHILMNORSXaeiou").find(what[0]) != std::string::npos;
    return (an ? "an " : "a ") + what;
}

}  // namespace

long long bounded_index(const cards::FieldValue& f, const std::string& name, const Bound& b)
{
    const std::string allowed = "; allowed 1 <= " + name + " <= " + std::to_string(b.value);
    if (f.blank)
        throw nml::Error(f.pos, name + " is missing" + allowed + " (" + bound_text(b, true) + ")");
    if (f.i > b.value)
        throw nml::Error(
            f.pos, name + " = " + std::to_string(f.i) + " is beyond " + bound_text(b) + allowed);
    if (f.i < 1)
        throw nml::Error(f.pos,
                         name + " = " + std::to_string(f.i) + " is out of range" + allowed + " (" +
                             bound_text(b, true) + ")");
    return f.i;
}

Bound CardReader::nblade_bound() const { return {"NBLADE", n_, "control card", control_line_}; }

// Whether line is a card of kind k: it reads with k's format without a
// warning (no blank inside a number, no text after the last field) and its
// index fields are given and in range; indices gets "J = 1, M = 2".
bool CardReader::reads_as(const std::string& line, const CardKind& k, std::string* indices) const
{
    std::vector<nml::Warning> w;
    std::vector<cards::FieldValue> f;
    try {
        f = cards::read_card(line, cards::parse_format(k.format), {file_, 0, 0}, &w);
    } catch (const nml::Error&) {
        return false;
    }
    if (!w.empty()) return false;
    std::string text;
    for (std::size_t i = 0; i < k.indices.size(); ++i) {
        const IndexField& x = k.indices[i];
        if (f[i].blank || f[i].i < x.lo || f[i].i > x.hi) return false;
        text += (i ? ", " : "") + x.name + " = " + std::to_string(f[i].i);
    }
    if (indices) *indices = text;
    return true;
}

// What line (from 0) holds when it is no card of plan_[group]: the next
// group's card, the next case's title card (a control card follows it), or
// "" when it is neither.
std::string CardReader::found_at(std::size_t line, std::size_t group) const
{
    for (std::size_t g = group + 1; g < plan_.size(); ++g) {
        if (plan_[g].count == 0) continue;
        std::string idx;
        if (reads_as(lines_[line], plan_[g], &idx))
            return with_article(plan_[g].what) + (idx.empty() ? "" : " (" + idx + ")");
        break;
    }
    std::size_t title = line;  // blank lines between cases are skipped
    while (title < lines_.size() && blank_line(lines_[title])) ++title;
    std::size_t after = title + 1;
    while (after < lines_.size() && blank_line(lines_[after])) ++after;
    if (after >= lines_.size()) return "";
    const CardKind control{
        "control card", "(11I5,F10.0,I5,I2)", {{"NBLADE", 2, max_blades, {}}}, 1, {}, ""};
    if (!reads_as(lines_[after], control, nullptr)) return "";
    std::string text = lines_[title].substr(0, 80);
    text.erase(text.find_last_not_of(" \t\r") + 1);
    return std::string(title > line ? "a blank line, then " : "") +
        "the title card of the next case ('" + text + "')";
}

// Before card c (from 0) of plan_[group]: when the deck has ended, or the line
// is no card of the group but found_at recognises it, the card is missing
// (which: "the mode card for M = 2").
void CardReader::expect_card(std::size_t group, long long c, const std::string& which)
{
    const CardKind& k = plan_[group];
    bool at_end = true;
    for (std::size_t i = next_; i < lines_.size() && at_end; ++i) at_end = blank_line(lines_[i]);
    std::string found;
    if (!at_end) {
        if (reads_as(lines_[next_], k, nullptr)) return;
        found = found_at(next_, group);
        if (found.empty()) return;
    }
    const std::string card = k.what + " " + std::to_string(c + 1) + " of " +
        std::to_string(k.count) + " (" + bound_text(k.total, true) + ")";
    const std::string head = case_name_ + ": " + which + " missing: ";
    const std::string also = absorbed(group);
    if (at_end)
        throw nml::Error({file_, static_cast<int>(lines_.size()), 0},
                         head + "the deck ends at line " + std::to_string(lines_.size()) +
                             ", before " + card + also + "; allowed " + k.allowed);
    const int line = static_cast<int>(next_) + 1;
    throw nml::Error({file_, line, 1},
                     head + "line " + std::to_string(line) + ", where " + card +
                         " was expected, holds " + found + also + "; allowed " + k.allowed);
}

// When the last card read for the group before plan_[group] reads as a card
// of plan_[group] too (shape and blade-mode cards can), the card missing may
// be that group's: "; or a shape card is missing and line 23, read as shape
// card 10 of 10, is a blade-mode card (K = 1, M = 2)".
std::string CardReader::absorbed(std::size_t group) const
{
    const std::size_t start = starts_.at(group);
    std::size_t prev = group;
    while (prev > 0 && plan_[prev - 1].count == 0) --prev;
    if (prev == 0 || start == 0) return "";
    const CardKind& p = plan_[prev - 1];
    std::string idx;
    // SCFA/SCMA and SCFQ/SCMQ cards share one layout: no second reading.
    if (p.indices.size() < 2 || std::string(p.format) == plan_[group].format ||
        !reads_as(lines_[start - 1], plan_[group], &idx))
        return "";
    return "; or " + with_article(p.what) + " is missing and line " + std::to_string(start) +
        ", read as " + p.what + " " + std::to_string(p.count) + " of " + std::to_string(p.count) +
        ", is " + with_article(plan_[group].what) + " (" + idx + ")";
}

// The groups from the strip cards on, in the order they are read.
void CardReader::plan_strip_groups(long long nscard, long long nmcard)
{
    const Bound strips{"NSTRIP", nstrip_, "strip-model card", model_line_};
    const Bound modes{"NMODE", nmode_, "strip-model card", model_line_};
    const Bound blades = nblade_bound();
    const IndexField j{"J", 1, nstrip_, strips}, m{"M", 1, nmode_, modes}, k{"K", 1, n_, blades};
    const std::string ns = std::to_string(nstrip_), nm = std::to_string(nmode_);
    plan_ = {
        {"strip card", "(I5,8F8.0)", {j}, nstrip_, strips, "one strip card per strip J = 1.." + ns},
        {"mode card", "(I5,2F10.0)", {m}, nmode_, modes, "one mode card per mode M = 1.." + nm},
        {"modal-force card",
         "(I5,2F15.0)",
         {m},
         iforce_ == 1 ? nmode_ : 0,
         modes,
         "one modal-force card per mode M = 1.." + nm + " when IFORCE = 1"},
        {"shape card",
         "(2I5,2F15.0)",
         {j, m},
         nscard,
         {"NSCARD", nscard, "strip-model card", model_line_},
         "NSCARD = " + std::to_string(nscard) + " shape cards, each (J, M) once"},
        {"blade-mode card",
         "(2I5,2F10.0)",
         {k, m},
         nmcard,
         {"NMCARD", nmcard, "strip-model card", model_line_},
         "NMCARD = " + std::to_string(nmcard) + " blade-mode cards, each (K, M) once"},
        {"blade card", "(I5,5F10.0)", {k}, nkcard_, {}, ""},
    };
    const std::string nb = std::to_string(n_);
    for (int s = 1; iaero_ == 3 && s <= nstrip_; ++s)
        for (const char* kind : {"SCFA/SCMA card", "SCFQ/SCMQ card"})
            plan_.push_back({kind,
                             "(2I5,4F15.0)",
                             {{"J", s, s, strips}, {"R", 1, n_, blades}},
                             n_,
                             blades,
                             "N = " + nb + " " + kind + "s of strip " + std::to_string(s) +
                                 ", one per phase R = 1.." + nb + ", strips in order"});
    plan_.push_back({"ASUP card", "(2I5,6F10.0)", {k, {"L", 1, n_, blades}}, nacard_, {}, ""});
    const long long fnd = static_cast<long long>(nmode_) * ((n_ / 2 + 1 + 6) / 7);
    plan_.push_back({"FNDM card", "(7F10.0)", {}, imech_ == 4 ? fnd : 0, {}, ""});
    starts_.assign(plan_.size(), 0);
}

// The cards of plan_[group], each index (pair) at most once; the values
// after the indices go to names (complex_values: one complex, re and im).
void CardReader::read_indexed(std::size_t group, const std::vector<std::string>& names,
                              bool complex_values)
{
    const CardKind& k = plan_[group];
    starts_[group] = next_;
    const bool each = k.indices.size() == 1;  // every index value once: strips, modes
    std::map<std::pair<long long, long long>, int> seen;
    for (long long c = 0; c < k.count; ++c) {
        std::string which;
        if (each) {
            std::string left;
            int n_left = 0;
            for (long long i = 1; i <= k.indices[0].hi; ++i)
                if (!seen.count({i, 0})) {
                    left += (n_left++ ? ", " : "") + std::to_string(i);
                }
            which = "the " + k.what + (n_left > 1 ? "s" : "") + " for " + k.indices[0].name +
                " = " + left + (n_left > 1 ? " are" : " is");
        } else {
            which = c + 1 < k.count ? std::to_string(k.count - c) + " " + k.what + "s are"
                                    : with_article(k.what) + " is";
        }
        expect_card(group, c, which);
        const auto f =
            read(k.format, k.what + " " + std::to_string(c + 1) + " of " + std::to_string(k.count));
        const long long a = bounded_index(f[0], k.indices[0].name, k.indices[0].bound);
        const long long b = each ? 0 : bounded_index(f[1], k.indices[1].name, k.indices[1].bound);
        const std::string idx = k.indices[0].name + " = " + std::to_string(a) +
            (each ? "" : ", " + k.indices[1].name + " = " + std::to_string(b));
        if (seen.count({a, b})) {
            // A shape card and a blade-mode card can read as each other.
            const std::string other = found_at(next_ - 1, group);
            throw nml::Error(
                f[0].pos,
                k.what + " for " + idx + " repeats the card of line " +
                    std::to_string(seen[{a, b}]) +
                    (other.empty() || each ? std::string()
                                           : ", or " + with_article(k.what) + " is missing (" +
                             bound_text(k.total, true) + ") and this is " + other) +
                    "; allowed one card each");
        }
        seen[{a, b}] = static_cast<int>(next_);
        const std::size_t v0 = k.indices.size();
        if (complex_values) {
            take_complex(names[0], f[v0], f[v0 + 1], static_cast<int>(a));
            continue;
        }
        for (std::size_t i = 0; i < names.size(); ++i)
            take(names[i], f[v0 + i], static_cast<int>(a), static_cast<int>(b));
    }
}

// IBLADE = 3 (namelist/README.md): the strip-model card (4I5) NSTRIP, NMODE,
// NSCARD, NMCARD; NSTRIP strip cards (I5, 8F8.0); NMODE mode cards (I5,
// 2F10.0); with IFORCE = 1 NMODE modal-force cards (I5, 2F15.0): M, FEXCM(M)
// re, im; NSCARD shape cards (2I5, 2F15.0); NMCARD blade-mode cards (2I5,
// 2F10.0).
void CardReader::read_strip_cards()
{
    if (iblade_ != 3) return;
    model_line_ = static_cast<int>(next_) + 1;
    const auto sm = read("(4I5)", "strip-model card");
    take("NSTRIP", sm[0]);
    take("NMODE", sm[1]);
    nstrip_ = static_cast<int>(card_integer(sm[0], "NSTRIP", 1, max_strips, "", false));
    nmode_ = static_cast<int>(card_integer(sm[1], "NMODE", 1, max_modes, "", false));
    const long long nscard = card_integer(
        sm[2], "NSCARD", 0, static_cast<long long>(nstrip_) * nmode_,
        " (NSTRIP NMODE = " + std::to_string(nstrip_) + " x " + std::to_string(nmode_) + ")", true);
    const long long nmcard = card_integer(
        sm[3], "NMCARD", 0, static_cast<long long>(n_) * nmode_,
        " (NBLADE NMODE = " + std::to_string(n_) + " x " + std::to_string(nmode_) + ")", true);
    plan_strip_groups(nscard, nmcard);
    read_indexed(0, {"SDR", "SCHORD", "SRHO", "SSOVERC", "SSTAGGR", "SMACH", "SRFREQ", "SETA"},
                 false);
    read_indexed(1, {"FMODE", "GMASS"}, false);
    read_indexed(2, {"FEXCM"}, true);
    read_indexed(3, {"QMODE", "AMODE"}, false);
    read_indexed(4, {"GAMMAM", "DPIM"}, false);
}

// How many lines from from (from 0) read as strip j's coefficient cards.
std::size_t CardReader::strip_run(int j, std::size_t from) const
{
    const CardKind& k = plan_[6 + 2 * static_cast<std::size_t>(j - 1)];
    std::size_t i = from;
    while (i < lines_.size() && reads_as(lines_[i], k, nullptr)) ++i;
    return i - from;
}

// Block b (0: SCFA/SCMA, 1: SCFQ/SCMQ) of strip j: N cards (2I5, 4F15.0) J,
// R, two complex values; J the strip's, each R once.
void CardReader::read_strip_block(int j, int b, std::size_t group)
{
    const CardKind& k = plan_[group];
    const std::string kind = b == 0 ? "SCFA/SCMA" : "SCFQ/SCMQ";
    const std::size_t start = next_;
    starts_[group] = next_;
    std::map<long long, int> phase_line;
    for (int c = 0; c < n_; ++c) {
        std::string left;
        for (int r = 1; r <= n_; ++r)
            if (!phase_line.count(r)) left += (left.empty() ? "" : ", ") + std::to_string(r);
        const std::string which = "the " + kind + " card" + (c + 1 < n_ ? "s" : "") +
            " for J = " + std::to_string(j) + ", R = " + left + (c + 1 < n_ ? " are" : " is");
        expect_card(group, c, which);
        const std::string what = "strip " + std::to_string(j) + " " + kind + " card " +
            std::to_string(c + 1) + " of " + std::to_string(n_);
        const auto co = read("(2I5,4F15.0)", what);
        const long long jj = bounded_index(co[0], "J", k.indices[0].bound);
        if (jj != j)
            throw nml::Error(co[0].pos,
                             "J = " + std::to_string(jj) + " on " + what +
                                 "; allowed J = " + std::to_string(j) + " (" + k.allowed + ")");
        const long long r = bounded_index(co[1], "R", nblade_bound());
        if (phase_line.count(r)) {
            const std::size_t run = strip_run(j, start - (b == 1 ? n_ : 0));
            if (b == 0 && run < 2 * static_cast<std::size_t>(n_))
                throw nml::Error(
                    {file_, static_cast<int>(next_), 1},
                    case_name_ + ": " + which + " missing: line " + std::to_string(next_) +
                        ", where " + kind + " card " + std::to_string(c + 1) + " of " +
                        std::to_string(n_) + " of strip " + std::to_string(j) + " was expected (" +
                        bound_text(nblade_bound(), true) + "), holds R = " + std::to_string(r) +
                        " again: strip " + std::to_string(j) + " has " + std::to_string(run) +
                        " of its 2 N = " + std::to_string(2 * n_) +
                        " cards, so this is its first SCFQ/SCMQ card; allowed " + k.allowed);
            throw nml::Error(co[1].pos,
                             "R = " + std::to_string(r) + " repeats the " + kind +
                                 " card of line " + std::to_string(phase_line[r]) +
                                 "; allowed one card per phase r = 1.." + std::to_string(n_));
        }
        phase_line[r] = static_cast<int>(next_);
        take_complex(b == 0 ? "SCFA" : "SCFQ", co[2], co[3], j, static_cast<int>(r));
        take_complex(b == 0 ? "SCMA" : "SCMQ", co[4], co[5], j, static_cast<int>(r));
    }
}

// IBLADE = 3 with IAERO = 3, per strip j = 1..NSTRIP: N x (2I5, 4F15.0) J,
// R, SCFA(J,R), SCMA(J,R), then N x: J, R, SCFQ(J,R), SCMQ(J,R).
void CardReader::read_strip_coefficient_cards()
{
    if (iaero_ != 3) return;
    for (int j = 1; j <= nstrip_; ++j)
        for (int b = 0; b < 2; ++b) read_strip_block(j, b, 6 + 2 * (j - 1) + b);
}

}  // namespace card_detail
}  // namespace mistflut
