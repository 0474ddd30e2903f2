// Deck text -> cases. A deck is a sequence of cases; each is a title card
// (first non-blank line, up to 80 columns) followed by a NAMELIST group
// &CASE ... / ($CASE ... $END) or the fixed-format card form
// (namelist/README.md, "The mistflut card deck", read in deck_cards.cpp):
// the first non-blank line after the title decides, '&' or '$' -> NAMELIST.
// Both forms become a CaseInput and go through build_case (deck_check.cpp).
// Every error is collected: a case whose values are wrong is reported and the
// next case read; a syntax error ends the deck. At most max_deck_errors.
#include "deck.hpp"

#include "deck_cards.hpp"
#include "deck_check_detail.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <limits>
#include <utility>

namespace mistflut {

namespace {

using nml::Pos;

bool blank_line(const std::string& s) { return s.find_first_not_of(" \r") == std::string::npos; }

// "&CASE" or "$CASE" (any case) at the start of s after blanks, as a whole word.
bool starts_group(const std::string& s)
{
    const std::size_t b = s.find_first_not_of(' ');
    if (b == std::string::npos || (s[b] != '&' && s[b] != '$')) return false;
    if (upper_trim(s.substr(b + 1, 4)) != "CASE" || s.size() < b + 5) return false;
    return s.size() == b + 5 || !std::isalnum(static_cast<unsigned char>(s[b + 5]));
}

// The title: columns 1-80, trailing blanks removed; control characters
// (tabs included: they do not keep columns) are rejected.
std::string title_of(const std::string& line, const Pos& pos)
{
    std::string t = line.substr(0, std::min<std::size_t>(line.size(), 80));
    for (std::size_t i = 0; i < t.size(); ++i) {
        const unsigned char ch = static_cast<unsigned char>(t[i]);
        if (ch < 0x20 || ch == 0x7f) {
            char code[8];
            std::snprintf(code, sizeof code, "0x%02X", ch);
            throw nml::Error({pos.file, pos.line, static_cast<int>(i) + 1},
                             std::string(ch == '\t' ? "tab" : "control character ") +
                                 (ch == '\t' ? "" : code) + " in column " + std::to_string(i + 1) +
                                 " of the title card; allowed printable characters");
        }
    }
    const std::size_t e = t.find_last_not_of(' ');
    return e == std::string::npos ? "" : t.substr(0, e + 1);
}

// A deck is text: a NUL byte (a binary file, or UTF-16) is refused at its line
// and column before anything is read, once the first title card has passed
// title_of (which names the first control character of a title).
void refuse_nul(const std::vector<std::string>& lines, const std::string& file)
{
    std::size_t i = 0;
    while (i < lines.size() && blank_line(lines[i])) ++i;
    if (i < lines.size()) title_of(lines[i], Pos{file, static_cast<int>(i) + 1, 0});
    for (; i < lines.size(); ++i) {
        const std::size_t at = lines[i].find('\0');
        if (at == std::string::npos) continue;
        const int col = static_cast<int>(at) + 1;
        throw nml::Error({file, static_cast<int>(i) + 1, col},
                         "NUL byte (0x00) in column " + std::to_string(col) +
                             ": the deck is not text; allowed printable characters, blanks and "
                             "tabs");
    }
}

// Text past column 80 of a title card is not part of the title (a card has
// 80 columns); like text past a card's last field it is a warning, with
// --strict an error. Empty when the card ends by column 80.
std::string long_title_text(const std::string& line)
{
    const std::size_t e = line.find_last_not_of(' ');
    if (e == std::string::npos || e < 80) return "";
    return "the title card has text past column 80 (columns 81-" + std::to_string(e + 1) +
        " are not part of the title); allowed a title of at most 80 columns";
}

// What a NAMELIST group declares NBLADE to be and whether it names ASUP, read
// before the group so that ASUP can be declared N x N. A light scan (quotes,
// '!' comments, the terminator); where it cannot tell, the caller declares
// ASUP max_namelist_asup_blades square.
struct Prescan {
    long long nblade = -1;
    bool asup = false;
    Pos asup_pos;
};

Prescan prescan_group(const std::vector<std::string>& lines, std::size_t start,
                      const std::string& file)
{
    Prescan ps;
    char quote = 0;
    for (std::size_t li = start; li < lines.size(); ++li) {
        const std::string& s = lines[li];
        std::size_t p = 0;
        if (li == start) p = s.find_first_not_of(' ') + 5;  // past "&CASE"
        while (p < s.size()) {
            const char ch = s[p];
            if (quote) {
                if (ch == quote) quote = 0;
                ++p;
                continue;
            }
            if (ch == '\'' || ch == '"') {
                quote = ch;
                ++p;
                continue;
            }
            if (ch == '!') break;
            if (ch == '/' || ch == '$' || ch == '&') return ps;
            if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.') {
                std::size_t e = p;
                while (
                    e < s.size() &&
                    (std::isalnum(static_cast<unsigned char>(s[e])) || s[e] == '_' || s[e] == '.'))
                    ++e;
                const std::string word = upper_trim(s.substr(p, e - p));
                if (word == "ASUP" && !ps.asup) {
                    ps.asup = true;
                    ps.asup_pos = {file, static_cast<int>(li) + 1, static_cast<int>(p) + 1};
                }
                if (word == "NBLADE") {
                    std::size_t q = s.find_first_not_of(' ', e);
                    if (q != std::string::npos && s[q] == '=') {
                        q = s.find_first_not_of(' ', q + 1);
                        std::size_t d = q == std::string::npos ? s.size() : q;
                        if (d < s.size() && s[d] == '+') ++d;
                        std::size_t digits = d;
                        while (digits < s.size() &&
                               std::isdigit(static_cast<unsigned char>(s[digits])))
                            ++digits;
                        const bool ends = digits == s.size() ||
                            std::string(" ,/$&!").find(s[digits]) != std::string::npos;
                        if (digits > d && digits - d < 10 && ends)
                            ps.nblade = std::stoll(s.substr(d, digits - d));
                    }
                }
                p = e;
                continue;
            }
            ++p;
        }
    }
    return ps;
}

// dims per index: blades (and ASUP's) asup_dim when the prescan knew NBLADE.
// A subscript outside the declared dims is named as the builder names an index
// outside NBLADE (check_indices), with NBLADE if the prescan knew it (else
// -1), NSTRIP and NMODE not yet known: "GAMMA(0): index 0 is outside 1..4
// (NBLADE = 4); allowed 1 <= k <= 4", not the reader's bounds of the declaration.
nml::GroupSpec case_group(int asup_dim, int nblade_dim, long long nblade)
{
    nml::GroupSpec spec;
    spec.name = "CASE";
    const IndexCounts counts{nblade >= 2 && nblade <= max_blades ? static_cast<int>(nblade) : -1,
                             -1, -1};
    spec.outside_bounds = [counts](const nml::VarSpec& var, std::size_t d, long long x) {
        const std::vector<std::string> names = index_names(*find_deck_variable(var.name));
        std::string element = var.name + "(";
        for (std::size_t i = 0; i < names.size(); ++i)
            element += (i ? "," : "") + (i == d ? std::to_string(x) : names[i]);
        return element + "): " + index_outside_text(names.at(d), x, counts);
    };
    for (const DeckVariable& v : deck_variables()) {
        nml::VarSpec vs;
        vs.name = v.name;
        vs.type = v.type;
        for (const std::string& index : index_names(v)) {
            const int blades = v.rank == 2 ? nblade_dim : max_blades;
            vs.dims.push_back(index == "j"        ? max_strips
                                  : index == "m"  ? max_modes
                                  : index == "nd" ? blades / 2 + 1
                                                  : blades);
            vs.lower.push_back(index_lo(index));
        }
        if (v.rank == 1 && index_first(v) != 0) vs.lower.clear();
        if (std::string(v.name) == "ASUP") {
            vs.dims = {asup_dim, asup_dim};
            vs.lower.clear();
        }
        spec.vars.push_back(vs);
    }
    return spec;
}

// A scalar assigned more than once: NAMELIST takes the last; the reader doubts
// it (a value left from an edit), at the last assignment.
std::vector<nml::Warning> repeated_scalars(const nml::Group& group)
{
    std::vector<nml::Warning> out;
    for (const nml::Variable& var : group.vars) {
        if (var.scalar_names.size() < 2) continue;
        std::string lines;
        for (std::size_t k = 0; k < var.scalar_names.size(); ++k)
            lines += (k == 0                                 ? ""
                          : k + 1 == var.scalar_names.size() ? " and "
                                                             : ", ") +
                deck_detail::pos_text(var.scalar_names[k]);
        out.push_back({var.scalar_names.back(),
                       var.spec->name + " is given " + std::to_string(var.scalar_names.size()) +
                           " times (" + lines +
                           "): the last value is taken; allowed each "
                           "variable once"});
    }
    return out;
}

// Reads one NAMELIST case whose group starts at lines[start]. *next is set
// once the group was read (a DeckErrors then leaves the deck readable).
Case namelist_case(const std::vector<std::string>& lines, std::size_t start,
                   const std::string& file, int number, const std::string& title, const Pos& where,
                   const DeckOptions& options, std::size_t* next)
{
    const Prescan ps = prescan_group(lines, start, file);
    int dim = max_namelist_asup_blades;
    if (ps.nblade >= 2 && ps.nblade <= max_namelist_asup_blades) dim = static_cast<int>(ps.nblade);
    if (ps.asup && ps.nblade > max_namelist_asup_blades && ps.nblade <= max_blades)
        throw nml::Error(ps.asup_pos,
                         "ASUP with NBLADE = " + std::to_string(ps.nblade) +
                             " is too large for the NAMELIST form (it stores N*N values); "
                             "allowed NBLADE <= " +
                             std::to_string(max_namelist_asup_blades) +
                             " with NAMELIST ASUP, or the card form's ASUP cards");
    const int blades = ps.nblade >= 2 && ps.nblade <= max_blades ? static_cast<int>(ps.nblade)
                                                                 : max_blades;
    const nml::GroupSpec spec = case_group(dim, blades, ps.nblade);
    CaseInput in;
    std::size_t after = 0;
    nml::Group group;
    try {
        group = nml::read_group(lines, start, spec, file, &after, &in.errors);
    } catch (const nml::Error& e) {  // the names gone past before it count too
        in.errors.push_back(e);
        throw DeckErrors(in.errors, false);
    }
    *next = after;
    for (const nml::Variable& var : group.vars) {
        const std::vector<int>& dims = var.spec->dims;
        for (std::size_t i = 0; i < var.elem.size(); ++i) {
            if (!var.elem[i]) continue;
            GivenValue g;
            g.name = var.spec->name;
            const int first = var.spec->lower.empty() ? 1 : var.spec->lower[0];
            if (dims.size() >= 1) g.k = static_cast<int>(i % dims[0]) + first;
            if (dims.size() == 2) g.l = static_cast<int>(i / dims[0]) + 1;
            g.value = *var.elem[i];
            if (g.value.pos.line == 0) g.value.pos = var.pos;
            in.given.push_back(g);
        }
        for (const nml::Variable::List& l : var.lists)
            in.lists.push_back({var.spec->name, l.count, l.pos});
        if (var.rejected) in.rejected.insert(var.spec->name);
    }
    in.number = number;
    in.title = title;
    in.where = where;
    in.missing_at = group.end;
    std::vector<nml::Warning> warnings = repeated_scalars(group);
    if (options.strict) {
        for (const nml::Warning& w : warnings) in.errors.emplace_back(w.pos, w.message);
        warnings.clear();
    }
    try {
        Case c = build_case(in);
        c.warnings = warnings;
        return c;
    } catch (const DeckErrors& e) {
        throw DeckErrors(e.errors, e.cut, warnings);
    }
}

// The errors of one deck so far, in deck order, at most max_deck_errors.
struct DeckReport {
    std::vector<nml::Error> errors;
    std::vector<nml::Warning> warnings;  // of the cases with errors (DeckErrors)
    bool cut = false;
    void add(const std::vector<nml::Error>& more)
    {
        for (const nml::Error& e : more) {
            if (static_cast<int>(errors.size()) == max_deck_errors) {
                cut = true;
                return;
            }
            errors.push_back(e);
        }
    }
    bool full() const { return cut || static_cast<int>(errors.size()) >= max_deck_errors; }
};

// Reads the case whose title card is lines[i]; *next is where the next case
// may start (unchanged when the case could not be read to its end).
Case read_case(const std::vector<std::string>& lines, std::size_t i, const std::string& file,
               int number, const DeckOptions& options, std::size_t* next)
{
    const Pos where{file, static_cast<int>(i) + 1, 0};
    if (starts_group(lines[i]))
        throw nml::Error({file, where.line, static_cast<int>(lines[i].find_first_not_of(' ')) + 1},
                         "case " + std::to_string(number) +
                             " begins with its &CASE group; allowed a title card first "
                             "(one line of any text)");
    const std::string title = title_of(lines[i], where);
    std::size_t j = i + 1;
    while (j < lines.size() && blank_line(lines[j])) ++j;
    if (j >= lines.size())
        throw nml::Error(where,
                         "case " + std::to_string(number) + " ('" + title +
                             "') has a title card and nothing else; allowed a "
                             "title card followed by &CASE ... / or the control card");
    const std::size_t b = lines[j].find_first_not_of(' ');
    const char lead = lines[j][b];
    if (lead != '&' && lead != '$')
        return card_case(lines, j, file, number, title, where, options, next);
    if (!starts_group(lines[j])) {
        std::size_t e = b + 1;
        while (e < lines[j].size() &&
               (std::isalnum(static_cast<unsigned char>(lines[j][e])) || lines[j][e] == '_'))
            ++e;
        throw nml::Error({file, static_cast<int>(j) + 1, static_cast<int>(b) + 1},
                         "case " + std::to_string(number) + " ('" + title + "'): group " +
                             lines[j].substr(b, e - b) +
                             " is not &CASE; allowed &CASE ... / or $CASE ... $END");
    }
    return namelist_case(lines, j, file, number, title, where, options, next);
}

}  // namespace

std::vector<Case> read_deck(const std::string& text, const std::string& file, int first_number,
                            const DeckOptions& options)
{
    const bool bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0;
    const std::vector<std::string> lines = nml::split_lines(bom ? text.substr(3) : text);
    try {
        refuse_nul(lines, file);
    } catch (const nml::Error& e) {
        throw DeckErrors({e}, false);
    }
    std::vector<Case> cases;
    DeckReport report;
    int number = first_number;
    std::size_t i = 0;
    for (;;) {
        while (i < lines.size() && blank_line(lines[i])) ++i;
        if (i >= lines.size()) break;
        if (report.full()) {  // more may follow
            report.cut = true;
            break;
        }
        std::size_t next = std::numeric_limits<std::size_t>::max();
        try {
            Case c = read_case(lines, i, file, number, options, &next);
            const std::string long_title = long_title_text(lines[i]);
            const Pos col81{file, static_cast<int>(i) + 1, 81};
            if (!long_title.empty() && options.strict) {
                report.add({nml::Error(col81, long_title)});
            } else {
                if (!long_title.empty())
                    c.warnings.insert(c.warnings.begin(), nml::Warning{col81, long_title});
                cases.push_back(std::move(c));
            }
        } catch (const DeckErrors& e) {
            report.add(e.errors);
            report.warnings.insert(report.warnings.end(), e.warnings.begin(), e.warnings.end());
        } catch (const nml::Error& e) {
            report.add({e});
            break;
        }
        if (next == std::numeric_limits<std::size_t>::max()) break;
        ++number;
        i = next;
    }
    if (report.errors.empty() && cases.empty())
        report.add({nml::Error({file, 1, 0},
                               "the deck holds no case; allowed one or more cases, "
                               "each a title card and &CASE ... / or the card form")});
    if (!report.errors.empty()) throw DeckErrors(report.errors, report.cut, report.warnings);
    return cases;
}

}  // namespace mistflut
