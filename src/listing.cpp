// The printed listing, one section per routine in the order of the report's
// calculation procedure: input echo, blades, aerodynamic coefficients
// (Eqs. 3, 4, 13), shroud ring (Appendix B eq. 6 and the influence
// coefficients), eigenvalues (Appendix A Eq. 21), mode shapes, harmonic
// strengths, summary verdict. Widths are fixed; no line exceeds 132 columns.
#include "listing.hpp"
#include "listing_arrangement.hpp"
#include "listing_forced.hpp"

#include "listing_blade.hpp"

#include "failure.hpp"
#include "listing_sections.hpp"
#include "pk.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <utility>

namespace mistflut {

namespace listing_detail {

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

}  // namespace listing_detail

using namespace listing_detail;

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

std::string spread_f(double v, std::size_t n, int w, int d)
{
    if (n < 2) return printf_string("%*s", w, "UNDEFINED");
    return fortran_f(v, w, d);
}

std::string samples_text(long long n)
{
    return printf_string("%lld SAMPLE%s", n, n == 1 ? "" : "S");
}

std::string undefined_note(std::size_t n)
{
    return n < 2 ? " (" + samples_text(static_cast<long long>(n)) + ")" : "";
}

// The values of a switch the cases use, each once in case order, in the table's words
// (without their parenthesised variable lists), upper case, "; " between.
static std::string used_choices(const std::vector<Case>& cases, const char* name, int Case::*field)
{
    std::vector<int> seen;
    for (const Case& c : cases)
        if (std::find(seen.begin(), seen.end(), c.*field) == seen.end()) seen.push_back(c.*field);
    std::string s;
    for (int v : seen) {
        std::string words = choice_text(*find_deck_variable(name), v);
        const std::size_t list = words.find(" (");
        if (list != std::string::npos) words.resize(list);
        s += (s.empty() ? "" : "; ") + words;
    }
    for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return s.empty() ? "NONE" : s;
}

std::string listing_banner(const std::string& version, const std::vector<Case>& cases)
{
    const std::string aero = " AERODYNAMICS: " + used_choices(cases, "IAERO", &Case::iaero) + ".";
    const std::string rest = "  SUPPORT: " + used_choices(cases, "IMECH", &Case::imech) +
        ".  EIGENVALUES: LAPACK ZGEEV.\n";
    std::string s = rule('=');
    s += " MISTFLUT " + version +
        "   BLADE TORSIONAL FLUTTER OF A MISTUNED ROTOR"
        " (SRINIVASAN, SRIDHAR, LABARRE, NASA CONTRACT NAS3-21603, 1980)\n";
    const bool wrap = aero.size() + rest.size() - 1 > static_cast<std::size_t>(page_width);
    s += wrap ? aero + "\n" + rest.substr(1) : aero + rest;
    s += rule('=');
    return s;
}

// With NPK > 0 only some eigenvalues are frequency-consistent; the verdict's
// count says how many of each kind have Im p < 0 (": 1 OF 1 CONSISTENT, 1 OF
// 37 AT THE REPORT FORM"), so that a report-form root is not read as a
// consistent one. Empty otherwise.
static std::string consistent_split(const Case& c, const UnstableCount& n)
{
    if (c.ipk != 1 || pk_follows_every_mode(c)) return "";
    return printf_string(": %d OF %d CONSISTENT, %d OF %d AT THE REPORT FORM",
                         n.consistent_unstable, n.consistent, n.unstable - n.consistent_unstable,
                         n.modes - n.consistent);
}

// "VERDICT: FLUTTER (u OF m EIGENVALUES WITH IM P < 0[: the split])" of a
// case's SUMMARY and of a sweep's at the deck's own value.
static std::string verdict_text(const Case& c, const UnstableCount& n)
{
    return printf_string("  VERDICT: %s (%d OF %d EIGENVALUES WITH IM P < 0%s)",
                         n.unstable ? "FLUTTER" : "STABLE", n.unstable, n.modes,
                         consistent_split(c, n).c_str());
}

// The SUMMARY's note when the answer rests on legacy coefficients that are
// more than kLegacyWarn off the converged ones (the accuracy table's warning).
static std::string legacy_summary(const Case& c, const CaseResult& r)
{
    if (c.iaero != 1 || c.iconv) return "";
    int off = 0;
    double worst = 0.0;
    for (const PhaseResult& ph : r.phases)
        if (legacy_offset(ph) > kLegacyWarn) {
            ++off;
            worst = std::max(worst, legacy_offset(ph));
        }
    if (off == 0) return "";
    return printf_string(
        "  *** THIS ANSWER RESTS ON LEGACY COEFFICIENTS (NCOLL = %d) MORE THAN %s OFF THE\n"
        "      CONVERGED ONES AT %d OF %d PHASES (LARGEST %s): ICONV = 1 GIVES THE CONVERGED "
        "ANSWER\n",
        c.ncoll, fortran_e(kLegacyWarn, 8, 1).c_str(), off, static_cast<int>(r.phases.size()),
        fortran_e(worst, 9, 2).c_str());
}

static std::string summary(const Case& c, const CaseResult& r)
{
    std::string s = heading("SUMMARY");
    if (r.eigen.modes.empty()) return s;
    const FlutterMode& m = r.eigen.modes.front();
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
    if (c.sweep.empty()) s += verdict_text(c, unstable_count(r)) + "\n" + pk_verdict_caveat(c);
    return s + legacy_summary(c, r);
}

std::string case_listing(const Case& c, const CaseResult& r)
{
    std::string s = "\n" + rule('=');
    std::string title = c.title;
    s += printf_string(" CASE %3d   %s\n", c.number, title.substr(0, page_width - 12).c_str());
    s += rule('=');
    s += arrangement_note(c);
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
        s += "    X, N  NONE: " +
            (c.iaero != 1 ? c.sweep + " (NO SMITH AERODYNAMICS)\n"
                 : aerodynamic_sweep(c.sweep)
                 ? std::string("NO EQ. (4) PHASE MEETS A BLADE PHASE IN THE RANGE\n")
                 : c.sweep + " DOES NOT MOVE THE EQ. (4) PHASES\n");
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
    s += printf_string(
        "       (INTERVALS NOT HALVED BELOW (SWTO - SWFROM)/%.0f; NO X OR N NODE NEARER"
        " THAN THAT TO ANOTHER NODE)\n",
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
    if (c.ipk == 1 && !pk_follows_every_mode(c))
        s += printf_string(
            "  MIN IM P AT EACH POINT: THE LEAST STABLE OF ITS NPK = %d FREQUENCY-CONSISTENT"
            " MODES (REPORT-FORM ROOTS NOT COUNTED)\n",
            c.npk);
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
        s += "  FLUTTER BOUNDARIES (LEAST DAMPING ZERO; BRACKETED TO 5E-7, SO THE SIX DECIMALS ARE"
             " GOOD TO 1E-6 IN " +
            c.sweep + ")\n";
        for (const Boundary& b : sw.boundaries) {
            s += printf_string("    %s = %s   FREQ HZ = %s   ND = %4d\n", c.sweep.c_str(),
                               fortran_f(b.value, 15, 6).c_str(),
                               fortran_f(b.freq_hz, 10, 3).c_str(), b.nd);
            if (b.jump())
                s += printf_string(
                    "      A JUMP, NOT A ZERO: LEAST DAMPING %s AND %s AT THE ENDS OF ITS 5E-7"
                    " BRACKET\n      (THE LEAST STABLE FIXED POINT ENDS OR ANOTHER MODE TAKES"
                    " OVER THERE%s)\n",
                    fortran_f(b.below, 10, 6).c_str(), fortran_f(b.above, 10, 6).c_str(),
                    c.ipk == 1 && !pk_follows_every_mode(c)
                        ? "; NPK > 0 MAY NOT FOLLOW A MODE THAT FLUTTERS BEYOND IT:"
                          " NPK = 0 FOLLOWS EVERY MODE"
                        : "");
        }
    }
    return s;
}

// The SUMMARY's last line for a swept case: the verdict at the deck's own
// value (not "only" there: the next line gives the sweep's boundaries), and how
// many boundaries the sweep found. SIGMAF enters only the
// Monte Carlo, so a SIGMAF sweep's verdict is that of the deck's own blades
// and its sweep values are Monte Carlo means: the text says so.
static std::string swept_verdict(const Case& c, const SweepResult& sw)
{
    const std::size_t nb = sw.boundaries.size();
    const bool sigmaf = c.sweep == "SIGMAF";
    const std::string verdict = verdict_text(c, sw.at_deck_value);
    const std::string where = sigmaf ? std::string("OF THE DECK'S OWN BLADES (GAMMA);")
                                     : printf_string("AT THE DECK'S OWN %s = %s;", c.sweep.c_str(),
                                                     fortran_e(sweep_value(c), 13, 6).c_str());
    // The IPK = 1 split makes the line too long for the page: then two lines.
    const bool wrap = verdict.size() + 1 + where.size() > static_cast<std::size_t>(page_width);
    std::string s = verdict + (wrap ? "\n           " : " ") + where + "\n";
    s += printf_string(
        "           THE SWEEP OF %s FROM %s TO %s (BELOW%s) FINDS %d FLUTTER"
        " BOUNDAR%s\n",
        c.sweep.c_str(), fortran_e(c.swfrom, 13, 6).c_str(), fortran_e(c.swto, 13, 6).c_str(),
        sigmaf ? ", MONTE CARLO MEANS" : "", static_cast<int>(nb), nb == 1 ? "Y" : "IES");
    return s + pk_verdict_caveat(c);
}

static std::string monte_carlo_section(const Case& c, const MonteCarloResult& m)
{
    std::string s = heading("MONTE CARLO MISTUNING");
    s += printf_string(
        "  NMC = %s, SIGMAF = %s (STD OF W_K/W0 - 1, NORMAL),"
        " ISEED = %lld\n",
        samples_text(c.nmc).c_str(), fortran_f(c.sigmaf, 10, 6).c_str(), c.iseed);
    s += "  GENERATOR: MT19937_64 PER SAMPLE, SEED SPLITMIX64(SPLITMIX64(ISEED)+SAMPLE),"
         " BOX-MULLER NORMALS\n";
    s += "  LEAST DAMPING MIN IM P OVER THE SAMPLES\n";
    const std::size_t n_samples = m.samples.size();
    s += printf_string(
        "    MEAN %s   STD DEV %s   STD ERROR OF THE MEAN %s%s\n", fortran_f(m.mean, 11, 6).c_str(),
        spread_f(m.stddev, n_samples, 11, 6).c_str(),
        spread_f(m.stderr_mean, n_samples, 11, 6).c_str(), undefined_note(n_samples).c_str());
    s += printf_string(
        "    PERCENTILES  5: %s   50: %s   95: %s   (LINEAR BETWEEN ORDER"
        " STATISTICS)\n",
        fortran_f(m.p05, 11, 6).c_str(), fortran_f(m.p50, 11, 6).c_str(),
        fortran_f(m.p95, 11, 6).c_str());
    const int n = static_cast<int>(m.samples.size());
    if (m.unstable == 0)
        s += printf_string(
            "  PROBABILITY OF FLUTTER (MIN IM P < 0): 0 OF %s, AT MOST %s"
            " (UPPER END OF THE 95 %% WILSON SCORE INTERVAL)\n",
            samples_text(n).c_str(), fortran_e(m.flutter_interval.upper, 10, 3).c_str());
    else
        s += printf_string(
            "  PROBABILITY OF FLUTTER (MIN IM P < 0): %d OF %s = %s,"
            " 95 %% WILSON SCORE INTERVAL %s TO %s\n",
            m.unstable, samples_text(n).c_str(), fortran_f(m.flutter_probability, 6, 4).c_str(),
            fortran_e(m.flutter_interval.lower, 10, 3).c_str(),
            fortran_e(m.flutter_interval.upper, 10, 3).c_str());
    s += least_line("TUNED (GAMMA = 0)", m.tuned);
    return s;
}

std::string studies_listing(const Case& c, const Studies& st)
{
    std::string s;
    if (st.have_sweep) s += swept_verdict(c, st.sweep);
    if (st.have_arrangement) s += arrangement_section(c, st.arrangement);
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
    if (st.forced)
        s += forced_listing(c, *st.forced, st.have_monte_carlo ? &st.monte_carlo : nullptr);
    return s;
}

}  // namespace mistflut
