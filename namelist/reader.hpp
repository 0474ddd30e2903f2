// Internals of the NAMELIST reader, not part of the library's interface: the
// cursor over the lines, the token-level helpers (lexer.cpp), and the Reader
// of one group, whose members live in namelist.cpp (the group and its
// assignments), lexer.cpp (subscripts) and values.cpp (the values after '=').
#pragma once

#include "namelist.hpp"

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

namespace nml::detail {

constexpr int kEof = -1;
constexpr int kEol = '\n';

inline bool is_digit(int c) { return c >= '0' && c <= '9'; }
inline bool is_alpha(int c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
inline bool is_name_char(int c) { return is_alpha(c) || is_digit(c) || c == '_'; }
inline char to_upper(char c) { return (c >= 'a' && c <= 'z') ? char(c - 'a' + 'A') : c; }
inline bool is_blank(int c) { return c == ' ' || c == '\t'; }

inline std::string upper(std::string s)
{
    for (char& c : s) c = to_upper(c);
    return s;
}

// A read position in the lines; end of a line reads as '\n', past the last
// line as kEof.
// A value of the wrong type, or a malformed or out-of-range number, whose
// text the reader has gone past: with a list for recovered errors the reader
// stores it there, skips the assignment's other values and reads on.
struct TypeError : Error {
    using Error::Error;
};

struct Cursor {
    const std::vector<std::string>& lines;
    const std::string& file;
    std::size_t line = 0;
    std::size_t col = 0;

    bool eof() const { return line >= lines.size(); }
    int peek(std::size_t ahead = 0) const
    {
        if (eof()) return kEof;
        const std::string& s = lines[line];
        if (col + ahead >= s.size()) return kEol;
        return static_cast<unsigned char>(s[col + ahead]);
    }
    void next()
    {
        if (eof()) return;
        if (col >= lines[line].size()) {
            ++line;
            col = 0;
        } else {
            ++col;
        }
    }
    void skip_line()
    {
        if (!eof()) {
            ++line;
            col = 0;
        }
    }
    Pos pos() const
    {
        if (eof()) {
            if (lines.empty()) return Pos{file, 1, 0};
            return Pos{file, static_cast<int>(lines.size()),
                       static_cast<int>(lines.back().size()) + 1};
        }
        return Pos{file, static_cast<int>(line + 1), static_cast<int>(col + 1)};
    }
};

// Ends a number, logical or name token: a value separator, a comment, the
// group terminators, or the end of the line or file.
bool ends_token(int c);

// Blanks, tabs, line ends and '!' comments separate everything in a group.
void skip_space(Cursor& c);

// Blanks and tabs on the current line.
void skip_line_blanks(Cursor& c);

// The name at the cursor (letters, digits, '_'), as written.
std::string read_name(Cursor& c);

// The text of the token at the cursor (for messages and number parsing);
// in_complex: '(' and ')' end it too.
std::string read_token(Cursor& c, bool in_complex = false);

// A character for a message: "'x'", "end of line" or "end of file".
std::string show(int ch);

// The number of elements of v (1 for a scalar).
std::size_t element_count(const VarSpec& v);

// One subscript of a designator: lo:hi:step (an index i is i:i:1).
struct Sub {
    long long lo, hi, step;
};

// The column-major element numbers of a section, first subscript fastest
// (an odometer over the subscripts).
std::vector<std::size_t> section_elements(const std::vector<Sub>& subs,
                                          const std::vector<int>& dims,
                                          const std::vector<int>& lower);

// Reads one group instance (namelist.hpp read_group); each member's contract
// is at its definition.
class Reader {
public:
    Reader(const std::vector<std::string>& lines, std::size_t first, const GroupSpec& spec,
           const std::string& file, std::vector<Error>* recovered)
        : c_{lines, file, first, 0}, spec_(spec), first_(first), recovered_(recovered)
    {}

    Group read(std::size_t* next_line);

private:
    Cursor c_;
    const GroupSpec& spec_;
    std::size_t first_;
    std::vector<Error>* recovered_;
    Group group_;

    // The group and its assignments (namelist.cpp).
    void find_start();
    const VarSpec* lookup(const std::string& name) const;
    Variable& variable(const VarSpec* spec);
    void read_assignment();
    Error unknown(const std::string& name, const Pos& at) const;
    void skip_assignment(bool past_equals = false);

    // Subscripts (lexer.cpp).
    bool read_subscript_int(long long* v, Pos* p);
    Sub read_one_subscript(const VarSpec& spec, std::size_t d, const Pos& open, std::string* text,
                           bool* section);
    std::vector<std::size_t> read_subscripts(const VarSpec& spec, std::string* designator);

    // The values after '=' (values.cpp).
    bool at_name() const;
    std::size_t read_values(Variable& var, const std::vector<std::size_t>& targets,
                            const std::string& designator);
    void decimal_comma(const Pos& at, const std::string& designator) const;
    Value read_value(const VarSpec& spec, const std::string& designator);
    double real_or_throw(const std::string& t, const Pos& at, const std::string& want);
    void expect_separator(const std::string& what);
    std::string read_string();
    std::complex<double> read_complex(const std::string& designator);
};

}  // namespace nml::detail
