// Pictures of the studies (plots.hpp study_plot_scripts): the sweep with its
// flutter boundaries, labelled so that none overlaps (plot_labels.hpp), and
// the Monte Carlo histogram. Same script conventions as plots.cpp.
#include "forced_plots.hpp"
#include "plot_labels.hpp"
#include "plots.hpp"
#include "plots_detail.hpp"
#include "tables.hpp"
#include "vg_plots.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace mistflut {

using namespace plots_detail;

namespace {

// Sweep (issue "beyond the report"): least damping against the swept
// variable, zero line, flutter boundaries from caseNN_boundary.csv marked.
const char* const sweep_plot = R"GP(
sw = '%{PRE}sweep.csv'
bd = '%{PRE}boundary.csv'
var = '%{SWEEP}'
stats sw using "value" nooutput prefix "SV"
stats sw using "min_damping" nooutput prefix "SD"
nb = %{NBOUND}
if (check) {
    set print out.".check"
    print sprintf("records %d", SD_records)
    print sprintf("sum_value %.17g", SV_sum)
    print sprintf("sum_damping %.17g", SD_sum)
    unset print
}
set title case_title."\nLeast damping min Im p against ".var.(nb > 0 ? "; flutter boundaries marked" : "; no boundary in the range") noenhanced
set xlabel var noenhanced
set ylabel "least damping min Im p   (< 0 flutters)"
ylo = min(SD_min, 0); yhi = max(SD_max, 0); dy = (yhi - ylo > 0) ? yhi - ylo : 1e-3
# Headroom for the boundary labels: one rotated label per group of
# boundaries closer than 16 px, so that none overlaps (plot_labels.hpp).
set yrange [ylo - 0.08 * dy : yhi + (nb > 0 ? 0.75 : 0.08) * dy]
set xrange [%{SXLO} : %{SXHI}]
set lmargin at screen 0.11
set rmargin at screen 0.965
set tmargin at screen 0.88
set bmargin at screen 0.17
%{BLABELS}
set object 1 rect from graph 0, first ylo - 0.08 * dy to graph 1, first 0 behind fc rgb "#fbe3e3" fs solid noborder
set key at screen 0.5, screen 0.01 center bottom horizontal
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    if (nb > 0) {
        plot sw using "value":"min_damping" with linespoints pt 7 ps 0.5 lw 1.5 lc rgb "#1f4e9c" title "least damping (sweep nodes)", \
             bd using "value":(0) with points pt 9 ps 2.2 lc rgb "#c00000" title "flutter boundary"
    } else {
        plot sw using "value":"min_damping" with linespoints pt 7 ps 0.8 lw 1.5 lc rgb "#1f4e9c" title "least damping"
    }
    unset output
}
)GP";

// Monte Carlo: histogram of the least damping of the samples, zero and the
// tuned value marked; the tuned value's label on its side of zero (TUNED_SIDE).
const char* const montecarlo_plot = R"GP(
mc = '%{PRE}montecarlo.csv'
tuned = %{TUNED}
stats mc using "min_damping" nooutput prefix "MC"
if (check) {
    set print out.".check"
    print sprintf("records %d", MC_records)
    print sprintf("sum_damping %.17g", MC_sum)
    unset print
}
nbin = (MC_records < 50) ? 10 : (MC_records < 1000) ? 25 : 50
lo = min(MC_min, min(0, tuned)); hi = max(MC_max, max(0, tuned))
w = (hi - lo > 0) ? (hi - lo) / nbin : 1e-4
bin(x) = lo + w * (floor((x - lo) / w) + 0.5)
set title case_title.sprintf("\nMonte Carlo: least damping of %d mistuned samples", MC_records) noenhanced
set xlabel "least damping min Im p   (< 0 flutters)"
set ylabel "samples"
set style fill solid 0.6 border lc rgb "#1f4e9c"
set boxwidth w * 0.95
set xrange [lo - 2 * w : hi + 2 * w]
set yrange [0:*]
set offsets 0, 0, graph 0.15, 0
set key top right
set arrow 1 from 0, graph 0 to 0, graph 1 nohead front dt 2 lw 2 lc rgb "#c00000"
set arrow 2 from tuned, graph 0 to tuned, graph 1 nohead front lw 2 lc rgb "#404040"
set label 1 "flutter | stable" at 0, graph 0.96 center front font ",9" tc rgb "#c00000"
set label 2 sprintf("tuned blades: %.4g", tuned) at tuned, graph 0.90 %{TUNED_SIDE} front font ",9"
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    plot mc using (bin(column("min_damping"))):(1) smooth freq with boxes lc rgb "#7ea6e0" title "samples"
    unset output
}
)GP";

// The sweep picture's x range (SXLO, SXHI) and its boundary labels
// (BLABELS): one rotated label per group of boundaries closer than 16 px,
// hanging from the top, with a dotted line down to the zero line.
void sweep_labels(const SweepResult& sw, std::map<std::string, std::string>& v)
{
    double lo = 0.0, hi = 1.0;
    if (!sw.points.empty()) {
        lo = hi = sw.points.front().value;
        for (const SweepPoint& p : sw.points) {
            lo = std::min(lo, p.value);
            hi = std::max(hi, p.value);
        }
    }
    if (!(hi > lo)) hi = lo + 1.0;
    v["SXLO"] = number(lo);
    v["SXHI"] = number(hi);
    std::vector<double> b;
    for (const Boundary& x : sw.boundaries) b.push_back(x.value);
    std::sort(b.begin(), b.end());
    const PlotFrame f;
    std::string cmds;
    int tag = 10;
    for (const std::vector<double>& g : cluster_values(b, 16.0 / f.width_px * (hi - lo))) {
        char text[96];
        if (g.size() == 1)
            std::snprintf(text, sizeof text, "%.6g", g[0]);
        else
            std::snprintf(text, sizeof text, g.size() == 2 ? "%.6g to %.6g" : "%.6g to %.6g (%d)",
                          g.front(), g.back(), static_cast<int>(g.size()));
        const std::string at = number(0.5 * (g.front() + g.back()));
        cmds += "set label " + std::to_string(tag++) + " '" + text + "' at " + at +
            ", graph 0.985 rotate by 90 right front font \",9\" tc rgb \"#c00000\"\n";
        cmds += "set arrow " + std::to_string(tag++) + " from " + at + ", first 0 to " + at +
            ", graph 0.57 nohead dt 3 lc rgb \"#c00000\"\n";
    }
    v["BLABELS"] = cmds;
}
}  // namespace

std::map<std::string, std::string> study_plot_scripts(const Case& c, const Studies& st)
{
    const std::string pre = case_file_prefix(c.number);
    std::map<std::string, std::string> v = case_values(c);
    std::map<std::string, std::string> scripts;
    auto add = [&](const std::string& what, const std::string& description, const char* body) {
        v["NAME"] = pre + what;
        v["WHAT"] = description;
        scripts[pre + what + ".gp"] = fill(std::string(preamble) + body, v);
    };
    if (st.have_sweep) {
        v["SWEEP"] = c.sweep;
        v["NBOUND"] = std::to_string(st.sweep.boundaries.size());
        sweep_labels(st.sweep, v);
        add("sweep", "least damping against " + c.sweep + ", flutter boundaries", sweep_plot);
        for (auto& f : vg_plot_scripts(c, st.sweep)) scripts.insert(std::move(f));
    }
    for (auto& f : arrangement_plot_scripts(c, st)) scripts.insert(std::move(f));
    if (st.have_monte_carlo) {
        v["TUNED"] = number(st.monte_carlo.tuned.min_damping);
        // The tuned label runs away from the zero line, never across it.
        v["TUNED_SIDE"] = st.monte_carlo.tuned.min_damping < 0.0 ? "right offset char -0.5,0"
                                                                 : "left offset char 0.5,0";
        add("montecarlo", "Monte Carlo histogram of the least damping", montecarlo_plot);
    }
    if (st.forced) scripts.merge(forced_plot_scripts(c, *st.forced));
    return scripts;
}
}  // namespace mistflut
