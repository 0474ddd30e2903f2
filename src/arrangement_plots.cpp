// Picture of the arrangement search (plots.hpp arrangement_plot_scripts;
// docs/theory.md §8.4): the histogram of the least damping (IFORCE = 1: the
// amplification factor) of the NARR random arrangements, with the as-given,
// the best and the worst arrangement and the flutter boundary (zero; AF: 1,
// the tuned peak) marked. The sample is written into the script as a
// gnuplot data block (it is no CSV table of docs/deck.md); same script
// conventions as plots.cpp.
#include "plots.hpp"
#include "plots_detail.hpp"
#include "tables.hpp"

namespace mistflut {

using namespace plots_detail;

namespace {

const char* const arrangement_plot = R"GP(
$sample << EOD
%{SAMPLE}EOD
given = %{GIVEN}; best = %{BEST}; worst = %{WORST}
stats $sample using 1 nooutput prefix "AR"
if (check) {
    set print out.".check"
    print sprintf("records %d", AR_records)
    print sprintf("sum_damping %.17g", AR_sum)
    unset print
}
nbin = (AR_records < 50) ? 10 : (AR_records < 1000) ? 25 : 50
lo = min(min(AR_min, worst), min(%{BOUNDARY}, min(best, given))); hi = max(max(AR_max, best), max(%{BOUNDARY}, max(worst, given)))
w = (hi - lo > 0) ? (hi - lo) / nbin : 1e-4
bin(x) = lo + w * (floor((x - lo) / w) + 0.5)
set title case_title.sprintf("\n%{QUANTITY} of %d random arrangements of the given blades", AR_records) noenhanced
set xlabel "%{XLABEL}"
set ylabel "arrangements"
set style fill solid 0.6 border lc rgb "#1f4e9c"
set boxwidth w * 0.95
set xrange [lo - 2 * w : hi + 2 * w]
set yrange [0:*]
set offsets 0, 0, graph 0.25, 0
unset key
set arrow 1 from %{BOUNDARY}, graph 0 to %{BOUNDARY}, graph 1 nohead front dt 2 lw 2 lc rgb "#c00000"
set arrow 2 from given, graph 0 to given, graph 1 nohead front lw 2 lc rgb "#404040"
set arrow 3 from best, graph 0 to best, graph 1 nohead front lw 2 lc rgb "#2a8a2a"
set arrow 4 from worst, graph 0 to worst, graph 1 nohead front lw 2 lc rgb "#b05a00"
set label 1 "%{BOUNDLABEL}" at %{BOUNDARY}, graph 0.97 center front font ",9" tc rgb "#c00000"
set label 2 sprintf("as given: %.4g", given) at given, graph 0.91 left offset char 0.5,0 front font ",9"
set label 3 sprintf("%{BESTWORD}: %.4g", best) at best, graph 0.85 right offset char -0.5,0 front font ",9" tc rgb "#2a8a2a"
set label 4 sprintf("%{WORSTWORD}: %.4g", worst) at worst, graph 0.79 %{WORSTSIDE} front font ",9" tc rgb "#b05a00"
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    plot $sample using (bin($1)):(1) smooth freq with boxes lc rgb "#7ea6e0" title "random arrangements"
    unset output
}
)GP";

}  // namespace

std::map<std::string, std::string> arrangement_plot_scripts(const Case& c, const Studies& st)
{
    std::map<std::string, std::string> scripts;
    if (!st.have_arrangement || st.arrangement.random_scores.empty()) return scripts;
    const ArrangementResult& a = st.arrangement;
    std::map<std::string, std::string> v = case_values(c);
    const std::string pre = case_file_prefix(c.number);
    v["NAME"] = pre + "arrangement";
    // IFORCE = 1: the objective is the amplification factor AF = -score.
    const bool af = c.iforce == 1;
    const double sign = af ? -1.0 : 1.0;
    v["WHAT"] = af ? "histogram of the amplification factor of random arrangements"
                   : "histogram of the least damping of random arrangements";
    v["QUANTITY"] = af ? "Amplification factor" : "Least damping";
    v["XLABEL"] = af ? "amplification factor AF   (1: the tuned peak)"
                     : "least damping min Im p   (< 0 flutters)";
    v["BOUNDARY"] = af ? "1" : "0";
    v["BOUNDLABEL"] = af ? "tuned" : "flutter | stable";
    // The worst lies at the right end for AF: its label goes to the line's left.
    v["WORSTSIDE"] = af ? "right offset char -0.5,0" : "left offset char 0.5,0";
    std::string sample;
    for (double x : a.random_scores) sample += number(sign * x) + "\n";
    v["SAMPLE"] = sample;
    v["GIVEN"] = number(af ? -a.given_score : a.given_least.min_damping);
    v["BEST"] = number(af ? -a.best_score : a.best_least.min_damping);
    v["WORST"] = number(af ? -a.worst_score : a.worst_least.min_damping);
    v["BESTWORD"] = a.exhaustive ? "best (proved)" : "best found";
    v["WORSTWORD"] = a.exhaustive ? "worst (proved)" : "worst found";
    scripts[pre + "arrangement.gp"] = fill(std::string(preamble) + arrangement_plot, v);
    return scripts;
}

}  // namespace mistflut
