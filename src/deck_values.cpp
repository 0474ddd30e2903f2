// Check A of the case builder (deck_check.cpp): each value on its own, its
// type, finiteness and the table's range, and the helpers its messages and
// the builder's other checks share. Messages: "NAME = value what; allowed ...".
#include "deck_check_detail.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

namespace mistflut {

namespace deck_detail {

using nml::Pos;
using nml::Type;
using nml::Value;

bool before(const Pos& a, const Pos& b)
{
    return a.line != b.line ? a.line < b.line : a.col < b.col;
}

std::string pos_text(const Pos& p) { return std::to_string(p.line) + ":" + std::to_string(p.col); }

double number(const Value& v) { return v.type == Type::Integer ? static_cast<double>(v.i) : v.r; }

// "GAMMA(3)", "ASUP(2,5)", "MACH".
std::string element_name(const DeckVariable& dv, int k, int l)
{
    if (dv.rank == 0) return dv.name;
    if (dv.rank == 1) return std::string(dv.name) + "(" + std::to_string(k) + ")";
    return std::string(dv.name) + "(" + std::to_string(k) + "," + std::to_string(l) + ")";
}

// "NAME = value" as the deck gave it (a string without its card field's blanks).
std::string said(const DeckVariable& dv, const GivenValue& g)
{
    const std::string name = element_name(dv, g.k, g.l);
    if (g.value.type != Type::Character) return name + " = " + value_text(g.value);
    return name + " = '" + upper_trim(g.value.s) + "'";
}

// Check A for one value; false when it is rejected.
bool check_value(const GivenValue& g, Violations& bad)
{
    const DeckVariable* dv = find_deck_variable(g.name);
    const Pos& pos = g.value.pos;
    if (!dv) {
        std::string names;
        for (const DeckVariable& v : deck_variables())
            names += (names.empty() ? "" : " ") + std::string(v.name);
        bad.add(pos, g.name + " is not a deck variable; allowed " + names);
        return false;
    }
    const Type t = g.value.type;
    if (!(t == dv->type || (dv->type == Type::Real && t == Type::Integer))) {
        bad.add(pos,
                said(*dv, g) + " is " + nml::type_name(t) + "; allowed " +
                    nml::type_name(dv->type) + ": " + allowed_text(*dv));
        return false;
    }
    if (dv->type == Type::Character) {
        const std::string s = upper_trim(g.value.s);
        const std::vector<std::string> sweepable = sweep_names();
        if (s.empty() || std::find(sweepable.begin(), sweepable.end(), s) != sweepable.end())
            return true;
        const std::string near = nml::nearest_name(s, sweepable);
        bad.add(pos,
                said(*dv, g) + " is not a variable that can be swept" +
                    (near.empty() ? "" : " (did you mean " + near + "?)") + "; allowed " +
                    allowed_text(*dv));
        return false;
    }
    if (dv->type == Type::Complex) {
        if (std::isfinite(g.value.z.real()) && std::isfinite(g.value.z.imag())) return true;
        bad.add(pos, said(*dv, g) + " is not finite; allowed " + allowed_text(*dv));
        return false;
    }
    const double v = number(g.value);
    if (in_range(v, dv->range)) return true;
    std::string what = std::isfinite(v) ? "is out of range" : "is not a finite number";
    if (g.name == "STAGGR" && std::isfinite(v))
        what = "is a degenerate stagger (xi = 90 - STAGGR = " + real_text(90.0 - v) +
            " deg, not strictly between -90 and 90)";
    bad.add(pos, said(*dv, g) + " " + what + "; allowed " + allowed_text(*dv));
    return false;
}

namespace {

// Whether b repeats a (check_run).
bool repeats(const GivenValue& a, const GivenValue& b)
{
    return b.name == a.name && b.k == a.k + 1 && b.l == a.l && a.k > 0 &&
        b.value.pos.line == a.value.pos.line && b.value.pos.col == a.value.pos.col &&
        b.value.type == a.value.type && value_text(b.value) == value_text(a.value);
}

}  // namespace

bool check_run(const std::vector<GivenValue>& given, std::size_t i, std::size_t& e, Violations& bad)
{
    for (e = i + 1; e < given.size() && repeats(given[e - 1], given[e]);) ++e;
    const GivenValue& g = given[i];
    Violations one;
    if (check_value(g, one)) return true;
    const DeckVariable* dv = find_deck_variable(g.name);
    const std::string first = dv ? element_name(*dv, g.k, g.l) : g.name;
    for (const nml::Error& x : one.list) {
        std::string m = x.message;
        if (e - i > 1 && m.compare(0, first.size(), first) == 0)
            m = g.name + "(" + std::to_string(g.k) + ".." + std::to_string(given[e - 1].k) +
                (g.l ? "," + std::to_string(g.l) : "") + ")" + m.substr(first.size());
        bad.add(x.pos, m);
    }
    return false;
}

bool required_now(const char* rule, const std::string& on, long long value)
{
    const std::string head = "required if ", r = rule;
    if (r.compare(0, head.size(), head) != 0) return false;
    return condition_holds(r.substr(head.size()), on, value);
}

const char* used_when(const DeckVariable& dv)
{
    if (dv.used) return dv.used;
    if (!dv.rule) return nullptr;
    for (const char* on : {"required if IAERO", "required if IMECH"})
        if (std::string(dv.rule).compare(0, std::strlen(on), on) == 0)
            return dv.rule + std::strlen("required if ");
    // a strip's input: "IBLADE=3 with IAERO=1" (IBLADE itself is the strips' own check)
    const char* strips = "IBLADE=3 with ";
    if (std::string(dv.rule).compare(0, std::strlen(strips), strips) == 0)
        return dv.rule + std::strlen(strips);
    return nullptr;
}

std::string condition_text(const std::string& condition)
{
    const std::size_t in = condition.find(" in ");
    if (in != std::string::npos) {
        std::string list = condition.substr(in + 4);
        const std::size_t last = list.rfind(',');
        if (last != std::string::npos) list.replace(last, 1, " or ");
        for (std::size_t c = list.find(','); c != std::string::npos; c = list.find(',', c + 2))
            list.replace(c, 1, ", ");
        return condition.substr(0, in) + " = " + list;
    }
    const std::size_t op = condition.find_first_of("=>");
    return condition.substr(0, op) + " " + condition[op] + " " + condition.substr(op + 1);
}

bool condition_holds(const std::string& condition, const std::string& on, long long value)
{
    if (condition.compare(0, on.size(), on) != 0) return false;
    const std::string cond = condition.substr(on.size());
    if (cond[0] == '>') return value > std::stoll(cond.substr(1));
    if (cond[0] == '=') return value == std::stoll(cond.substr(1));
    if (cond.compare(0, 4, " in ") != 0) return false;
    for (std::size_t p = 4; p < cond.size(); p = cond.find(',', p) + 1) {
        if (std::stoll(cond.substr(p)) == value) return true;
        if (cond.find(',', p) == std::string::npos) break;
    }
    return false;
}

}  // namespace deck_detail

std::string upper_trim(const std::string& s)
{
    const std::size_t b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
    if (b == std::string::npos) return "";
    std::string t = s.substr(b, e - b + 1);
    for (char& c : t) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return t;
}

}  // namespace mistflut
