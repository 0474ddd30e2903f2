// Pictures of the forced response (IFORCE = 1; docs/theory.md §8.3): every
// blade's response curve with the tuned rotor's, and with NMC > 0 the
// histogram of the samples' amplification factors with Whitehead's bound and
// the deck's own blades marked. Same script conventions as plots.cpp.
#include "forced_plots.hpp"

#include "plots_detail.hpp"
#include "tables.hpp"

namespace mistflut {

using namespace plots_detail;

namespace {

// Response curves: blade 1..N thin, blade 0 (the tuned travelling wave) thick.
const char* const forced_plot = R"GP(
fc = '%{PRE}forced.csv'
stats fc using "amp" nooutput prefix "FA"
if (check) {
    set print out.".check"
    print sprintf("records %d", FA_records)
    print sprintf("sum_amp %.17g", FA_sum)
    unset print
}
set title case_title.sprintf("\nForced response, engine order %d: %d blades and the tuned rotor (AF = %.4f)", %{EO}, %{NBLADE}, %{AF}) noenhanced
set xlabel "excitation frequency   [Hz]"
set ylabel "response amplitude per unit force / K0"
set logscale y
set key top left
set grid
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    plot for [k=1:%{NBLADE}] fc using "freq_hz":(column("blade") == k ? column("amp") : NaN) with lines lw 0.8 lc rgb "#7ea6e0" notitle, \
         fc using "freq_hz":(column("blade") == 0 ? column("amp") : NaN) with lines lw 2.5 lc rgb "#202020" title "tuned rotor", \
         NaN with lines lw 0.8 lc rgb "#7ea6e0" title "mistuned blades"
    unset output
}
)GP";

// Amplification factors of the Monte Carlo samples (rows 1..NMC), Whitehead's
// bound and the deck's own blades (row 0) marked.
const char* const amplification_plot = R"GP(
af = '%{PRE}amplification.csv'
bound = %{BOUND}
own = %{AF}
stats af using "af" nooutput prefix "ALL"
stats af using (column("sample") > 0 ? column("af") : NaN) nooutput prefix "AF"
if (check) {
    set print out.".check"
    print sprintf("records %d", ALL_records)
    print sprintf("sum_af %.17g", ALL_sum)
    unset print
}
nbin = (AF_records < 50) ? 10 : (AF_records < 1000) ? 25 : 50
lo = min(AF_min, own); hi = max(AF_max, max(own, bound))
w = (hi - lo > 0) ? (hi - lo) / nbin : 1e-3
bin(x) = lo + w * (floor((x - lo) / w) + 0.5)
set title case_title.sprintf("\nAmplification factor of %d mistuned samples", AF_records) noenhanced
set xlabel "amplification factor AF = largest blade peak / tuned peak"
set ylabel "samples"
set style fill solid 0.6 border lc rgb "#1f4e9c"
set boxwidth w * 0.95
set xrange [lo - 2 * w : hi + 2 * w]
set yrange [0:*]
set offsets 0, 0, graph 0.15, 0
set key top right
set arrow 1 from bound, graph 0 to bound, graph 1 nohead front dt 2 lw 2 lc rgb "#c00000"
set arrow 2 from own, graph 0 to own, graph 1 nohead front lw 2 lc rgb "#404040"
set label 1 sprintf("Whitehead (1 + sqrt N)/2 = %.4g", bound) at bound, graph 0.80 right offset char -0.5,0 front font ",9" tc rgb "#c00000"
set label 2 sprintf("deck's blades: %.4g", own) at own, graph 0.90 left offset char 0.5,0 front font ",9"
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    plot af using (column("sample") > 0 ? bin(column("af")) : NaN):(1) smooth freq with boxes lc rgb "#7ea6e0" title "samples"
    unset output
}
)GP";

}  // namespace

std::map<std::string, std::string> forced_plot_scripts(const Case& c, const ForcedStudy& st)
{
    const std::string pre = case_file_prefix(c.number);
    std::map<std::string, std::string> v = case_values(c);
    v["EO"] = std::to_string(c.eo);
    v["AF"] = number(st.deck.amp.af);
    v["BOUND"] = number(whitehead_bound(c.nblade));
    std::map<std::string, std::string> scripts;
    auto add = [&](const std::string& what, const std::string& description, const char* body) {
        v["NAME"] = pre + what;
        v["WHAT"] = description;
        scripts[pre + what + ".gp"] = fill(std::string(preamble) + body, v);
    };
    add("forced", "forced response curves of every blade and the tuned rotor", forced_plot);
    if (st.have_monte_carlo)
        add("amplification", "histogram of the amplification factor, Whitehead's bound",
            amplification_plot);
    return scripts;
}

}  // namespace mistflut
