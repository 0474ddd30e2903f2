// The sections of one case's listing that case_listing (listing.cpp) strings
// together: INPUT echo, reader warnings, blades, aerodynamic coefficients
// (Eqs. 3, 4, 13), shroud ring, eigenvalues and mode shapes. Widths are fixed;
// no line exceeds 132 columns.
#include "listing_sections.hpp"

#include "listing.hpp"
#include "listing_blade.hpp"
#include "listing_arrangement.hpp"
#include "listing_forced.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace mistflut {
namespace listing_detail {

// The deck's values as the case uses them; names, units and meanings from the
// table of deck variables (deck.hpp), so the echo says what the deck reference says.
std::string input_echo(const Case& c)
{
    std::string s = heading("INPUT");
    auto row = [](const char* name) { return *find_deck_variable(name); };
    auto line = [&](const char* name, const std::string& value, const char* unit,
                    const std::string& meaning) {
        s += printf_string("  %-8s %s %-8s %s\n", name, value.c_str(), unit, meaning.c_str());
    };
    auto iv = [&](const char* name, long long v, const std::string& meaning) {
        line(name, printf_string("%14lld", v), "", meaning);
    };
    auto rv = [&](const char* name, double v) {  // a value from its rule says so
        const bool by_rule = std::count(c.by_rule.begin(), c.by_rule.end(), name) > 0;
        line(name, fortran_e(v, 14, 6), row(name).unit,
             row(name).meaning + (by_rule ? ", default: " + rule_value_text(row(name)) : ""));
    };
    auto choice = [&](const char* name, long long v) { iv(name, v, choice_text(row(name), v)); };
    iv("NBLADE", c.nblade, row("NBLADE").meaning);
    rv("FREF", c.fref_hz);
    s += blade_model_echo(c);
    choice("IAERO", c.iaero);
    if (c.iaero > 0) {
        if (c.iaero == 1) {
            rv("SOVERC", c.soverc);
            rv("STAGGR", c.staggr_deg);
            line("(XI)", fortran_e(90.0 - c.staggr_deg, 14, 6), "deg",
                 "chord to axial direction, 90 - STAGGR");
            rv("MACH", c.mach);
        }
        rv("RFREQ", c.rfreq);
        if (c.iaero != 2) rv("ETA", c.eta);
        rv("AMU", c.amu);
        if (c.iaero == 1) {
            iv("NCOLL", c.ncoll,
               std::string(row("NCOLL").meaning) +
                   (c.iconv ? " (not used: converged solution)" : "") +
                   (c.ncoll_by_option ? ", set by --ncoll" : ""));
            iv("ICONV", c.iconv,
               choice_text(row("ICONV"), c.iconv) +
                   (c.converged_by_option ? ", set by --converged" : "") +
                   (c.legacy_error && !c.iconv
                        ? ", with the converged solution beside it at every phase "
                          "(--legacy-error)"
                        : ""));
            if (c.iconv) rv("ATOL", c.atol);
        }
    }
    choice("IMECH", c.imech);
    if (c.imech == 1 || c.imech == 2) {
        const std::pair<const char*, double> ring[] = {{"EIRING", c.eiring}, {"RRING", c.rring},
                                                       {"RGYR", c.rgyr},     {"RMASS", c.rmass},
                                                       {"KSUPP", c.ksupp},   {"KBLADE", c.kblade}};
        for (const auto& r : ring) rv(r.first, r.second);
        rv("FRING", c.fring_hz);
        iv("NHARM", c.nharm, row("NHARM").meaning);
    }
    if (c.imech == 4)
        for (std::size_t nd = 0; nd < c.fnd.size(); ++nd)
            line(printf_string("FND(%d)", static_cast<int>(nd)).c_str(),
                 fortran_e(c.fnd[nd], 14, 6), "Hz",
                 nd == 0 ? std::string(row("FND").meaning)
                         : "tuned system frequency, " + std::to_string(nd) + " nodal diameters");
    iv("IVEC", c.ivec, row("IVEC").meaning);
    iv("NMC", c.nmc, row("NMC").meaning);
    rv("SIGMAF", c.sigmaf);
    iv("ISEED", c.iseed, row("ISEED").meaning);
    line("SWEEP", printf_string("%14s", c.sweep.empty() ? "' '" : ("'" + c.sweep + "'").c_str()),
         "", row("SWEEP").meaning);
    rv("SWFROM", c.swfrom);
    rv("SWTO", c.swto);
    iv("NSWEEP", c.nsweep, row("NSWEEP").meaning);
    iv("ITERF", c.iterf, row("ITERF").meaning);
    s += pk_echo(c);
    s += arrangement_echo(c);
    s += forced_echo(c);
    return s;
}

// What the reader let pass but doubts (deck.hpp Case::warnings), "LINE:COL:
// message", wrapped at the page width; empty when there is none.
std::string warnings_section(const Case& c)
{
    if (c.warnings.empty()) return "";
    std::string s = heading("WARNINGS");
    for (const nml::Warning& w : c.warnings) {
        std::string text = std::to_string(w.pos.line) + ":" + std::to_string(w.pos.col) + ": " +
            w.message;
        std::string indent = "  ";
        while (static_cast<int>(text.size() + indent.size()) > page_width) {
            std::size_t cut = text.rfind(' ', page_width - indent.size());
            if (cut == std::string::npos || cut == 0) cut = page_width - indent.size();
            s += indent + text.substr(0, cut) + "\n";
            text = text.substr(cut + (text[cut] == ' ' ? 1 : 0));
            indent = "      ";
        }
        s += indent + text + "\n";
    }
    return s;
}

std::string blade_table(const Case& c)
{
    std::string s = heading("BLADES");
    s += "     K      GAMMA(K)   FREQUENCY HZ     DPI(K)    JRAT(K)\n";
    for (int k = 0; k < c.nblade; ++k) {
        s += printf_string("  %4d %s %s %s %s\n", k + 1, fortran_f(c.gamma[k], 13, 7).c_str(),
                           fortran_f(c.fref_hz * std::sqrt(1.0 + c.gamma[k]), 14, 3).c_str(),
                           fortran_f(c.dpi[k], 10, 6).c_str(), fortran_f(c.jrat[k], 10, 6).c_str());
    }
    return s;
}

double legacy_offset(const PhaseResult& ph)
{
    // without a converged solution (it failed) the indicator is the estimate
    return ph.smith.legacy_difference >= 0.0 ? ph.smith.legacy_difference
                                             : ph.smith.legacy_indicator;
}

// The legacy (NCOLL) coefficients' accuracy, per phase: the NCOLL + 2 indicator and, where it
// was computed (--legacy-error, or the indicator above smith.hpp's kLegacySuspect), the
// difference to the converged coefficients; a warning names the phases more than
// kLegacyWarn off (by the indicator where the converged solution failed). Nothing when no
// phase needed (or was asked for) the converged solution.
static std::string legacy_accuracy(const Case& c, const CaseResult& r)
{
    bool any = false;
    for (const PhaseResult& ph : r.phases)
        any = any || ph.smith.legacy_difference >= 0.0 ||
            ph.smith.legacy_indicator > kLegacySuspect;
    if (!any) return "";
    std::string s = heading("ACCURACY OF THE LEGACY COEFFICIENTS (MAX ABSOLUTE DIFFERENCE)");
    s += printf_string("     R  BETA DEG  NCOLL VS NCOLL+2  VS CONVERGED (ATOL %s)\n",
                       fortran_e(c.atol, 8, 1).c_str());
    std::string off, line;
    for (const PhaseResult& ph : r.phases) {
        const double d = ph.smith.legacy_difference;
        s += printf_string("  %4d %s   %s      %s\n", ph.r,
                           fortran_f(ph.beta * deg_per_rad, 9, 4).c_str(),
                           fortran_e(ph.smith.legacy_indicator, 11, 2).c_str(),
                           d >= 0.0 ? fortran_e(d, 11, 2).c_str() : "  NOT COMPUTED");
        if (!(legacy_offset(ph) > kLegacyWarn)) continue;
        if (line.size() > 100) {  // the phase list wraps within the 132-column page
            off += line + "\n";
            line.clear();
        }
        line += printf_string(" %d", ph.r);
    }
    if (line.empty()) return s;
    const std::string warning = printf_string(
        "  *** WARNING: LEGACY COEFFICIENTS MORE THAN %s OFF THE CONVERGED ONES"
        " (USE ICONV=1) AT PHASES R =",
        fortran_e(kLegacyWarn, 8, 1).c_str());
    // the phases beside the warning when they fit on its line, else below it
    if (off.empty() && warning.size() + line.size() <= static_cast<std::size_t>(page_width))
        return s + warning + line + "\n";
    return s + warning + "\n" + off + line + "\n";
}

std::string coefficient_tables(const Case& c, const CaseResult& r)
{
    std::string s;
    if (c.iaero == 1) {
        s += heading("AERODYNAMIC COEFFICIENTS, SMITH'S THEORY, ABOUT THE LEADING EDGE");
        if (c.iconv)
            s += printf_string("  CONVERGED SOLUTION, TOLERANCE %s\n",
                               fortran_e(c.atol, 10, 2).c_str());
        else
            s += printf_string("  LEGACY SOLUTION, %d COLLOCATION POINTS\n", c.ncoll);
        s += printf_string("  ACOUSTIC RESONANCE (EQ. 4)  BETA+ = %s DEG   BETA- = %s DEG\n",
                           fortran_f(r.resonance.beta_plus * deg_per_rad, 10, 4).c_str(),
                           fortran_f(r.resonance.beta_minus * deg_per_rad, 10, 4).c_str());
        s += "  FLAGS: S SUBRESONANT ARC (NO ACOUSTIC MODE PROPAGATES), R WITHIN 1 DEG OF A"
             " RESONANCE PHASE\n";
    } else if (c.iaero == 3) {
        s += heading("AERODYNAMIC COEFFICIENTS, SUPPLIED, ABOUT THE LEADING EDGE");
    }
    if (c.iaero == 1 || c.iaero == 3) {
        s += "     R  BETA DEG        CFA RE      CFA IM      CMA RE      CMA IM"
             "      CFQ RE      CFQ IM      CMQ RE      CMQ IM  FLAGS\n";
        for (const PhaseResult& ph : r.phases) {
            const LeCoefficients& k = ph.smith.c;
            std::string flags;
            if (ph.subresonant) flags += 'S';
            if (ph.near_resonance) flags += 'R';
            s += printf_string("  %4d %s   %s%s%s%s  %s\n", ph.r,
                               fortran_f(ph.beta * deg_per_rad, 9, 4).c_str(),
                               cf(k.cfa, 12, 6).c_str(), cf(k.cma, 12, 6).c_str(),
                               cf(k.cfq, 12, 6).c_str(), cf(k.cmq, 12, 6).c_str(), flags.c_str());
        }
        if (c.iaero == 1 && !c.iconv) s += legacy_accuracy(c, r);
        if (c.iaero == 1 && c.iconv) {
            s += heading("ERROR ESTIMATES OF THE CONVERGED COEFFICIENTS (ABSOLUTE)");
            s += "     R  BETA DEG       CFA        CMA        CFQ        CMQ    TERMS  MODES\n";
            for (const PhaseResult& ph : r.phases) {
                const LeCoefficients& e = ph.smith.error;
                s += printf_string("  %4d %s  %s%s%s%s %6d %6d\n", ph.r,
                                   fortran_f(ph.beta * deg_per_rad, 9, 4).c_str(),
                                   fortran_e(std::abs(e.cfa), 11, 2).c_str(),
                                   fortran_e(std::abs(e.cma), 11, 2).c_str(),
                                   fortran_e(std::abs(e.cfq), 11, 2).c_str(),
                                   fortran_e(std::abs(e.cmq), 11, 2).c_str(), ph.smith.terms,
                                   ph.smith.modes);
            }
        }
    }
    if (c.iaero > 0) {
        if (c.iaero == 2)
            s += heading("MOMENT COEFFICIENT ABOUT THE ELASTIC AXIS, SUPPLIED (CMETA)");
        else
            s += heading(
                "MOMENT COEFFICIENT ABOUT THE ELASTIC AXIS (EQ. 13) AND INCIPIENT"
                " FLUTTER (EQ. 3)");
        if (c.iaero != 2)
            s += printf_string(
                "  ETA = %s.  * IM C_M > 0: THE TUNED BLADE ROW FLUTTERS AT"
                " THIS PHASE.  ETA ROOTS: AXES IN [0,1] WITH IM C_M = 0\n",
                fortran_f(c.eta, 6, 4).c_str());
        else
            s += "  * IM C_M > 0: THE TUNED BLADE ROW FLUTTERS AT THIS PHASE\n";
        s += "     R  BETA DEG   ND     C_M RE      C_M IM     ETA ROOTS\n";
        for (const PhaseResult& ph : r.phases) {
            std::string roots;
            for (double e : ph.flutter_axes) roots += fortran_f(e, 9, 5);
            s += printf_string("  %4d %s %4d %s %c%s\n", ph.r,
                               fortran_f(ph.beta * deg_per_rad, 9, 4).c_str(),
                               signed_nd(ph.r, c.nblade), cf(ph.cm, 12, 6).c_str(),
                               ph.cm.imag() > 0.0 ? '*' : ' ', roots.c_str());
        }
    }
    return s;
}

// IMECH = 4: the tuned system frequencies and the diagonal s_r of
// K0 a^s = E diag(s_r) E^-1 they give (docs/theory.md §5.8).
static std::string tuned_frequency_support_text(const Case& c)
{
    std::string s = heading("SUPPORT COMPLIANCE FROM TUNED SYSTEM FREQUENCIES (FND)");
    s += "  K0 A = E DIAG(S) E^-1, S = (FREF/FND)^2 - 1 FOR EACH NODAL DIAMETER\n";
    s += "     ND         FND HZ     (FND/FREF)^2        S\n";
    for (std::size_t nd = 0; nd < c.fnd.size(); ++nd) {
        const double ratio = c.fnd[nd] / c.fref_hz;
        s += printf_string("  %5d %s %s %s\n", static_cast<int>(nd),
                           fortran_f(c.fnd[nd], 14, 3).c_str(),
                           fortran_f(ratio * ratio, 16, 6).c_str(),
                           fortran_e(1.0 / (ratio * ratio) - 1.0, 15, 6).c_str());
    }
    return s;
}

std::string ring_section(const Case& c, const CaseResult& r)
{
    if (c.imech == 0) return "";
    std::string s;
    const int n = c.nblade;
    if (c.imech == 1 || c.imech == 2) {
        s += heading("SHROUD RING (APPENDIX B)");
        s += printf_string(
            "  %s, CHARACTERISED AT FRING = %s HZ\n",
            c.imech == 1 ? "REPORT'S DISCRETISATION (EQS. 24-30)" : "EXACT CONCENTRATED TORQUE",
            fortran_f(c.fring_hz, 12, 3).c_str());
        s += "  RING FREQUENCIES (EQ. 6)\n        N    FREQUENCY HZ\n";
        for (std::size_t h = 0; h < r.ring_hz.size(); ++h)
            s += printf_string("     %4d %s\n", static_cast<int>(h),
                               fortran_f(r.ring_hz[h], 15, 3).c_str());
    } else if (c.imech == 4) {
        s += tuned_frequency_support_text(c);
    } else {
        s += heading("SUPPORT COMPLIANCE, SUPPLIED (ASUP)");
    }
    // Properties the report states for the ring (equal diagonal, symmetric,
    // equal sub-diagonals), checked on the matrix actually used, relative to
    // its largest entry.
    const std::vector<double>& a = r.support;
    double scale = 0.0;
    for (double v : a) scale = std::max(scale, std::fabs(v));
    const InfluenceChecks chk = influence_checks(a, n);
    const double tol = 1e-12 * scale;
    auto yes = [&](double departure) { return departure <= tol ? "YES" : "NO"; };
    s += "  DIMENSIONLESS SUPPORT COMPLIANCE K0 A(1,L), FIRST ROW\n";
    for (int l = 0; l < n; ++l) {
        s += printf_string("     %4d %s%s", l + 1, fortran_e(a[l], 15, 6).c_str(),
                           (l % 4 == 3 || l == n - 1) ? "\n" : "   ");
    }
    s += printf_string("  IDENTICAL DIAGONAL: %s   SYMMETRIC: %s   IDENTICAL SUB-DIAGONALS: %s\n",
                       yes(chk.diagonal), yes(chk.symmetry), yes(chk.subdiagonal));
    return s;
}

// A note under the eigenvalue table when eigenvalues coincide (nu within
// 1e-9 of max(1, largest |nu|)): any combination of their modes is a mode, so
// the shapes listed and their ND are one choice (a tuned row without
// aerodynamics: standing waves of +ND and -ND; identical blades not coupled:
// any mix of them). No digits in its text (listcmp compares numbers).
std::string coincidence_note(const std::vector<FlutterMode>& modes)
{
    double scale = 1.0;
    for (const FlutterMode& m : modes) scale = std::max(scale, std::abs(m.nu));
    std::vector<char> shared(modes.size(), 0);
    for (std::size_t i = 0; i < modes.size(); ++i)
        for (std::size_t j = i + 1; j < modes.size(); ++j)
            if (std::abs(modes[i].nu - modes[j].nu) <= 1e-9 * scale) shared[i] = shared[j] = 1;
    const auto count = std::count(shared.begin(), shared.end(), 1);
    if (count == 0) return "";
    if (count == static_cast<long>(modes.size()) && modes.size() > 2 &&
        std::abs(modes.front().nu - modes.back().nu) <= 1e-9 * scale)
        return "  ALL EIGENVALUES COINCIDE: ANY SHAPE IS A MODE, SO THE SHAPES AND THE ND"
               " LISTED ARE ONE CHOICE, NOT A PROPERTY OF THE ROTOR.\n";
    return "  ROWS WITH THE SAME NU ARE ONE EIGENVALUE OF SEVERAL MODES (A TUNED ROW'S"
           " STANDING WAVES OF +ND AND -ND, OR\n"
           "  IDENTICAL BLADES NOT COUPLED): ANY COMBINATION OF THEM IS A MODE, SO THEIR"
           " SHAPES AND ND ARE ONE CHOICE.\n";
}

std::string eigen_section(const Case& c, const CaseResult& r)
{
    const int n = c.nblade;
    const std::vector<FlutterMode>& modes = r.eigen.modes;
    std::string s = heading("EIGENVALUES (APPENDIX A EQ. 21), ORDERED BY DAMPING IM P");
    s += "  P = (W^2 - W0^2)/W0^2 = -NU/(1+NU).  IM P > 0 STABLE, IM P < 0 FLUTTER; THE LOSS"
         " FACTOR OF A MODE IS IM(W^2)/RE(W^2).\n";
    s += pk_note(c);
    s += "  INDEX       NU RE        NU IM         P RE         P IM    FREQ HZ     LOG DEC"
         "  STATE      ND" +
        share_heading(c) + pk_heading(c) + "\n";
    for (std::size_t i = 0; i < modes.size(); ++i) {
        const FlutterMode& m = modes[i];
        s += printf_string(
            "  %5d %s%s%s%s %s %s  %-7s %4d%s%s\n", static_cast<int>(i + 1),
            fortran_f(m.nu.real(), 12, 6).c_str(), fortran_f(m.nu.imag(), 13, 6).c_str(),
            fortran_f(m.p.real(), 13, 6).c_str(), fortran_f(m.p.imag(), 13, 6).c_str(),
            fortran_f(m.freq_hz, 10, 3).c_str(), fortran_f(m.logdec, 11, 6).c_str(),
            m.stable ? "STABLE" : "FLUTTER", m.nd, share_columns(c, m).c_str(),
            pk_columns(c, m).c_str());
    }
    s += coincidence_note(modes);
    if (c.ivec > 0) {
        const std::size_t shown = c.ivec == 1 ? std::min<std::size_t>(1, modes.size())
                                              : modes.size();
        for (std::size_t i = 0; i < shown; ++i) {
            const FlutterMode& m = modes[i];
            if (m.shape.empty()) continue;
            s += heading(printf_string("MODE SHAPE %d, P = %s %s %sI, LARGEST COMPONENT 1 + 0I",
                                       static_cast<int>(i + 1), fortran_f(m.p.real(), 9, 6).c_str(),
                                       m.p.imag() < 0 ? "-" : "+",
                                       fortran_f(std::fabs(m.p.imag()), 8, 6).c_str()));
            if (c.iblade >= 2)
                s += bending_torsion_shape(c, m);
            else
                s += "   BLADE   AMPLITUDE   PHASE DEG         RE          IM\n";
            for (int k = 0; k < n && c.iblade == 1; ++k) {
                const cplx y = m.shape[k];
                const double ph = phase_degrees(y);
                s += printf_string("   %5d %s %s %s %s\n", k + 1,
                                   fortran_f(std::abs(y), 11, 6).c_str(),
                                   fortran_f(ph, 11, 4).c_str(), fortran_f(y.real(), 11, 6).c_str(),
                                   fortran_f(y.imag(), 11, 6).c_str());
            }
            s += "  HARMONIC STRENGTHS |U(R)| OF U = E^-1 Y, NORMALISED TO THE LARGEST\n";
            s += "       R    ND   STRENGTH\n";
            for (int h = 0; h < n && h < static_cast<int>(m.harmonics.size()); ++h)
                s += printf_string("   %5d %5d %s\n", h + 1, signed_nd(h + 1, n),
                                   fortran_f(m.harmonics[h], 10, 6).c_str());
        }
    }
    return s;
}

}  // namespace listing_detail
}  // namespace mistflut
