// The printed listing, one section per routine in the order of the report's
// calculation procedure: input echo, blades, aerodynamic coefficients
// (Eqs. 3, 4, 13), shroud ring (Appendix B eq. 6 and the influence
// coefficients), eigenvalues (Appendix A Eq. 21), mode shapes, harmonic
// strengths, summary verdict. Widths are fixed; no line exceeds 132 columns.
#include "listing.hpp"

#include "listing_blade.hpp"

#include "failure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <utility>

namespace mistflut {

namespace {

constexpr double deg = 180.0 / pi;
constexpr int page_width = 132;

std::string printf_string(const char* format, ...)
{
    char buffer[512];
    va_list args;
    va_start(args, format);
    const int n = std::vsnprintf(buffer, sizeof buffer, format, args);
    va_end(args);
    return std::string(buffer, n < 0 ? 0 : std::min<int>(n, sizeof buffer - 1));
}

void check_finite(double v, const char* what)
{
    if (!std::isfinite(v))
        throw NumericalFailure(std::string("listing: ") + what + " is not finite");
}

// Right-justify s in w columns, asterisks when it does not fit (Fortran).
std::string fit(const std::string& s, int w)
{
    if (static_cast<int>(s.size()) > w) return std::string(w, '*');
    return std::string(w - s.size(), ' ') + s;
}

std::string rule(char c) { return std::string(page_width, c) + "\n"; }

std::string heading(const std::string& title)
{
    std::string s = "\n " + title + "\n ";
    s += std::string(title.size(), '-');
    return s + "\n";
}

std::string cf(cplx z, int w, int d)  // a complex value as two F fields
{
    return fortran_f(z.real(), w, d) + fortran_f(z.imag(), w, d);
}

int signed_nd(int r, int n) { return signed_nodal_diameter(r, n); }

}  // namespace

std::string fortran_f(double v, int w, int d)
{
    check_finite(v, "a value");
    const double half_unit = 0.5 * std::pow(10.0, -d);
    if (std::fabs(v) < half_unit) v = 0.0;
    return fit(printf_string("%.*f", d, v), w);
}

std::string fortran_e(double v, int w, int d)
{
    check_finite(v, "a value");
    if (v == 0.0) v = 0.0;  // no negative zero
    return fit(printf_string("%.*E", d, v), w);
}

std::string listing_banner(const std::string& version)
{
    std::string s = rule('=');
    s += " MISTFLUT " + version +
        "   BLADE TORSIONAL FLUTTER OF A MISTUNED ROTOR"
        " (SRINIVASAN, SRIDHAR, LABARRE, NASA CONTRACT NAS3-21603, 1980)\n";
    s += " AERODYNAMICS: SMITH'S SUBSONIC CASCADE THEORY.  SUPPORT: SHROUD RING ON AN ELASTIC"
         " FOUNDATION.  EIGENVALUES: LAPACK ZGEEV.\n";
    s += rule('=');
    return s;
}

// The deck's values as the case uses them; names, units and meanings from the
// table of deck variables (deck.hpp), so the echo says what the deck reference says.
static std::string input_echo(const Case& c)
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
    auto rv = [&](const char* name, double v) {
        line(name, fortran_e(v, 14, 6), row(name).unit, row(name).meaning);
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
                   (c.iconv ? " (not used: converged solution)" : ""));
            iv("ICONV", c.iconv,
               choice_text(row("ICONV"), c.iconv) +
                   (c.converged_by_option ? ", set by --converged" : ""));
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
    return s;
}

// What the reader let pass but doubts (deck.hpp Case::warnings), "LINE:COL:
// message", wrapped at the page width; empty when there is none.
static std::string warnings_section(const Case& c)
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

static std::string blade_table(const Case& c)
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
        s += printf_string("  %4d %s   %s      %s\n", ph.r, fortran_f(ph.beta * deg, 9, 4).c_str(),
                           fortran_e(ph.smith.legacy_indicator, 11, 2).c_str(),
                           d >= 0.0 ? fortran_e(d, 11, 2).c_str() : "  NOT COMPUTED");
        // without a converged solution (it failed) the indicator is the estimate
        if (!((d >= 0.0 ? d : ph.smith.legacy_indicator) > kLegacyWarn)) continue;
        if (line.size() > 100) {  // the phase list wraps within the 132-column page
            off += line + "\n";
            line.clear();
        }
        line += printf_string(" %d", ph.r);
    }
    if (!line.empty())
        s += printf_string(
            "  *** WARNING: LEGACY COEFFICIENTS MORE THAN %s OFF THE CONVERGED ONES"
            " (USE ICONV=1) AT PHASES R =\n%s%s\n",
            fortran_e(kLegacyWarn, 8, 1).c_str(), off.c_str(), line.c_str());
    return s;
}

static std::string coefficient_tables(const Case& c, const CaseResult& r)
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
                           fortran_f(r.resonance.beta_plus * deg, 10, 4).c_str(),
                           fortran_f(r.resonance.beta_minus * deg, 10, 4).c_str());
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
                               fortran_f(ph.beta * deg, 9, 4).c_str(), cf(k.cfa, 12, 6).c_str(),
                               cf(k.cma, 12, 6).c_str(), cf(k.cfq, 12, 6).c_str(),
                               cf(k.cmq, 12, 6).c_str(), flags.c_str());
        }
        if (c.iaero == 1 && !c.iconv) s += legacy_accuracy(c, r);
        if (c.iaero == 1 && c.iconv) {
            s += heading("ERROR ESTIMATES OF THE CONVERGED COEFFICIENTS (ABSOLUTE)");
            s += "     R  BETA DEG       CFA        CMA        CFQ        CMQ    TERMS  MODES\n";
            for (const PhaseResult& ph : r.phases) {
                const LeCoefficients& e = ph.smith.error;
                s += printf_string(
                    "  %4d %s  %s%s%s%s %6d %6d\n", ph.r, fortran_f(ph.beta * deg, 9, 4).c_str(),
                    fortran_e(std::abs(e.cfa), 11, 2).c_str(),
                    fortran_e(std::abs(e.cma), 11, 2).c_str(),
                    fortran_e(std::abs(e.cfq), 11, 2).c_str(),
                    fortran_e(std::abs(e.cmq), 11, 2).c_str(), ph.smith.terms, ph.smith.modes);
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
                               fortran_f(ph.beta * deg, 9, 4).c_str(), signed_nd(ph.r, c.nblade),
                               cf(ph.cm, 12, 6).c_str(), ph.cm.imag() > 0.0 ? '*' : ' ',
                               roots.c_str());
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

static std::string ring_section(const Case& c, const CaseResult& r)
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

static std::string eigen_section(const Case& c, const CaseResult& r)
{
    const int n = c.nblade;
    const std::vector<FlutterMode>& modes = r.eigen.modes;
    std::string s = heading("EIGENVALUES (APPENDIX A EQ. 21), ORDERED BY DAMPING IM P");
    s += "  P = (W^2 - W0^2)/W0^2 = -NU/(1+NU).  IM P > 0 STABLE (LOSS FACTOR), IM P < 0"
         " FLUTTER.\n";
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

static std::string summary(const Case& c, const CaseResult& r)
{
    std::string s = heading("SUMMARY");
    if (r.eigen.modes.empty()) return s;
    const FlutterMode& m = r.eigen.modes.front();
    int unstable = 0;
    for (const FlutterMode& x : r.eigen.modes) unstable += x.stable ? 0 : 1;
    s += printf_string(
        "  LEAST DAMPING IM P = %s AT %s HZ (P RE = %s), DOMINANT NODAL DIAMETER"
        " %d\n",
        fortran_f(m.p.imag(), 10, 6).c_str(), fortran_f(m.freq_hz, 10, 3).c_str(),
        fortran_f(m.p.real(), 10, 6).c_str(), m.nd);
    if (!m.harmonics.empty()) {
        // Nodal-diameter content: harmonics of at least 10 % of the largest,
        // wrapped at the page width.
        std::string line = "  NODAL DIAMETERS OF THAT MODE WITH STRENGTH >= 0.10:";
        for (int h = 0; h < c.nblade; ++h) {
            if (m.harmonics[h] < 0.1) continue;
            const std::string item = printf_string(" %d(%s)", signed_nd(h + 1, c.nblade),
                                                   fortran_f(m.harmonics[h], 4, 2).c_str());
            if (line.size() + item.size() > static_cast<std::size_t>(page_width)) {
                s += line + "\n";
                line = "     ";
            }
            line += item;
        }
        s += line + "\n";
    }
    // A swept case's verdict needs the sweep: studies_listing prints it.
    if (c.sweep.empty())
        s += printf_string("  VERDICT: %s (%d OF %d EIGENVALUES WITH IM P < 0)\n",
                           unstable ? "FLUTTER" : "STABLE", unstable,
                           static_cast<int>(r.eigen.modes.size()));
    return s;
}

std::string case_listing(const Case& c, const CaseResult& r)
{
    std::string s = "\n" + rule('=');
    std::string title = c.title;
    s += printf_string(" CASE %3d   %s\n", c.number, title.substr(0, page_width - 12).c_str());
    s += rule('=');
    s += input_echo(c);
    s += warnings_section(c);
    s += blade_table(c);
    s += bending_table(c);
    s += coefficient_tables(c, r);
    s += ring_section(c, r);
    s += eigen_section(c, r);
    s += summary(c, r);
    return s;
}

static std::string least_line(const char* label, const LeastStable& l)
{
    return printf_string("  %-28s MIN IM P = %s   FREQ HZ = %s   ND = %4d\n", label,
                         fortran_f(l.min_damping, 11, 6).c_str(),
                         fortran_f(l.freq_hz, 10, 3).c_str(), l.nd);
}

// What the sweep's search did and what it guarantees (sweep.hpp).
static std::string sweep_search_text(const Case& c, const SweepResult& sw)
{
    int count[4] = {0, 0, 0, 0};
    for (const SweepPoint& p : sw.points) ++count[static_cast<int>(p.kind)];
    const std::vector<double>& d = resonance_offsets();
    std::string s = printf_string("  %-93s %6s\n", "NODES OF THE SEARCH (NODE COLUMN)", "NODES");
    auto row = [&](const std::string& text, int n) {
        s += printf_string("    %-91s %6d\n", text.c_str(), n);
    };
    row(printf_string("G  NSWEEP = %d EQUALLY SPACED, SWFROM TO SWTO", c.nsweep), count[0]);
    if (sw.crossings.empty() && count[1] + count[2] == 0) {
        s += "    X, N  NONE: " + c.sweep +
            (c.iaero == 1 ? " DOES NOT MOVE THE EQ. (4) PHASES\n" : " (NO SMITH AERODYNAMICS)\n");
    } else {
        row("X  EQ. (4) BETA+ OR BETA- EQUALS A BLADE PHASE 2 PI R/N", count[1]);
        row(printf_string("N  EITHER SIDE OF AN X: EQ. (4) PHASE = 2 PI R/N +- D,"
                          " D = %.2E * 2^K RAD,"
                          " K = 0..%d",
                          d.front(), static_cast<int>(d.size()) - 1),
            count[2]);
    }
    row(printf_string("A  MIDPOINTS, %d ROUNDS: NEIGHBOURS DIFFER IN ND%s OR BY > 1/%.0f OF THE"
                      " DAMPING RANGE",
                      sw.rounds, c.nmc > 0 ? " (OFF: MEANS)" : "", 1.0 / refine_fraction),
        count[3]);
    s += printf_string("       (INTERVALS NOT HALVED BELOW (SWTO - SWFROM)/%.0f)\n",
                       1.0 / refine_min_width);
    s += "  GUARANTEED: EVERY SIGN CHANGE OF THE LEAST DAMPING BETWEEN NEIGHBOURING NODES IS A"
         " BOUNDARY, SO EVERY FLUTTER WINDOW\n"
         "  HOLDING A NODE IS FOUND, WHATEVER NSWEEP. NOT GUARANTEED: A WINDOW HOLDING NO NODE,"
         " I.E. BETWEEN TWO NEIGHBOURS OF ONE ND\n"
         "  AND NEARLY EQUAL DAMPING, AWAY FROM THE RESONANCE NODES (OR NARROWER THAN THE LEAST"
         " INTERVAL).\n";
    return s;
}

static std::string sweep_section(const Case& c, const SweepResult& sw)
{
    std::string s = heading("SWEEP OF " + c.sweep);
    if (c.nmc > 0) s += "  LEAST DAMPING IS THE MONTE CARLO MEAN AT EACH POINT\n";
    s += sweep_search_text(c, sw);
    s += "  FLAGS OF THE LEAST STABLE MODE'S PHASE: S SUBRESONANT ARC, R WITHIN 1 DEG OF A"
         " RESONANCE PHASE\n";
    s += "     POINT          VALUE     MIN IM P    FREQ HZ    ND  FLAGS  NODE\n";
    for (std::size_t i = 0; i < sw.points.size(); ++i) {
        const SweepPoint& p = sw.points[i];
        s += printf_string("  %8d %s %s %s %5d  %-5s  %c\n", static_cast<int>(i + 1),
                           fortran_e(p.value, 14, 6).c_str(),
                           fortran_f(p.least.min_damping, 12, 6).c_str(),
                           fortran_f(p.least.freq_hz, 10, 3).c_str(), p.least.nd, p.flags.c_str(),
                           node_letter(p.kind));
    }
    if (sw.boundaries.empty()) {
        s += "  NO FLUTTER BOUNDARY IN THE RANGE (THE LEAST DAMPING KEEPS ITS SIGN AT EVERY"
             " NODE)\n";
    } else {
        s += "  FLUTTER BOUNDARIES (LEAST DAMPING ZERO, TO 1E-6 IN " + c.sweep + ")\n";
        for (const Boundary& b : sw.boundaries)
            s += printf_string("    %s = %s   FREQ HZ = %s   ND = %4d\n", c.sweep.c_str(),
                               fortran_e(b.value, 15, 8).c_str(),
                               fortran_f(b.freq_hz, 10, 3).c_str(), b.nd);
    }
    return s;
}

// The SUMMARY's last line for a swept case: the verdict at the deck's own
// value, and how many boundaries the sweep found. SIGMAF enters only the
// Monte Carlo, so a SIGMAF sweep's verdict is that of the deck's own blades
// and its sweep values are Monte Carlo means: the text says so.
static std::string swept_verdict(const Case& c, const SweepResult& sw)
{
    const int u = sw.unstable_at_deck_value;
    const std::size_t nb = sw.boundaries.size();
    const bool sigmaf = c.sweep == "SIGMAF";
    std::string s = printf_string("  VERDICT: %s (%d OF %d EIGENVALUES WITH IM P < 0) ",
                                  u ? "FLUTTER" : "STABLE", u, sw.modes_at_deck_value);
    if (sigmaf)
        s += "OF THE DECK'S OWN BLADES (GAMMA) ONLY;\n";
    else
        s += printf_string("AT THE DECK'S OWN %s = %s ONLY;\n", c.sweep.c_str(),
                           fortran_e(sweep_value(c), 13, 6).c_str());
    s += printf_string(
        "           THE SWEEP OF %s FROM %s TO %s (BELOW%s) FINDS %d FLUTTER"
        " BOUNDAR%s\n",
        c.sweep.c_str(), fortran_e(c.swfrom, 13, 6).c_str(), fortran_e(c.swto, 13, 6).c_str(),
        sigmaf ? ", MONTE CARLO MEANS" : "", static_cast<int>(nb), nb == 1 ? "Y" : "IES");
    return s;
}

static std::string monte_carlo_section(const Case& c, const MonteCarloResult& m)
{
    std::string s = heading("MONTE CARLO MISTUNING");
    s += printf_string(
        "  NMC = %d SAMPLES, SIGMAF = %s (STD OF W_K/W0 - 1, NORMAL),"
        " ISEED = %lld\n",
        c.nmc, fortran_f(c.sigmaf, 10, 6).c_str(), c.iseed);
    s += "  GENERATOR: MT19937_64 PER SAMPLE, SEED SPLITMIX64(SPLITMIX64(ISEED)+SAMPLE),"
         " BOX-MULLER NORMALS\n";
    s += "  LEAST DAMPING MIN IM P OVER THE SAMPLES\n";
    s += printf_string("    MEAN %s   STD DEV %s   STD ERROR OF THE MEAN %s\n",
                       fortran_f(m.mean, 11, 6).c_str(), fortran_f(m.stddev, 11, 6).c_str(),
                       fortran_f(m.stderr_mean, 11, 6).c_str());
    s += printf_string(
        "    PERCENTILES  5: %s   50: %s   95: %s   (LINEAR BETWEEN ORDER"
        " STATISTICS)\n",
        fortran_f(m.p05, 11, 6).c_str(), fortran_f(m.p50, 11, 6).c_str(),
        fortran_f(m.p95, 11, 6).c_str());
    const int n = static_cast<int>(m.samples.size());
    if (m.unstable == 0)
        s += printf_string(
            "  PROBABILITY OF FLUTTER (MIN IM P < 0): 0 OF %d SAMPLES, AT MOST %s"
            " (UPPER END OF THE 95 %% WILSON SCORE INTERVAL)\n",
            n, fortran_e(m.flutter_interval.upper, 10, 3).c_str());
    else
        s += printf_string(
            "  PROBABILITY OF FLUTTER (MIN IM P < 0): %d OF %d SAMPLES = %s,"
            " 95 %% WILSON SCORE INTERVAL %s TO %s\n",
            m.unstable, n, fortran_f(m.flutter_probability, 6, 4).c_str(),
            fortran_e(m.flutter_interval.lower, 10, 3).c_str(),
            fortran_e(m.flutter_interval.upper, 10, 3).c_str());
    s += least_line("TUNED (GAMMA = 0)", m.tuned);
    return s;
}

std::string studies_listing(const Case& c, const Studies& st)
{
    std::string s;
    if (st.have_sweep) s += swept_verdict(c, st.sweep);
    if (st.have_monte_carlo) s += monte_carlo_section(c, st.monte_carlo);
    if (st.have_sweep) s += sweep_section(c, st.sweep);
    if (st.have_iterf) {
        const IterfResult& it = st.iterf;
        s += heading("FREQUENCY-CONSISTENT RING AND DAMPING (ITERF)");
        s += "     PASS   CHARACTERISATION HZ\n";
        for (std::size_t i = 0; i < it.history_hz.size(); ++i)
            s += printf_string("  %7d %s\n", static_cast<int>(i),
                               fortran_f(it.history_hz[i], 18, 6).c_str());
        s += least_line("ONE SHOT (AT FRING)", it.one_shot);
        s += least_line("CONSISTENT", least_stable(it.consistent));
        s += eigen_section(c, it.consistent);
    }
    return s;
}

}  // namespace mistflut
