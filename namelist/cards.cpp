// Fixed-format card reader: Fortran edit descriptors on 80-column cards.
// See README.md in this directory for the rules.
#include "cards.hpp"

#include <limits>
#include <stdexcept>

namespace cards {

namespace {

constexpr int kCardColumns = 72;  // columns 73-80 hold sequence numbers

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Format text cursor; every error is a std::invalid_argument naming the format.
struct FormatParser {
    std::string text;  // upper case, blanks removed
    std::string original;
    std::size_t i = 0;

    [[noreturn]] void fail(const std::string& what) const
    {
        throw std::invalid_argument("bad format \"" + original + "\": " + what);
    }
    bool more() const { return i < text.size(); }
    char peek() const { return more() ? text[i] : '\0'; }
    bool number(int* v)
    {
        if (!is_digit(peek())) return false;
        long long n = 0;
        while (is_digit(peek())) {
            n = n * 10 + (text[i++] - '0');
            if (n > 1000000) fail("number too large");
        }
        *v = static_cast<int>(n);
        return true;
    }

    // list := item {',' item}; item := [r] ( '(' list ')' | descriptor ).
    void list(std::vector<Field>* out)
    {
        for (;;) {
            item(out);
            if (peek() == ',') {
                ++i;
                continue;
            }
            return;
        }
    }

    void item(std::vector<Field>* out)
    {
        int rep = 1;
        bool has_rep = number(&rep);
        char c = peek();
        if (c == '(') {
            ++i;
            std::vector<Field> inner;
            list(&inner);
            if (peek() != ')') fail("expected ')'");
            ++i;
            if (rep < 1) fail("zero repeat count");
            for (int r = 0; r < rep; ++r) out->insert(out->end(), inner.begin(), inner.end());
            return;
        }
        if (!more()) fail("expected an edit descriptor at the end");
        ++i;
        Field f;
        f.kind = c;
        if (c == 'X') {  // nX: n is the width, not a repeat count
            f.width = has_rep ? rep : 1;
            if (f.width < 1) fail("0X");
            out->push_back(f);
            return;
        }
        if (c != 'I' && c != 'F' && c != 'E' && c != 'D' && c != 'A')
            fail(std::string("unsupported edit descriptor '") + c + "'");
        if (!number(&f.width) || f.width < 1)
            fail(std::string("expected a width after '") + c + "'");
        if (c == 'F' || c == 'E' || c == 'D') {
            if (peek() != '.')
                fail(std::string("expected '.d' after '") + c + std::to_string(f.width) + "'");
            ++i;
            if (!number(&f.decimals)) fail("expected the number of decimals d");
        }
        if (rep < 1) fail("zero repeat count");
        for (int r = 0; r < rep; ++r) out->push_back(f);
    }
};

std::string columns(int first, int width)
{
    return "columns " + std::to_string(first) + "-" + std::to_string(first + width - 1);
}

// Integer field (BN): [sign] digits. Returns false for anything else.
bool field_integer(const std::string& s, long long* out)
{
    std::size_t i = 0;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = (s[i++] == '-');
    if (i == s.size()) return false;
    long long v = 0;
    for (; i < s.size(); ++i) {
        if (!is_digit(s[i])) return false;
        if (v > (std::numeric_limits<long long>::max() - 9) / 10) return false;
        v = v * 10 + (s[i] - '0');
    }
    *out = negative ? -v : v;
    return true;
}

// Real field (F, E, D input are the same, Fortran 2008 10.7.2.3.2):
// [sign] mantissa [exponent]. Without a decimal point in the mantissa, the
// point is implied d digits from its right end. Rewrites the field with an
// explicit point and lets nml::parse_fortran_real convert it.
std::optional<double> field_real(const std::string& s, int d)
{
    std::size_t i = 0;
    std::string sign;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) sign = s[i++];
    std::string digits;
    bool point = false;
    std::size_t start = i;
    while (i < s.size() && (is_digit(s[i]) || (s[i] == '.' && !point))) {
        if (s[i] == '.') point = true;
        digits += s[i++];
    }
    if (i == start) return std::nullopt;
    std::string rest = s.substr(i);  // exponent, checked by the converter
    if (!point) {
        if (static_cast<int>(digits.size()) <= d)
            digits = "0." + std::string(d - digits.size(), '0') + digits;
        else
            digits.insert(digits.size() - d, ".");
    }
    return nml::parse_fortran_real(sign + digits + rest);
}

// The card's columns as read_card reads them: columns 73-80 dropped, padded
// with blanks to the fields' total width (and to 72 columns). A tab in the card
// is an error (nml::Error naming its column); text after the last field and
// before column 73 is a warning (when warnings is given).
std::string card_columns(const std::string& line, std::size_t total, const nml::Pos& line_pos,
                         std::vector<nml::Warning>* warnings)
{
    nml::Pos at = line_pos;
    for (std::size_t k = 0; k < line.size(); ++k) {
        if (line[k] == '\t') {
            at.col = static_cast<int>(k) + 1;
            throw nml::Error(at,
                             "tab character in column " + std::to_string(at.col) +
                                 ": cards are read by column, use blanks");
        }
    }
    std::string card = line.substr(0, std::min<std::size_t>(line.size(), kCardColumns));
    card.resize(std::max<std::size_t>(total, kCardColumns), ' ');
    if (warnings && total < kCardColumns) {
        const std::size_t b = card.find_first_not_of(' ', total);
        if (b != std::string::npos) {
            const std::size_t e = card.find_last_not_of(' ');
            nml::Pos p = line_pos;
            p.col = static_cast<int>(b) + 1;
            warnings->push_back({p,
                                 "text '" + card.substr(b, e - b + 1) + "' in " +
                                     columns(p.col, static_cast<int>(e - b) + 1) +
                                     " is after the card's last field (column " +
                                     std::to_string(total) +
                                     ") and is ignored; allowed "
                                     "blanks there (or a sequence number in columns 73-80)"});
        }
    }
    return card;
}

}  // namespace

// Parses a format such as "(I5,2X,3F10.0,A8)" or "2(I5,F10.3)".
// In: format text (case and blanks ignored). Out: the fields in order, repeat
// counts expanded. Fails: std::invalid_argument for a malformed format.
std::vector<Field> parse_format(const std::string& format)
{
    FormatParser p;
    p.original = format;
    for (char c : format)
        if (c != ' ') p.text += (c >= 'a' && c <= 'z') ? char(c - 'a' + 'A') : c;
    if (p.text.size() >= 2 && p.text.front() == '(' && p.text.back() == ')')
        p.text = p.text.substr(1, p.text.size() - 2);
    std::vector<Field> out;
    if (p.text.empty()) p.fail("empty format");
    p.list(&out);
    if (p.more()) p.fail(std::string("unexpected '") + p.peek() + "'");
    return out;
}

// Reads one card by columns.
// In: the card text, the fields, the file and line. Out: one value per non-X
// field. Rules: columns 73-80 are ignored and a short card is padded with
// blanks (so fields past column 72 read blank); numeric fields ignore blanks
// (BN) and an all-blank one reads 0; A fields keep their text as is.
// Fails (nml::Error): a tab in the card (names its column); a field that is
// not a number of its kind (names the field's columns).
std::vector<FieldValue> read_card(const std::string& line, const std::vector<Field>& format,
                                  const nml::Pos& line_pos, std::vector<nml::Warning>* warnings)
{
    std::size_t total = 0;
    for (const Field& f : format) total += static_cast<std::size_t>(f.width);
    const std::string card = card_columns(line, total, line_pos, warnings);

    std::vector<FieldValue> out;
    std::size_t col = 0;
    for (const Field& f : format) {
        std::string raw = card.substr(col, static_cast<std::size_t>(f.width));
        FieldValue v;
        v.kind = f.kind;
        v.pos = line_pos;
        v.pos.col = static_cast<int>(col) + 1;
        col += static_cast<std::size_t>(f.width);
        if (f.kind == 'X') continue;
        if (f.kind == 'A') {
            v.s = raw;
            v.blank = raw.find_first_not_of(' ') == std::string::npos;
            out.push_back(v);
            continue;
        }
        std::string s;
        for (char c : raw)
            if (c != ' ') s += c;
        if (s.empty()) {
            v.blank = true;
            out.push_back(v);
            continue;
        }
        const std::size_t first = raw.find_first_not_of(' '), last = raw.find_last_not_of(' ');
        if (warnings && last - first + 1 != s.size())
            warnings->push_back({v.pos,
                                 "blank inside the number '" + raw.substr(first, last - first + 1) +
                                     "' in " + columns(v.pos.col, f.width) + ", read as '" + s +
                                     "' (blanks ignored); allowed a number without blanks"});
        if (f.kind == 'I') {
            if (!field_integer(s, &v.i))
                throw nml::Error(v.pos,
                                 "expected an integer in " + columns(v.pos.col, f.width) +
                                     ", found '" + raw + "'");
        } else {
            std::optional<double> r = field_real(s, f.decimals);
            const std::size_t comma = s.find(',');
            if (!r && comma != std::string::npos)
                throw nml::Error(v.pos,
                                 "'" + s + "' in " + columns(v.pos.col, f.width) +
                                     " has a decimal comma; allowed a decimal point: '" +
                                     s.substr(0, comma) + "." + s.substr(comma + 1) + "'");
            if (!r)
                throw nml::Error(v.pos,
                                 "expected a real number in " + columns(v.pos.col, f.width) +
                                     " (forms: 12, -1.5, .5, 1.5E-3, 1.5D-3, 1.5-3), found '" +
                                     raw + "'");
            v.r = *r;
        }
        out.push_back(v);
    }
    return out;
}

}  // namespace cards
