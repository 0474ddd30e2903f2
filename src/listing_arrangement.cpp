// Listing lines of the arrangement search (IARR = 1, arrangement.hpp;
// docs/theory.md §8.4): the INPUT lines of IARR and NARR, the note that the
// case's blades, eigenvalues and modes are those of the best arrangement, and
// the section ARRANGEMENT (search, as-given / best / worst, the distribution
// over NARR random arrangements, the blades by slot).
#include "listing_arrangement.hpp"

#include "listing.hpp"
#include "listing_sections.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mistflut {

using namespace listing_detail;

namespace {

// "(N-1)! = 5040" exactly while it fits in a long long, else "(N-1)! = 1.4E+43".
std::string count_text(int n)
{
    double f = 1.0;
    long long exact = 1;
    bool fits = true;
    for (int i = 2; i < n; ++i) {
        f *= i;
        if (fits && exact > 9000000000000000000LL / i) fits = false;
        if (fits) exact *= i;
    }
    return fits ? std::to_string(exact) : fortran_e(f, 9, 2);
}

std::string search_text(const Case& c, const ArrangementResult& a)
{
    std::string s = printf_string(
        "  ROTATING AN ARRANGEMENT CHANGES NO EIGENVALUE: SLOT 1 HOLDS DECK BLADE"
        " 1, SO THERE ARE (N-1)! = %s ARRANGEMENTS\n",
        count_text(c.nblade).c_str());
    if (a.exhaustive)
        return s +
            printf_string(
                   "  SEARCH: EXHAUSTIVE, EVERY ARRANGEMENT EVALUATED ((N-1)! <= %lld ARE"
                   " ENUMERATED): THE BEST AND THE WORST ARE PROVED\n",
                   max_exhaustive_arrangements);
    s += printf_string(
        "  SEARCH: SIMULATED ANNEALING ON SWAPS OF TWO SLOTS, %d RESTARTS FOR THE BEST"
        " AND %d FOR THE WORST, %d SWAPS EACH, ISEED = %lld\n",
        a.restarts, a.restarts, a.steps, c.iseed);
    s += printf_string(
        "          TEMPERATURE 0.3 TO 0.001 TIMES THE STD DEV OF THE RANDOM SAMPLE"
        " (GEOMETRIC); %lld ARRANGEMENTS EVALUATED\n",
        a.evaluations);
    s += "          BEST AND WORST ARE THE EXTREMES OF ALL ARRANGEMENTS EVALUATED (INCLUDING THE"
         " AS-GIVEN AND THE RANDOM SAMPLE), NOT PROVED\n";
    return s;
}

std::string least_row(const char* label, const LeastStable& l)
{
    return printf_string("  %-22s %s %s %5d\n", label, fortran_f(l.min_damping, 12, 6).c_str(),
                         fortran_f(l.freq_hz, 10, 3).c_str(), l.nd);
}

// IFORCE = 1: the sample's amplification factors AF = -score.
std::string af_distribution_text(const ArrangementResult& a)
{
    std::string s = printf_string(
        "    AMPLIFICATION FACTOR: MEAN %s   STD DEV %s   PERCENTILES  5: %s   50: %s   95: %s\n",
        fortran_f(-a.mean, 11, 6).c_str(), fortran_f(a.stddev, 11, 6).c_str(),
        fortran_f(-a.p95, 11, 6).c_str(), fortran_f(-a.p50, 11, 6).c_str(),
        fortran_f(-a.p05, 11, 6).c_str());
    return s +
        printf_string(
               "    RANDOM ARRANGEMENTS WITH A SMALLER AMPLIFICATION FACTOR THAN THE AS-GIVEN:"
               " %d OF %d\n",
               a.better_than_given, static_cast<int>(a.random_scores.size()));
}

std::string distribution_text(const Case& c, const ArrangementResult& a)
{
    std::string s = printf_string(
        "  NARR = %d RANDOM ARRANGEMENTS: SLOT 1 BLADE 1, SLOTS 2..N SHUFFLED"
        " (MT19937_64 PER SAMPLE, FISHER-YATES)\n",
        c.narr);
    if (c.iforce == 1) return s + af_distribution_text(a);
    s += printf_string("    MEAN %s   STD DEV %s   PERCENTILES  5: %s   50: %s   95: %s\n",
                       fortran_f(a.mean, 11, 6).c_str(), fortran_f(a.stddev, 11, 6).c_str(),
                       fortran_f(a.p05, 11, 6).c_str(), fortran_f(a.p50, 11, 6).c_str(),
                       fortran_f(a.p95, 11, 6).c_str());
    const int n = static_cast<int>(a.random_scores.size());
    if (a.unstable == 0)
        s += printf_string(
            "    PROBABILITY OF FLUTTER (MIN IM P < 0): 0 OF %d, AT MOST %s (UPPER END OF"
            " THE 95 %% WILSON SCORE INTERVAL)\n",
            n, fortran_e(a.flutter_upper, 10, 3).c_str());
    else
        s += printf_string(
            "    PROBABILITY OF FLUTTER (MIN IM P < 0): %d OF %d = %s, 95 %% WILSON SCORE"
            " INTERVAL %s TO %s\n",
            a.unstable, n, fortran_f(a.flutter_probability, 6, 4).c_str(),
            fortran_e(a.flutter_lower, 10, 3).c_str(), fortran_e(a.flutter_upper, 10, 3).c_str());
    s += printf_string(
        "    RANDOM ARRANGEMENTS WITH LARGER LEAST DAMPING THAN THE AS-GIVEN: %d OF %d\n",
        a.better_than_given, n);
    return s;
}

// IBLADE = 3: the blades by slot, a row per slot and blade mode (GAMMAM,
// the mode's frequency FMODE(M) sqrt(1 + GAMMAM), DPIM).
std::string modal_slot_table(const Case& c, const ArrangementResult& a)
{
    const std::size_t n = static_cast<std::size_t>(c.nblade);
    std::string s = "  BLADES BY SLOT (K: DECK BLADE NUMBER, M: BLADE MODE)\n";
    s += "     SLOT  K BEST     M   GAMMAM(K,M)   FREQUENCY HZ   DPIM(K,M)  K WORST\n";
    for (std::size_t k = 0; k < n; ++k)
        for (int m = 0; m < c.nmode; ++m) {
            const double g = c.gammam[m * n + k];
            s += printf_string("  %7zu %7d %5d %s %s %s %8d\n", k + 1, a.best[k] + 1, m + 1,
                               fortran_f(g, 13, 7).c_str(),
                               fortran_f(c.fmode[m] * std::sqrt(1.0 + g), 14, 3).c_str(),
                               fortran_f(c.dpim[m * n + k], 11, 6).c_str(), a.worst[k] + 1);
        }
    return s;
}

// The blades by slot: the best arrangement (c is the case in it) with its
// blades' inputs, and the worst's deck blades.
std::string slot_table(const Case& c, const ArrangementResult& a)
{
    if (c.iblade == 3) return modal_slot_table(c, a);
    std::string s = "  BLADES BY SLOT (K: DECK BLADE NUMBER)\n";
    s += "     SLOT  K BEST      GAMMA(K)   FREQUENCY HZ     DPI(K)    JRAT(K)  K WORST\n";
    for (int k = 0; k < c.nblade; ++k)
        s += printf_string("  %7d %7d %s %s %s %s %8d\n", k + 1, a.best[k] + 1,
                           fortran_f(c.gamma[k], 13, 7).c_str(),
                           fortran_f(c.fref_hz * std::sqrt(1.0 + c.gamma[k]), 14, 3).c_str(),
                           fortran_f(c.dpi[k], 10, 6).c_str(), fortran_f(c.jrat[k], 10, 6).c_str(),
                           a.worst[k] + 1);
    return s;
}

// IFORCE = 1: the objective, search, rows and distribution in the
// amplification factor AF = -score, with each arrangement's least damping.
std::string af_objective_text(const Case& c, const ArrangementResult& a)
{
    std::string s =
        "  OBJECTIVE: THE SMALLEST AMPLIFICATION FACTOR AF (LARGEST BLADE PEAK OVER THE"
        " TUNED PEAK, IFORCE = 1) OVER THE ARRANGEMENTS\n";
    s += search_text(c, a);
    s += "                          AMPLIFICATION FACTOR    MIN IM P    FREQ HZ    ND\n";
    auto row = [&](const char* label, double score, const LeastStable& l) {
        return printf_string("  %-22s %s     %s %s %5d\n", label, fortran_f(-score, 12, 6).c_str(),
                             fortran_f(l.min_damping, 12, 6).c_str(),
                             fortran_f(l.freq_hz, 10, 3).c_str(), l.nd);
    };
    s += row("AS GIVEN (DECK ORDER)", a.given_score, a.given_least);
    s += row(a.exhaustive ? "BEST (PROVED)" : "BEST FOUND", a.best_score, a.best_least);
    s += row(a.exhaustive ? "WORST (PROVED)" : "WORST FOUND", a.worst_score, a.worst_least);
    s += printf_string(
        "  AMPLIFICATION FACTOR: THE BEST LOWERS IT BY %s FROM THE AS-GIVEN; THE WORST"
        " RAISES IT BY %s\n",
        fortran_f(a.best_score - a.given_score, 11, 6).c_str(),
        fortran_f(a.given_score - a.worst_score, 11, 6).c_str());
    if (!a.random_scores.empty()) s += distribution_text(c, a);
    return s + slot_table(c, a);
}

}  // namespace

std::string arrangement_echo(const Case& c)
{
    if (c.iarr != 1) return "";
    const DeckVariable& iarr = *find_deck_variable("IARR");
    return printf_string("  %-8s %14d %-8s %s\n", "IARR", c.iarr, "",
                         choice_text(iarr, c.iarr).c_str()) +
        printf_string("  %-8s %14d %-8s %s\n", "NARR", c.narr, "",
                      find_deck_variable("NARR")->meaning);
}

std::string arrangement_note(const Case& c)
{
    if (c.arrangement.empty()) return "";
    return "\n THE BLADES, EIGENVALUES AND MODES OF THIS CASE ARE THOSE OF THE BEST ARRANGEMENT"
           " FOUND (IARR = 1): SLOT K HOLDS THE\n DECK BLADE NAMED IN SECTION ARRANGEMENT, BELOW."
           " THE INPUT ECHO IS THE DECK'S.\n";
}

std::string arrangement_section(const Case& c, const ArrangementResult& a)
{
    std::string s = heading("ARRANGEMENT OF THE GIVEN BLADES (IARR = 1)");
    if (c.iforce == 1) return s + af_objective_text(c, a);
    s += "  OBJECTIVE: THE LARGEST LEAST DAMPING MIN IM P OVER THE ARRANGEMENTS (IM P > 0 IS"
         " STABLE, P = -NU/(1+NU))\n";
    s += search_text(c, a);
    s += "                             MIN IM P    FREQ HZ    ND\n";
    s += least_row("AS GIVEN (DECK ORDER)", a.given_least);
    s += least_row(a.exhaustive ? "BEST (PROVED)" : "BEST FOUND", a.best_least);
    s += least_row(a.exhaustive ? "WORST (PROVED)" : "WORST FOUND", a.worst_least);
    s += printf_string(
        "  GAIN OF THE BEST OVER THE AS-GIVEN: %s IN MIN IM P; THE WORST LOSES %s\n",
        fortran_f(a.best_least.min_damping - a.given_least.min_damping, 11, 6).c_str(),
        fortran_f(a.given_least.min_damping - a.worst_least.min_damping, 11, 6).c_str());
    if (!a.random_scores.empty()) s += distribution_text(c, a);
    s += slot_table(c, a);
    return s;
}

}  // namespace mistflut
