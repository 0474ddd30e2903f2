// The V-g / V-f picture of a sweep (vg_plots.hpp): one gnuplot script, two
// panels (damping Im p above, frequency below) sharing the x axis; the
// boundaries' vertical lines are drawn from caseNN_boundary.csv itself, their
// values labelled (one rotated label per group closer than 16 px,
// plot_labels.hpp). Same script conventions as plots.cpp.
#include "vg_plots.hpp"

#include "plot_labels.hpp"
#include "plots.hpp"
#include "plots_detail.hpp"
#include "tables.hpp"

#include <algorithm>
#include <cstdio>

namespace mistflut {

using namespace plots_detail;

namespace {

const char* const vg_plot = R"GP(
md = '%{PRE}sweep_modes.csv'
bd = '%{PRE}boundary.csv'
nb = %{NBOUND}
ncurve = %{NCURVE}
speed = %{SPEED}
x0 = %{X0}
xv(v) = speed ? x0 / v : v
stats md using (xv(column("value"))) nooutput prefix "MV"
stats md using "p_im" nooutput prefix "MI"
stats md using "freq_hz" nooutput prefix "MF"
BV_records = 0; BV_sum = 0
if (nb > 0) { stats bd using (xv(column("value"))) nooutput prefix "BV" }
if (check) {
    set print out.".check"
    print sprintf("records %d", MI_records)
    print sprintf("curves %d", ncurve)
    print sprintf("sum_x %.17g", MV_sum)
    print sprintf("sum_p_im %.17g", MI_sum)
    print sprintf("sum_freq %.17g", MF_sum)
    print sprintf("boundaries %d", BV_records)
    print sprintf("sum_boundary_x %.17g", BV_sum)
    unset print
}
ylo = min(MI_min, 0); yhi = max(MI_max, 0); dy = (yhi - ylo > 0) ? yhi - ylo : 1e-3
flo = MF_min; fhi = MF_max; df = (fhi - flo > 0) ? fhi - flo : max(abs(fhi), 1.0) * 1e-3
set title case_title."\n%{TITLE2}" noenhanced
set xrange [%{SXLO} : %{SXHI}]
set lmargin at screen 0.12
set rmargin at screen 0.965
set key at screen 0.5, screen 0.01 center bottom horizontal
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    set multiplot
    # Upper panel: damping, flutter half shaded, zero line, boundary labels.
    set tmargin at screen 0.87
    set bmargin at screen 0.52
    set format x ""
    unset xlabel
    set ylabel "damping Im p   (< 0 flutters)"
    set yrange [ylo - 0.08 * dy : yhi + (nb > 0 ? 0.6 : 0.08) * dy]
    set object 1 rect from graph 0, first ylo - 0.08 * dy to graph 1, first 0 behind fc rgb "#fbe3e3" fs solid noborder
%{BLABELS}
    if (nb > 0) {
        plot 0 with lines dt 2 lc rgb "#c00000" notitle, \
             for [k = 1:ncurve] md using (xv(column("value"))):(column("curve") == k ? column("p_im") : NaN) with linespoints pt 7 ps 0.45 lw 1.3 lc k notitle, \
             bd using (xv(column("value"))):(ylo - 0.08 * dy):(0):(0.68 * dy + yhi - ylo) with vectors nohead dt 3 lc rgb "#c00000" notitle
    } else {
        plot 0 with lines dt 2 lc rgb "#c00000" notitle, \
             for [k = 1:ncurve] md using (xv(column("value"))):(column("curve") == k ? column("p_im") : NaN) with linespoints pt 7 ps 0.45 lw 1.3 lc k notitle
    }
    # Lower panel: frequency, the same x axis and boundary lines.
    unset object 1
    unset label
    unset title
    set tmargin at screen 0.50
    set bmargin at screen 0.15
    set format x "% h"
    set xlabel %{XLABEL} noenhanced
    set ylabel "frequency [Hz]"
    set yrange [flo - 0.08 * df : fhi + 0.08 * df]
    if (nb > 0) {
        plot for [k = 1:ncurve] md using (xv(column("value"))):(column("curve") == k ? column("freq_hz") : NaN) with linespoints pt 7 ps 0.45 lw 1.3 lc k notitle, \
             bd using (xv(column("value"))):(flo - 0.08 * df):(0):(1.16 * df) with vectors nohead dt 3 lc rgb "#c00000" title "flutter boundary", \
             keyentry with linespoints pt 7 lc rgb "#404040" title "%{KEYTEXT}"
    } else {
        plot for [k = 1:ncurve] md using (xv(column("value"))):(column("curve") == k ? column("freq_hz") : NaN) with linespoints pt 7 ps 0.45 lw 1.3 lc k notitle, \
             keyentry with linespoints pt 7 lc rgb "#404040" title "%{KEYTEXT}"
    }
    unset multiplot
    unset output
}
)GP";

// The x range (SXLO, SXHI) in picture units and the boundary labels
// (BLABELS) of the upper panel: the swept value to the digits the boundary
// search guarantees (1e-6, six decimals), with U/U0 in speed form.
void vg_labels(const SweepResult& sw, bool speed, double x0, std::map<std::string, std::string>& v)
{
    auto xv = [&](double value) { return speed ? x0 / value : value; };
    double lo = 0.0, hi = 1.0;
    if (!sw.points.empty()) {
        lo = hi = xv(sw.points.front().value);
        for (const SweepPoint& p : sw.points) {
            lo = std::min(lo, xv(p.value));
            hi = std::max(hi, xv(p.value));
        }
    }
    if (!(hi > lo)) hi = lo + 1.0;
    v["SXLO"] = number(lo);
    v["SXHI"] = number(hi);
    std::vector<double> b;
    for (const Boundary& x : sw.boundaries) b.push_back(xv(x.value));
    std::sort(b.begin(), b.end());
    const PlotFrame f;
    std::string cmds;
    int tag = 10;
    for (const std::vector<double>& g : cluster_values(b, 16.0 / f.width_px * (hi - lo))) {
        char text[128];
        const char* fmt = speed ? "U/U0 %.6g" : "%.6f";
        char one[48], two[48];
        std::snprintf(one, sizeof one, fmt, g.front());
        std::snprintf(two, sizeof two, fmt, g.back());
        if (g.size() == 1)
            std::snprintf(text, sizeof text, "%s", one);
        else if (g.size() == 2)
            std::snprintf(text, sizeof text, "%s to %s", one, two);
        else
            std::snprintf(text, sizeof text, "%s to %s (%d)", one, two, static_cast<int>(g.size()));
        cmds += "    set label " + std::to_string(tag++) + " '" + text + "' at " +
            number(0.5 * (g.front() + g.back())) +
            ", graph 0.985 rotate by 90 right offset char -0.7,0 front font \",9\" tc rgb "
            "\"#c00000\"\n";
    }
    v["BLABELS"] = cmds;
}

}  // namespace

std::map<std::string, std::string> vg_plot_scripts(const Case& c, const SweepResult& sw)
{
    std::map<std::string, std::string> out;
    int ncurve = 0;
    drawn_curves(sw.points, &ncurve);
    if (ncurve == 0) return out;
    const std::string pre = case_file_prefix(c.number);
    std::map<std::string, std::string> v = case_values(c);
    const bool speed = c.sweep == "RFREQ" && c.ipk == 1;
    v["NAME"] = pre + "vg";
    v["WHAT"] = "V-g / V-f: damping and frequency of the least stable modes against " + c.sweep;
    v["NBOUND"] = std::to_string(sw.boundaries.size());
    v["NCURVE"] = std::to_string(ncurve);
    v["SPEED"] = speed ? "1" : "0";
    v["X0"] = number(c.rfreq);
    const std::string var = speed ? "flow speed U/U0" : c.sweep;
    // with IPK = 1, NPK > 0 a node keeps its NPK consistent modes alone (one curve for NPK = 1)
    const int kept = c.ipk == 1 && c.npk > 0 ? std::min(vg_modes, c.npk) : vg_modes;
    const std::string which = c.ipk == 1 ? " consistent" : "";
    v["TITLE2"] = "V-g / V-f: the " +
        (kept == 1 ? "least stable" + which + " mode"
                   : std::to_string(kept) + " least stable" + which + " modes") +
        " against " + var +
        (sw.boundaries.empty() ? "; no boundary in the range" : "; flutter boundaries dotted");
    char xlabel[160];
    if (speed)
        std::snprintf(xlabel, sizeof xlabel,
                      "flow speed U/U0 = RFREQ0/RFREQ   (RFREQ0 = %.6g, the deck's; p-k)", c.rfreq);
    else
        std::snprintf(xlabel, sizeof xlabel, "%s", c.sweep.c_str());
    v["XLABEL"] = gnuplot_quote(xlabel);
    v["KEYTEXT"] = c.ipk == 1 ? "followed modes, p-k" : "followed modes";
    vg_labels(sw, speed, c.rfreq, v);
    out[pre + "vg.gp"] = fill(std::string(preamble) + vg_plot, v);
    return out;
}

}  // namespace mistflut
