// The case builder's checks and assembly of the modal blade on strips
// (IBLADE = 3; docs/theory.md §8.2, docs/deck.md): its strip and mode tables,
// what it replaces (the single cascade SOVERC .. AMU, FND, the section and
// per-blade torsion inputs), and the sweeps that make sense for it.
#include "deck_builder.hpp"

#include <cmath>

namespace mistflut {
namespace deck_detail {

namespace {

// The strip model's own variables, and the strip table needed with IAERO = 1.
const char* const strip_own[] = {"NSTRIP",  "NMODE", "SDR",    "SCHORD", "SRHO",  "SSOVERC",
                                 "SSTAGGR", "SMACH", "SRFREQ", "SETA",   "FMODE", "GMASS",
                                 "QMODE",   "AMODE", "GAMMAM", "DPIM",   "FNDM",  "SCFA",
                                 "SCMA",    "SCFQ",  "SCMQ"};
const char* const strip_table[] = {"SDR", "SCHORD", "SRHO", "SSOVERC", "SSTAGGR", "SRFREQ", "SETA"};
// The strip table the loads need with supplied coefficients (IAERO = 3): the
// scale, eta and lam, not the cascade Smith's routine would take.
const char* const strip_scale[] = {"SDR", "SCHORD", "SRHO", "SRFREQ", "SETA"};
const char* const strip_supplied[] = {"SCFA", "SCMA", "SCFQ", "SCMQ"};
// What IBLADE = 3 takes from its strips and modes instead.
const char* const not_with_strips[] = {"SOVERC", "STAGGR", "MACH",   "RFREQ",   "ETA",  "AMU",
                                       "FND",    "GAMMA",  "FBLADE", "DPI",     "JRAT", "FBEND",
                                       "XALPHA", "RALPHA", "GAMMAB", "FBLADEB", "DPIB", "CFA",
                                       "CMA",    "CFQ",    "CMQ"};

}  // namespace

bool strip_variable(const std::string& name)
{
    for (const char* v : strip_own)
        if (name == v) return true;
    return false;
}

bool replaced_by_strips(const std::string& name)
{
    for (const char* v : not_with_strips)
        if (name == v) return true;
    return false;
}

// IBLADE = 3: the strip table (IAERO = 1), FNDM (IMECH = 4), the refused
// inputs and sweeps; IBLADE 1, 2: no strip variable.
void Builder::check_strip_model()
{
    if (!iblade_) return;
    if (*iblade_ != 3) {
        for (const char* v : strip_own)
            if (const GivenValue* g = first_given(v))
                bad_.add(g->value.pos,
                         said(*find_deck_variable(v), *g) +
                             " has no effect unless IBLADE = 3; allowed IBLADE = 3 "
                             "with " +
                             v + ", or no " + v);
        return;
    }
    for (const char* v : not_with_strips)
        if (const GivenValue* g = first_given(v))
            bad_.add(g->value.pos,
                     said(*find_deck_variable(v), *g) +
                         " has no effect when IBLADE = 3 (the strip and mode tables give it); "
                         "allowed the strip variables SSOVERC .. SETA, FMODE, GMASS, GAMMAM, "
                         "DPIM, FNDM, or IBLADE 1, 2 with " +
                         v);
    if (iaero_ && *iaero_ == 2)
        bad_.add(has("IAERO") ? value("IAERO").pos : in_.missing_at,
                 "IAERO = 2 with IBLADE = 3: a strip's load needs all four LE coefficients, "
                 "C_M(eta) alone gives no lift; allowed IAERO = 0, 1 or 3 (SCFA .. SCMQ) "
                 "with IBLADE = 3");
    check_strip_coefficients();
    if (imech_ && *imech_ != 0 && *imech_ != 4)
        bad_.add(has("IMECH") ? value("IMECH").pos : in_.missing_at,
                 "IMECH = " + std::to_string(*imech_) +
                     " with IBLADE = 3: a ring or ASUP acts on one twist, a modal blade has "
                     "NMODE families; allowed IMECH = 0 or 4 (FNDM) with IBLADE = 3");
    if (iaero_ && *iaero_ == 3)
        for (const char* v : strip_scale)
            need_all(v,
                     "required for every j = 1.." + std::to_string(counts_.nstrip) +
                         " when IBLADE = 3 and IAERO = 3");
    if (iaero_ && *iaero_ == 1)
        for (const char* v : strip_table)
            need_all(v,
                     "required for every j = 1.." + std::to_string(counts_.nstrip) +
                         " when IBLADE = 3 and IAERO = 1");
    if (imech_ && *imech_ == 4 && !given_bad_.count("FNDM")) {
        const auto it = mat_.find("FNDM");
        for (int m = 1; m <= counts_.nmode; ++m)
            for (int nd = 0; nd <= n_ / 2; ++nd)
                if (it == mat_.end() || !it->second.count({nd, m})) {
                    bad_.add(in_.missing_at,
                             "FNDM(" + std::to_string(nd) + "," + std::to_string(m) +
                                 ") is missing (required for every nd = 0.." +
                                 std::to_string(n_ / 2) + ", m = 1.." +
                                 std::to_string(counts_.nmode) +
                                 " when IMECH = 4 and IBLADE = 3); allowed FNDM(nd,m) > 0");
                    m = counts_.nmode + 1;
                    break;
                }
    }
    if (!sweep_ || sweep_->empty() || !iaero_ || !nmc_) return;
    // MACH scales SMACH (IAERO = 1 only: check_sweep refuses it otherwise).
    const bool eta = *sweep_ == "ETA";
    const bool mach = *sweep_ == "MACH" && *iaero_ == 1 &&
        (!vec_.count("SMACH") || !vec_.at("SMACH").count(counts_.nstrip));
    if (!eta && !mach) return;
    std::string list;
    for (const std::string& u : usable_sweeps(*iaero_, *nmc_, true))
        list += (list.empty() ? "" : ", ") + u + (u == "MACH" ? " (SMACH(NSTRIP) > 0)" : "");
    bad_.add(value("SWEEP").pos,
             "SWEEP = '" + *sweep_ + "' with IBLADE = 3: " +
                 (eta ? std::string("the mode shapes twist about each strip's own axis")
                      : std::string("MACH scales every SMACH by its ratio to "
                                    "SMACH(NSTRIP), which is 0")) +
                 "; allowed one of " + list + " or blank");
}

// IBLADE = 3: SCFA .. SCMQ(j,r) for every strip and phase with IAERO = 3 (given
// with another IAERO they do nothing: check_no_effect, from the table's rule).
void Builder::check_strip_coefficients()
{
    const bool supplied = iaero_ && *iaero_ == 3;
    for (const char* v : strip_supplied) {
        const auto it = mat_.find(v);
        if (!supplied) continue;  // given without IAERO = 3: check_no_effect
        if (given_bad_.count(v)) continue;
        for (int r = 1; r <= n_; ++r)
            for (int j = 1; j <= counts_.nstrip; ++j)
                if (it == mat_.end() || !it->second.count({j, r})) {
                    bad_.add(in_.missing_at,
                             std::string(v) + "(" + std::to_string(j) + "," + std::to_string(r) +
                                 ") is missing (required for every j = 1.." +
                                 std::to_string(counts_.nstrip) + ", r = 1.." + std::to_string(n_) +
                                 " when IBLADE = 3 and IAERO = 3); allowed finite complex");
                    r = n_ + 1;
                    break;
                }
    }
}

std::vector<cplx> Builder::per_strip_phase(const std::string& name) const
{
    std::vector<cplx> v(static_cast<std::size_t>(counts_.nstrip) * n_);
    const auto it = mat_.find(name);
    if (it != mat_.end())
        for (const auto& e : it->second)
            v[static_cast<std::size_t>(e.first.first - 1) * n_ + (e.first.second - 1)] =
                e.second->value.z;
    return v;
}

std::vector<double> Builder::per_index(const std::string& name, int count) const
{
    std::vector<double> v(static_cast<std::size_t>(count), find_deck_variable(name)->value);
    const auto it = vec_.find(name);
    if (it != vec_.end())
        for (const auto& e : it->second)
            if (e.first >= 1 && e.first <= count) v[e.first - 1] = number(e.second->value);
    return v;
}

// [(l - 1) count1 + (k - first_lo)]: the second index slowest.
std::vector<double> Builder::per_pair(const std::string& name, int first_lo, int count1,
                                      int count2) const
{
    std::vector<double> v(static_cast<std::size_t>(count1) * count2,
                          find_deck_variable(name)->value);
    const auto it = mat_.find(name);
    if (it != mat_.end())
        for (const auto& e : it->second)
            v[static_cast<std::size_t>(e.first.second - 1) * count1 + (e.first.first - first_lo)] =
                number(e.second->value);
    return v;
}

// The strip and mode tables into c, and the reference (last) strip's values
// into the scalars SOVERC .. AMU (a swept one starts at SWFROM).
void Builder::assemble_strips(Case& c)
{
    c.nstrip = counts_.nstrip;
    c.nmode = counts_.nmode;
    const int ns = c.nstrip, nm = c.nmode;
    c.sdr = per_index("SDR", ns);
    c.schord = per_index("SCHORD", ns);
    c.srho = per_index("SRHO", ns);
    c.ssoverc = per_index("SSOVERC", ns);
    c.sstaggr = per_index("SSTAGGR", ns);
    c.smach = per_index("SMACH", ns);
    c.srfreq = per_index("SRFREQ", ns);
    c.seta = per_index("SETA", ns);
    c.fmode = per_index("FMODE", nm);
    c.gmass = per_index("GMASS", nm);
    c.qmode = per_pair("QMODE", 1, ns, nm);
    c.amode = per_pair("AMODE", 1, ns, nm);
    c.gammam = per_pair("GAMMAM", 1, n_, nm);
    c.dpim = per_pair("DPIM", 1, n_, nm);
    if (c.imech == 4) c.fndm = per_pair("FNDM", 0, n_ / 2 + 1, nm);
    if (c.iaero == 3) {
        c.scfa = per_strip_phase("SCFA");
        c.scma = per_strip_phase("SCMA");
        c.scfq = per_strip_phase("SCFQ");
        c.scmq = per_strip_phase("SCMQ");
    }
    const int tip = ns - 1;
    c.amu_reference = pi * c.srho[tip] * std::pow(c.schord[tip], 4) / c.gmass[0];
    auto handle = [&](const char* name, double tip_value) {
        return *sweep_ == name ? number(value("SWFROM")) : tip_value;
    };
    c.soverc = handle("SOVERC", c.ssoverc[tip]);
    c.staggr_deg = handle("STAGGR", c.sstaggr[tip]);
    c.mach = handle("MACH", c.smach[tip]);
    c.rfreq = handle("RFREQ", c.srfreq[tip]);
    c.eta = c.seta[tip];
    c.amu = handle("AMU", c.amu_reference);
}

}  // namespace deck_detail
}  // namespace mistflut
