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

#include <map>
#include <utility>

namespace mistflut {

namespace {

using nml::Pos;
using nml::Type;

class CardReader {
public:
    CardReader(const std::vector<std::string>& lines, std::size_t control, const std::string& file,
               int number, const std::string& title)
        : lines_(lines),
          file_(file),
          next_(control),
          case_name_("case " + std::to_string(number) + " ('" + title + "')")
    {}

    // Reads every card of the case into in (given, absent_at, warnings).
    void read_all(CaseInput& in);
    std::size_t next() const { return next_; }
    const std::vector<nml::Warning>& warnings() const { return warnings_; }
    // The message with the case and the card of its line in front.
    nml::Error on_card(const nml::Error& e) const;

private:
    const std::vector<std::string>& lines_;
    const std::string& file_;
    std::size_t next_;
    std::string case_name_;
    std::map<int, std::string> card_at_;  // line (from 1) -> "cascade card"
    std::vector<nml::Warning> warnings_;
    CaseInput* in_ = nullptr;
    int n_ = 0, iaero_ = 1, imech_ = 0, iblade_ = 1, ipk_ = 0, iforce_ = 0, iarr_ = 0;
    bool ifreq_ = false;
    long long nkcard_ = 0, nacard_ = 0;

    std::vector<cards::FieldValue> read(const char* format, const std::string& what);
    void take(const std::string& name, const cards::FieldValue& f, int k = 0, int l = 0);
    void take_complex(const std::string& name, const cards::FieldValue& re,
                      const cards::FieldValue& im, int r, int l = 0);
    void read_control();
    void read_fixed_cards();
    void read_bending_card();
    void read_pk_card();
    void read_forced_cards();
    void read_arrangement_card();
    void read_blade_cards();
    void read_coefficient_cards();
    void read_strip_coefficient_cards();
    void read_asup_cards();
    void read_fnd_cards();
    void read_strip_cards();
    void read_modal_force_cards();
    void read_indexed(const char* format, const std::string& what, long long count,
                      const char* first, long long first_hi, const char* second,
                      long long second_hi, const std::vector<std::string>& names);
    int nstrip_ = 0, nmode_ = 0;
};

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

// IBLADE = 3 with IAERO = 3, per strip j = 1..NSTRIP: N x (2I5, 4F15.0) J,
// R, SCFA(J,R), SCMA(J,R), then N x: J, R, SCFQ(J,R), SCMQ(J,R); J is the
// strip's, each R once per block.
void CardReader::read_strip_coefficient_cards()
{
    if (iaero_ != 3) return;
    const std::string of = " of " + std::to_string(n_);
    for (int j = 1; j <= nstrip_; ++j)
        for (int b = 0; b < 2; ++b) {
            const std::string kind = b == 0 ? "SCFA/SCMA" : "SCFQ/SCMQ";
            std::map<long long, int> phase_line;
            for (int c = 0; c < n_; ++c) {
                const auto co = read("(2I5,4F15.0)",
                                     "strip " + std::to_string(j) + " " + kind + " card " +
                                         std::to_string(c + 1) + of);
                const long long jj = card_integer(co[0], "J", j, j, " (this strip's cards)", false);
                const long long r = card_integer(co[1], "R", 1, n_, " (NBLADE)", false);
                if (phase_line.count(r))
                    throw nml::Error(co[1].pos,
                                     "R = " + std::to_string(r) + " repeats the " + kind +
                                         " card of line " + std::to_string(phase_line[r]) +
                                         "; allowed one card per phase r = 1.." +
                                         std::to_string(n_));
                phase_line[r] = static_cast<int>(next_);
                const int k = static_cast<int>(jj), l = static_cast<int>(r);
                take_complex(b == 0 ? "SCFA" : "SCFQ", co[2], co[3], k, l);
                take_complex(b == 0 ? "SCMA" : "SCMQ", co[4], co[5], k, l);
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
                                 name + " = " + real_text(f.r) + ": index " +
                                     std::to_string(l + j) + " is outside 1.." +
                                     std::to_string(n_) + nb +
                                     "; allowed 1 <= l <= " + std::to_string(n_));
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

// Cards holding an index (and a second one) and values: count cards of
// format, each (first, [second,] names...) at most once.
void CardReader::read_indexed(const char* format, const std::string& what, long long count,
                              const char* first, long long first_hi, const char* second,
                              long long second_hi, const std::vector<std::string>& names)
{
    std::map<std::pair<long long, long long>, int> seen;
    const std::string of = " of " + std::to_string(count);
    for (long long c = 0; c < count; ++c) {
        const auto f = read(format, what + " card " + std::to_string(c + 1) + of);
        const long long k = card_integer(f[0], first, 1, first_hi, "", false);
        const long long l = second ? card_integer(f[1], second, 1, second_hi, "", false) : 0;
        if (seen.count({k, l}))
            throw nml::Error(f[0].pos,
                             what + " card for " + first + " = " + std::to_string(k) +
                                 (second ? std::string(", ") + second + " = " + std::to_string(l)
                                         : std::string()) +
                                 " repeats the card of line " + std::to_string(seen[{k, l}]) +
                                 "; allowed one card each");
        seen[{k, l}] = static_cast<int>(next_);
        const std::size_t v0 = second ? 2 : 1;
        for (std::size_t i = 0; i < names.size(); ++i)
            take(names[i], f[v0 + i], static_cast<int>(k), static_cast<int>(l));
    }
}

// IBLADE = 3 with IFORCE = 1: NMODE modal-force cards (I5, 2F15.0): M,
// FEXCM(M) re, im; each mode once, any order (both parts blank: not given).
void CardReader::read_modal_force_cards()
{
    std::map<long long, int> seen;
    const std::string of = " of " + std::to_string(nmode_);
    for (int c = 0; c < nmode_; ++c) {
        const auto f = read("(I5,2F15.0)", "modal-force card " + std::to_string(c + 1) + of);
        const long long m = card_integer(f[0], "M", 1, nmode_, " (NMODE)", false);
        if (seen.count(m))
            throw nml::Error(f[0].pos,
                             "M = " + std::to_string(m) + " repeats the modal-force card of line " +
                                 std::to_string(seen[m]) +
                                 "; allowed one modal-force card per mode");
        seen[m] = static_cast<int>(next_);
        take_complex("FEXCM", f[1], f[2], static_cast<int>(m));
    }
}

// IBLADE = 3 (namelist/README.md): the strip-model card (4I5) NSTRIP, NMODE,
// NSCARD, NMCARD; NSTRIP strip cards (I5, 8F8.0); NMODE mode cards (I5,
// 2F10.0); with IFORCE = 1 NMODE modal-force cards (I5, 2F15.0); NSCARD shape
// cards (2I5, 2F15.0); NMCARD blade-mode cards (2I5, 2F10.0).
void CardReader::read_strip_cards()
{
    if (iblade_ != 3) return;
    const auto sm = read("(4I5)", "strip-model card");
    take("NSTRIP", sm[0]);
    take("NMODE", sm[1]);
    nstrip_ = static_cast<int>(card_integer(sm[0], "NSTRIP", 1, max_strips, "", false));
    nmode_ = static_cast<int>(card_integer(sm[1], "NMODE", 1, max_modes, "", false));
    const long long nscard =
        card_integer(sm[2], "NSCARD", 0, static_cast<long long>(nstrip_) * nmode_, "", true);
    const long long nmcard =
        card_integer(sm[3], "NMCARD", 0, static_cast<long long>(n_) * nmode_, "", true);
    read_indexed("(I5,8F8.0)", "strip", nstrip_, "J", nstrip_, nullptr, 0,
                 {"SDR", "SCHORD", "SRHO", "SSOVERC", "SSTAGGR", "SMACH", "SRFREQ", "SETA"});
    read_indexed("(I5,2F10.0)", "mode", nmode_, "M", nmode_, nullptr, 0, {"FMODE", "GMASS"});
    if (iforce_ == 1) read_modal_force_cards();
    read_indexed("(2I5,2F15.0)", "shape", nscard, "J", nstrip_, "M", nmode_, {"QMODE", "AMODE"});
    read_indexed("(2I5,2F10.0)", "blade-mode", nmcard, "K", n_, "M", nmode_, {"GAMMAM", "DPIM"});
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

}  // namespace

Case card_case(const std::vector<std::string>& lines, std::size_t control, const std::string& file,
               int number, const std::string& title, const Pos& where, const DeckOptions& options,
               std::size_t* next)
{
    CardReader rd(lines, control, file, number, title);
    CaseInput in;
    in.number = number;
    in.title = title;
    in.where = where;
    in.card_form = true;
    in.missing_at = where;
    try {
        rd.read_all(in);
    } catch (const DeckErrors& e) {
        throw DeckErrors(with_card(rd, e.errors), false);
    } catch (const nml::Error& e) {
        throw rd.on_card(e);
    }
    *next = rd.next();
    if (options.strict)
        for (const nml::Warning& w : rd.warnings()) in.errors.emplace_back(w.pos, w.message);
    try {
        Case c = build_case(in);
        if (!options.strict) c.warnings = rd.warnings();
        return c;
    } catch (const DeckErrors& e) {
        std::vector<nml::Error> out;
        for (const nml::Error& x : e.errors) {
            // The reader's own (strict warnings) carry their card already.
            const bool own = x.message.rfind("case " + std::to_string(number) + " (", 0) == 0;
            out.push_back(own ? x : rd.on_card(x));
        }
        throw DeckErrors(out, false);
    }
}

}  // namespace mistflut
