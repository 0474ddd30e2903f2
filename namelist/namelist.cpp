// Fortran NAMELIST reader (list-directed NAMELIST input as gfortran reads it):
// positions and errors, and the Reader's group level, from the group start to its
// end and each NAME [(subscripts)] = values assignment; the subscripts are read in
// lexer.cpp, the values in values.cpp. See README.md in this directory for the
// rules and the deliberate departures.
#include "namelist.hpp"

#include "reader.hpp"

#include <utility>

namespace nml {

// ---------------------------------------------------------------------------
// Positions, errors, type names.
// In:  a position / a message. Out: "FILE:LINE:COL" text, exception objects.
// ---------------------------------------------------------------------------

std::string format_pos(const Pos& pos)
{
    std::string s = pos.file + ":" + std::to_string(pos.line);
    if (pos.col > 0) s += ":" + std::to_string(pos.col);
    return s;
}

Error::Error(Pos p, const std::string& m)
    : std::runtime_error(format_pos(p) + ": error: " + m), pos(std::move(p)), message(m)
{}

std::string Warning::text() const { return format_pos(pos) + ": warning: " + message; }

const char* type_name(Type t)
{
    switch (t) {
        case Type::Integer: return "integer";
        case Type::Real: return "real";
        case Type::Complex: return "complex";
        case Type::Logical: return "logical";
        case Type::Character: return "character";
    }
    return "?";
}

const Variable* Group::find(const std::string& upper_name) const
{
    for (const Variable& v : vars)
        if (v.spec && v.spec->name == upper_name) return &v;
    return nullptr;
}

// Splits text at LF, dropping a CR before it. A final line without LF counts;
// a final LF does not open an empty line.
std::vector<std::string> split_lines(const std::string& text)
{
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t nl = text.find('\n', start);
        std::size_t stop = (nl == std::string::npos) ? text.size() : nl;
        std::string line = text.substr(start, stop - start);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        lines.push_back(std::move(line));
        if (nl == std::string::npos) break;
        start = nl + 1;
    }
    return lines;
}

// ---------------------------------------------------------------------------
// The NAMELIST reader.
// In:  lines, the line to start at, the group's declaration, the file name.
// Out: what the group instance assigned (Group), and the line after its end.
// Rules (Fortran 2008 10.11.3, gfortran's list_read.c where the standard is
// silent): see README.md. Fails: every syntax and type error, with the
// position of the offending token.
// ---------------------------------------------------------------------------

namespace detail {

Group Reader::read(std::size_t* next_line)
{
    group_.name = spec_.name;
    find_start();
    for (;;) {
        skip_space(c_);
        int ch = c_.peek();
        if (ch == ',') {
            c_.next();
            continue;
        }  // leading or extra null values
        if (ch == kEof)
            throw Error(group_.begin,
                        "group &" + spec_.name +
                            " is not terminated: expected '/' or '&END' "
                            "before the end of the file");
        if (ch == '/') {
            group_.end = c_.pos();
            break;
        }
        if (ch == '&' || ch == '$') {
            Pos p = c_.pos();
            c_.next();
            std::string name = upper(read_name(c_));
            if (name == "END") {
                group_.end = p;
                break;
            }
            throw Error(p,
                        "group &" + spec_.name +
                            " is not terminated: expected '/' or "
                            "'&END', found '" +
                            static_cast<char>(ch) + name + "'");
        }
        if (!is_alpha(ch))
            throw Error(c_.pos(),
                        "expected a variable name, '/' or '&END' in group &" + spec_.name +
                            ", found " + show(ch));
        read_assignment();
    }
    if (next_line) *next_line = c_.line + 1;
    return std::move(group_);
}

// Skips text up to '&NAME' or '$NAME' (NAME case-insensitive, followed by
// a non-name character). As gfortran, '!' comments are skipped and other
// text (other groups, titles) is not parsed.
void Reader::find_start()
{
    for (;;) {
        int ch = c_.peek();
        if (ch == kEof)
            throw Error(Pos{c_.file, static_cast<int>(first_ + 1), 0},
                        "no &" + spec_.name + " group found (expected '&" + spec_.name + "' or '$" +
                            spec_.name + "' from this line on)");
        if (ch == '!') {
            c_.skip_line();
            continue;
        }
        if (ch == '&' || ch == '$') {
            Pos p = c_.pos();
            c_.next();
            if (upper(read_name(c_)) == spec_.name) {
                group_.begin = p;
                return;
            }
            continue;
        }
        c_.next();
    }
}

const VarSpec* Reader::lookup(const std::string& name) const
{
    for (const VarSpec& v : spec_.vars)
        if (v.name == name) return &v;
    return nullptr;
}

Variable& Reader::variable(const VarSpec* spec)
{
    for (Variable& v : group_.vars)
        if (v.spec == spec) return v;
    Variable v;
    v.spec = spec;
    v.elem.resize(element_count(*spec));
    group_.vars.push_back(std::move(v));
    return group_.vars.back();
}

// NAME [(subscripts)] = values
void Reader::read_assignment()
{
    Pos name_pos = c_.pos();
    std::string name = upper(read_name(c_));
    const VarSpec* spec = lookup(name);
    if (!spec) {
        Error e = unknown(name, name_pos);
        if (!recovered_) throw e;
        recovered_->push_back(std::move(e));
        skip_assignment();
        return;
    }
    const bool whole = c_.peek() != '(';
    std::vector<std::size_t> targets;
    std::string designator = name;
    if (c_.peek() == '(') {
        targets = read_subscripts(*spec, &designator);
    } else {
        for (std::size_t k = 0; k < element_count(*spec); ++k) targets.push_back(k);
    }
    skip_line_blanks(c_);
    if (c_.peek() == ')') throw Error(c_.pos(), "unbalanced parentheses: ')' without '('");
    if (c_.peek() != '=')
        throw Error(c_.pos(), "expected '=' after '" + designator + "', found " + show(c_.peek()));
    c_.next();
    Variable& var = variable(spec);
    var.pos = name_pos;
    if (spec->dims.empty()) var.scalar_names.push_back(name_pos);
    const std::size_t count = read_values(var, targets, designator);
    if (whole && !spec->dims.empty()) var.lists.push_back({name_pos, count});
}

// "unknown variable 'X' in group &G; did you mean Y?" (or the names allowed).
Error Reader::unknown(const std::string& name, const Pos& at) const
{
    std::vector<std::string> names;
    for (const VarSpec& v : spec_.vars) names.push_back(v.name);
    const std::string near = nearest_name(name, names);
    std::string m = "unknown variable '" + name + "' in group &" + spec_.name;
    if (!near.empty()) return Error(at, m + "; did you mean " + near + "?");
    m += "; allowed";
    for (const std::string& n : names) m += " " + n;
    return Error(at, m);
}

// Past an unknown name's subscript, '=' and values (past_equals: the rest of
// the values), to the next name or the group's end. Strings and parentheses
// are skipped whole.
void Reader::skip_assignment(bool past_equals)
{
    for (bool values = past_equals;;) {
        skip_space(c_);
        int ch = c_.peek();
        if (ch == kEof || ch == '/' || ch == '&' || ch == '$') return;
        if (values && is_alpha(ch) && at_name()) return;
        if (ch == '=') values = true;
        if (ch == '\'' || ch == '"') {
            c_.next();
            while (c_.peek() != kEof && c_.peek() != ch) c_.next();
        } else if (ch == '(') {
            while (c_.peek() != kEof && c_.peek() != ')' && c_.peek() != '/') c_.next();
        } else if (ch != ',' && ch != '=' && ch != ')') {
            read_token(c_);
            continue;
        }
        c_.next();
    }
}

}  // namespace detail

Group read_group(const std::vector<std::string>& lines, std::size_t first_line,
                 const GroupSpec& spec, const std::string& file, std::size_t* next_line,
                 std::vector<Error>* recovered)
{
    detail::Reader reader(lines, first_line, spec, file, recovered);
    return reader.read(next_line);
}

}  // namespace nml
