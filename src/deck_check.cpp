// The form-independent case builder: CaseInput -> validated Case. Checks, in
// this order, and every violation is collected (thrown together, text order):
//   A. each value on its own: type, finite, inside the table's range (deck_values.cpp);
//   B. indices against NBLADE (GAMMA(13) with NBLADE = 12), lists too short;
//   C. required-if rules and rules between variables (GAMMA with FBLADE,
//      the sweep's range), and study inputs that do nothing or contradict.
// A value rejected in A counts as given in C (no second "is missing" for it),
// and a rule that depends on a rejected IAERO, IMECH, NMC or SWEEP is skipped.
// Fails: DeckErrors, "FILE:LINE:COL: error: NAME = value what; allowed ...".
#include "deck_builder.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <set>
#include <utility>

namespace mistflut {

namespace deck_detail {

void Builder::check_each()
{
    const std::vector<GivenValue>& given = in_.given;
    for (std::size_t i = 0, e = 0; i < given.size(); i = e) {
        if (check_run(given, i, e, bad_)) continue;
        for (std::size_t j = i; j < e; ++j) rejected_.insert(&given[j]);
        given_bad_.insert(given[i].name);
    }
}

// NBLADE decides every index: without a good one the indices are not checked.
bool Builder::check_nblade()
{
    const GivenValue* nblade = nullptr;
    for (const GivenValue& g : in_.given)
        if (g.name == "NBLADE" && !rejected_.count(&g)) nblade = &g;
    if (nblade && !given_bad_.count("NBLADE")) {
        n_ = static_cast<int>(nblade->value.i);
        return true;
    }
    if (!given("NBLADE"))
        bad_.add(where_absent("NBLADE"),
                 "NBLADE is missing; allowed " + allowed_text(*find_deck_variable("NBLADE")));
    return false;
}

void Builder::check_indices()
{
    for (const GivenValue& g : in_.given) {
        if (rejected_.count(&g)) continue;
        const DeckVariable& dv = *find_deck_variable(g.name);
        const std::string s = said(dv, g);
        bool ok = true;
        if (dv.rank == 0 && (g.k != 0 || g.l != 0)) {
            bad_.add(g.value.pos, s + ": " + g.name + " is not an array; allowed " + g.name);
            ok = false;
        }
        const std::vector<std::string> names = index_names(dv);
        for (std::size_t d = 0; d < names.size(); ++d) {
            const int at = d == 0 ? g.k : g.l, first = index_lo(names[d]);
            const int last = index_hi(names[d], counts_);
            if (at >= first && at <= last) continue;
            bad_.add(g.value.pos, s + ": " + index_outside_text(names[d], at, counts_));
            ok = false;
        }
        if (!ok) {
            given_bad_.insert(g.name);
            continue;
        }
        if (dv.rank == 0) scalar_[g.name] = &g;
        if (dv.rank == 1) vec_[g.name][g.k] = &g;
        if (dv.rank == 2) mat_[g.name][{g.k, g.l}] = &g;
        if (g.name == "ASUP") asup_[{g.k, g.l}] = &g;
    }
}

// A per-blade array given as a plain list must give every blade (unless the
// reader refused one of its values: its list is cut short there).
void Builder::check_lists()
{
    for (const ListGiven& l : in_.lists) {
        const DeckVariable* dv = find_deck_variable(l.name);
        if (!dv || dv->rank != 1 || dv->type == Type::Complex || in_.rejected.count(l.name))
            continue;
        const std::string index = index_names(*dv).at(0);
        const int all = index_hi(index, counts_) - index_lo(index) + 1;
        if (l.count >= static_cast<std::size_t>(all)) continue;
        short_list_.insert(l.name);
        const bool nd = index_first(*dv) == 0;
        const bool own = index == "j" || index == "m";  // strips, modes (IBLADE = 3)
        const std::string count = index == "j" ? "NSTRIP = " + std::to_string(counts_.nstrip)
            : index == "m"                     ? "NMODE = " + std::to_string(counts_.nmode)
                                               : "NBLADE = " + std::to_string(n_);
        bad_.add(
            l.pos,
            l.name + " = " + std::to_string(l.count) + " value" + (l.count == 1 ? "" : "s") +
                " for " + count + "; allowed a list of all " + std::to_string(all) +
                " values, or " + l.name +
                (own ? "(" + index + ") = ... for single " + (index == "j" ? "strips" : "modes")
                     : nd ? std::string("(nd) = ... for single nodal diameters")
                          : std::string("(k) = ... for single blades")));
    }
}

void Builder::need(const std::string& name, const std::string& why)
{
    if (given(name) || (sweep_ && name == *sweep_)) return;  // a swept variable takes SWFROM
    for (const nml::Error& e : in_.errors)  // a misspelling of it was reported already
        if (e.message.find("did you mean " + name + "?") != std::string::npos) return;
    bad_.add(
        where_absent(name),
        name + " is missing (" + why + "); allowed " + allowed_text(*find_deck_variable(name)));
}

void Builder::need_all(const std::string& name, const std::string& why)
{
    if (given_bad_.count(name) || short_list_.count(name)) return;
    const auto it = vec_.find(name);
    const DeckVariable& dv = *find_deck_variable(name);
    const std::string index = index_names(dv).at(0);
    for (int k = index_lo(index); k <= index_hi(index, counts_); ++k)
        if (it == vec_.end() || !it->second.count(k)) {
            bad_.add(
                in_.missing_at,
                element_name(dv, k, 0) + " is missing (" + why + "); allowed " + allowed_text(dv));
            return;
        }
}

const GivenValue* Builder::first_of(const std::string& name) const
{
    const GivenValue* first = nullptr;
    const auto it = vec_.find(name);
    if (it == vec_.end()) return nullptr;
    for (const auto& e : it->second)
        if (!first || before(e.second->value.pos, first->value.pos)) first = e.second;
    return first;
}

const GivenValue* Builder::first_given(const std::string& name) const
{
    if (has(name)) return scalar_.at(name);
    if (const GivenValue* g = first_of(name)) return g;
    const auto it = mat_.find(name);
    return it == mat_.end() || it->second.empty() ? nullptr : it->second.begin()->second;
}

void Builder::check_blades()
{
    if (!check_frequency_or_departure("FBLADE", "GAMMA"))
        need("FREF", "required unless FBLADE is given");
}

// A blade frequency array (FBLADE, FBLADEB) and its departure array (GAMMA,
// GAMMAB) exclude each other (the later one is the error), and the frequency
// array, once given, is needed for every blade. True when it was given.
bool Builder::check_frequency_or_departure(const std::string& freq, const std::string& departure)
{
    const GivenValue* f = first_of(freq);
    const GivenValue* g = first_of(departure);
    if (f && g) {
        const GivenValue* later = before(f->value.pos, g->value.pos) ? g : f;
        const GivenValue* earlier = later == f ? g : f;
        bad_.add(later->value.pos,
                 said(*find_deck_variable(later->name), *later) + " conflicts with " +
                     earlier->name + ", given at " + pos_text(earlier->value.pos) + "; allowed " +
                     departure + " or " + freq + ", not both");
    }
    if (!f && !given_bad_.count(freq)) return false;
    need_all(freq, freq + ", once given, is needed for every k = 1.." + std::to_string(n_));
    return true;
}

// The table's required-if rules on IAERO and IMECH, and IMECH = 3's ASUP.
void Builder::check_required(bool scalars_only)
{
    for (const DeckVariable& dv : deck_variables()) {
        if (!dv.rule || (scalars_only && dv.rank != 0)) continue;
        for (const char* on : {"IAERO", "IMECH", "IBLADE"}) {
            const std::string o = on;
            const std::optional<long long>& v = o == "IAERO" ? iaero_
                : o == "IMECH"                               ? imech_
                                                             : iblade_;
            if (!v || !required_now(dv.rule, on, *v)) continue;
            if (iblade_ && *iblade_ == 3 && replaced_by_strips(dv.name)) continue;
            const std::string when = " when " + std::string(on) + " = " + std::to_string(*v);
            const std::string index = dv.rank == 1 ? index_names(dv).at(0) : "";
            if (dv.rank == 0)
                need(dv.name, "required" + when);
            else if (index == "j" || index == "m")
                need_all(dv.name,
                         "required for every " + index + " = 1.." +
                             std::to_string(index_hi(index, counts_)) + when);
            else if (index_first(dv) == 0)
                need_all(dv.name, "required for every nd = 0.." + std::to_string(n_ / 2) + when);
            else
                need_all(dv.name, "required for every r = 1.." + std::to_string(n_) + when);
        }
    }
    if (!imech_) return;
    if (*imech_ == 3 && asup_.empty() && !given_bad_.count("ASUP"))
        bad_.add(in_.missing_at,
                 "ASUP is missing (required when IMECH = 3: at least one ASUP(k,l); entries "
                 "not given are zero); allowed ASUP(k,l) finite");
}

// A variable given with an IAERO or IMECH that does not use it (the table's
// used_when): the ring's inputs with IMECH 0, 3, 4, Smith's cascade with
// supplied coefficients, CMETA or CFA .. CMQ with another IAERO. IBLADE = 3's
// replaced inputs are refused by check_strip_model instead.
void Builder::check_no_effect()
{
    for (const DeckVariable& dv : deck_variables()) {
        const char* when = used_when(dv);
        const GivenValue* g = when ? first_given(dv.name) : nullptr;
        if (!g || (iblade_ && *iblade_ == 3 && replaced_by_strips(dv.name))) continue;
        if (strip_variable(dv.name) && !(iblade_ && *iblade_ == 3)) continue;  // strips' check
        const std::string on = std::string(when).substr(0, 5);                 // IAERO, IMECH
        const std::optional<long long>& v = on == "IAERO" ? iaero_ : imech_;
        if (!v || condition_holds(when, on, *v)) continue;
        bad_.add(g->value.pos,
                 said(dv, *g) + " has no effect when " + on + " = " + std::to_string(*v) +
                     "; allowed " + condition_text(when) + " with " + dv.name + ", or no " +
                     dv.name);
    }
}

// Study inputs that do nothing or contradict each other.
void Builder::check_studies()
{
    if (sweep_ && sweep_->empty())
        for (const char* v : {"SWFROM", "SWTO", "NSWEEP"})
            if (has(v))
                bad_.add(value(v).pos,
                         std::string(v) + " = " + value_text(value(v)) +
                             " has no effect without SWEEP; allowed SWEEP = "
                             "'name' with SWFROM, SWTO and NSWEEP, or no " +
                             v);
    if (!nmc_) return;
    const bool worst = has("IWORST") && integer("IWORST") == 1;  // SIGMAF bounds the search
    const bool arranged = has("IARR") && integer("IARR") == 1;   // ISEED draws arrangements
    if (*nmc_ == 0 && has("ISEED") && !worst && !arranged)
        bad_.add(value("ISEED").pos,
                 "ISEED = " + value_text(value("ISEED")) +
                     " has no effect without Monte Carlo samples (NMC = 0); allowed NMC > 0, "
                     "IWORST = 1 or IARR = 1 with ISEED, or no ISEED");
    const bool swept_sigmaf = sweep_ && *sweep_ == "SIGMAF";
    if (*nmc_ > 0 && !swept_sigmaf && !given_bad_.count("SIGMAF") && real("SIGMAF") == 0.0)
        bad_.add(value("NMC").pos,
                 "NMC = " + std::to_string(*nmc_) +
                     " with SIGMAF = 0 draws the tuned rotor every time; "
                     "allowed SIGMAF > 0 with NMC > 0, or SWEEP = 'SIGMAF'");
    if (*nmc_ == 0 && has("SIGMAF") && !worst)
        bad_.add(value("SIGMAF").pos,
                 "SIGMAF = " + real_text(real("SIGMAF")) +
                     " has no effect without Monte Carlo samples (NMC = 0); "
                     "allowed NMC > 0 with SIGMAF, or no SIGMAF");
}

// IPK = 1 needs Smith's theory, NPK needs IPK = 1. IBLADE = 2's inputs: the
// four LE coefficients (not CMETA alone), a mass block that is positive
// definite (XALPHA^2 < RALPHA^2), GAMMAB or FBLADEB; with IBLADE = 1 its
// variables would do nothing.
void Builder::check_blade_model()
{
    if (has("IPK") && integer("IPK") == 1 && iaero_ && *iaero_ != 1)
        bad_.add(value("IPK").pos,
                 "IPK = 1 takes Smith's coefficients at each mode's own "
                 "frequency, but IAERO = " +
                     std::to_string(*iaero_) +
                     " gives none at other frequencies; allowed IPK = 1 with IAERO = 1");
    if (has("NPK") && !(has("IPK") && integer("IPK") == 1))
        bad_.add(value("NPK").pos,
                 "NPK = " + value_text(value("NPK")) +
                     " has no effect without IPK = 1; allowed IPK = 1 with NPK");
    if (!iblade_) return;
    const char* own[] = {"FBEND", "XALPHA", "RALPHA", "GAMMAB", "FBLADEB", "DPIB"};
    if (*iblade_ == 1) {
        for (const char* v : own) {
            const GivenValue* g = has(v) ? scalar_.at(v) : first_of(v);
            if (g)
                bad_.add(g->value.pos,
                         said(*find_deck_variable(v), *g) +
                             " has no effect when IBLADE = 1; allowed IBLADE = 2 "
                             "with " +
                             v + ", or no " + v);
        }
        return;
    }
    if (iaero_ && *iaero_ == 2)
        bad_.add(has("IAERO") ? value("IAERO").pos : in_.missing_at,
                 "IAERO = 2 supplies only C_M(eta), but IBLADE = 2 needs the four leading-edge "
                 "coefficients; allowed IAERO = 0, 1 or 3 with IBLADE = 2");
    if (has("XALPHA") && has("RALPHA") && std::fabs(real("XALPHA")) >= real("RALPHA"))
        bad_.add(value("XALPHA").pos,
                 "XALPHA = " + real_text(real("XALPHA")) +
                     " with RALPHA = " + real_text(real("RALPHA")) +
                     " makes the blade's mass block singular or indefinite; "
                     "allowed |XALPHA| < RALPHA");
    check_frequency_or_departure("FBLADEB", "GAMMAB");
}

// IFORCE = 1 needs EO (0..N-1) (IPK = 1: the held-speed response); IWORST = 1
// needs SIGMAF > 0; a band FRFROM < FRTO; FEXCH only with IBLADE = 2; the
// forced-response variables do nothing without IFORCE = 1 (AFLIM without NMC);
// the force shape of its blade model (check_force_shape).
void Builder::check_forced()
{
    const bool on = has("IFORCE") && integer("IFORCE") == 1;
    auto no_effect = [&](const char* v, const std::string& without, const std::string& with) {
        if (has(v))
            bad_.add(value(v).pos,
                     std::string(v) + " = " + value_text(value(v)) + " has no effect without " +
                         without + "; allowed " + with + " with " + v + ", or no " + v);
    };
    if (!on) {
        for (const char* v : {"EO", "FEXCH", "FEXCA", "FRFROM", "FRTO", "NFRF", "IWORST", "AFLIM"})
            no_effect(v, "IFORCE = 1", "IFORCE = 1");
        if (const GivenValue* g = first_of("FEXCM"))
            bad_.add(g->value.pos,
                     said(*find_deck_variable("FEXCM"), *g) +
                         " has no effect without IFORCE = 1; allowed IFORCE = 1 "
                         "with FEXCM, or no FEXCM");
        return;
    }
    check_force_shape();
    need("EO", "IFORCE = 1");
    if (has("EO") && integer("EO") >= n_)
        bad_.add(value("EO").pos,
                 "EO = " + value_text(value("EO")) + " is not an engine order of " +
                     std::to_string(n_) + " blades; allowed 0 <= EO <= NBLADE - 1");
    if (has("FRFROM") && has("FRTO") && !(real("FRFROM") < real("FRTO")))
        bad_.add(value("FRTO").pos,
                 "FRTO = " + real_text(real("FRTO")) + " is not above FRFROM = " +
                     real_text(real("FRFROM")) + "; allowed FRFROM < FRTO");
    if (iblade_ && *iblade_ == 1) no_effect("FEXCH", "IBLADE = 2", "IBLADE = 2");
    if (nmc_ && *nmc_ == 0) no_effect("AFLIM", "NMC > 0", "NMC > 0");
    if (has("IWORST") && integer("IWORST") == 1 && !given_bad_.count("SIGMAF") &&
        !(real("SIGMAF") > 0.0))
        bad_.add(value("IWORST").pos,
                 "IWORST = 1 searches mistuning patterns with |w_k/w0 - 1| <= SIGMAF, but "
                 "SIGMAF = 0; allowed SIGMAF > 0 with IWORST = 1");
}

// IFORCE = 1: the force shape of the blade model. IBLADE = 3 needs FEXCM(m)
// for every mode and refuses FEXCH, FEXCA (a modal blade is forced mode by
// mode); IBLADE 1, 2 refuse FEXCM.
void Builder::check_force_shape()
{
    if (!iblade_) return;
    auto refuse = [&](const GivenValue* g, const std::string& why, const std::string& instead) {
        if (g)
            bad_.add(g->value.pos,
                     said(*find_deck_variable(g->name), *g) + " has no effect when IBLADE = " +
                         std::to_string(*iblade_) + why + "; allowed " + instead);
    };
    const std::string own = " (its force shape is ";
    if (*iblade_ == 3) {
        for (const char* v : {"FEXCH", "FEXCA"})
            refuse(
                has(v) ? scalar_.at(v) : nullptr, own + "FEXCM(m))",
                "FEXCM(m), m = 1..NMODE, with IBLADE = 3, or IBLADE 1, 2 with " + std::string(v));
        need_all("FEXCM",
                 "required for every m = 1.." + std::to_string(counts_.nmode) +
                     " when IFORCE = 1 and IBLADE = 3");
        return;
    }
    refuse(first_of("FEXCM"), own + (*iblade_ == 1 ? "FEXCA)" : "FEXCH, FEXCA)"),
           "IBLADE = 3 with FEXCM, or no FEXCM");
}

void Builder::throw_if_any()
{
    if (!bad_.list.empty()) throw DeckErrors(bad_.list, false);  // which sorts them
}

// The switches the other checks depend on, from the scalars read.
void Builder::read_switches()
{
    iaero_ = known("IAERO");
    imech_ = known("IMECH");
    nmc_ = known("NMC");
    iblade_ = known("IBLADE");
}

Case Builder::build()
{
    check_each();
    if (!check_nblade()) {  // the missing scalars too, all errors at once
        for (const GivenValue& g : in_.given)
            if (!rejected_.count(&g) && find_deck_variable(g.name)->rank == 0 && g.k == 0)
                scalar_[g.name] = &g;
        read_switches();
        check_required(true);
        throw_if_any();
    }
    counts_ = {n_, max_strips, max_modes};
    for (const char* count : {"NSTRIP", "NMODE"})
        for (const GivenValue& g : in_.given)
            if (g.name == count && !rejected_.count(&g) && g.k == 0) {
                const bool strips = std::string(count) == "NSTRIP";
                (strips ? counts_.nstrip : counts_.nmode) = static_cast<int>(g.value.i);
                (strips ? counts_.nstrip_line : counts_.nmode_line) = g.value.pos.line;
            }
    check_indices();
    check_lists();
    read_switches();
    if (!given_bad_.count("SWEEP")) sweep_ = has("SWEEP") ? upper_trim(value("SWEEP").s) : "";
    check_blades();
    check_required();
    check_no_effect();
    if (sweep_ && !sweep_->empty()) check_sweep();
    check_studies();
    check_blade_model();
    check_forced();
    check_strip_model();
    throw_if_any();
    Case c = assemble();
    bad_.list = study_cross_checks(in_, c);
    throw_if_any();
    return c;
}

// GAMMA from GAMMA or from FBLADE and FREF (default: the mean of FBLADE).
void Builder::assemble_blades(Case& c)
{
    auto per_blade = [&](const std::string& name) {
        std::vector<double> v(n_, find_deck_variable(name)->value);
        const auto it = vec_.find(name);
        if (it != vec_.end())
            for (const auto& e : it->second) v[e.first - 1] = number(e.second->value);
        return v;
    };
    c.dpi = per_blade("DPI");
    c.jrat = per_blade("JRAT");
    if (c.iblade == 2) {
        c.dpib = per_blade("DPIB");
        c.gammab = per_blade("GAMMAB");
        if (first_of("FBLADEB")) {  // FBEND is the reference bending frequency
            const std::vector<double> fb = per_blade("FBLADEB");
            for (int k = 0; k < n_; ++k) {
                const double ratio = fb[k] / c.fbend_hz;
                c.gammab[k] = ratio * ratio - 1.0;
            }
        }
    }
    if (!first_of("FBLADE")) {
        c.gamma = per_blade("GAMMA");
        return;
    }
    const std::vector<double> f = per_blade("FBLADE");
    double sum = 0.0;
    for (double x : f) sum += x;
    c.fref_hz = has("FREF") ? real("FREF") : sum / n_;
    if (!has("FREF")) c.by_rule.push_back("FREF");
    if (!std::isfinite(c.fref_hz))
        bad_.add(first_of("FBLADE")->value.pos,
                 "FREF = mean of FBLADE = " + real_text(c.fref_hz) +
                     " is not a finite number; allowed FREF > 0");
    c.gamma.resize(n_);
    for (int k = 0; k < n_; ++k) {
        const double ratio = f[k] / c.fref_hz;
        c.gamma[k] = ratio * ratio - 1.0;
        if (!(c.gamma[k] > -1.0) || !std::isfinite(c.gamma[k]))
            bad_.add(vec_.at("FBLADE").at(k + 1)->value.pos,
                     "FBLADE(" + std::to_string(k + 1) + ") = " + real_text(f[k]) +
                         " gives GAMMA(" + std::to_string(k + 1) + ") = " + real_text(c.gamma[k]) +
                         " with FREF = " + real_text(c.fref_hz) +
                         "; allowed GAMMA(k) > -1 and finite");
    }
    throw_if_any();
}

Case Builder::assemble()
{
    // A swept variable not given starts at SWFROM.
    auto swept_real = [&](const std::string& name) {
        return !has(name) && name == *sweep_ ? number(value("SWFROM")) : real(name);
    };
    auto per_phase = [&](const std::string& name) {
        std::vector<cplx> v(n_);
        for (const auto& e : vec_.at(name)) v[e.first - 1] = e.second->value.z;
        return v;
    };
    Case c;
    c.number = in_.number;
    c.title = in_.title;
    c.where = in_.where;
    c.card_form = in_.card_form;
    c.nblade = n_;
    c.fref_hz = swept_real("FREF");
    c.iblade = static_cast<int>(*iblade_);
    c.fbend_hz = real("FBEND");
    c.xalpha = real("XALPHA");
    c.ralpha = real("RALPHA");
    assemble_blades(c);
    c.iaero = static_cast<int>(*iaero_);
    c.soverc = swept_real("SOVERC");
    c.staggr_deg = swept_real("STAGGR");
    c.mach = swept_real("MACH");
    c.rfreq = swept_real("RFREQ");
    c.eta = swept_real("ETA");
    c.amu = swept_real("AMU");
    c.ncoll = static_cast<int>(integer("NCOLL"));
    c.iconv = static_cast<int>(integer("ICONV"));
    c.atol = real("ATOL");
    if (c.iaero == 2) c.cmeta = per_phase("CMETA");
    if (c.iaero == 3 && c.iblade != 3) {  // IBLADE = 3: SCFA .. SCMQ (assemble_strips)
        c.cfa = per_phase("CFA");
        c.cma = per_phase("CMA");
        c.cfq = per_phase("CFQ");
        c.cmq = per_phase("CMQ");
    }
    c.imech = static_cast<int>(*imech_);
    c.eiring = real("EIRING");
    c.rring = real("RRING");
    c.rgyr = real("RGYR");
    c.rmass = real("RMASS");
    c.ksupp = real("KSUPP");
    c.kblade = real("KBLADE");
    c.fring_hz = has("FRING") ? real("FRING") : c.fref_hz;  // the table's rule: FREF
    if (!has("FRING")) c.by_rule.push_back("FRING");
    c.nharm = static_cast<int>(integer("NHARM"));
    if (c.imech == 3) {
        c.asup.assign(static_cast<std::size_t>(n_) * n_, 0.0);
        for (const auto& e : asup_)
            c.asup[static_cast<std::size_t>(e.first.first - 1) * n_ + (e.first.second - 1)] =
                number(e.second->value);
    }
    if (c.imech == 4 && c.iblade != 3) {
        c.fnd.assign(static_cast<std::size_t>(n_ / 2 + 1), 0.0);
        for (const auto& e : vec_.at("FND")) c.fnd[e.first] = number(e.second->value);
    }
    assemble_studies(c);
    if (c.iblade == 3) assemble_strips(c);
    return c;
}

// The study, forced-response and arrangement inputs of the case.
void Builder::assemble_studies(Case& c)
{
    c.ivec = static_cast<int>(integer("IVEC"));
    c.nmc = static_cast<int>(*nmc_);
    c.sigmaf = !has("SIGMAF") && *sweep_ == "SIGMAF" ? number(value("SWFROM")) : real("SIGMAF");
    c.iseed = integer("ISEED");
    c.sweep = *sweep_;
    c.swfrom = real("SWFROM");
    c.swto = real("SWTO");
    c.nsweep = static_cast<int>(integer("NSWEEP"));
    c.iterf = static_cast<int>(integer("ITERF"));
    c.ipk = static_cast<int>(integer("IPK"));
    c.npk = static_cast<int>(integer("NPK"));
    c.iforce = static_cast<int>(integer("IFORCE"));
    c.eo = has("EO") ? static_cast<int>(integer("EO")) : 0;
    if (has("FEXCH")) c.fexch = value("FEXCH").z;
    if (has("FEXCA")) c.fexca = value("FEXCA").z;
    if (c.iblade == 3 && c.iforce == 1) {
        c.fexcm.assign(static_cast<std::size_t>(counts_.nmode), cplx(0.0, 0.0));
        const auto it = vec_.find("FEXCM");
        if (it != vec_.end())
            for (const auto& e : it->second) c.fexcm[e.first - 1] = e.second->value.z;
    }
    c.frfrom_hz = has("FRFROM") ? real("FRFROM") : 0.0;  // 0: the table's rule, from the poles
    c.frto_hz = has("FRTO") ? real("FRTO") : 0.0;
    c.nfrf = static_cast<int>(integer("NFRF"));
    c.iworst = static_cast<int>(integer("IWORST"));
    c.aflim = real("AFLIM");
    c.iarr = static_cast<int>(integer("IARR"));
    c.narr = static_cast<int>(integer("NARR"));
}

}  // namespace deck_detail

Case build_case(const CaseInput& in) { return deck_detail::Builder(in).build(); }

Case case_from_values(int number, const std::string& title, const nml::Pos& where, bool card_form,
                      const std::vector<GivenValue>& given, const nml::Pos& missing_at,
                      const std::map<std::string, nml::Pos>& absent_at)
{
    CaseInput in;
    in.number = number;
    in.title = title;
    in.where = where;
    in.card_form = card_form;
    in.given = given;
    in.missing_at = missing_at;
    in.absent_at = absent_at;
    return build_case(in);
}

}  // namespace mistflut
