// The two loci pictures of a case (case_plot_scripts, plots.cpp, fills and
// writes them): the eigenvalues p in the complex plane and C_M(eta) over the
// phases, with the nodal-diameter labels placed by locus_labels.cpp.
#include "plots_detail.hpp"

namespace mistflut {
namespace plots_detail {

// Figs. 2, 3, 6, 13, 17: the eigenvalues p in the complex plane.
const char* const eigen_locus = R"GP(
eig = '%{PRE}eigenvalues.csv'
tun = '%{PRE}tuned.csv'
overlay = %{OVERLAY}
stats eig using "p_re" nooutput prefix "ER"
stats eig using "p_im" nooutput prefix "EI"
stats eig using "nd" nooutput prefix "END"
stats eig using (column("index") == 1 ? column("p_re") : NaN) nooutput prefix "L1"
least_re = L1_max
stats eig using (column("index") == 1 ? column("p_im") : NaN) nooutput prefix "L1"
least_im = L1_max
stats eig using (column("index") == 1 ? column("freq_hz") : NaN) nooutput prefix "L1"
least_hz = L1_max
xlo = ER_min; xhi = ER_max; ylo = min(EI_min, 0); yhi = max(EI_max, 0)
if (overlay) {
    stats tun using "p_re" nooutput prefix "TR"
    stats tun using "p_im" nooutput prefix "TI"
    xlo = min(xlo, TR_min); xhi = max(xhi, TR_max)
    ylo = min(ylo, TI_min); yhi = max(yhi, TI_max)
    # close the tuned curve: beta_N = 360 deg joins beta_1
    stats tun using (column("r") == 1 ? column("p_re") : NaN) nooutput prefix "T1"
    stats tun using (column("r") == 1 ? column("p_im") : NaN) nooutput prefix "T2"
    stats tun using (column("r") == nblade ? column("p_re") : NaN) nooutput prefix "TN"
    stats tun using (column("r") == nblade ? column("p_im") : NaN) nooutput prefix "TM"
    set arrow 1 from TN_max, TM_max to T1_max, T2_max nohead lc rgb "#999999" lw 1
}
dx = (xhi - xlo > 0) ? xhi - xlo : max(abs(xhi), 1e-3)
dy = (yhi - ylo > 0) ? yhi - ylo : max(abs(yhi), 1e-3)
# The same ranges as these, computed by mistflut to place the labels.
set xrange [%{XLO} : %{XHI}]
set yrange [%{YLO} : %{YHI}]
set lmargin at screen 0.11
set rmargin at screen 0.965
set tmargin at screen 0.88
set bmargin at screen 0.17
if (check) {
    set print out.".check"
    print sprintf("records %d", ER_records)
    print sprintf("labels_placed %d", %{E_NLABELS})
    print sprintf("labels_omitted %d", %{E_NOMITTED})
    print sprintf("sum_p_re %.17g", ER_sum)
    print sprintf("sum_p_im %.17g", EI_sum)
    print sprintf("sum_nd %.17g", END_sum)
    print sprintf("least_p_re %.17g", least_re)
    print sprintf("least_p_im %.17g", least_im)
    if (overlay) {
        print sprintf("tuned_records %d", TR_records)
        print sprintf("sum_tuned_re %.17g", TR_sum)
        print sprintf("sum_tuned_im %.17g", TI_sum)
    }
    unset print
}
set title case_title."\nEigenvalues p = (ω² − ω₀²)/ω₀², each labelled with its dominant nodal diameter" noenhanced
set xlabel "Re p   (frequency: ω_R^2/ω_0^2 − 1)"
set ylabel "Im p   (damping as a loss factor; Im p < 0 flutters)"
set object 1 rectangle from graph 0, graph 0 to graph 1, first 0 behind fc rgb "#fbe0e0" fs solid 1.0 noborder
set label 1 "Im p < 0: flutter" at graph 0.98, first ylo - 0.06 * dy right tc rgb "#b00000"
set label 2 sprintf("least stable: p = %.4f %s %.4fi, f = %.1f Hz", least_re, least_im < 0 ? "−" : "+", abs(least_im), least_hz) \
    at graph 0.02, graph 0.95 left front
set label 3 "labels: nodal diameter, + forward, − backward%{E_OMITTED_TEXT}" at graph 0.02, graph 0.90 left front font ",9"
%{E_LABELS}set xzeroaxis lt -1 lw 1
set key at screen 0.5, screen 0.01 center bottom horizontal
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    plot (overlay ? tun : eig) using "p_re":(overlay ? column("p_im") : NaN) \
             with linespoints pt 6 ps 1.4 lw 1 lc rgb "#999999" title (overlay ? "tuned, aerodynamics only" : ""), \
         eig using "p_re":"p_im" with points pt 7 ps 1.2 lc rgb "#1f4e9c" title "eigenvalues of this case", \
         eig using "p_re":(column("index") == 1 ? column("p_im") : NaN) \
             with points pt 4 ps 2.6 lw 2 lc rgb "#c00000" title "least stable"
    unset output
}
)GP";

// Figs. 9, 10, 20: C_M(eta) in the complex plane over the N phases.
const char* const coeff_locus = R"GP(
cf = '%{PRE}coefficients.csv'
aero_text = '%{AERO}'
stats cf using "CMeta_re" nooutput prefix "CR"
stats cf using "CMeta_im" nooutput prefix "CI"
stats cf using (column("r") == 1 ? column("CMeta_re") : NaN) nooutput prefix "F1"
stats cf using (column("r") == 1 ? column("CMeta_im") : NaN) nooutput prefix "F2"
stats cf using (column("r") == nblade ? column("CMeta_re") : NaN) nooutput prefix "FN"
stats cf using (column("r") == nblade ? column("CMeta_im") : NaN) nooutput prefix "FM"
stats cf using (in_sub(column("beta_deg")) ? 1 : 0) nooutput prefix "SUB"
xlo = CR_min; xhi = CR_max; ylo = min(CI_min, 0); yhi = max(CI_max, 0)
dx = (xhi - xlo > 0) ? xhi - xlo : max(abs(xhi), 1e-3)
dy = (yhi - ylo > 0) ? yhi - ylo : max(abs(yhi), 1e-3)
# The same ranges as these, computed by mistflut to place the labels.
set xrange [%{CXLO} : %{CXHI}]
set yrange [%{CYLO} : %{CYHI}]
set lmargin at screen 0.11
set rmargin at screen 0.965
set tmargin at screen 0.86
set bmargin at screen 0.20
if (check) {
    set print out.".check"
    print sprintf("records %d", CR_records)
    print sprintf("labels_placed %d", %{C_NLABELS})
    print sprintf("labels_omitted %d", %{C_NOMITTED})
    print sprintf("sum_cm_re %.17g", CR_sum)
    print sprintf("sum_cm_im %.17g", CI_sum)
    print sprintf("subresonant_points %d", SUB_sum)
    if (have_res) {
        print sprintf("beta_plus %.17g", beta_plus)
        print sprintf("beta_minus %.17g", beta_minus)
        print sprintf("sub_width %.17g", sub_w)
    }
    unset print
}
set title case_title."\nMoment about the elastic axis C_M(η) at β_r = 360 r/N deg\n".aero_text noenhanced
set xlabel "Re C_M(η)   (moment / π ρ U^2 c^2 α)"
set ylabel "Im C_M(η)   (Im C_M > 0: negative aerodynamic damping)"
set object 1 rectangle from graph 0, first 0 to graph 1, graph 1 behind fc rgb "#fbe0e0" fs solid 1.0 noborder
set label 1 "Im C_M > 0: the tuned blade row flutters" at graph 0.98, graph 0.95 right tc rgb "#b00000"
set label 2 res_text at screen 0.5, screen 0.015 center front font ",9"
set label 3 "labels: nodal diameter, + forward, − backward%{C_OMITTED_TEXT}" at graph 0.02, graph 0.95 left front font ",9"
%{C_LABELS}set arrow 1 from FN_max, FM_max to F1_max, F2_max nohead lc rgb "#999999" lw 1
set xzeroaxis lt -1 lw 1
set yzeroaxis lt -1 lw 1
set key at screen 0.5, screen 0.045 center bottom horizontal
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    plot cf using "CMeta_re":"CMeta_im" with lines lc rgb "#999999" lw 1 notitle, \
         cf using "CMeta_re":"CMeta_im" with points pt 7 ps 1.1 lc rgb "#1f4e9c" title "C_M(η) at β_r", \
         cf using "CMeta_re":(in_sub(column("beta_deg")) ? column("CMeta_im") : NaN) \
             with points pt 13 ps 2.0 lc rgb "#c00000" title (have_res ? "β_r on the subresonant arc" : "")
    unset output
}
)GP";

}  // namespace plots_detail
}  // namespace mistflut
