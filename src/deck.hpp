// Deck variables (docs/deck.md) -> one validated Case per case. No physics.
// A deck is a sequence of cases; each is a title card followed by a NAMELIST
// group &CASE ... / ($CASE ... $END) or the fixed-format card form
// (namelist/README.md). Every case of every deck is validated before any
// output is written. One table of deck variables (deck_variables(), in
// src/deck_table.cpp) holds each variable's type, typed default, allowed
// range, unit and meaning; the checks, the defaults, the listing's INPUT echo,
// --help and docs/deck.md all come from it.
// Errors: every error of a deck (at most max_deck_errors) is thrown at once as
// DeckErrors, in deck order, each "FILE:LINE:COL: error: what; allowed ...".
#pragma once

#include "constants.hpp"
#include "smith.hpp"

#include "namelist.hpp"

#include <complex>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace mistflut {

// Largest NBLADE accepted (memory: a few N x N complex matrices).
constexpr int max_blades = 2000;

// Largest NSTRIP and NMODE accepted (IBLADE = 3).
constexpr int max_strips = 200;
constexpr int max_modes = 10;

// Allowed NCOLL (collocation points of the legacy solution); the table's NCOLL
// row and main's --ncoll check use these.
constexpr int ncoll_min = kNcollMin;  // smith.hpp: the routine's own range
constexpr int ncoll_max = kNcollMax;

// At most this many errors of one deck are reported.
constexpr int max_deck_errors = 20;

struct Case {
    int number = 0;                      // 1-based, across all decks of one run
    std::string title;                   // the title card, trailing blanks removed
    nml::Pos where;                      // the title card
    bool card_form = false;              // read from fixed-format cards
    std::vector<nml::Warning> warnings;  // what the reader let pass but doubts (card fields)
    bool converged_by_option = false;    // ICONV = 1 set by --converged, not by the deck
    bool ncoll_by_option = false;        // NCOLL set by --ncoll, not by the deck
    // The variables the deck left out whose value the table's rule made, not a
    // number of the table: FREF (the mean of FBLADE), FRING (FREF).
    std::vector<std::string> by_rule;

    // Blades
    int nblade = 0;             // N
    double fref_hz = 0.0;       // reference blade frequency w0/2pi [Hz]
    std::vector<double> gamma;  // (w_k/w0)^2 - 1, size N (from GAMMA or FBLADE)
    std::vector<double> dpi;    // loss factor delta_k/pi, size N
    std::vector<double> jrat;   // J_k/J0, size N

    // Blade model (docs/theory.md §8.1)
    int iblade = 1;              // 1 torsion (the report); 2 bending-torsion section
    double fbend_hz = 0.0;       // IBLADE=2: uncoupled bending frequency of the reference blade
    double xalpha = 0.0;         // IBLADE=2: centre of gravity aft of the axis, fraction of chord
    double ralpha = 0.0;         // IBLADE=2: radius of gyration about the axis, fraction of chord
    std::vector<double> gammab;  // IBLADE=2: (w_bk/w_b0)^2 - 1, size N (GAMMAB or FBLADEB)
    std::vector<double> dpib;    // IBLADE=2: bending loss factor, size N

    // Modal blade on strips (IBLADE = 3, docs/theory.md §8.2). The scalars
    // SOVERC, STAGGR, MACH, RFREQ, ETA hold the reference (last) strip's
    // values and AMU = pi rho c^4 / GMASS(1) of that strip: the listing shows
    // them, and a sweep of one of them moves every strip (strip_cascade).
    int nstrip = 0, nmode = 0;
    std::vector<double> sdr, schord, srho;                      // size NSTRIP [m, m, kg/m^3]
    std::vector<double> ssoverc, sstaggr, smach, srfreq, seta;  // size NSTRIP
    std::vector<double> fmode, gmass;                           // size NMODE [Hz, kg m^2]
    std::vector<double> qmode, amode;          // [j * NMODE + m] (0-based) [m, rad]
    std::vector<double> gammam, dpim;          // mode-major [m * N + k] (0-based)
    std::vector<double> fndm;                  // IMECH=4: [m * (N/2 + 1) + nd] [Hz]
    double amu_reference = 0.0;                // the deck's reference-strip AMU (sweep handle base)
    std::vector<cplx> scfa, scma, scfq, scmq;  // IAERO=3: [j * N + r - 1] (j 0-based)

    // Aerodynamics
    int iaero = 1;            // 0 none, 1 Smith, 2 CMETA, 3 CFA..CMQ
    double soverc = 0.0;      // gap/chord
    double staggr_deg = 0.0;  // stagger from the tangential plane [deg]; xi = 90 - STAGGR
    double mach = 0.0;
    double rfreq = 0.0;  // lam = w c / U (full chord)
    double eta = 0.0;    // elastic axis, fraction of chord from LE
    double amu = 0.0;    // mu = pi rho c^4 / J0
    int ncoll = 5;
    int iconv = 0;
    double atol = 1e-8;
    bool legacy_error = false;             // run option --legacy-error (not a deck variable)
    std::vector<cplx> cmeta;               // IAERO=2: C_M(eta) at beta_r, r = 1..N
    std::vector<cplx> cfa, cma, cfq, cmq;  // IAERO=3, r = 1..N

    // Mechanical coupling
    int imech = 0;             // 0 none, 1 ring legacy, 2 ring exact, 3 ASUP, 4 FND
    double eiring = 0.0;       // EI [N m^2]
    double rring = 0.0;        // R [m]
    double rgyr = 0.0;         // r [m]
    double rmass = 0.0;        // m [kg/rad]
    double ksupp = 0.0;        // k [N/m/rad]
    double kblade = 0.0;       // K0 [N m/rad]
    double fring_hz = 0.0;     // ring characterisation frequency [Hz] (default FREF)
    int nharm = 0;             // 0: default (N for IMECH=1, to convergence for IMECH=2)
    std::vector<double> asup;  // IMECH=3: K0 a^s, N*N, row-major asup[(k-1)*N + (l-1)]
    std::vector<double> fnd;   // IMECH=4: tuned system frequency [Hz], nd = 0..N/2

    // Output and studies
    int ivec = 1;
    int nmc = 0;
    double sigmaf = 0.0;
    long long iseed = 1;
    std::string sweep;  // upper case, empty when off
    double swfrom = 0.0, swto = 0.0;
    int nsweep = 0;
    int iterf = 0;
    int ipk = 0;  // 1: frequency-consistent (p-k) modes
    int npk = 1;  // IPK=1: least stable modes made consistent (0: all)

    // Forced response (docs/theory.md §8.3)
    int iforce = 0;                         // 1: engine-order forced response
    int eo = 0;                             // engine order, 0..N-1
    cplx fexch{0.0, 0.0};                   // IBLADE=2: translation share of the force shape
    cplx fexca{1.0, 0.0};                   // twist share (IBLADE=1: the twist moment)
    std::vector<cplx> fexcm;                // modal blades: force on each blade mode
    double frfrom_hz = 0.0, frto_hz = 0.0;  // band of the curves; 0: the poles -+5 %
    int nfrf = 400;                         // points of the printed curves
    int iworst = 0;                         // 1: worst-case mistuning search
    double aflim = 1.5;                     // NMC > 0: the AF whose exceedance is listed
    int iarr = 0;     // 1: search the arrangement of the blades (docs/theory.md §8.4)
    int narr = 1000;  // IARR=1: random arrangements sampled for the distribution
    // The deck blade (1-based) fitted at each slot when IARR = 1 rearranged the
    // case (arranged_case, arrangement.hpp); empty: the deck's own order.
    std::vector<int> arrangement;
};

// How a deck is read. strict: every warning is an error.
struct DeckOptions {
    bool strict = false;
};

// Every error of a deck, in deck order (at most max_deck_errors; a last line
// says when more were cut). The base nml::Error is the first one; what() is
// one "FILE:LINE:COL: error: ..." line per error, joined by newlines.
class DeckErrors : public nml::Error {
public:
    // The errors and the warnings of the cards they were found with (which
    // may say why: a blank inside a number), printed in deck order, an error
    // repeated at one position once.
    DeckErrors(std::vector<nml::Error> all, bool cut, std::vector<nml::Warning> notes = {});
    const char* what() const noexcept override { return text_.c_str(); }
    std::vector<nml::Error> errors;
    bool cut = false;
    std::vector<nml::Warning> warnings;

private:
    std::string text_;
};

// Reads every case of one deck (file name for messages; "-" for stdin is the
// caller's business: pass the text). first_number numbers the first case.
// A UTF-8 byte-order mark at the start is skipped. Throws DeckErrors with
// every error found: after a validation error the next case is still read;
// a syntax error ends the reading (what follows cannot be trusted).
// Warnings (card fields) are on each Case; with options.strict they are errors.
std::vector<Case> read_deck(const std::string& text, const std::string& file, int first_number,
                            const DeckOptions& options = {});

// ---- The table of deck variables ----

// Allowed values of a number: lo < v < hi, with the bounds included when
// lo_in / hi_in; +-infinity when unbounded. NaN and Inf are never allowed.
struct Range {
    double lo, hi;
    bool lo_in, hi_in;
};

// One deck variable. The NAMELIST group &CASE declares exactly these, the
// card form gives the same names, and the builder applies default and range.
struct DeckVariable {
    const char* name;     // upper case
    nml::Type type;       // Integer, Real, Complex or Character
    int rank;             // 0 scalar; 1 indexed k (blade) or r (phase) = 1..N; 2 (k,l)
    double value;         // the default when rule is null (integers exact, SWEEP blank)
    const char* rule;     // null: `value` is the default; else the rule in words
    Range range;          // each value (real, integer); unused for complex and SWEEP
    bool sweepable;       // SWEEP may name it
    const char* unit;     // SI unit, "" when dimensionless
    const char* meaning;  // one line; enumerations as "0 none; 1 ...; 2 ..."
    // The setting of IAERO or IMECH under which the variable does something
    // ("IMECH in 1,2"), given elsewhere it is an error; null: the switch its
    // rule "required if IAERO..." or "required if IMECH..." names, if any
    // (used_when, deck_check_detail.hpp).
    const char* used = nullptr;
};
const std::vector<DeckVariable>& deck_variables();

// The row of a variable (nullptr when name is none).
const DeckVariable* find_deck_variable(const std::string& name);

// s without its leading and trailing blanks, in upper case (deck names and
// string values compare this way).
std::string upper_trim(const std::string& s);

// The names of an array's indices, one per dimension: "k" blade, "r" phase,
// "nd" nodal diameter, "l" blade (ASUP's second), "j" strip, "m" blade mode.
std::vector<std::string> index_names(const DeckVariable& v);
// The counts the indices run to, and index i's first and last value:
// 1..N (k, l, r), 0..N/2 (nd), 1..NSTRIP (j), 1..NMODE (m).
struct IndexCounts {
    int nblade = 0, nstrip = 0, nmode = 0;
    int nstrip_line = 0, nmode_line = 0;  // where NSTRIP, NMODE were given (0: not given)
};
int index_lo(const std::string& index);
int index_hi(const std::string& index, const IndexCounts& n);
// Index `at` outside its range, plainly: "index 0 is outside 1..4 (NBLADE = 4);
// allowed 1 <= k <= 4". A count not known yet (-1: NBLADE before the NAMELIST
// group is read, NSTRIP, NMODE) is named instead ("allowed 1 <= j <= NSTRIP").
std::string index_outside_text(const std::string& index, long long at, const IndexCounts& n);
// The first index's range with NSTRIP, NMODE at their largest.
int index_first(const DeckVariable& v);
int index_last(const DeckVariable& v, int nblade);

// Text of the table for people, all from deck_variables():
std::string default_text(const DeckVariable& v);  // "1", "required if IAERO=1", "' '"
// The value a variable's rule gives it when the deck leaves it out, in the
// table's words: the rule up to ", else" ("mean of FBLADE" of FREF's "mean of
// FBLADE, else required"; "FREF" of FRING's). The listing's INPUT echo adds it
// to a value the case took from its rule (Case::by_rule).
std::string rule_value_text(const DeckVariable& v);
std::string allowed_text(const DeckVariable& v);  // "0 <= MACH < 1", "one of RFREQ, ... or blank"
std::string type_text(const DeckVariable& v);     // "int", "real", "complex", "string"
std::string generic_name(const DeckVariable& v);  // "GAMMA(k)", "ASUP(k,l)", "QMODE(j,m)"
// The words after "v " in an enumeration meaning ("Smith's cascade theory"
// for IAERO 1); the whole meaning when v is not listed.
std::string choice_text(const DeckVariable& v, long long value);
// The Markdown table of docs/deck.md (header, rule and one row per variable).
std::string deck_reference_table();
// A short table for --help: name, type, default, meaning; one line each.
std::string deck_summary();
// Whether v is finite and inside r.
bool in_range(double v, const Range& r);
// Whether --ncoll N is allowed, the same test as the deck's NCOLL.
bool ncoll_allowed(long long n);

// SWEEP may also name GSCALE, a factor on every gamma_k of the case
// (docs/theory.md §7.2), which is no deck variable. sweep_names(): the
// sweepable variables of the table, then GSCALE; sweep_range(name): the
// allowed values of the swept quantity (a variable's range; GSCALE >= 0) and
// sweep_allowed_text(name) says them ("GSCALE >= 0").
constexpr const char* gscale_sweep = "GSCALE";
std::vector<std::string> sweep_names();
Range sweep_range(const std::string& name);
std::string sweep_allowed_text(const std::string& name);

// Largest NBLADE for which ASUP may be given in the NAMELIST form: the input
// library stores every element of a declared array as an optional Value
// (about 130 bytes), so ASUP(N,N) costs 130 N^2 bytes. The card form has no limit.
constexpr int max_namelist_asup_blades = 500;

// ---- The form-independent case builder ----

// A deck variable (or array element) as given in either form.
struct GivenValue {
    std::string name;  // upper case
    int k = 0, l = 0;  // 1-based indices; 0 for a scalar (l: ASUP only)
    nml::Value value;  // typed value, with the position of its text
};

// An array given as a plain list, `GAMMA = v1, v2, ...` (no subscript):
// it must give every blade (NAMELIST only; indexed GAMMA(5) = ... is free).
struct ListGiven {
    std::string name;
    std::size_t count = 0;  // values and null values in the list
    nml::Pos pos;           // the name
};

// Everything one case gives, from either form.
struct CaseInput {
    int number = 0;
    std::string title;
    nml::Pos where;  // the title card
    bool card_form = false;
    std::vector<GivenValue> given;
    // Where a required variable not given is reported (the group's end; the
    // title card for cards), unless absent_at names its (blank) field.
    nml::Pos missing_at;
    std::map<std::string, nml::Pos> absent_at;
    std::vector<ListGiven> lists;
    std::vector<nml::Error> errors;  // the reader's own, found and gone past
    // Variables the reader refused a value of (a wrong type; its error in
    // errors): given, but neither checked further nor missing.
    std::set<std::string> rejected;
};

// Applies the defaults, checks every value, every index against NBLADE, every
// required-if rule and every rule between variables, and builds the Case.
// Both deck forms go through here, so one case in either form gives the same
// Case. A variable given twice: the last wins. Throws DeckErrors with every
// violation (and in.errors), in text order.
Case build_case(const CaseInput& in);

// The rules between variables of the arrangement search (IARR, NARR) and of
// SWEEP = 'GSCALE', checked on the built case c (deck_check_studies.cpp):
// one error per violation, at the variable's position in `in`.
std::vector<nml::Error> study_cross_checks(const CaseInput& in, const Case& c);

// build_case with the fields of CaseInput as arguments (no lists, no errors).
Case case_from_values(int number, const std::string& title, const nml::Pos& where, bool card_form,
                      const std::vector<GivenValue>& given, const nml::Pos& missing_at,
                      const std::map<std::string, nml::Pos>& absent_at = {});

// ---- Text of values (messages) ----
std::string real_text(double v);  // shortest text that reads back to v
std::string value_text(const nml::Value& v);

}  // namespace mistflut
