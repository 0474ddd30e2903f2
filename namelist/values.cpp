// The values of a NAMELIST assignment (reader.hpp): [r*]value lists, null
// values, and one value of each type (integer, real, complex, logical,
// character), with the messages for what is not one.
#include "reader.hpp"

#include "numbers.hpp"

#include <cmath>

namespace nml::detail {

// True when the word at the cursor is followed (on the same line) by '='
// or '(' : then it names the next variable rather than being a value.
bool Reader::at_name() const
{
    std::size_t k = 0;
    while (is_name_char(c_.peek(k))) ++k;
    while (is_blank(c_.peek(k))) ++k;
    return c_.peek(k) == '=' || c_.peek(k) == '(';
}

// Values after '=': [r*]value, r* (null repeat), and null values
// (a comma right after '=' or after another comma). Values fill targets in
// order; null values leave their element alone; null values past the end
// are ignored (as gfortran does), anything else past the end is an error.
// Returns how many targets the values (null values too) reached.
std::size_t Reader::read_values(Variable& var, const std::vector<std::size_t>& targets,
                                const std::string& designator)
{
    const VarSpec& spec = *var.spec;
    std::size_t k = 0;
    bool after_value = false;
    auto too_many = [&](const Pos& at, long long rep, bool has_rep) {
        if (!has_rep && spec.dims.empty() && spec.type == Type::Real) decimal_comma(at, designator);
        std::string what = has_rep ? "repeat count " + std::to_string(rep) + " is too large"
                                   : "too many values";
        throw Error(at,
                    what + " for '" + designator + "': it takes " + std::to_string(targets.size()) +
                        " value(s), " + std::to_string(targets.size() - k) + " left");
    };
    for (;;) {
        skip_space(c_);
        int ch = c_.peek();
        if (ch == kEof || ch == '/' || ch == '&' || ch == '$') return k;
        if (ch == ',') {
            c_.next();
            if (after_value) {
                after_value = false;
                continue;
            }
            if (k < targets.size()) ++k;
            continue;
        }
        if (is_alpha(ch) && at_name()) return k;

        Pos item = c_.pos();
        long long rep = 1;
        bool has_rep = false;
        if (is_digit(ch)) {
            std::size_t n = 0;
            while (is_digit(c_.peek(n))) ++n;
            if (c_.peek(n) == '*') {
                std::string digits;
                for (std::size_t i = 0; i < n; ++i) {
                    digits += static_cast<char>(c_.peek());
                    c_.next();
                }
                c_.next();  // '*'
                if (convert_integer(digits, &rep) != 0)
                    throw Error(item, "repeat count " + digits + " is too large");
                if (rep == 0) throw Error(item, "zero repeat count in '" + digits + "*'");
                has_rep = true;
            }
        }
        if (has_rep && (ends_token(c_.peek()))) {  // r*  : r null values
            if (static_cast<std::size_t>(rep) > targets.size() - k) too_many(item, rep, true);
            k += static_cast<std::size_t>(rep);
            after_value = true;
            continue;
        }
        Value v;
        try {
            v = read_value(spec, designator);
        } catch (const TypeError& e) {
            if (!recovered_) throw;
            recovered_->push_back(e);
            var.rejected = true;
            if (spec.dims.empty() && !var.scalar_names.empty())
                var.scalar_names.pop_back();  // the refused assignment gave nothing
            skip_assignment(true);
            return k;
        }
        if (static_cast<std::size_t>(rep) > targets.size() - k) too_many(item, rep, has_rep);
        for (long long r = 0; r < rep; ++r) var.elem[targets[k++]] = v;
        after_value = true;
    }
}

// Throws when the extra value at `at` follows "digits," directly, as the
// 7 of `X = 0,7`: a decimal comma, not a second value.
void Reader::decimal_comma(const Pos& at, const std::string& designator) const
{
    const std::string& s = c_.lines[static_cast<std::size_t>(at.line) - 1];
    const std::size_t col = static_cast<std::size_t>(at.col) - 1;
    if (col < 2 || s[col - 1] != ',' || !is_digit(s[col - 2]) || !is_digit(s[col])) return;
    std::size_t b = col - 1, e = col;
    while (b > 0 && (is_digit(s[b - 1]) || s[b - 1] == '+' || s[b - 1] == '-')) --b;
    while (e < s.size() && !ends_token(static_cast<unsigned char>(s[e]))) ++e;
    const std::string whole = s.substr(b, col - 1 - b), frac = s.substr(col, e - col);
    throw Error(Pos{at.file, at.line, static_cast<int>(b) + 1},
                "'" + designator + " = " + whole + "," + frac + "' has a decimal comma; " +
                    "allowed a decimal point: " + designator + " = " + whole + "." + frac);
}

// One value of the variable's type at the cursor; the cursor ends on the
// separator after it.
Value Reader::read_value(const VarSpec& spec, const std::string& designator)
{
    Value v;
    v.type = spec.type;
    v.pos = c_.pos();
    int ch = c_.peek();
    const std::string want = std::string("expected ") +
        (spec.type == Type::Integer ? "an " : "a ") + type_name(spec.type) + " value for '" +
        designator + "'";
    if (spec.type == Type::Character) {
        if (ch != '\'' && ch != '"')
            throw TypeError(v.pos, want + " (a string in quotes), found '" + read_token(c_) + "'");
        v.s = read_string();
        return v;
    }
    if (spec.type == Type::Complex) {
        if (ch == '\'' || ch == '"') throw TypeError(v.pos, want + " (re,im), found a string");
        if (ch != '(') throw TypeError(v.pos, want + " (re,im), found '" + read_token(c_) + "'");
        v.z = read_complex(designator);
        return v;
    }
    if (ch == '\'' || ch == '"') throw TypeError(v.pos, want + ", found a string");
    if (ch == '(') throw TypeError(v.pos, want + ", found a complex value");
    if (ch == ')') throw Error(v.pos, "unbalanced parentheses: ')' without '('");
    std::string t = read_token(c_);
    if (spec.type == Type::Integer) {
        int rc = convert_integer(t, &v.i);
        if (rc == 2)
            throw TypeError(
                v.pos,
                "integer " + t + " for '" + designator +
                    "' is outside the range of a default INTEGER; allowed -2147483648 to "
                    "2147483647");
        if (rc == 0) return v;
        if (convert_real(t)) throw TypeError(v.pos, want + ", found the real number '" + t + "'");
        throw TypeError(v.pos, want + ", found '" + t + "'");
    }
    if (spec.type == Type::Real) {
        v.r = real_or_throw(t, v.pos, want);
        return v;
    }
    // Logical: [.]T... or [.]F... (Fortran 2008 10.7.3.3).
    std::size_t i = (t.size() > 1 && t[0] == '.') ? 1 : 0;
    char first = i < t.size() ? to_upper(t[i]) : ' ';
    if (first != 'T' && first != 'F')
        throw TypeError(v.pos, want + " (T, F, .TRUE. or .FALSE.), found '" + t + "'");
    v.l = (first == 'T');
    return v;
}

double Reader::real_or_throw(const std::string& t, const Pos& at, const std::string& want)
{
    std::optional<double> r = convert_real(t);
    if (!r) {
        if (t.empty()) throw Error(at, want + ", found " + show(c_.peek()));
        if (is_alpha(t[0])) throw TypeError(at, want + ", found '" + t + "'");
        throw TypeError(at,
                        want + ", found the malformed number '" + t +
                            "' (forms: 2, -1.5, .5, 1., 1.5E-3, 1.5D-3, 1.5-3)");
    }
    if (!std::isfinite(*r))
        throw TypeError(at, "real number '" + t + "' is outside the range of DOUBLE PRECISION");
    return *r;
}

// The character after a string or complex constant must separate it.
void Reader::expect_separator(const std::string& what)
{
    int ch = c_.peek();
    if (ch == ')') throw Error(c_.pos(), "unbalanced parentheses: ')' without '('");
    if (!ends_token(ch))
        throw Error(
            c_.pos(),
            "expected a separator (blank, ',' or '/') after " + what + ", found " + show(ch));
}

// 'text' or "text"; a doubled delimiter stands for one; the string may
// continue on the next line (the line end is not part of it).
std::string Reader::read_string()
{
    Pos open = c_.pos();
    int q = c_.peek();
    c_.next();
    std::string s;
    for (;;) {
        int ch = c_.peek();
        if (ch == kEof)
            throw Error(
                open,
                std::string("unterminated string: expected a closing ") + static_cast<char>(q));
        if (ch == kEol) {
            c_.next();
            continue;
        }
        c_.next();
        if (ch == q) {
            if (c_.peek() != q) break;
            c_.next();
        }
        s += static_cast<char>(ch);
    }
    expect_separator("the string");
    return s;
}

// (re, im): two reals (or integers); blanks and line ends allowed inside.
std::complex<double> Reader::read_complex(const std::string& designator)
{
    Pos open = c_.pos();
    c_.next();
    auto unbalanced = [&]() {
        return Error(open,
                     "unbalanced parentheses: the complex value for '" + designator +
                         "' opened here is not closed by ')'");
    };
    double part[2] = {0.0, 0.0};
    for (int k = 0; k < 2; ++k) {
        skip_space(c_);
        Pos at = c_.pos();
        int ch = c_.peek();
        if (ch == kEof || ch == '/' || ch == '&' || ch == '$') throw unbalanced();
        std::string t = read_token(c_, true);
        part[k] = real_or_throw(t, at,
                                std::string("expected the ") + (k == 0 ? "real" : "imaginary") +
                                    " part of the complex value for '" + designator + "'");
        skip_space(c_);
        ch = c_.peek();
        char want = (k == 0) ? ',' : ')';
        if (ch == want) {
            c_.next();
            continue;
        }
        if (ch == kEof || ch == '/' || ch == '&' || ch == '$') throw unbalanced();
        throw Error(c_.pos(),
                    std::string("expected '") + want + "' in the complex value for '" + designator +
                        "', found " + show(ch));
    }
    expect_separator("the complex value");
    return {part[0], part[1]};
}

}  // namespace nml::detail
