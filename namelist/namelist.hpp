// Fortran NAMELIST and fixed-format card readers. This library knows nothing
// of flutter: it turns text into typed values with their source positions.
//
// Error messages have the form "FILE:LINE:COL: error: <what>" (LINE and COL
// from 1), which is also what nml::Error::what() returns.
#pragma once

#include <complex>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace nml {

// A place in an input file. line and col count from 1; col 0 means "whole line".
struct Pos {
    std::string file;
    int line = 0;
    int col = 0;
};

std::string format_pos(const Pos& pos);  // "FILE:LINE:COL" (or "FILE:LINE" when col is 0)

// Any input error. what() is "FILE:LINE:COL: error: message".
class Error : public std::runtime_error {
public:
    Error(Pos pos, const std::string& message);
    Pos pos;
    std::string message;  // without the position prefix
};

// Input that was read but may not mean what its author meant. text() is
// "FILE:LINE:COL: warning: message".
struct Warning {
    Pos pos;
    std::string message;
    std::string text() const;
};

enum class Type { Integer, Real, Complex, Logical, Character };
const char* type_name(Type t);  // "integer", "real", ...

struct Value {
    Type type = Type::Real;
    long long i = 0;         // Integer
    double r = 0.0;          // Real
    std::complex<double> z;  // Complex
    bool l = false;          // Logical
    std::string s;           // Character
    Pos pos;                 // where the value's text begins
};

// A declared namelist variable: scalar (dims empty) or array with extents
// dims (column-major element order as in Fortran) and lower bounds lower
// (empty: every lower bound 1, as Fortran's default; else one per dimension,
// as A(0:N) declares lower 0). Element numbers count from 0 at the lower bounds.
struct VarSpec {
    std::string name;  // upper case
    Type type = Type::Real;
    std::vector<int> dims;
    std::vector<int> lower = {};  // lower bound per dimension; empty: all 1
};

struct GroupSpec {
    std::string name;  // upper case, without & or $
    std::vector<VarSpec> vars;
    // What is wrong with subscript x of var's dimension d (from 0) outside the
    // declared bounds, for a caller whose allowed subscripts are not the
    // declared ones; unset: "subscript x of 'A' is outside its bounds lo:hi;
    // allowed lo <= subscript <= hi". Either way the error ends the group.
    std::function<std::string(const VarSpec& var, std::size_t d, long long x)> outside_bounds =
        nullptr;
};

// What one group instance assigned. Only variables named in the text appear.
struct Variable {
    const VarSpec* spec = nullptr;
    // Column-major elements; an element never assigned (or assigned a null
    // value) is std::nullopt and keeps the caller's default.
    std::vector<std::optional<Value>> elem;
    Pos pos;                        // position of the name's last assignment
    std::vector<Pos> scalar_names;  // a scalar's every assignment (its name), in order
    // Each assignment of the whole array without a subscript (`A = 1, 2, 3`):
    // where its name is and how many values (null values included) it gave.
    struct List {
        Pos pos;
        std::size_t count = 0;
    };
    std::vector<List> lists;
    // A value refused for its type (or a malformed number), the error
    // recovered (read_group with recovered): the rest of that assignment
    // was skipped.
    bool rejected = false;
};

struct Group {
    std::string name;
    Pos begin;                   // the '&' or '$'
    Pos end;                     // the terminating '/' or '$END' / '&END'
    std::vector<Variable> vars;  // in order of first appearance
    const Variable* find(const std::string& upper_name) const;
};

// Reads the group named spec.name starting at lines[first_line] (0-based index
// into lines; positions reported 1-based). Text before the group start is
// skipped as a Fortran READ skips it; other groups' text is skipped too.
// On return *next_line is the index of the first line after the group's end.
// Throws nml::Error for every syntax or type error, and when no group start
// is found ("no &NAME group") or the group is not terminated. An unknown
// variable name is named with the nearest declared one ("did you mean X?");
// with recovered given, it is stored there instead and its values skipped, so
// that the rest of the group is still read; so is a value of the wrong type
// or a malformed number (the variable then marked rejected). A decimal comma given to a scalar
// (`X = 0,7`) is named as such.
Group read_group(const std::vector<std::string>& lines, std::size_t first_line,
                 const GroupSpec& spec, const std::string& file, std::size_t* next_line,
                 std::vector<Error>* recovered = nullptr);

// The declared name nearest to name (edit distance, a swap of neighbours
// counting one), or "" when none is within 2 edits and half of name's length.
std::string nearest_name(const std::string& name, const std::vector<std::string>& names);

// Splits text into lines (LF or CRLF), without the terminators.
std::vector<std::string> split_lines(const std::string& text);

// Parses a Fortran real in any input spelling: 1.5D-03, 1.5E-3, .5, 1., 1.5+3,
// -2, 1.5q0 is rejected. Returns nullopt when text is not a real.
std::optional<double> parse_fortran_real(const std::string& text);

}  // namespace nml
