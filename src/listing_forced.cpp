// FORCED RESPONSE listing sections and tables (listing_forced.hpp).
#include "listing_forced.hpp"

#include "listing_sections.hpp"

#include "failure.hpp"
#include "listing.hpp"
#include "tables.hpp"

#include <cmath>
#include <cstdio>

namespace mistflut {

using namespace listing_detail;

namespace {

std::string ff(double v, int w, int d)
{
    if (!std::isfinite(v)) throw NumericalFailure("listing: a forced-response value is not finite");
    return fortran_f(v, w, d);
}

std::string fe(double v, int w, int d)
{
    if (!std::isfinite(v)) throw NumericalFailure("listing: a forced-response value is not finite");
    return fortran_e(v, w, d);
}

std::string shape_text(const Case& c, const std::vector<cplx>& fshape)
{
    const char* names = c.iblade == 1 ? "FEXCA" : c.iblade == 2 ? "(FEXCH, FEXCA)" : "FEXCM";
    std::string s = std::string("  FORCE SHAPE ") + names + " =";
    for (const cplx& f : fshape) s += " (" + ff(f.real(), 10, 6) + "," + ff(f.imag(), 10, 6) + ")";
    return s + "\n";
}

// Frequency ratios w as Hz, six to a line after a label of 11 characters.
std::string hz_rows(const std::vector<double>& w, double fref_hz)
{
    std::string s;
    for (std::size_t i = 0; i < w.size(); ++i)
        s += (i > 0 && i % 6 == 0 ? "\n           " : "") + ff(w[i] * fref_hz, 12, 4);
    return s + "\n";
}

// IPK = 1, IBLADE = 3 with several strips: every strip's interpolation and
// the summed bound.
std::string strips_held_speed_text(const FrequencyLoads& l, double fref_hz)
{
    std::string s = printf_string(
        "  IPK = 1: FLOW SPEED HELD, (I - OMEGA^2 ABAR MBAR - ABAR ALOAD(OMEGA)) Y = ABAR F\n"
        "  SOLVED DIRECTLY (LU) AT EVERY FREQUENCY, ALOAD WITH SMITH'S COEFFICIENTS AT\n"
        "  LAM = OMEGA SRFREQ(J): EACH STRIP'S SHARE CHEBYSHEV-INTERPOLATED ON ITS OWN\n"
        "  PANELS (ENDS AT ITS ACOUSTIC RESONANCE CROSSINGS), THE %d STRIPS' SERIES\n"
        "  SUMMED; %d PHASE COEFFICIENT SETS COMPUTED\n",
        static_cast<int>(l.terms.size()), l.smith_phases);
    for (std::size_t j = 0; j < l.terms.size(); ++j) {
        const TermLoads& t = l.terms[j];
        s += printf_string(
            "  STRIP %2d: %d FREQUENCIES ON %d PANELS, ERROR <= %s OF ITS LARGEST "
            "LOAD\n",
            static_cast<int>(j + 1), static_cast<int>(t.nodes.size()),
            static_cast<int>(t.crossings.size() + 1), fe(t.bound, 9, 2).c_str());
        if (!t.crossings.empty()) s += "  CROSS HZ:" + hz_rows(t.crossings, fref_hz);
        s += "  NODES HZ:" + hz_rows(t.nodes, fref_hz);
    }
    s += printf_string(
        "  %s HZ TO %s HZ; INTERPOLATION ERROR <= %s OF THE LARGEST LOAD\n"
        "  (THE STRIPS' ERRORS SUMMED; %s)\n",
        ff(l.aload.lo() * fref_hz, 12, 4).c_str(), ff(l.aload.hi() * fref_hz, 12, 4).c_str(),
        fe(l.bound, 9, 2).c_str(),
        l.converged ? "EVERY STRIP'S WITHIN THE TOLERANCE 1E-6 OF ITS OWN"
                    : "A STRIP'S ABOVE THE TOLERANCE 1E-6 OF ITS OWN");
    return s + "  PEAKS NEAR THE POLES OF THE LOADS FROZEN AT 7 ANCHORS OF THE BAND";
}

// IPK = 1: the held-speed system, the interpolation nodes and the bound.
std::string held_speed_text(const FrequencyLoads& l, double fref_hz)
{
    if (l.terms.size() > 1) return strips_held_speed_text(l, fref_hz);
    std::string s =
        "  IPK = 1: FLOW SPEED HELD, (I - OMEGA^2 ABAR MBAR - ABAR ALOAD(OMEGA)) Y = ABAR F\n"
        "  SOLVED DIRECTLY (LU) AT EVERY FREQUENCY, ALOAD WITH SMITH'S COEFFICIENTS AT\n"
        "  LAM = OMEGA RFREQ, CHEBYSHEV-INTERPOLATED BETWEEN " +
        std::to_string(l.nodes.size()) + " EVALUATED FREQUENCIES ON " +
        std::to_string(l.aload.panels.size()) + " PANELS\n";
    if (!l.crossings.empty()) {
        s += "  PANELS END AT THE ACOUSTIC RESONANCE CROSSINGS HZ:";
        for (std::size_t i = 0; i < l.crossings.size(); ++i)
            s += (i > 0 && i % 6 == 0 ? "\n           " : "") + ff(l.crossings[i] * fref_hz, 12, 4);
        s += "\n";
    }
    s += printf_string("  %s HZ TO %s HZ; INTERPOLATION ERROR <= %s OF THE LARGEST LOAD (%s)\n",
                       ff(l.aload.lo() * fref_hz, 12, 4).c_str(),
                       ff(l.aload.hi() * fref_hz, 12, 4).c_str(), fe(l.bound, 9, 2).c_str(),
                       l.converged ? "WITHIN THE TOLERANCE 1E-6" : "ABOVE THE TOLERANCE 1E-6");
    s += "  NODES HZ:";
    for (std::size_t i = 0; i < l.nodes.size(); ++i)
        s += (i > 0 && i % 6 == 0 ? "\n           " : "") + ff(l.nodes[i] * fref_hz, 12, 4);
    return s + "\n  PEAKS NEAR THE POLES OF THE LOADS FROZEN AT 7 ANCHORS OF THE BAND";
}

// IPK = 1: the Im p of the consistent modes at the largest and the tuned peak.
std::string damping_text(bool settled, double damping)
{
    return settled ? fe(damping, 11, 4) : std::string("(DID NOT SETTLE)");
}

std::string peak_modes_text(const ForcedResult& r)
{
    return printf_string(
        "  CONSISTENT MODE NEAREST A PEAK (LOADS FROZEN AT ITS FREQUENCY): IM P = %s AT THE\n"
        "  LARGEST PEAK, %s AT THE TUNED PEAK\n",
        damping_text(r.amp.peak_mode, r.amp.peak_damping).c_str(),
        damping_text(r.tuned.mode.settled, r.tuned.mode.damping).c_str());
}

std::string deck_section(const Case& c, const ForcedResult& r)
{
    std::string s = heading("FORCED RESPONSE");
    const double beta = 360.0 * c.eo / c.nblade;
    s += printf_string(
        "  ENGINE ORDER EO = %d, BLADE K FORCED WITH EXP(I K BETA_EO), BETA_EO = %s DEG\n", c.eo,
        ff(beta, 11, 6).c_str());
    s += shape_text(c, r.rotor.fshape);
    if (r.loads)
        s += held_speed_text(*r.loads, c.fref_hz);
    else
        s += "  (I - OMEGA^2 Z) Y = ABAR F WITH THE EIGENPROBLEM'S Z (REPORT FORM), FROM ONE\n"
             "  EIGEN-DECOMPOSITION (LEFT AND RIGHT VECTORS)";
    s += "; AMPLITUDE |Y_K| PER UNIT FORCE / ";
    s += c.iblade == 3 ? "(GMASS(1) W0^2),\n  |Y_K| THE 2-NORM OF BLADE K'S MODAL COORDINATES\n"
                       : "K0\n";
    s += printf_string(
        "  BAND %s HZ TO %s HZ (%s); PEAKS LOCATED TO 1E-8 RELATIVE, NOT SAMPLED\n",
        ff(r.band.lo * c.fref_hz, 12, 4).c_str(), ff(r.band.hi * c.fref_hz, 12, 4).c_str(),
        c.frfrom_hz > 0.0 || c.frto_hz > 0.0 ? "FRFROM, FRTO" : "ALL POLES -5 % TO +5 %");
    s += "   BLADE   PEAK AMPLITUDE    FREQUENCY HZ   PHASE DEG   PEAK/TUNED\n";
    const double tuned = r.tuned.peak.amp;
    for (int k = 0; k < c.nblade; ++k) {
        const BladePeak& p = r.peaks[k];
        s += printf_string("  %6d   %s  %s  %s   %s\n", k + 1, fe(p.amp, 14, 6).c_str(),
                           ff(p.omega * c.fref_hz, 14, 6).c_str(),
                           ff(blade_phase_deg(r.rotor, k, p.omega), 10, 3).c_str(),
                           ff(p.amp / tuned, 10, 6).c_str());
    }
    int at_end = 0;  // blades whose largest amplitude is at a band end: no resonance peak there
    for (const BladePeak& p : r.peaks)
        at_end += std::fabs(p.omega - r.band.lo) <= 1e-12 * r.band.lo ||
            std::fabs(p.omega - r.band.hi) <= 1e-12 * r.band.hi;
    if (at_end > 0)
        s += printf_string(
            "  *** %d OF %d BLADES' LARGEST AMPLITUDE IS AT AN END OF THE BAND, NOT AT A RESONANCE"
            " PEAK:\n      THEIR PEAK MAY LIE OUTSIDE IT (WIDEN FRFROM, FRTO); AF BELOW IS THEN"
            " A LOWER BOUND\n",
            at_end, c.nblade);
    s += printf_string("  TUNED (EVERY BLADE THE REFERENCE BLADE, %s): PEAK %s AT %s HZ\n",
                       r.tuned.travelling_wave ? "THE EXCITED TRAVELLING WAVE" : "WHOLE ROTOR",
                       fe(tuned, 14, 6).c_str(), ff(r.tuned.peak.omega * c.fref_hz, 14, 6).c_str());
    s += printf_string(
        "  AMPLIFICATION FACTOR AF = LARGEST BLADE PEAK / TUNED PEAK = %s (BLADE %d AT %s HZ)\n",
        ff(r.amp.af, 10, 6).c_str(), r.amp.blade, ff(r.amp.freq_hz, 14, 6).c_str());
    const double bound = whitehead_bound(c.nblade);
    s += printf_string("  WHITEHEAD'S BOUND (1 + SQRT N)/2 = %s, AF / BOUND = %s\n",
                       ff(bound, 10, 6).c_str(), ff(r.amp.af / bound, 8, 4).c_str());
    if (r.loads) s += peak_modes_text(r);
    return s;
}

std::string monte_carlo_section(const Case& c, const ForcedMonteCarlo& m)
{
    std::string s = heading("FORCED RESPONSE MONTE CARLO");
    s += printf_string(
        "  NMC = %s, SIGMAF = %s, ISEED = %lld (THE STREAMS OF THE MONTE CARLO"
        " MISTUNING)\n",
        samples_text(c.nmc).c_str(), ff(c.sigmaf, 10, 6).c_str(), c.iseed);
    s += printf_string("  AMPLIFICATION FACTOR: MEAN %s   STD DEV %s%s\n",
                       ff(m.mean, 10, 6).c_str(),
                       spread_f(m.stddev, m.samples.size(), 10, 6).c_str(),
                       undefined_note(m.samples.size()).c_str());
    for (const PercentileEstimate& p : m.percentiles) {
        const bool lo = std::isfinite(p.interval.lower), hi = std::isfinite(p.interval.upper);
        const std::string range = lo && hi ? ff(p.interval.lower, 10, 6) + " TO " +
                ff(p.interval.upper, 10, 6) + " (ORDER STATISTICS)"
            : lo ? "ABOVE " + ff(p.interval.lower, 10, 6) + " (TOO FEW SAMPLES FOR AN UPPER END)"
            : hi ? "BELOW " + ff(p.interval.upper, 10, 6) + " (TOO FEW SAMPLES FOR A LOWER END)"
                 : "NONE (TOO FEW SAMPLES FOR EITHER END)";
        s += printf_string("    PERCENTILE %2d: %s   95 %% INTERVAL %s\n",
                           static_cast<int>(std::lround(100 * p.q)), ff(p.value, 10, 6).c_str(),
                           range.c_str());
    }
    const Amplification& big = m.samples[m.largest - 1];
    s += printf_string("    LARGEST %s (SAMPLE %d, BLADE %d AT %s HZ), AF / BOUND = %s\n",
                       ff(big.af, 10, 6).c_str(), m.largest, big.blade,
                       ff(big.freq_hz, 14, 6).c_str(),
                       ff(big.af / whitehead_bound(c.nblade), 8, 4).c_str());
    s += printf_string(
        "  PROBABILITY OF AF > AFLIM = %s: %lld OF %s = %s, 95 %% WILSON SCORE"
        " INTERVAL %s TO %s\n",
        ff(c.aflim, 8, 4).c_str(), m.exceeding, samples_text(c.nmc).c_str(),
        ff(m.exceed_probability, 6, 4).c_str(), fe(m.exceed_interval.lower, 10, 3).c_str(),
        fe(m.exceed_interval.upper, 10, 3).c_str());
    return s;
}

std::string worst_section(const Case& c, const WorstCase& w)
{
    static const char* const start_names[] = {"ALTERNATING",     "SEEDED RANDOM 1",
                                              "SEEDED RANDOM 2", "MONTE CARLO WORST",
                                              "MONTE CARLO 2ND", "MONTE CARLO 3RD"};
    std::string s = heading("WORST-CASE MISTUNING (IWORST)");
    s += printf_string(
        "  MAXIMUM AF OVER |W_K/W0 - 1| <= SIGMAF = %s: COMPASS SEARCH FROM THE %s START,"
        " %d EVALUATIONS\n",
        ff(c.sigmaf, 10, 6).c_str(), start_names[w.start], w.evaluations);
    const double bound = whitehead_bound(c.nblade);
    s += printf_string("  AF = %s (BLADE %d AT %s HZ), AF / BOUND = %s\n",
                       ff(w.amp.af, 10, 6).c_str(), w.amp.blade, ff(w.amp.freq_hz, 14, 6).c_str(),
                       ff(w.amp.af / bound, 8, 4).c_str());
    s += "  PATTERN W_K/W0 - 1:\n";
    for (int k = 0; k < c.nblade; ++k)
        s += printf_string("%s%4d %s", k % 6 == 0 ? "  " : "   ", k + 1,
                           ff(w.deviation[k], 10, 6).c_str()) +
            (k % 6 == 5 || k + 1 == c.nblade ? "\n" : "");
    return s;
}

std::string num(double v)
{
    if (!std::isfinite(v)) throw NumericalFailure("tables: a value is not finite");
    if (v == 0.0) v = 0.0;
    char b[40];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

}  // namespace

std::string forced_echo(const Case& c)
{
    if (c.iforce != 1) return "";
    std::string s;
    auto line = [&](const char* name, const std::string& value) {
        const DeckVariable& v = *find_deck_variable(name);
        s += printf_string("  %-8s %s %-8s %s\n", name, value.c_str(), v.unit, v.meaning);
    };
    auto iv = [&](const char* name, long long v) { line(name, printf_string("%14lld", v)); };
    auto cv = [&](const char* name, cplx z) {
        line(name, "(" + fe(z.real(), 13, 6) + "," + fe(z.imag(), 13, 6) + ")");
    };
    iv("IFORCE", c.iforce);
    iv("EO", c.eo);
    if (c.iblade == 2) cv("FEXCH", c.fexch);
    if (c.iblade <= 2) cv("FEXCA", c.fexca);
    for (std::size_t m = 0; c.iblade == 3 && m < c.fexcm.size(); ++m) {
        const DeckVariable& v = *find_deck_variable("FEXCM");
        const std::string name = "FEXCM(" + std::to_string(m + 1) + ")";
        s += printf_string("  %-8s (%s,%s) %-8s %s\n", name.c_str(),
                           fe(c.fexcm[m].real(), 13, 6).c_str(),
                           fe(c.fexcm[m].imag(), 13, 6).c_str(), v.unit, v.meaning);
    }
    if (c.frfrom_hz > 0.0) line("FRFROM", fe(c.frfrom_hz, 14, 6));
    if (c.frto_hz > 0.0) line("FRTO", fe(c.frto_hz, 14, 6));
    iv("NFRF", c.nfrf);
    iv("IWORST", c.iworst);
    if (c.nmc > 0) line("AFLIM", fe(c.aflim, 14, 6));
    return s;
}

// A forced response of a rotor that flutters solves the equations but is no
// steady state (the free unstable mode grows without the excitation): said
// for the deck, and counted for the Monte Carlo from the flutter Monte Carlo
// of the same samples.
std::string flutter_caveat(const ForcedStudy& st, const MonteCarloResult* flutter_mc)
{
    std::string s;
    if (st.least_damping < 0.0)
        s += printf_string(
            "  THE ROTOR FLUTTERS (LEAST IM P = %s < 0): ITS FORCED RESPONSE HAS NO STEADY STATE;"
            " AF IS THAT OF THE EQUATIONS ONLY\n",
            fe(st.least_damping, 12, 4).c_str());
    if (!st.have_monte_carlo || !flutter_mc) return s;
    const int fluttering = flutter_mc->unstable;
    if (fluttering > 0)
        s += printf_string(
            "  %d OF %d MONTE CARLO SAMPLES FLUTTER (FLUTTER MONTE CARLO, SAME STREAMS): THEIR AF"
            " IS NO STEADY-STATE AMPLIFICATION\n",
            fluttering, static_cast<int>(flutter_mc->samples.size()));
    return s;
}

// IPK = 1: a peak on a consistent mode that flutters has no steady state; one
// on a nearly neutral mode (Im p below neutral_fraction of the tuned peak's)
// is about the modal force over 2 Im Omega, so its AF is that damping's. Said
// for the deck's largest peak and counted for the Monte Carlo samples.
std::string peak_mode_caveat(const ForcedStudy& st)
{
    const ForcedResult& r = st.deck;
    if (!r.loads || !r.tuned.mode.settled) return "";
    const double neutral = neutral_fraction * r.tuned.mode.damping;
    std::string s;
    if (r.amp.peak_mode && r.amp.peak_damping < 0.0)
        s += "  THE LARGEST PEAK IS ON A CONSISTENT MODE THAT FLUTTERS (IM P < 0): NO STEADY "
             "STATE;\n"
             "  AF IS THAT OF THE EQUATIONS ONLY\n";
    else if (r.amp.peak_mode && r.amp.peak_damping < neutral)
        s += printf_string(
            "  THE LARGEST PEAK IS ON A NEARLY NEUTRAL CONSISTENT MODE (IM P < %s OF THE TUNED\n"
            "  PEAK'S): THE PEAK IS ABOUT ITS MODAL FORCE / (2 IM OMEGA), AF IS GOVERNED BY IT\n",
            ff(neutral_fraction, 4, 2).c_str());
    if (!st.have_monte_carlo) return s;
    int flutter = 0, near = 0, unsettled = 0, least = 0;
    const std::vector<Amplification>& m = st.monte_carlo.samples;
    for (std::size_t i = 0; i < m.size(); ++i) {
        if (!m[i].peak_mode) {
            ++unsettled;
            continue;
        }
        flutter += m[i].peak_damping < 0.0 ? 1 : 0;
        near += m[i].peak_damping >= 0.0 && m[i].peak_damping < neutral ? 1 : 0;
        if (least == 0 || m[i].peak_damping < m[least - 1].peak_damping)
            least = static_cast<int>(i) + 1;
    }
    const int n = static_cast<int>(m.size());
    s += printf_string(
        "  IPK = 1, MONTE CARLO: %d OF %d SAMPLES PEAK ON A CONSISTENT MODE THAT FLUTTERS (NO\n"
        "  STEADY STATE), %d ON A NEARLY NEUTRAL ONE (0 <= IM P < %s OF THE TUNED PEAK'S: AF\n"
        "  GOVERNED BY THAT DAMPING), %d DID NOT SETTLE",
        flutter, n, near, ff(neutral_fraction, 4, 2).c_str(), unsettled);
    if (least > 0)
        s += printf_string("; LEAST IM P %s (SAMPLE %d, AF %s)",
                           fe(m[least - 1].peak_damping, 11, 4).c_str(), least,
                           ff(m[least - 1].af, 10, 4).c_str());
    return s + "\n";
}

std::string forced_listing(const Case& c, const ForcedStudy& st, const MonteCarloResult* flutter_mc)
{
    std::string s = deck_section(c, st.deck);
    if (st.have_monte_carlo) s += monte_carlo_section(c, st.monte_carlo);
    s += flutter_caveat(st, flutter_mc);
    s += peak_mode_caveat(st);
    if (st.have_worst) s += worst_section(c, st.worst);
    return s;
}

std::map<std::string, std::string> forced_tables(const Case& c, const ForcedStudy& st)
{
    std::map<std::string, std::string> files;
    const std::string pre = case_file_prefix(c.number);
    const ForcedResult& r = st.deck;
    std::string& s = files[pre + "forced.csv"];
    s = "freq_hz,blade,amp,phase_deg\n";
    for (int k = 0; k <= c.nblade; ++k) {
        const ModalResponse& m = k == 0 ? r.tuned.wave : r.rotor;
        const int blade = k == 0 ? 0 : k - 1;
        for (double f : r.curve_hz) {
            const double omega = f / c.fref_hz;
            s += num(f) + "," + std::to_string(k) + "," + num(blade_amplitude(m, blade, omega)) +
                "," + num(blade_phase_deg(m, blade, omega)) + "\n";
        }
    }
    std::string& a = files[pre + "amplification.csv"];
    a = "sample,af,blade,freq_hz\n";
    auto row = [&](int i, const Amplification& x) {
        a += std::to_string(i) + "," + num(x.af) + "," + std::to_string(x.blade) + "," +
            num(x.freq_hz) + "\n";
    };
    row(0, r.amp);
    if (st.have_monte_carlo)
        for (std::size_t i = 0; i < st.monte_carlo.samples.size(); ++i)
            row(static_cast<int>(i) + 1, st.monte_carlo.samples[i]);
    return files;
}

}  // namespace mistflut
