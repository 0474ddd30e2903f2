// Listing sections of the bending-torsion blade (listing_blade.hpp).
#include "listing_blade.hpp"

#include "flutter.hpp"
#include "listing.hpp"
#include "listing_sections.hpp"
#include "listing_strips.hpp"
#include "pk.hpp"

#include <cmath>
#include <cstdio>

namespace mistflut {

using listing_detail::heading;

namespace {

std::string field(const char* format, int i, const std::string& a = "", const std::string& b = "",
                  const std::string& c = "", const std::string& d = "")
{
    char buf[256];
    std::snprintf(buf, sizeof buf, format, i, a.c_str(), b.c_str(), c.c_str(), d.c_str());
    return buf;
}

}  // namespace

std::string blade_model_echo(const Case& c)
{
    if (c.iblade == 3) return strip_model_echo(c);
    if (c.iblade != 2) return "";
    auto row = [](const char* name) { return *find_deck_variable(name); };
    char buf[256];
    std::string s;
    std::snprintf(buf, sizeof buf, "  %-8s %14d %-8s %s\n", "IBLADE", c.iblade, "",
                  choice_text(row("IBLADE"), c.iblade).c_str());
    s += buf;
    const std::pair<const char*, double> reals[] = {
        {"FBEND", c.fbend_hz}, {"XALPHA", c.xalpha}, {"RALPHA", c.ralpha}};
    for (const auto& r : reals) {
        std::snprintf(buf, sizeof buf, "  %-8s %s %-8s %s\n", r.first,
                      fortran_e(r.second, 14, 6).c_str(), row(r.first).unit, row(r.first).meaning);
        s += buf;
    }
    return s;
}

std::string pk_echo(const Case& c)
{
    if (c.ipk != 1) return "";
    char buf[256];
    std::string s;
    std::snprintf(buf, sizeof buf, "  %-8s %14d %-8s %s\n", "IPK", c.ipk, "",
                  choice_text(*find_deck_variable("IPK"), c.ipk).c_str());
    s += buf;
    std::snprintf(buf, sizeof buf, "  %-8s %14d %-8s %s\n", "NPK", c.npk, "",
                  find_deck_variable("NPK")->meaning);
    return s + buf;
}

std::string bending_table(const Case& c)
{
    if (c.iblade == 3) return strip_tables(c);
    if (c.iblade != 2) return "";
    std::string s = heading("BLADE BENDING (IBLADE = 2)");
    s += "     K     GAMMAB(K)   FREQUENCY HZ    DPIB(K)\n";
    for (int k = 0; k < c.nblade; ++k)
        s += field("  %4d %s %s %s\n", k + 1, fortran_f(c.gammab[k], 13, 7),
                   fortran_f(c.fbend_hz * std::sqrt(1.0 + c.gammab[k]), 14, 3),
                   fortran_f(c.dpib[k], 10, 6));
    return s;
}

std::string share_heading(const Case& c)
{
    return c.iblade == 2 ? "    BEND    TORS" : participation_heading(c);
}

std::string share_columns(const Case& c, const FlutterMode& m)
{
    if (c.iblade == 3) return participation_columns(c, m);
    if (c.iblade != 2 || m.share.size() != 2) return "";
    return fortran_f(m.share[0], 8, 4) + fortran_f(m.share[1], 8, 4);
}

std::string bending_torsion_shape(const Case& c, const FlutterMode& m)
{
    if (c.iblade == 3) return modal_shape(c, m);
    const int n = c.nblade;
    std::string s =
        "   BLADE   H AMPLITUDE    H PHASE DEG   ALPHA AMPLITUDE  ALPHA PHASE DEG"
        "    (H = Q/C TOWARDS +Y, ALPHA NOSE-DOWN)\n";
    for (int k = 0; k < n; ++k) {
        const cplx h = m.shape[k], a = m.shape[n + k];
        s += field("   %5d %s %s %s %s\n", k + 1, fortran_f(std::abs(h), 13, 6),
                   fortran_f(phase_degrees(h), 14, 4), fortran_f(std::abs(a), 17, 6),
                   fortran_f(phase_degrees(a), 16, 4));
    }
    s += "  SHARES OF |Y|^2: BENDING " + fortran_f(m.share[0], 8, 6) + ", TORSION " +
        fortran_f(m.share[1], 8, 6) + "\n";
    return s;
}

std::string pk_heading(const Case& c) { return c.ipk == 1 ? "  ITER  RFREQ MODE" : ""; }

std::string pk_columns(const Case& c, const FlutterMode& m)
{
    if (c.ipk != 1) return "";
    if (m.pk_iterations == 0) return "     -            -";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%6d %s", m.pk_iterations,
                  fortran_f(m.rfreq_mode, 12, 7).c_str());
    return buf;
}

std::string pk_note(const Case& c)
{
    if (c.ipk != 1) return "";
    const std::string which = pk_follows_every_mode(c) ? "EVERY MODE"
                                                       : "THE " + std::to_string(c.npk) +
            " LEAST STABLE OF A SCREEN OF EVERY MODE (A TUNED ROW: AND OF THE\n  REPORT FORM)";
    const std::string s = "  IPK = 1: " + which +
        " MADE FREQUENCY-CONSISTENT (FLOW SPEED HELD,\n"
        "  COEFFICIENTS AT RFREQ MODE = RFREQ RE SQRT(1+P))";
    if (pk_follows_every_mode(c)) return s + ".\n";
    return s +
        "; - : REPORT FORM, WHOSE STATE IS NOT\n"
        "  A P-K ANSWER (THE MODE WAS NOT FOLLOWED; IT MAY SETTLE MORE OR LESS STABLE).\n";
}

std::string pk_verdict_caveat(const Case& c)
{
    if (c.ipk != 1 || pk_follows_every_mode(c)) return "";
    return "  (IPK = 1, NPK = " + std::to_string(c.npk) +
        ": EVERY MODE WAS SCREENED BY A LOOSE P-K ITERATION (LAM TO 1E-3) AND ONLY THE\n"
        "   SCREEN'S " +
        std::to_string(c.npk) +
        " LEAST STABLE FOLLOWED TO CONSISTENCY (A TUNED ROW: ALSO THE REPORT FORM'S); A\n"
        "   MODE THE SCREEN RANKS LOWER MAY STILL SETTLE LESS STABLE. NPK = 0 FOLLOWS EVERY\n"
        "   MODE.)\n";
}

}  // namespace mistflut
