// The table of deck variables: one row per variable with its type, typed
// default (or the rule that replaces one), allowed range, unit and meaning.
// The builder (deck_check.cpp), the NAMELIST group, the listing's INPUT echo,
// --help and docs/deck.md (checked by test_deck) all read this table.
#include "deck.hpp"
#include "deck_check_detail.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace mistflut {

namespace {

using nml::Type;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double none = 0.0;  // `value` of a row whose default is a rule

constexpr Range closed(double lo, double hi) { return {lo, hi, true, true}; }
constexpr Range above(double lo) { return {lo, inf, false, false}; }
constexpr Range at_least(double lo) { return {lo, inf, true, false}; }
constexpr Range any_finite{-inf, inf, false, false};
constexpr Range positive = above(0);

// Bounds on the work of Smith's routine: its explicit cascade modes grow like
// (s/c) lam; s/c = 100 is already the isolated aerofoil (docs/theory.md) and
// fan and compressor blades have lam of order 0.1 to 3.
constexpr Range soverc_range{0, 100, false, true};
constexpr Range rfreq_range{0, 20, false, true};

const char* const required_aero1 = "required if IAERO=1";
const char* const required_ring = "required if IMECH in 1,2";
const char* const used_ring = "IMECH in 1,2";  // the ring's optional inputs
const char* const strip_rule = "IBLADE=3 with IAERO=1";
const char* const strip_scale_rule = "IBLADE=3 with IAERO in 1,3";
const char* const strip_supplied = "IBLADE=3 with IAERO=3";

const std::vector<DeckVariable> table = {
    {"NBLADE", Type::Integer, 0, none, "required", closed(2, max_blades), false, "",
     "number of blades N"},
    {"FREF", Type::Real, 0, none, "mean of FBLADE, else required", positive, true, "Hz",
     "reference (datum) blade frequency w0/2pi"},
    {"IBLADE", Type::Integer, 0, 1, nullptr, closed(1, 3), false, "",
     "1 torsion only (the report); 2 bending-torsion typical section; 3 modal blade on "
     "aerodynamic strips (NSTRIP, NMODE)"},
    {"FBEND", Type::Real, 0, none, "required if IBLADE=2", positive, false, "Hz",
     "uncoupled bending frequency of the reference blade"},
    {"XALPHA",
     Type::Real,
     0,
     0,
     nullptr,
     {-1, 1, false, false},
     false,
     "",
     "centre of gravity aft of the elastic axis, fraction of chord (|XALPHA| < RALPHA)"},
    {"RALPHA",
     Type::Real,
     0,
     none,
     "required if IBLADE=2",
     {0, 1, false, true},
     false,
     "",
     "radius of gyration about the elastic axis, fraction of chord"},
    {"GAMMAB", Type::Real, 1, 0, nullptr, above(-1), false, "",
     "blade bending frequency departure (w_bk/w_b0)^2 - 1, k = 1..N (IBLADE=2)"},
    {"FBLADEB", Type::Real, 1, none, "-", positive, false, "Hz",
     "blade bending frequencies; alternative to GAMMAB (all N; IBLADE=2)"},
    {"DPIB", Type::Real, 1, 0, nullptr, at_least(0), false, "",
     "blade bending loss factor (IBLADE=2)"},
    {"NSTRIP", Type::Integer, 0, none, "required if IBLADE=3", closed(1, max_strips), false, "",
     "IBLADE=3: aerodynamic strips, root (j = 1) to tip (j = NSTRIP, the reference strip)"},
    {"NMODE", Type::Integer, 0, none, "required if IBLADE=3", closed(1, max_modes), false, "",
     "IBLADE=3: tuned blade modes"},
    {"SDR", Type::Real, 1, none, strip_scale_rule, positive, false, "m", "strip width dr_j"},
    {"SCHORD", Type::Real, 1, none, strip_scale_rule, positive, false, "m", "strip chord c_j"},
    {"SRHO", Type::Real, 1, none, strip_scale_rule, positive, false, "kg/m^3", "strip air density"},
    {"SSOVERC", Type::Real, 1, none, strip_rule, soverc_range, false, "", "strip gap/chord s/c"},
    {"SSTAGGR",
     Type::Real,
     1,
     none,
     strip_rule,
     {0, 180, false, false},
     false,
     "deg",
     "strip stagger from the tangential plane (as STAGGR)"},
    {"SMACH",
     Type::Real,
     1,
     0,
     nullptr,
     {0, 1, true, false},
     false,
     "",
     "strip relative Mach number",
     "IAERO=1"},
    {"SRFREQ", Type::Real, 1, none, strip_scale_rule, rfreq_range, false, "",
     "strip reduced frequency w0 c_j/U_j at FREF"},
    {"SETA", Type::Real, 1, none, strip_scale_rule, closed(0, 1), false, "",
     "strip elastic axis, fraction of chord from the LE"},
    {"FMODE", Type::Real, 1, none, "required if IBLADE=3", positive, false, "Hz",
     "tuned blade mode frequency f_m"},
    {"GMASS", Type::Real, 1, none, "required if IBLADE=3", positive, false, "kg m^2",
     "generalised mass of mode m (shapes in m and rad)"},
    {"QMODE", Type::Real, 2, 0, nullptr, any_finite, false, "m",
     "mode m's translation at strip j (towards +Y)"},
    {"AMODE", Type::Real, 2, 0, nullptr, any_finite, false, "rad",
     "mode m's twist at strip j about the strip's elastic axis (nose-down)"},
    {"GAMMAM", Type::Real, 2, 0, nullptr, above(-1), false, "",
     "blade k, mode m: frequency departure (w_km/w_m)^2 - 1"},
    {"DPIM", Type::Real, 2, 0, nullptr, at_least(0), false, "", "blade k, mode m: loss factor"},
    {"IAERO", Type::Integer, 0, 1, nullptr, closed(0, 3), false, "",
     "0 no aerodynamic coupling; 1 Smith's cascade theory; 2 supplied C_M(eta) (CMETA); "
     "3 supplied LE coefficients (CFA, CMA, CFQ, CMQ)"},
    {"SOVERC", Type::Real, 0, none, required_aero1, soverc_range, true, "", "gap/chord s/c"},
    {"STAGGR",
     Type::Real,
     0,
     none,
     required_aero1,
     {0, 180, false, false},
     true,
     "deg",
     "stagger from the tangential plane, as the report (xi = 90 - STAGGR)"},
    {"MACH",
     Type::Real,
     0,
     0,
     nullptr,
     {0, 1, true, false},
     true,
     "",
     "relative Mach number M",
     "IAERO=1"},
    {"RFREQ", Type::Real, 0, none, "required if IAERO>0", rfreq_range, true, "",
     "reduced frequency lam = w c/U on the full chord"},
    {"ETA", Type::Real, 0, none, "required if IAERO in 1,3", closed(0, 1), true, "",
     "elastic axis, fraction of chord from the LE"},
    {"AMU", Type::Real, 0, none, "required if IAERO>0", positive, true, "",
     "inertia ratio mu = pi rho c^4/J0 (full chord c; the inverse of the classical mass ratio)"},
    {"NCOLL", Type::Integer, 0, 5, nullptr, closed(ncoll_min, ncoll_max), false, "",
     "collocation points of the legacy solution"},
    {"ICONV", Type::Integer, 0, 0, nullptr, closed(0, 1), false, "",
     "0 legacy NCOLL solution; 1 converged solution to ATOL"},
    {"ATOL",
     Type::Real,
     0,
     1e-8,
     nullptr,
     {1e-14, 1, true, false},
     false,
     "",
     "tolerance of the converged solution"},
    {"CMETA", Type::Complex, 1, none, "required if IAERO=2", any_finite, false, "",
     "supplied C_M(eta) at beta_r = 2 pi r/N, r = 1..N"},
    {"CFA", Type::Complex, 1, none, "required if IAERO=3", any_finite, false, "",
     "supplied LE lift coefficient of pitch at beta_r"},
    {"CMA", Type::Complex, 1, none, "required if IAERO=3", any_finite, false, "",
     "supplied LE moment coefficient of pitch at beta_r"},
    {"CFQ", Type::Complex, 1, none, "required if IAERO=3", any_finite, false, "",
     "supplied LE lift coefficient of plunge at beta_r"},
    {"CMQ", Type::Complex, 1, none, "required if IAERO=3", any_finite, false, "",
     "supplied LE moment coefficient of plunge at beta_r"},
    {"SCFA", Type::Complex, 2, none, strip_supplied, any_finite, false, "",
     "strip j's supplied LE lift coefficient of pitch at beta_r"},
    {"SCMA", Type::Complex, 2, none, strip_supplied, any_finite, false, "",
     "strip j's supplied LE moment coefficient of pitch at beta_r"},
    {"SCFQ", Type::Complex, 2, none, strip_supplied, any_finite, false, "",
     "strip j's supplied LE lift coefficient of plunge at beta_r"},
    {"SCMQ", Type::Complex, 2, none, strip_supplied, any_finite, false, "",
     "strip j's supplied LE moment coefficient of plunge at beta_r"},
    {"GAMMA", Type::Real, 1, 0, nullptr, above(-1), false, "",
     "blade frequency departure (w_k/w0)^2 - 1, k = 1..N"},
    {"FBLADE", Type::Real, 1, none, "-", positive, false, "Hz",
     "blade frequencies; alternative to GAMMA (all N)"},
    {"DPI", Type::Real, 1, 0, nullptr, at_least(0), false, "",
     "blade mechanical damping delta_k/pi, delta_k the logarithmic decrement"},
    {"JRAT", Type::Real, 1, 1, nullptr, positive, false, "", "blade inertia ratio J_k/J0"},
    {"IMECH", Type::Integer, 0, 0, nullptr, closed(0, 4), false, "",
     "0 no mechanical coupling; 1 shroud ring, report's discretisation; 2 shroud ring, exact "
     "concentrated torque; 3 supplied support compliance (ASUP); 4 tuned system frequencies "
     "per nodal diameter (FND)"},
    {"EIRING", Type::Real, 0, none, required_ring, positive, false, "N m^2",
     "ring bending stiffness EI"},
    {"RRING", Type::Real, 0, none, required_ring, positive, false, "m", "ring radius R"},
    {"RGYR", Type::Real, 0, none, required_ring, at_least(0), false, "m",
     "radius of gyration of the ring section r"},
    {"RMASS", Type::Real, 0, none, required_ring, positive, false, "kg/rad",
     "ring mass per radian m"},
    {"KSUPP", Type::Real, 0, 0, nullptr, at_least(0), false, "N/m/rad",
     "foundation stiffness per radian k", used_ring},
    {"KBLADE", Type::Real, 0, none, required_ring, positive, false, "N m/rad",
     "reference blade torsional stiffness K0 = J0 w0^2"},
    {"FRING", Type::Real, 0, none, "FREF", positive, false, "Hz",
     "frequency at which the ring is characterised", used_ring},
    {"NHARM", Type::Integer, 0, 0, nullptr, closed(0, 1000000), false, "",
     "ring harmonics summed (0: N for IMECH=1, to convergence for IMECH=2)", used_ring},
    {"ASUP", Type::Real, 2, 0, nullptr, any_finite, false, "",
     "supplied dimensionless support compliance K0 a^s_kl (IMECH=3: at least one)", "IMECH=3"},
    {"FND", Type::Real, 1, none, "required if IMECH=4", positive, false, "Hz",
     "tuned system frequency of the torsion family with nd nodal diameters, nd = 0..N/2 "
     "(all N/2+1)"},
    {"FNDM", Type::Real, 2, none, "IMECH=4 with IBLADE=3", positive, false, "Hz",
     "tuned system frequency of mode family m with nd nodal diameters (all nd = 0..N/2)",
     "IMECH=4"},
    {"IVEC", Type::Integer, 0, 1, nullptr, closed(0, 2), false, "",
     "eigenvectors printed: 0 none; 1 least stable; 2 all"},
    {"NMC", Type::Integer, 0, 0, nullptr, closed(0, 10000000), false, "",
     "Monte Carlo samples (0 off; needs SIGMAF)"},
    {"SIGMAF",
     Type::Real,
     0,
     0,
     nullptr,
     {0, 1, true, false},
     true,
     "",
     "Monte Carlo: std of w_k/w0 - 1 (normal), replaces GAMMA"},
    {"ISEED", Type::Integer, 0, 1, nullptr, closed(-2147483648.0, 2147483647.0), false, "",
     "Monte Carlo seed"},
    {"SWEEP", Type::Character, 0, 0, nullptr, any_finite, false, "",
     "name of the real variable swept (blank: no sweep)"},
    {"SWFROM", Type::Real, 0, none, "required if SWEEP set", any_finite, false, "",
     "first value of the swept variable"},
    {"SWTO", Type::Real, 0, none, "required if SWEEP set", any_finite, false, "",
     "last value of the swept variable"},
    {"NSWEEP", Type::Integer, 0, none, "required if SWEEP set", closed(2, 100000), false, "",
     "points of the sweep"},
    {"ITERF", Type::Integer, 0, 0, nullptr, closed(0, 1), false, "",
     "1: re-characterise ring and damping at the least stable frequency until consistent"},
    {"IPK", Type::Integer, 0, 0, nullptr, closed(0, 1), false, "",
     "0 report form (coefficients at RFREQ); 1 frequency-consistent (p-k, flow speed held, "
     "needs IAERO=1)"},
    {"NPK", Type::Integer, 0, 1, nullptr, closed(0, 100000), false, "",
     "IPK=1: how many modes are made consistent, the least stable of a screen of all (0: all)"},
    {"IFORCE", Type::Integer, 0, 0, nullptr, closed(0, 1), false, "",
     "1: forced response to engine-order excitation"},
    {"EO", Type::Integer, 0, none, "required if IFORCE=1", closed(0, max_blades - 1), false, "",
     "engine order, 0..N-1"},
    {"FEXCH", Type::Complex, 0, 0, nullptr, any_finite, false, "",
     "IFORCE=1, IBLADE=2: translation share of the force shape"},
    {"FEXCA", Type::Complex, 0, 1, nullptr, any_finite, false, "",
     "IFORCE=1: twist share of the force shape (IBLADE=1: the twist moment)"},
    {"FEXCM", Type::Complex, 1, none, "required if IFORCE=1 and IBLADE=3", any_finite, false, "",
     "IFORCE=1, IBLADE=3: generalised force on blade mode m, per GMASS(1) w0^2"},
    {"FRFROM", Type::Real, 0, none, "lowest pole - 5 %", positive, false, "Hz",
     "IFORCE=1: lowest frequency of the response curves"},
    {"FRTO", Type::Real, 0, none, "highest pole + 5 %", positive, false, "Hz",
     "IFORCE=1: highest frequency of the response curves"},
    {"NFRF", Type::Integer, 0, 400, nullptr, closed(2, 100000), false, "",
     "IFORCE=1: points of the response curves (peaks are located exactly)"},
    {"IWORST", Type::Integer, 0, 0, nullptr, closed(0, 1), false, "",
     "IFORCE=1: 1 search the mistuning pattern (each abs(w_k/w0 - 1) <= SIGMAF) of largest AF"},
    {"AFLIM", Type::Real, 0, 1.5, nullptr, positive, false, "",
     "IFORCE=1, NMC>0: amplification factor whose probability of being exceeded is listed"},
    {"IARR", Type::Integer, 0, 0, nullptr, closed(0, 1), false, "",
     "0 blades in the deck's order; 1 search the arrangement of the given blades of largest "
     "least damping"},
    {"NARR", Type::Integer, 0, 1000, nullptr, closed(10, 10000000), false, "",
     "IARR=1: random arrangements sampled for the distribution"},
};

std::string range_text(const std::string& v, const Range& r)
{
    const bool lo = r.lo > -inf, hi = r.hi < inf;
    if (lo && hi)
        return real_text(r.lo) + (r.lo_in ? " <= " : " < ") + v + (r.hi_in ? " <= " : " < ") +
            real_text(r.hi);
    if (lo) return v + (r.lo_in ? " >= " : " > ") + real_text(r.lo);
    if (hi) return v + (r.hi_in ? " <= " : " < ") + real_text(r.hi);
    return v + " finite";
}

}  // namespace

const std::vector<DeckVariable>& deck_variables() { return table; }

const DeckVariable* find_deck_variable(const std::string& name)
{
    for (const DeckVariable& v : table)
        if (name == v.name) return &v;
    return nullptr;
}

std::string real_text(double v)
{
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
    char buf[40];
    if (v == std::floor(v) && std::fabs(v) < 1e15) {
        std::snprintf(buf, sizeof buf, "%.0f", v);
        return buf;
    }
    for (int p = 1; p <= 17; ++p) {
        std::snprintf(buf, sizeof buf, "%.*g", p, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    std::string t = buf;  // 1e-08 -> 1e-8
    const std::size_t e = t.find('e');
    if (e != std::string::npos && e + 2 < t.size() && t[e + 2] == '0') t.erase(e + 2, 1);
    return t;
}

std::string value_text(const nml::Value& v)
{
    switch (v.type) {
        case Type::Integer: return std::to_string(v.i);
        case Type::Real: return real_text(v.r);
        case Type::Complex: return "(" + real_text(v.z.real()) + "," + real_text(v.z.imag()) + ")";
        case Type::Logical: return v.l ? ".TRUE." : ".FALSE.";
        case Type::Character: return "'" + v.s + "'";
    }
    return "";
}

std::vector<std::string> index_names(const DeckVariable& v)
{
    const std::string n = v.name;
    if (v.rank == 0) return {};
    if (n == "FND") return {"nd"};
    if (n == "ASUP") return {"k", "l"};
    if (n == "QMODE" || n == "AMODE") return {"j", "m"};
    if (n == "GAMMAM" || n == "DPIM") return {"k", "m"};
    if (n == "FNDM") return {"nd", "m"};
    if (n == "SCFA" || n == "SCMA" || n == "SCFQ" || n == "SCMQ") return {"j", "r"};
    if (n == "FMODE" || n == "GMASS" || n == "FEXCM") return {"m"};
    for (const char* strip :
         {"SDR", "SCHORD", "SRHO", "SSOVERC", "SSTAGGR", "SMACH", "SRFREQ", "SETA"})
        if (n == strip) return {"j"};
    return {v.type == Type::Complex ? "r" : "k"};
}

int index_lo(const std::string& index) { return index == "nd" ? 0 : 1; }

int index_hi(const std::string& index, const IndexCounts& n)
{
    if (index == "nd") return n.nblade / 2;
    if (index == "j") return n.nstrip;
    if (index == "m") return n.nmode;
    return n.nblade;
}

std::string index_outside_text(const std::string& index, long long at, const IndexCounts& n)
{
    const bool strip = index == "j", mode = index == "m";
    const int count = strip ? n.nstrip : mode ? n.nmode : n.nblade;
    const int line = strip ? n.nstrip_line : mode ? n.nmode_line : 0;
    const std::string count_name = strip ? "NSTRIP" : mode ? "NMODE" : "NBLADE";
    const std::string lo = std::to_string(index_lo(index));
    std::string hi = std::to_string(index_hi(index, n)), note;
    if (count < 0)
        hi = index == "nd" ? count_name + "/2" : count_name;
    else
        note = " (" + count_name + " = " + std::to_string(count) +
            (line > 0 ? ", line " + std::to_string(line) : "") + ")";
    return "index " + std::to_string(at) + " is outside " + lo + ".." + hi + note + "; allowed " +
        lo + " <= " + index + " <= " + hi;
}

int index_first(const DeckVariable& v) { return index_lo(index_names(v).at(0)); }

int index_last(const DeckVariable& v, int nblade)
{
    return index_hi(index_names(v).at(0), {nblade, max_strips, max_modes});
}

std::string generic_name(const DeckVariable& v)
{
    if (v.rank == 0) return v.name;
    std::string s = std::string(v.name) + "(";
    for (const std::string& i : index_names(v)) s += (s.back() == '(' ? "" : ",") + i;
    return s + ")";
}

std::string default_text(const DeckVariable& v)
{
    if (v.rule) return v.rule;
    if (v.type == Type::Character) return "' '";
    return real_text(v.value);
}

std::string rule_value_text(const DeckVariable& v)
{
    const std::string rule = v.rule ? v.rule : "";
    return rule.substr(0, rule.find(", else"));
}

std::vector<std::string> sweep_names()
{
    std::vector<std::string> names;
    for (const DeckVariable& w : table)
        if (w.sweepable) names.push_back(w.name);
    names.push_back(gscale_sweep);
    return names;
}

Range sweep_range(const std::string& name)
{
    if (name == gscale_sweep) return at_least(0);
    return find_deck_variable(name)->range;
}

std::string sweep_allowed_text(const std::string& name)
{
    if (name == gscale_sweep) return range_text(name, sweep_range(name));
    return allowed_text(*find_deck_variable(name));
}

std::string allowed_text(const DeckVariable& v)
{
    if (v.type == Type::Character) {
        std::string s = "one of";
        for (const std::string& w : sweep_names()) s += (s == "one of" ? " " : ", ") + w;
        return s + " or blank";
    }
    if (v.type == Type::Complex) return generic_name(v) + " finite (re,im)";
    return range_text(generic_name(v), v.range);
}

std::string type_text(const DeckVariable& v)
{
    switch (v.type) {
        case Type::Integer: return "int";
        case Type::Real: return "real";
        case Type::Complex: return "complex";
        default: return "string";
    }
}

std::string choice_text(const DeckVariable& v, long long value)
{
    const std::string m = v.meaning, key = std::to_string(value) + " ";
    for (std::size_t at = 0; at != std::string::npos; at = m.find("; ", at + 1)) {
        const std::size_t b = at == 0 ? 0 : at + 2;
        if (m.compare(b, key.size(), key) != 0) continue;
        const std::size_t e = m.find(';', b);
        return m.substr(b + key.size(),
                        e == std::string::npos ? std::string::npos : e - b - key.size());
    }
    return m;
}

std::string deck_reference_table()
{
    std::string s =
        "| name | type | default | allowed | unit | meaning |\n"
        "| --- | --- | --- | --- | --- | --- |\n";
    for (const DeckVariable& v : table)
        s += "| `" + generic_name(v) + "` | " + type_text(v) + " | " + default_text(v) + " | " +
            allowed_text(v) + " | " + (*v.unit ? v.unit : "-") + " | " + v.meaning + " |\n";
    return s;
}

std::string deck_summary()
{
    // columns as wide as their longest entry; the meaning wraps at width, aligned
    std::size_t wname = 0, wdefault = 0;
    for (const DeckVariable& v : table) {
        wname = std::max(wname, generic_name(v).size());
        wdefault = std::max(wdefault, default_text(v).size());
    }
    const std::size_t indent = 2 + wname + 1 + 7 + 1 + wdefault + 1,
                      width = std::max<std::size_t>(100, indent + 40);
    std::string s;
    char head[256];
    for (const DeckVariable& v : table) {
        std::snprintf(head, sizeof head, "  %-*s %-7s %-*s ", int(wname), generic_name(v).c_str(),
                      type_text(v).c_str(), int(wdefault), default_text(v).c_str());
        std::string line = head, meaning = v.meaning;
        while (line.size() + meaning.size() > width) {
            std::size_t cut = meaning.rfind(' ', width - line.size());
            if (cut == std::string::npos || cut == 0) break;
            s += line + meaning.substr(0, cut) + "\n";
            meaning = meaning.substr(cut + 1);
            line = std::string(indent, ' ');
        }
        s += line + meaning + "\n";
    }
    return s;
}

bool in_range(double v, const Range& r)
{
    if (!std::isfinite(v)) return false;
    if (r.lo_in ? v < r.lo : v <= r.lo) return false;
    if (r.hi_in ? v > r.hi : v >= r.hi) return false;
    return true;
}

bool ncoll_allowed(long long n)
{
    return in_range(static_cast<double>(n), find_deck_variable("NCOLL")->range);
}

DeckErrors::DeckErrors(std::vector<nml::Error> all, bool was_cut, std::vector<nml::Warning> notes)
    : nml::Error(all.empty() ? nml::Error({}, "no error") : all.front()),
      cut(was_cut),
      warnings(std::move(notes))
{
    for (nml::Error& e : all) {  // an error found twice at one position (a strict warning) once
        const bool seen = std::any_of(errors.begin(), errors.end(), [&](const nml::Error& x) {
            return x.pos.line == e.pos.line && x.pos.col == e.pos.col && x.message == e.message;
        });
        if (!seen) errors.push_back(std::move(e));
    }
    using deck_detail::before;
    std::stable_sort(errors.begin(), errors.end(), [&](const nml::Error& a, const nml::Error& b) {
        return before(a.pos, b.pos);
    });
    std::stable_sort(
        warnings.begin(), warnings.end(),
        [&](const nml::Warning& a, const nml::Warning& b) { return before(a.pos, b.pos); });
    std::size_t w = 0;
    auto line = [&](const std::string& t) { text_ += (text_.empty() ? "" : "\n") + t; };
    for (const nml::Error& e : errors) {
        for (; w < warnings.size() && !before(e.pos, warnings[w].pos); ++w)
            line(warnings[w].text());
        line(e.what());
    }
    for (; w < warnings.size(); ++w) line(warnings[w].text());
    if (cut)
        text_ += "\n" + errors.back().pos.file + ": error: stopped after " +
            std::to_string(errors.size()) + " errors; correct these and read the deck again";
}

}  // namespace mistflut
