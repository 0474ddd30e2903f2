// Rules between variables of the design studies: the variables a sweep can
// follow (the case builder's check_sweep), and, checked on the built Case
// (deck.hpp study_cross_checks), the arrangement search (IARR, NARR) and the
// intentional-mistuning sweep SWEEP = 'GSCALE' (docs/theory.md §7.2, §8.4).
// Fails: each violation as "NAME = value what; allowed ...", at NAME's
// position in the deck (the card's field, or the group's end when not given).
#include "deck.hpp"
#include "deck_builder.hpp"

#include <algorithm>
#include <cmath>

namespace mistflut {

namespace deck_detail {

// The variables a sweep can follow: FREF; RFREQ, AMU with aerodynamics; ETA
// with IAERO = 1, 3 (not on strips: their own axes); the cascade MACH, SOVERC,
// STAGGR with Smith's routine only (supplied coefficients do not depend on
// them); SIGMAF with NMC > 0, GSCALE (GAMMA) with NMC = 0 and IBLADE 1, 2.
std::vector<std::string> usable_sweeps(int iaero, int nmc, bool strips)
{
    std::vector<std::string> usable = {"FREF"};
    if (iaero > 0) usable.insert(usable.end(), {"RFREQ", "AMU"});
    if (!strips && (iaero == 1 || iaero == 3)) usable.push_back("ETA");
    if (iaero == 1) usable.insert(usable.end(), {"MACH", "SOVERC", "STAGGR"});
    if (nmc > 0) usable.push_back("SIGMAF");
    if (nmc == 0 && !strips) usable.push_back(gscale_sweep);  // Monte Carlo replaces GAMMA
    return usable;
}

// SWEEP: its range variables, their values, and a swept variable the case uses.
void Builder::check_sweep()
{
    const std::string& sweep = *sweep_;
    const std::string why = "required when SWEEP = '" + sweep + "'";
    for (const char* v : {"SWFROM", "SWTO", "NSWEEP"}) need(v, why);
    for (const char* v : {"SWFROM", "SWTO"}) {
        if (!has(v)) continue;
        const double x = number(value(v));
        if (!in_range(x, sweep_range(sweep)))
            bad_.add(value(v).pos,
                     std::string(v) + " = " + real_text(x) +
                         " is outside the range of the swept variable " + sweep + "; allowed " +
                         sweep_allowed_text(sweep));
    }
    if (has("SWFROM") && has("SWTO") && number(value("SWFROM")) == number(value("SWTO")))
        bad_.add(value("SWTO").pos,
                 "SWTO = " + real_text(number(value("SWTO"))) +
                     " equals SWFROM: a sweep needs a range; allowed SWTO "
                     "different from SWFROM");
    if (!iaero_ || !nmc_) return;
    const bool strips = iblade_ && *iblade_ == 3;
    if (strips && sweep == "ETA") return;  // check_strip_model says why
    const std::vector<std::string> usable = usable_sweeps(*iaero_, *nmc_, strips);
    if (std::find(usable.begin(), usable.end(), sweep) != usable.end()) return;
    std::string list;
    for (const std::string& u : usable) list += (list.empty() ? "" : ", ") + u;
    const bool cascade = sweep == "MACH" || sweep == "SOVERC" || sweep == "STAGGR";
    std::string effect = " has no effect when IAERO = " + std::to_string(*iaero_) +
        " and NMC = " + std::to_string(*nmc_);
    if (cascade && (*iaero_ == 2 || *iaero_ == 3))
        effect = " has no effect when IAERO = " + std::to_string(*iaero_) +
            ": the supplied coefficients (" +
            (*iaero_ == 2 ? "CMETA"
                 : strips ? "SCFA .. SCMQ"
                          : "CFA .. CMQ") +
            ") do not depend on " + sweep;
    if (strips && sweep == gscale_sweep)
        effect =
            " has no effect when IBLADE = 3: GSCALE scales GAMMA, and a modal blade is "
            "mistuned by GAMMAM";
    bad_.add(value("SWEEP").pos,
             "SWEEP = '" + sweep + "'" + effect + "; allowed one of " + list + " or blank");
}

}  // namespace deck_detail

namespace {

// The position of the last value given for name (the one that wins), or the
// place a missing variable is reported.
nml::Pos where(const CaseInput& in, const std::string& name)
{
    const GivenValue* last = nullptr;
    for (const GivenValue& g : in.given)
        if (g.name == name) last = &g;
    return last ? last->value.pos : in.missing_at;
}

bool given(const CaseInput& in, const std::string& name)
{
    return std::any_of(in.given.begin(), in.given.end(),
                       [&](const GivenValue& g) { return g.name == name; });
}

// Whether every blade's own inputs equal blade 1's, so that every
// arrangement is the same rotor (the inputs arranged_case moves).
bool identical_blades(const Case& c)
{
    for (const std::vector<double>* v : {&c.gamma, &c.dpi, &c.jrat, &c.gammab, &c.dpib})
        for (double x : *v)
            if (x != v->front()) return false;
    // IBLADE = 3: GAMMAM(k,m), DPIM(k,m), mode-major [m N + k].
    const std::size_t n = static_cast<std::size_t>(c.nblade);
    for (const std::vector<double>* v : {&c.gammam, &c.dpim})
        for (std::size_t i = 0; n > 0 && i < v->size(); ++i)
            if ((*v)[i] != (*v)[i - i % n]) return false;
    return true;
}

// Whether the N x N row-major a is circulant, a(k,l) = a(0, (l - k) mod N).
bool circulant(const std::vector<double>& a, int n)
{
    for (int k = 0; k < n; ++k)
        for (int l = 0; l < n; ++l)
            if (a[static_cast<std::size_t>(k) * n + l] != a[(l - k + n) % n]) return false;
    return true;
}

void check_arrangement(const CaseInput& in, const Case& c, std::vector<nml::Error>& bad)
{
    if (c.iarr != 1) {
        if (given(in, "NARR"))
            bad.emplace_back(where(in, "NARR"),
                             "NARR = " + std::to_string(c.narr) +
                                 " has no effect without IARR = 1; allowed IARR = 1 with NARR, "
                                 "or no NARR");
        return;
    }
    const nml::Pos at = where(in, "IARR");
    if (c.nblade < 3)
        bad.emplace_back(at,
                         "IARR = 1 with NBLADE = " + std::to_string(c.nblade) +
                             " has one arrangement only (rotations are the same rotor); "
                             "allowed IARR = 1 with NBLADE >= 3");
    if (c.nmc > 0)
        bad.emplace_back(at,
                         "IARR = 1 with NMC = " + std::to_string(c.nmc) +
                             ": the Monte Carlo draws new blade frequencies instead of the "
                             "given ones; allowed IARR = 1 with NMC = 0");
    if (c.imech == 3 && !circulant(c.asup, c.nblade))
        bad.emplace_back(at,
                         "IARR = 1 with IMECH = 3 and an ASUP that is not circulant (ASUP(k,l) "
                         "not a function of l - k mod N): the support differs from slot to "
                         "slot, so rotations are not the same rotor; allowed IARR = 1 with a "
                         "circulant ASUP, or IMECH 0, 1, 2, 4");
    if (c.nblade >= 3 && identical_blades(c))
        bad.emplace_back(at,
                         "IARR = 1 with identical blades (GAMMA, DPI, JRAT and the blade "
                         "model's GAMMAB, DPIB or GAMMAM, DPIM equal for every blade) makes every "
                         "arrangement the same rotor; allowed IARR = 1 "
                         "with blades that differ");
}

// GSCALE scales GAMMA: it needs some gamma_k != 0, and gamma_k GSCALE > -1 at
// both ends of the range (the scaled departure is linear in GSCALE).
void check_gscale(const CaseInput& in, const Case& c, std::vector<nml::Error>& bad)
{
    if (c.sweep != gscale_sweep) return;
    const nml::Pos at = where(in, "SWEEP");
    if (std::all_of(c.gamma.begin(), c.gamma.end(), [](double g) { return g == 0.0; })) {
        bad.emplace_back(at,
                         "SWEEP = 'GSCALE' with every GAMMA zero scales nothing; allowed "
                         "SWEEP = 'GSCALE' with GAMMA or FBLADE mistuned");
        return;
    }
    const double least = *std::min_element(c.gamma.begin(), c.gamma.end());
    for (const char* v : {"SWFROM", "SWTO"}) {
        const double x = std::string(v) == "SWFROM" ? c.swfrom : c.swto;
        if (least * x > -1.0) continue;
        bad.emplace_back(where(in, v),
                         std::string(v) + " = " + real_text(x) + " scales the least GAMMA " +
                             real_text(least) + " to " + real_text(least * x) +
                             ", a blade of no stiffness; allowed GSCALE GAMMA(k) > -1 for "
                             "every k");
    }
}

}  // namespace

std::vector<nml::Error> study_cross_checks(const CaseInput& in, const Case& c)
{
    std::vector<nml::Error> bad;
    check_arrangement(in, c, bad);
    check_gscale(in, c, bad);
    return bad;
}

}  // namespace mistflut
