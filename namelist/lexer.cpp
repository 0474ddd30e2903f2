// Tokens of the NAMELIST reader (reader.hpp): separators, names, the token
// text used by messages and numbers, and the subscripts of a designator,
// A(i), A(lo:hi:stride), A(i,j), as the column-major elements they assign.
#include "reader.hpp"

#include "numbers.hpp"

namespace nml::detail {

// Ends a number, logical or name token: a value separator, a comment, the
// group terminators, or the end of the line or file.
bool ends_token(int c)
{
    return c == ' ' || c == '\t' || c == ',' || c == '/' || c == '!' || c == '&' || c == '$' ||
        c == kEol || c == kEof;
}

// Blanks, tabs, line ends and '!' comments separate everything in a group.
void skip_space(Cursor& c)
{
    for (;;) {
        int ch = c.peek();
        if (is_blank(ch) || ch == kEol)
            c.next();
        else if (ch == '!')
            c.skip_line();
        else
            return;
    }
}

void skip_line_blanks(Cursor& c)
{
    while (is_blank(c.peek())) c.next();
}

std::string read_name(Cursor& c)
{
    std::string s;
    while (is_name_char(c.peek())) {
        s += static_cast<char>(c.peek());
        c.next();
    }
    return s;
}

// The text of the token at the cursor (for messages and number parsing).
std::string read_token(Cursor& c, bool in_complex)
{
    std::string s;
    for (;;) {
        int ch = c.peek();
        if (ends_token(ch) || (in_complex && (ch == ')' || ch == '('))) break;
        s += static_cast<char>(ch);
        c.next();
    }
    return s;
}

std::string show(int ch)
{
    if (ch == kEof) return "end of file";
    if (ch == kEol) return "end of line";
    return std::string("'") + static_cast<char>(ch) + "'";
}

std::size_t element_count(const VarSpec& v)
{
    std::size_t n = 1;
    for (int d : v.dims) n *= static_cast<std::size_t>(d);
    return n;
}

// The column-major element numbers of a section, first subscript fastest
// (an odometer over the subscripts).
std::vector<std::size_t> section_elements(const std::vector<Sub>& subs,
                                          const std::vector<int>& dims,
                                          const std::vector<int>& lower)
{
    std::vector<std::size_t> out;
    std::vector<long long> at(subs.size());
    for (std::size_t d = 0; d < subs.size(); ++d) at[d] = subs[d].lo;
    for (;;) {
        std::size_t flat = 0, stride = 1;
        for (std::size_t d = 0; d < subs.size(); ++d) {
            const long long lo = d < lower.size() ? lower[d] : 1;
            flat += static_cast<std::size_t>(at[d] - lo) * stride;
            stride *= static_cast<std::size_t>(dims[d]);
        }
        out.push_back(flat);
        std::size_t d = 0;
        for (; d < subs.size(); ++d) {
            at[d] += subs[d].step;
            if ((subs[d].step > 0 && at[d] <= subs[d].hi) ||
                (subs[d].step < 0 && at[d] >= subs[d].hi))
                break;
            at[d] = subs[d].lo;
        }
        if (d == subs.size()) return out;
    }
}

// An optionally signed integer in a subscript; false when none is there.
bool Reader::read_subscript_int(long long* v, Pos* p)
{
    skip_line_blanks(c_);
    *p = c_.pos();
    std::string t;
    if (c_.peek() == '+' || c_.peek() == '-') {
        t += static_cast<char>(c_.peek());
        c_.next();
    }
    while (is_digit(c_.peek())) {
        t += static_cast<char>(c_.peek());
        c_.next();
    }
    skip_line_blanks(c_);
    if (t.empty()) return false;
    if (convert_integer(t, v) != 0) throw Error(*p, "bad subscript '" + t + "'");
    return true;
}

// One subscript of spec's dimension d at the cursor: an index i (i:i:1) or a
// section [lo]:[hi][:stride], each bound inside the declared ones; a bound left
// out is the declared one. Appends its text to *text; *section says whether it
// was a section. open is the '(' (for the empty-section message).
Sub Reader::read_one_subscript(const VarSpec& spec, std::size_t d, const Pos& open,
                               std::string* text, bool* section)
{
    long long extent = d < spec.dims.size() ? spec.dims[d] : 0;
    const long long first = d < spec.lower.size() ? spec.lower[d] : 1;
    const long long last = first + extent - 1;
    Sub s{first, last, 1};
    long long v = 0;
    Pos p;
    auto check = [&](long long x, const Pos& at) {
        if (d >= spec.dims.size() || (x >= first && x <= last)) return;
        if (spec_.outside_bounds) throw Error(at, spec_.outside_bounds(spec, d, x));
        throw Error(at,
                    "subscript " + std::to_string(x) + " of '" + spec.name +
                        "' is outside its bounds " + std::to_string(first) + ":" +
                        std::to_string(last) + "; allowed " + std::to_string(first) +
                        " <= subscript <= " + std::to_string(last));
    };
    bool has_lo = read_subscript_int(&v, &p);
    if (has_lo) {
        check(v, p);
        s.lo = v;
        *text += std::to_string(v);
    }
    *section = false;
    if (c_.peek() == ':') {
        *section = true;
        c_.next();
        *text += ":";
        if (read_subscript_int(&v, &p)) {
            check(v, p);
            s.hi = v;
            *text += std::to_string(v);
        }
        if (c_.peek() == ':') {
            c_.next();
            if (!read_subscript_int(&v, &p))
                throw Error(c_.pos(),
                            "expected a stride after the second ':' in the "
                            "subscript of '" +
                                spec.name + "'");
            if (v == 0) throw Error(p, "zero stride in the subscript of '" + spec.name + "'");
            s.step = v;
            *text += ":" + std::to_string(v);
        }
        if (d < spec.dims.size() && (s.hi - s.lo) * s.step < 0)
            throw Error(open, "empty section in the subscript of '" + spec.name + "'");
    } else if (!has_lo) {
        throw Error(c_.pos(),
                    "expected a subscript of '" + spec.name + "', found " + show(c_.peek()));
    }
    if (!*section) s.hi = s.lo;
    return s;
}

// (s1, s2, ...) where each s is an index or a section lo:hi[:stride].
// Returns the column-major element numbers assigned, in order. An element
// designator A(i,j) starts a fill that runs, as in gfortran, over the
// section A(i:, j:), first subscript fastest.
std::vector<std::size_t> Reader::read_subscripts(const VarSpec& spec, std::string* designator)
{
    Pos open = c_.pos();
    c_.next();
    if (spec.dims.empty())
        throw Error(open, "'" + spec.name + "' is a scalar and takes no subscript");
    std::vector<Sub> subs;
    bool any_section = false;
    std::string text = "(";
    for (;;) {
        bool section = false;
        subs.push_back(read_one_subscript(spec, subs.size(), open, &text, &section));
        any_section = any_section || section;
        int ch = c_.peek();
        if (ch == ',') {
            c_.next();
            text += ",";
            continue;
        }
        if (ch == ')') {
            c_.next();
            text += ")";
            break;
        }
        if (ch == kEol || ch == kEof || ch == '=')
            throw Error(open,
                        "unbalanced parentheses: the subscript of '" + spec.name +
                            "' is not closed by ')'");
        throw Error(
            c_.pos(),
            "expected ',' or ')' in the subscript of '" + spec.name + "', found " + show(ch));
    }
    if (subs.size() != spec.dims.size())
        throw Error(open,
                    "'" + spec.name + "' has " + std::to_string(spec.dims.size()) +
                        " dimension(s) but " + std::to_string(subs.size()) +
                        " subscript(s) were given");
    if (!any_section)
        for (std::size_t d = 0; d < subs.size(); ++d)
            subs[d].hi = (d < spec.lower.size() ? spec.lower[d] : 1) + spec.dims[d] - 1;
    *designator = spec.name + text;

    return section_elements(subs, spec.dims, spec.lower);
}

}  // namespace nml::detail
