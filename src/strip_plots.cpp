// Pictures of the modal blade on strips (IBLADE = 3, docs/theory.md §8.2),
// beside case_plot_scripts (plots.hpp), with their data inline (gnuplot
// datablocks, so they need no CSV table):
//   strip_modes    each blade mode's translation QMODE [m] and twist AMODE
//                  [rad] against the span position of the strip midpoints
//                  (cumulative SDR from the root), one line per mode
//   participation  each eigenvalue's modal participation (family m's share of
//                  sum |xi|^2) against its frequency, one colour per mode
#include "plots_detail.hpp"
#include "strip_plots.hpp"

#include <string>

namespace mistflut {

namespace {

using namespace plots_detail;

const char* const strip_modes = R"GP(
$shapes << EOD
%{SHAPES}EOD
nmode = %{NMODE}
if (check) {
    stats $shapes using 2 nooutput prefix "Q"
    set print out.".check"
    print sprintf("records %d", Q_records)
    print sprintf("sum_q %.17g", Q_sum)
    unset print
}
set key top left
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    set multiplot layout 2,1 title case_title."\nBlade modes along the span" noenhanced
    set xlabel "span position of the strip midpoint, m (root 0)"
    set ylabel "translation q, m (+Y)"
    plot for [m=1:nmode] $shapes using 1:(column(2*m)) with linespoints pt 7 lw 1.5 title sprintf("mode %d", m)
    set ylabel "twist α, rad (nose-down)"
    plot for [m=1:nmode] $shapes using 1:(column(2*m+1)) with linespoints pt 7 lw 1.5 title sprintf("mode %d", m)
    unset multiplot
}
)GP";

const char* const participation = R"GP(
$share << EOD
%{SHARES}EOD
nmode = %{NMODE}
if (check) {
    stats $share using 2 nooutput prefix "S"
    set print out.".check"
    print sprintf("records %d", S_records)
    print sprintf("sum_share1 %.17g", S_sum)
    unset print
}
set key center right
set yrange [-0.05:1.05]
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    set title case_title."\nModal participation of each eigenvalue (share of |ξ|²)" noenhanced
    set xlabel "frequency, Hz"
    set ylabel "share"
    plot for [m=1:nmode] $share using 1:(column(m+1)) with points pt 7 ps 0.8 title sprintf("mode %d", m)
}
)GP";

}  // namespace

std::map<std::string, std::string> strip_plot_scripts(const Case& c, const CaseResult& r)
{
    std::map<std::string, std::string> scripts;
    if (c.iblade != 3) return scripts;
    std::map<std::string, std::string> v = case_values(c);
    const std::string pre = v["PRE"];
    v["NMODE"] = std::to_string(c.nmode);
    std::string shapes;
    double at = 0.0;
    for (int j = 0; j < c.nstrip; ++j) {
        shapes += number(at + 0.5 * c.sdr[j]);
        at += c.sdr[j];
        for (int m = 0; m < c.nmode; ++m) {
            const std::size_t k = static_cast<std::size_t>(m) * c.nstrip + j;
            shapes += "," + number(c.qmode[k]) + "," + number(c.amode[k]);
        }
        shapes += "\n";
    }
    v["SHAPES"] = shapes;
    v["NAME"] = pre + "strip_modes";
    v["WHAT"] = "blade mode shapes along the span (IBLADE = 3)";
    scripts[pre + "strip_modes.gp"] = fill(std::string(preamble) + strip_modes, v);
    std::string shares;
    for (const FlutterMode& m : r.eigen.modes) {
        if (m.share.size() != static_cast<std::size_t>(c.nmode)) continue;
        shares += number(m.freq_hz);
        for (double s : m.share) shares += "," + number(s);
        shares += "\n";
    }
    if (shares.empty()) return scripts;
    v["SHARES"] = shares;
    v["NAME"] = pre + "participation";
    v["WHAT"] = "modal participation of each eigenvalue (IBLADE = 3)";
    scripts[pre + "participation.gp"] = fill(std::string(preamble) + participation, v);
    return scripts;
}

}  // namespace mistflut
