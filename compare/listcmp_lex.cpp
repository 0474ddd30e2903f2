// listcmp_lex.cpp - lexer, tolerances and alignment for listcmp.
#include "listcmp_lex.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace listcmp {

// ---------------------------------------------------------------------------
// Character classes and number scanning.

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

static bool is_digit(char c) { return c >= '0' && c <= '9'; }
static bool is_sign(char c) { return c == '+' || c == '-'; }
static bool is_blank(char c) { return c == ' ' || c == '\t'; }

// Value of "1e<p>" correctly rounded, for the place value of a digit.
static double power_of_ten(long p)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "1e%ld", p);
    return std::strtod(buf, nullptr);
}

// Reads the digits s[from, to) as an exponent, saturating far outside the
// range of a double so that long digit strings cannot overflow a long.
static long read_exponent(const std::string& s, std::size_t from, std::size_t to)
{
    long v = 0;
    for (std::size_t i = from; i < to; ++i) {
        v = v * 10 + (s[i] - '0');
        if (v > 100000) v = 100000;
    }
    return v;
}

std::size_t scan_real(const std::string& s, std::size_t pos, Real& out)
{
    const std::size_t n = s.size();
    std::size_t i = pos;
    bool negative = false;
    if (i < n && is_sign(s[i])) negative = (s[i++] == '-');
    const std::size_t int_begin = i;
    while (i < n && is_digit(s[i])) ++i;
    const std::size_t int_end = i;
    std::size_t frac_begin = i, frac_end = i;
    bool point = false;
    if (i < n && s[i] == '.') {
        std::size_t j = i + 1;
        while (j < n && is_digit(s[j])) ++j;
        if (int_end > int_begin || j > i + 1) {
            point = true;
            frac_begin = i + 1;
            frac_end = j;
            i = j;
        }
    }
    if (int_end == int_begin && !point) return 0;

    // Exponent: a letter E, D or Q (either case) with optional sign and digits,
    // or - only after a mantissa with a point - a bare sign and digits, the
    // Fortran Ew.d spelling of a three-digit exponent ("0.1000-100").  A bare
    // exponent followed by a point or a word character is not taken: "1.5-3.0"
    // is the two numbers 1.5 and -3.0.
    long exponent = 0;
    bool has_exponent = false;
    if (i < n && std::strchr("EeDdQq", s[i]) != nullptr) {
        std::size_t j = i + 1;
        bool eneg = false;
        if (j < n && is_sign(s[j])) eneg = (s[j++] == '-');
        const std::size_t d0 = j;
        while (j < n && is_digit(s[j])) ++j;
        if (j > d0) {
            exponent = read_exponent(s, d0, j);
            if (eneg) exponent = -exponent;
            has_exponent = true;
            i = j;
        }
    } else if (point && i < n && is_sign(s[i])) {
        std::size_t j = i + 1;
        const std::size_t d0 = j;
        while (j < n && is_digit(s[j])) ++j;
        if (j > d0 && !(j < n && (s[j] == '.' || is_word_char(s[j])))) {
            exponent = read_exponent(s, d0, j);
            if (s[i] == '-') exponent = -exponent;
            has_exponent = true;
            i = j;
        }
    }

    // Normalised spelling for strtod: [-]int.frac e exp.
    std::string norm;
    if (negative) norm += '-';
    norm.append(s, int_begin, int_end - int_begin);
    if (int_end == int_begin) norm += '0';
    norm += '.';
    norm.append(s, frac_begin, frac_end - frac_begin);
    norm += '0';  // trailing zero keeps the spelling valid and the value unchanged
    norm += 'e';
    norm += std::to_string(exponent);
    out.value = std::strtod(norm.c_str(), nullptr);
    out.unit = power_of_ten(exponent - static_cast<long>(frac_end - frac_begin));
    out.real = point || has_exponent;
    return i - pos;
}

// ---------------------------------------------------------------------------
// Lexer.

// May a number (its sign, first digit or point) start at s[i]?  Not inside a
// word: the character before must not be a letter, digit, underscore, point
// or sign - except that a sign may directly follow a real number (abutting
// Fortran fields such as "1.5E-03-2.0E-01").
static bool may_start(const std::string& s, std::size_t i, bool after_real)
{
    const char c = s[i];
    if (!(is_digit(c) || c == '.' || is_sign(c))) return false;
    if (i == 0) return true;
    const char p = s[i - 1];
    if (is_sign(c) && after_real) return true;
    return !(is_word_char(p) || p == '.' || is_sign(p));
}

// May a number that ended just before s[end] stand there?  Not if a word
// character follows ("12AB") or a point and digit follow ("1.2.3").
static bool may_end(const std::string& s, std::size_t end)
{
    if (end >= s.size()) return true;
    if (is_word_char(s[end])) return false;
    if (s[end] == '.' && end + 1 < s.size() && is_digit(s[end + 1])) return false;
    return true;
}

// Tries "(re,im)" at s[i] == '('; blanks are allowed inside; both parts
// must be real (point or exponent) so that "A(1,2)" stays an index.
static std::size_t scan_complex(const std::string& s, std::size_t i, Real& re, Real& im)
{
    const std::size_t n = s.size();
    std::size_t j = i + 1;
    while (j < n && is_blank(s[j])) ++j;
    std::size_t len = scan_real(s, j, re);
    if (len == 0 || !re.real) return 0;
    j += len;
    while (j < n && is_blank(s[j])) ++j;
    if (j >= n || s[j] != ',') return 0;
    ++j;
    while (j < n && is_blank(s[j])) ++j;
    len = scan_real(s, j, im);
    if (len == 0 || !im.real) return 0;
    j += len;
    while (j < n && is_blank(s[j])) ++j;
    if (j >= n || s[j] != ')') return 0;
    return j + 1 - i;
}

// Tries "RE + IMI" / "RE - IMI" at s[i], where a number may start: a real or
// integer, optional blanks, a sign, optional blanks, an unsigned real or
// integer and the imaginary unit I (or i) - the way a program prints a
// complex value with the sign of the imaginary part as its operator.  The
// unit must end the word ("0.5IN" is not a pair).  Returns the length, 0 if
// there is no such pair.
static std::size_t scan_imaginary_pair(const std::string& s, std::size_t i, Real& re, Real& im)
{
    const std::size_t n = s.size();
    std::size_t j = i + scan_real(s, i, re);
    if (j == i) return 0;
    while (j < n && is_blank(s[j])) ++j;
    if (j >= n || !is_sign(s[j])) return 0;
    const bool negative = s[j++] == '-';
    while (j < n && is_blank(s[j])) ++j;
    if (j >= n || is_sign(s[j])) return 0;
    const std::size_t len = scan_real(s, j, im);
    if (len == 0) return 0;
    j += len;
    if (j >= n || (s[j] != 'I' && s[j] != 'i') || !may_end(s, j + 1)) return 0;
    if (negative) im.value = -im.value;
    return j + 1 - i;
}

static bool is_asterisk(char c) { return c == '*'; }

// The number of characters from s[i] on that all satisfy in_run.
static std::size_t run_length(const std::string& s, std::size_t i, bool (*in_run)(char))
{
    std::size_t j = i;
    while (j < s.size() && in_run(s[j])) ++j;
    return j - i;
}

std::vector<Token> lex_line(const std::string& s)
{
    std::vector<Token> out;
    const std::size_t n = s.size();
    std::size_t i = 0;
    bool after_real = false;     // previous token is a real number ending at i
    bool after_integer = false;  // previous token is an integer ending at i
    bool after_hyphen = false;   // s[i-1] is a hyphen right after an integer ("24-30")
    auto push = [&](Kind k, std::size_t col, std::size_t len) {
        Token t;
        t.kind = k;
        t.col = col;
        t.text = s.substr(col, len);
        out.push_back(t);
        return &out.back();
    };
    // A complex value (re, im) of len characters at i; the lexer moves past it.
    auto push_complex = [&](std::size_t len, const Real& re, const Real& im) {
        Token* t = push(Kind::Complex, i, len);
        t->re = re;
        t->im = im;
        i += len;
        after_real = after_integer = false;
    };
    while (i < n) {
        const char c = s[i];
        const std::size_t blanks = run_length(s, i, is_blank);
        const std::size_t stars = run_length(s, i, is_asterisk);
        if (blanks > 0 || stars >= 2) {  // a blank run, or an overflowed field (** or more)
            push(blanks > 0 ? Kind::Space : Kind::Overflow, i, blanks + stars);
            i += blanks + stars;
            after_real = after_integer = false;
            continue;
        }
        if (c == '(') {
            Real re, im;
            const std::size_t len = scan_complex(s, i, re, im);
            if (len > 0) {
                push_complex(len, re, im);
                continue;
            }
        }
        const bool hyphen = after_hyphen;
        after_hyphen = false;
        if ((hyphen && is_digit(c)) || may_start(s, i, after_real)) {
            Real re, im;
            std::size_t len = scan_imaginary_pair(s, i, re, im);
            if (len > 0) {
                push_complex(len, re, im);
                continue;
            }
            len = scan_real(s, i, re);
            if (len > 0 && may_end(s, i + len)) {
                Token* t = push(Kind::Number, i, len);
                t->re = re;
                i += len;
                after_real = re.real;
                after_integer = !re.real;
                continue;
            }
        }
        // Text: extend the previous text token or start one.  A sign right after
        // an integer and before a digit is a hyphen, and a number follows it.
        after_hyphen = after_integer && is_sign(c) && i + 1 < n && is_digit(s[i + 1]);
        if (!out.empty() && out.back().kind == Kind::Text &&
            out.back().col + out.back().text.size() == i) {
            out.back().text += c;
        } else {
            push(Kind::Text, i, 1);
        }
        ++i;
        after_real = after_integer = false;
    }
    return out;
}

// ---------------------------------------------------------------------------
// Tolerances.

bool parse_nonneg(const std::string& text, double& out)
{
    if (text.empty()) return false;
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (errno != 0 || end != text.c_str() + text.size() || !std::isfinite(v) || v < 0) return false;
    out = v;
    return true;
}

static std::string format_g(double v)
{
    char buf[40];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::string Tolerance::describe() const
{
    std::string s;
    auto add = [&](const char* name, double v) {
        if (v < 0) return;
        if (!s.empty()) s += ',';
        s += name;
        s += '=';
        s += format_g(v);
    };
    add("abs", abs);
    add("rel", rel);
    add("digits", digits);
    if (printed) s += s.empty() ? "printed" : ",printed";
    return s.empty() ? "exact" : s;
}

// Adds one item of a tolerance spec ("abs=X", "rel=X", "digits=K" or
// "printed") to t; false and err on a bad item.
static bool parse_tolerance_item(const std::string& item, Tolerance& t, std::string& err)
{
    if (item == "printed") {
        t.printed = true;
        return true;
    }
    const std::size_t eq = item.find('=');
    double v = 0;
    if (eq == std::string::npos || !parse_nonneg(item.substr(eq + 1), v)) {
        err = "bad tolerance item '" + item + "' (want abs=X, rel=X, digits=K, printed or exact)";
        return false;
    }
    const std::string key = item.substr(0, eq);
    if (key == "abs")
        t.abs = v;
    else if (key == "rel")
        t.rel = v;
    else if (key == "digits")
        t.digits = v;
    else {
        err = "unknown tolerance kind '" + key + "' (want abs, rel, digits or printed)";
        return false;
    }
    return true;
}

bool parse_tolerance(const std::string& spec, Tolerance& out, std::string& err)
{
    Tolerance t;
    if (spec == "exact") {
        out = t;
        return true;
    }
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = spec.find(',', start);
        const std::string item =
            spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (!parse_tolerance_item(item, t, err)) return false;
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    out = t;
    return true;
}

// Could a and b be roundings of one value to their printed digits?  Their
// rounding intervals, half a unit of the last digit either side, must meet:
// |a - b| <= (u_a + u_b)/2, with the slack of numbers_pass for the reading.
static bool same_when_printed(const Real& a, const Real& b)
{
    const double slack = 4 * DBL_EPSILON * std::max(std::fabs(a.value), std::fabs(b.value));
    return std::fabs(a.value - b.value) <= 0.5 * (a.unit + b.unit) + slack;
}

bool numbers_pass(const Token& ref, const Token& cand, const Tolerance& tol, Error& e)
{
    double mag_ref, mag_big, unit;
    bool identical;
    if (ref.kind == Kind::Complex) {
        const double dr = cand.re.value - ref.re.value, di = cand.im.value - ref.im.value;
        identical = cand.re.value == ref.re.value && cand.im.value == ref.im.value;
        e.abs = std::hypot(dr, di);
        mag_ref = std::hypot(ref.re.value, ref.im.value);
        mag_big = std::max(mag_ref, std::hypot(cand.re.value, cand.im.value));
        unit = std::max(ref.re.unit, ref.im.unit);  // the coarser printed digit
    } else {
        identical = cand.re.value == ref.re.value;  // also +inf == +inf, -0 == 0
        e.abs = std::fabs(cand.re.value - ref.re.value);
        mag_ref = std::fabs(ref.re.value);
        mag_big = std::max(mag_ref, std::fabs(cand.re.value));
        unit = ref.re.unit;
    }
    if (identical) {
        e.abs = e.rel = 0.0;
        return true;
    }
    e.rel = mag_ref > 0 ? e.abs / mag_ref : HUGE_VAL;
    if (!std::isfinite(e.abs)) return false;
    // The subtraction of two decimal values read into doubles is itself off by
    // up to about one unit in the last place of the larger operand; a
    // difference that equals a tolerance on paper must pass.
    const double slack = 4 * DBL_EPSILON * mag_big;
    if (tol.abs >= 0 && e.abs <= tol.abs + slack) return true;
    if (tol.rel >= 0 && e.abs <= tol.rel * mag_ref + slack) return true;
    if (tol.digits >= 0 && e.abs <= tol.digits * 0.5 * unit + slack) return true;
    if (tol.printed) {
        if (ref.kind != Kind::Complex) return same_when_printed(ref.re, cand.re);
        return same_when_printed(ref.re, cand.re) && same_when_printed(ref.im, cand.im);
    }
    return false;
}

}  // namespace listcmp
