// The card form of one case (namelist/README.md, "The mistflut card deck"):
// the control, cascade, ring and study cards, the bending card (IBLADE = 2),
// the p-k card (IPK = 1), the forced and force-shape cards (IFORCE = 1), the
// arrangement card (IARR = 1), the strip-model, strip, mode, shape and
// blade-mode cards (IBLADE = 3), then NKCARD blade cards, the coefficient
// cards (IAERO = 2, 3), NACARD ASUP cards and the FND cards (IMECH = 4; FNDM
// per mode with IBLADE = 3). Each field becomes a GivenValue (a blank field is
// "not given") and the case goes through build_case like a NAMELIST case.
// Every message is prefixed with the case and the card the line was read as:
// "case 1 ('TP125'), cascade card: MACH = ...".
#include "deck_cards.hpp"

#include "cards.hpp"
#include "deck_card_reader.hpp"
#include "deck_check_detail.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace mistflut {
namespace card_detail {

using nml::Type;

nml::Error CardReader::on_card(const nml::Error& e) const
{
    if (e.message.find(case_name_) != std::string::npos) return e;  // named already
    const auto it = card_at_.find(e.pos.line);
    if (it != card_at_.end())
        return nml::Error(e.pos, case_name_ + ", " + it->second + ": " + e.message);
    return nml::Error(e.pos, case_name_ + ": " + e.message);
}

std::vector<cards::FieldValue> CardReader::read(const char* format, const std::string& what)
{
    if (next_ >= lines_.size())
        throw nml::Error({file_, static_cast<int>(lines_.size()), 0},
                         "end of deck before the " + what + " of " + case_name_ +
                             "; allowed a complete card case (namelist/README.md)");
    const int line = static_cast<int>(next_) + 1;
    card_at_[line] = what;
    std::vector<nml::Warning> found;
    auto fields =
        cards::read_card(lines_[next_++], cards::parse_format(format), {file_, line, 0}, &found);
    for (const nml::Warning& w : found)
        warnings_.push_back({w.pos, case_name_ + ", " + what + ": " + w.message});
    return fields;
}

// A field as a deck variable: blank means "not given".
void CardReader::take(const std::string& name, const cards::FieldValue& f, int k, int l)
{
    if (f.blank) {
        if (k == 0) in_->absent_at[name] = f.pos;
        return;
    }
    GivenValue g;
    g.name = name;
    g.k = k;
    g.l = l;
    g.value.pos = f.pos;
    if (f.kind == 'I') {
        g.value.type = Type::Integer;
        g.value.i = f.i;
    } else if (f.kind == 'A') {
        g.value.type = Type::Character;
        g.value.s = f.s;
    } else {
        g.value.type = Type::Real;
        g.value.r = f.r;
    }
    in_->given.push_back(g);
}

void CardReader::take_complex(const std::string& name, const cards::FieldValue& re,
                              const cards::FieldValue& im, int r, int l)
{
    if (re.blank && im.blank) return;
    GivenValue g;
    g.name = name;
    g.k = r;
    g.l = l;
    g.value.type = Type::Complex;
    g.value.z = cplx(re.r, im.r);
    g.value.pos = re.blank ? im.pos : re.pos;
    in_->given.push_back(g);
}

// An integer field that the card form itself needs (counts, indices).
// bound: what hi is, " (NBLADE)" or "".
long long card_integer(const cards::FieldValue& f, const std::string& name, long long lo,
                       long long hi, const std::string& bound, bool blank_ok)
{
    if ((f.blank && !blank_ok) || f.i < lo || f.i > hi)
        throw nml::Error(f.pos,
                         name + " = " + (f.blank ? std::string("blank") : std::to_string(f.i)) +
                             " is out of range; allowed " + std::to_string(lo) + " <= " + name +
                             " <= " + std::to_string(hi) + bound);
    return f.i;
}

// Control card (11I5, F10.0, I5, I2). NBLADE and IAERO decide how many cards
// follow: they are checked here, and any error ends the case.
void CardReader::read_control()
{
    control_line_ = static_cast<int>(next_) + 1;
    const auto cc = read("(11I5,F10.0,I5,I2)", "control card");
    const char* names[] = {"NBLADE", "IAERO", "NCOLL", "ICONV", "IMECH", "NHARM", "ITERF", "IVEC"};
    for (int i = 0; i < 8; ++i) take(names[i], cc[i]);
    take("ATOL", cc[11]);
    take("IBLADE", cc[12]);
    iblade_ = cc[12].blank ? 1 : static_cast<int>(cc[12].i);
    take("IPK", cc[13]);
    ipk_ = cc[13].blank ? 0 : static_cast<int>(cc[13].i);
    std::vector<nml::Error> bad;
    for (const GivenValue& g : in_->given) {
        const DeckVariable& dv = *find_deck_variable(g.name);
        if ((g.name == "NBLADE" || g.name == "IAERO") &&
            !in_range(static_cast<double>(g.value.i), dv.range))
            bad.emplace_back(g.value.pos,
                             g.name + " = " + std::to_string(g.value.i) +
                                 " is out of range; allowed " + allowed_text(dv));
    }
    if (cc[0].blank)
        bad.emplace_back(
            cc[0].pos, "NBLADE is missing; allowed " + allowed_text(*find_deck_variable("NBLADE")));
    if (!bad.empty()) throw DeckErrors(bad, false);
    n_ = static_cast<int>(cc[0].i);
    iaero_ = cc[1].blank ? 1 : static_cast<int>(cc[1].i);
    imech_ = cc[4].blank ? 0 : static_cast<int>(cc[4].i);
    const std::string nb = " (NBLADE)";
    ifreq_ = card_integer(cc[8], "IFREQ", 0, 1, "", true) == 1;
    nkcard_ = card_integer(cc[9], "NKCARD", 0, n_, nb, true);
    nacard_ =
        card_integer(cc[10], "NACARD", 0, static_cast<long long>(n_) * n_, " (NBLADE**2)", true);
}

// Cascade and ring cards (7F10.0), study card (A10, 2F10.0, I10, F10.0, 2I10, 2I1).
void CardReader::read_fixed_cards()
{
    const auto ca = read("(7F10.0)", "cascade card");
    const char* cascade[] = {"SOVERC", "STAGGR", "MACH", "RFREQ", "ETA", "AMU", "FREF"};
    for (int i = 0; i < 7; ++i) take(cascade[i], ca[i]);
    const auto ri = read("(7F10.0)", "ring card");
    const char* ring[] = {"EIRING", "RRING", "RGYR", "RMASS", "KSUPP", "KBLADE", "FRING"};
    for (int i = 0; i < 7; ++i) take(ring[i], ri[i]);
    const auto st = read("(A10,2F10.0,I10,F10.0,2I10,2I1)", "study card");
    if (st[0].s.find_first_not_of(' ') == std::string::npos)
        in_->absent_at["SWEEP"] = st[0].pos;
    else
        take("SWEEP", st[0]);
    const char* study[] = {"SWEEP", "SWFROM", "SWTO", "NSWEEP", "SIGMAF", "NMC", "ISEED"};
    for (int i = 1; i < 7; ++i) take(study[i], st[i]);
    take("IFORCE", st[7]);
    iforce_ = st[7].blank ? 0 : static_cast<int>(st[7].i);
    take("IARR", st[8]);
    iarr_ = st[8].blank ? 0 : static_cast<int>(st[8].i);
}

// IBLADE = 2: the bending card (3F10.0): FBEND, XALPHA, RALPHA.
void CardReader::read_bending_card()
{
    if (iblade_ != 2) return;
    const auto bc = read("(3F10.0)", "bending card");
    const char* names[] = {"FBEND", "XALPHA", "RALPHA"};
    for (int i = 0; i < 3; ++i) take(names[i], bc[i]);
}

// IPK = 1: the p-k card (I5): NPK.
void CardReader::read_pk_card()
{
    if (ipk_ != 1) return;
    const auto pc = read("(I5)", "p-k card");
    take("NPK", pc[0]);
}

// IFORCE = 1: the forced card (3I5, 3F10.0): EO, NFRF, IWORST, FRFROM,
// FRTO, AFLIM; then the force-shape card (4F15.0): FEXCH, FEXCA (re, im),
// except for IBLADE = 3, whose modal-force cards follow its mode cards.
void CardReader::read_forced_cards()
{
    if (iforce_ != 1) return;
    const auto fc = read("(3I5,3F10.0)", "forced card");
    const char* names[] = {"EO", "NFRF", "IWORST", "FRFROM", "FRTO", "AFLIM"};
    for (int i = 0; i < 6; ++i) take(names[i], fc[i]);
    if (iblade_ == 3) return;
    const auto sc = read("(4F15.0)", "force-shape card");
    take_complex("FEXCH", sc[0], sc[1], 0);
    take_complex("FEXCA", sc[2], sc[3], 0);
}

// IARR = 1: the arrangement card (I10): NARR.
void CardReader::read_arrangement_card()
{
    if (iarr_ != 1) return;
    const auto ac = read("(I10)", "arrangement card");
    take("NARR", ac[0]);
}

// Blade cards (I5, 5F10.0): K, GAMMA(K) or FBLADE(K), DPI(K), JRAT(K), and
// for IBLADE = 2 GAMMAB(K) or FBLADEB(K), DPIB(K) (blank: not given).
void CardReader::read_blade_cards()
{
    std::map<long long, int> blade_line;
    const std::string of = " of " + std::to_string(nkcard_);
    for (long long c = 0; c < nkcard_; ++c) {
        const auto bl = read("(I5,5F10.0)", "blade card " + std::to_string(c + 1) + of);
        const int line = static_cast<int>(next_);
        const long long k = card_integer(bl[0], "K", 1, n_, " (NBLADE)", false);
        if (blade_line.count(k))
            throw nml::Error(bl[0].pos,
                             "K = " + std::to_string(k) + " repeats the blade card of line " +
                                 std::to_string(blade_line[k]) +
                                 "; allowed one blade card per blade");
        blade_line[k] = line;
        take(ifreq_ ? "FBLADE" : "GAMMA", bl[1], static_cast<int>(k));
        take("DPI", bl[2], static_cast<int>(k));
        take("JRAT", bl[3], static_cast<int>(k));
        take(ifreq_ ? "FBLADEB" : "GAMMAB", bl[4], static_cast<int>(k));
        take("DPIB", bl[5], static_cast<int>(k));
    }
}

// IAERO = 2, N x (I5, 2F15.0): R, CMETA(R); IAERO = 3, N x (I5, 4F15.0):
// R, CFA(R), CMA(R), then N x: R, CFQ(R), CMQ(R).
void CardReader::read_coefficient_cards()
{
    if (iblade_ == 3) return read_strip_coefficient_cards();
    const int blocks = iaero_ == 2 ? 1 : iaero_ == 3 ? 2 : 0;
    const std::string of = " of " + std::to_string(n_);
    for (int b = 0; b < blocks; ++b) {
        std::map<long long, int> phase_line;
        for (int c = 0; c < n_; ++c) {
            const std::string what = std::string(iaero_ == 2  ? "CMETA"
                                                     : b == 0 ? "CFA/CMA"
                                                              : "CFQ/CMQ") +
                " coefficient card " + std::to_string(c + 1) + of;
            const auto co = read(iaero_ == 2 ? "(I5,2F15.0)" : "(I5,4F15.0)", what);
            const int line = static_cast<int>(next_);
            const long long r = card_integer(co[0], "R", 1, n_, " (NBLADE)", false);
            if (phase_line.count(r))
                throw nml::Error(co[0].pos,
                                 "R = " + std::to_string(r) +
                                     " repeats the coefficient card of line " +
                                     std::to_string(phase_line[r]) +
                                     "; allowed one card per phase r = 1.." + std::to_string(n_));
            phase_line[r] = line;
            if (iaero_ == 2) {
                take_complex("CMETA", co[1], co[2], static_cast<int>(r));
            } else {
                take_complex(b == 0 ? "CFA" : "CFQ", co[1], co[2], static_cast<int>(r));
                take_complex(b == 0 ? "CMA" : "CMQ", co[3], co[4], static_cast<int>(r));
            }
        }
    }
}

// ASUP cards (2I5, 6F10.0): K, L, ASUP(K,L), ASUP(K,L+1), ... ASUP(K,L+5).
void CardReader::read_asup_cards()
{
    std::map<std::pair<long long, long long>, int> entry_line;
    const std::string nb = " (NBLADE)", of = " of " + std::to_string(nacard_);
    for (long long c = 0; c < nacard_; ++c) {
        const auto as = read("(2I5,6F10.0)", "ASUP card " + std::to_string(c + 1) + of);
        const int line = static_cast<int>(next_);
        const long long k = card_integer(as[0], "K", 1, n_, nb, false);
        const long long l = card_integer(as[1], "L", 1, n_, nb, false);
        for (int j = 0; j < 6; ++j) {
            const cards::FieldValue& f = as[2 + j];
            if (f.blank) continue;
            const std::string name = "ASUP(" + std::to_string(k) + "," + std::to_string(l + j) +
                ")";
            if (l + j > n_)
                throw nml::Error(f.pos,
                                 name + " = " + real_text(f.r) + ": " +
                                     index_outside_text("l", l + j, {n_, 0, 0}));
            if (entry_line.count({k, l + j}))
                throw nml::Error(f.pos,
                                 name + " = " + real_text(f.r) + " repeats the entry of line " +
                                     std::to_string(entry_line[{k, l + j}]) +
                                     "; allowed each ASUP(k,l) once");
            entry_line[{k, l + j}] = line;
            take("ASUP", f, static_cast<int>(k), static_cast<int>(l + j));
        }
    }
}

// IMECH = 4: FND cards (7F10.0), FND(0) .. FND(N/2) in order, seven to a
// card, as many cards as that takes; a blank field is not given.
void CardReader::read_fnd_cards()
{
    if (imech_ != 4) return;
    const int values = n_ / 2 + 1, ncards = (values + 6) / 7;
    const int families = iblade_ == 3 ? nmode_ : 1;  // IBLADE = 3: FNDM, family by family
    for (int m = 1; m <= families; ++m) {
        const std::string of = " of " + std::to_string(ncards) +
            (iblade_ == 3 ? " of mode " + std::to_string(m) : "");
        const std::string name = iblade_ == 3 ? "FNDM" : "FND";
        for (int c = 0; c < ncards; ++c) {
            const auto fc = read("(7F10.0)", name + " card " + std::to_string(c + 1) + of);
            for (int j = 0; j < 7 && 7 * c + j < values; ++j)
                take(name, fc[j], 7 * c + j, iblade_ == 3 ? m : 0);
        }
    }
}

void CardReader::read_all(CaseInput& in)
{
    in_ = &in;
    read_control();
    read_fixed_cards();
    read_bending_card();
    read_pk_card();
    read_forced_cards();
    read_arrangement_card();
    read_strip_cards();
    read_blade_cards();
    read_coefficient_cards();
    read_asup_cards();
    read_fnd_cards();
}

std::vector<nml::Error> with_card(const CardReader& rd, const std::vector<nml::Error>& errors)
{
    std::vector<nml::Error> out;
    for (const nml::Error& e : errors) out.push_back(rd.on_card(e));
    return out;
}

}  // namespace card_detail

Case card_case(const std::vector<std::string>& lines, std::size_t control, const std::string& file,
               int number, const std::string& title, const nml::Pos& where,
               const DeckOptions& options, std::size_t* next)
{
    card_detail::CardReader rd(lines, control, file, number, title);
    CaseInput in;
    in.number = number;
    in.title = title;
    in.where = where;
    in.card_form = true;
    in.missing_at = where;
    try {
        rd.read_all(in);
    } catch (const DeckErrors& e) {
        throw DeckErrors(card_detail::with_card(rd, e.errors), false);
    } catch (const nml::Error& e) {
        throw rd.on_card(e);
    }
    *next = rd.next();
    if (options.strict)
        for (const nml::Warning& w : rd.warnings()) in.errors.emplace_back(w.pos, w.message);
    std::vector<nml::Warning> warnings;
    if (!options.strict) warnings = rd.warnings();
    std::stable_sort(warnings.begin(), warnings.end(), [](const auto& a, const auto& b) {
        return deck_detail::before(a.pos, b.pos);
    });
    try {
        Case c = build_case(in);
        c.warnings = warnings;
        return c;
    } catch (const DeckErrors& e) {
        std::vector<nml::Error> out;
        for (const nml::Error& x : e.errors) {
            // The reader's own (strict warnings) carry their card already.
            const bool own = x.message.rfind("case " + std::to_string(number) + " (", 0) == 0;
            out.push_back(own ? x : rd.on_card(x));
        }
        throw DeckErrors(out, false, warnings);  // a warning may say why (a blank in a number)
    }
}

}  // namespace mistflut
