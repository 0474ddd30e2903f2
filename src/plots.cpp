// Pictures (mistflut --plot): gnuplot scripts over the CSV tables of a case.
// One raw string per picture (the two loci in plots_locus.cpp); %{KEY} marks
// what the case fills in (file prefix, N, lam, eta, FRING, title). The
// scripts compute nothing the tables do not hold except the flutter map,
// which evaluates Eq. (13)'s (docs/theory.md §2.5) imaginary part from the LE
// columns:
//   Im C_M(eta) = Im C_Ma - eta Im C_Fa - lam eta Re C_Mq + lam eta^2 Re C_Fq
// and the roots of Eq. (3), lam Re C_Fq eta^2 - (Im C_Fa + lam Re C_Mq) eta
// + Im C_Ma = 0. Sign of the nodal diameter: nd > 0 forward, nd < 0 backward
// (at TP125 the subresonant arc lies at beta = -70..-41 deg and holds the
// phases of nd -7, -6 and -5, which the report calls backward travelling
// waves). Labels are placed by plot_labels.hpp so that none overlaps.
#include "plots.hpp"

#include "plot_labels.hpp"
#include "plots_detail.hpp"
#include "tables.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace mistflut {

namespace {

// Set-up shared by every script. Terminals are chosen per pass of the
// drawing loop with eval term_cmd(ext), so one plot command serves both.
}  // namespace

namespace plots_detail {
const char* const preamble = R"GP(# %{NAME}.gp: %{WHAT}
# Written by mistflut for case %{NUMBER}. Rerun by hand in this directory:
#     gnuplot %{NAME}.gp
# It reads the CSV tables beside it and draws %{NAME}.png and %{NAME}.svg
# (800x600). With -e mf_check=1 it also writes %{NAME}.check: the number of
# records and the sums of what it read.
set encoding utf8
set datafile separator comma
case_title = %{TITLE}
out = '%{NAME}'
check = exists("mf_check")
term_cmd(ext) = (ext eq "png") ? \
    'set terminal pngcairo size 800,600 enhanced font "DejaVu Sans,11" linewidth 1.3' : \
    'set terminal svg size 800,600 enhanced font "DejaVu Sans,11" background rgb "white"'
min(a, b) = (a < b) ? a : b
max(a, b) = (a > b) ? a : b
fmod(a, b) = a - b * floor(a / b)
nblade = %{NBLADE}
ndof = %{NDOF}
nd(r) = (2 * fmod(r, nblade) <= nblade) ? int(fmod(r, nblade)) : int(fmod(r, nblade)) - nblade
ndlabel(n) = (n == 0 || 2 * n == nblade) ? sprintf("%d", n) : sprintf("%+d", n)
step = (nblade <= 24) ? 1 : (nblade <= 60) ? 2 : 0
set grid lc rgb "#d8d8d8"
set key box opaque samplen 2 spacing 1.1
)GP";
}  // namespace plots_detail

namespace {
using namespace plots_detail;

// Resonance phases and subresonant arc, read from caseNN_resonance.csv
// (tables.cpp) when the case has them; otherwise none.
const char* const resonance_reader = R"GP(
have_res = %{HAVE_RES}
beta_plus = NaN; beta_minus = NaN; sub_from = 0; sub_to = 0
if (have_res) {
    res = '%{PRE}resonance.csv'
    stats res using (strcol("which") eq "plus" ? column("beta_deg") : NaN) nooutput prefix "RES"
    beta_plus = RES_max
    stats res using (strcol("which") eq "minus" ? column("beta_deg") : NaN) nooutput prefix "RES"
    beta_minus = RES_max
    stats res using (strcol("which") eq "sub_from" ? column("beta_deg") : NaN) nooutput prefix "RES"
    sub_from = RES_max
    stats res using (strcol("which") eq "sub_to" ? column("beta_deg") : NaN) nooutput prefix "RES"
    sub_to = RES_max
}
sub_w = sub_to - sub_from
in_sub(b) = have_res && fmod(b - sub_from, 360.0) < sub_w
res_text = have_res ? sprintf("Eq. (4) resonance phases β = %.1f° and %.1f°; subresonant arc %.1f° to %.1f° (%.1f° wide)", \
    beta_plus, beta_minus, sub_from, fmod(sub_to, 360.0), sub_w) : ""
)GP";

// Re and Im C_M(eta) against beta, the resonance phases and the arc.
const char* const coeff_phase = R"GP(
cf = '%{PRE}coefficients.csv'
aero_text = '%{AERO}'
stats cf using "beta_deg" nooutput prefix "B"
stats cf using "CMeta_re" nooutput prefix "CR"
stats cf using "CMeta_im" nooutput prefix "CI"
ylo = min(min(CR_min, CI_min), 0); yhi = max(max(CR_max, CI_max), 0)
dy = (yhi - ylo > 0) ? yhi - ylo : 1e-3
set xrange [0:360]
set xtics 0, 45, 360 nomirror
set yrange [ylo - 0.08 * dy : yhi + 0.18 * dy]
if (check) {
    set print out.".check"
    print sprintf("records %d", B_records)
    print sprintf("sum_beta %.17g", B_sum)
    print sprintf("sum_cm_re %.17g", CR_sum)
    print sprintf("sum_cm_im %.17g", CI_sum)
    unset print
}
set title case_title."\nC_M(η) against interblade phase\n".aero_text noenhanced
set xlabel "interblade phase β (deg)"
set ylabel "C_M(η)   (moment / π ρ U^2 c^2 α)"
if (have_res && sub_w > 0) {
    set object 1 rectangle from sub_from, graph 0 to min(sub_to, 360), graph 1 behind fc rgb "#fff1c4" fs solid 1.0 noborder
    if (sub_to > 360) {
        set object 2 rectangle from 0, graph 0 to sub_to - 360, graph 1 behind fc rgb "#fff1c4" fs solid 1.0 noborder
    }
}
if (have_res) {
    set arrow 1 from beta_plus, graph 0 to beta_plus, graph 1 nohead dt 2 lw 1.5 lc rgb "#c07000"
    set arrow 2 from beta_minus, graph 0 to beta_minus, graph 1 nohead dt 2 lw 1.5 lc rgb "#c07000"
    set x2range [0:360]
    set x2tics (sprintf("%.1f°", beta_plus) beta_plus, sprintf("%.1f°", beta_minus) beta_minus) \
        out nomirror textcolor rgb "#c07000"
}
set xzeroaxis lt -1 lw 1
set bmargin 6
set key at screen 0.5, screen 0.01 center bottom horizontal maxrows 2
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    plot cf using "beta_deg":"CMeta_re" with linespoints pt 7 ps 1.0 lw 1.5 lc rgb "#1f4e9c" title "Re C_M(η)", \
         cf using "beta_deg":"CMeta_im" with linespoints pt 5 ps 1.0 lw 1.5 lc rgb "#c00000" title "Im C_M(η)  (> 0 flutter)", \
         keyentry with lines dt 2 lw 1.5 lc rgb "#c07000" title (have_res ? "resonance phase, Eq. (4) (top axis)" : ""), \
         keyentry with boxes fs solid 1.0 noborder lc rgb "#fff1c4" title (have_res ? "subresonant arc" : "")
    unset output
}
)GP";

// Fig. 11: incipient flutter in (beta, eta), from the LE coefficients.
const char* const flutter_map = R"GP(
cf = '%{PRE}coefficients.csv'
lam = %{LAM}
eta_case = %{ETA}
ne = 100
half = 180.0 / nblade
bx(b) = (fmod(b, 360.0) > 360.0 - half) ? fmod(b, 360.0) - 360.0 : fmod(b, 360.0)
imcm(e) = column("CMa_im") - e * column("CFa_im") - lam * e * column("CMq_re") + lam * e * e * column("CFq_re")
qa(d) = lam * column("CFq_re")
qb(d) = -(column("CFa_im") + lam * column("CMq_re"))
qc(d) = column("CMa_im")
disc(d) = qb(0)**2 - 4 * qa(0) * qc(0)
root(s) = (qa(0) != 0) ? ((disc(0) >= 0) ? (-qb(0) + s * sqrt(disc(0))) / (2 * qa(0)) : NaN) : \
          ((qb(0) != 0) ? -qc(0) / qb(0) : NaN)
inunit(e) = (e >= 0 && e <= 1) ? e : NaN
if (check) {
    stats cf using (imcm(eta_case)) nooutput prefix "IM"
    ncell = 0
    do for [j = 0:ne - 1] {
        stats cf using (imcm((j + 0.5) / ne) > 0 ? 1 : 0) nooutput prefix "FC"
        ncell = ncell + FC_sum
    }
    set print out.".check"
    print sprintf("records %d", IM_records)
    print sprintf("sum_imcm_at_eta %.17g", IM_sum)
    print sprintf("flutter_cells %d", ncell)
    print sprintf("cells %d", ne * IM_records)
    unset print
}
set title case_title.sprintf("\nIncipient flutter: cells with Im C_M(η) > 0 (λ = %g)", lam) noenhanced
set xlabel "interblade phase β (deg)"
set ylabel "elastic axis η (fraction of chord from the LE)"
set xrange [-half : 360 - half]
set xtics 0, 45, 360 nomirror
set yrange [0:1]
set ytics 0, 0.1, 1
set arrow 1 from graph 0, first eta_case to graph 1, first eta_case nohead dt 3 lw 1.5 lc rgb "#000000" front
set label 1 sprintf("η = %g (this case)", eta_case) at graph 0.01, first eta_case left offset 0,0.6 front font ",9"
if (have_res) {
    set arrow 2 from bx(beta_plus), graph 0 to bx(beta_plus), graph 1 nohead dt 2 lw 1.5 lc rgb "#c07000" front
    set arrow 3 from bx(beta_minus), graph 0 to bx(beta_minus), graph 1 nohead dt 2 lw 1.5 lc rgb "#c07000" front
    set x2range [-half : 360 - half]
    set x2tics (sprintf("%.1f°", beta_plus) bx(beta_plus), sprintf("%.1f°", beta_minus) bx(beta_minus)) \
        out nomirror textcolor rgb "#c07000"
    if (sub_w > 0) {
        set object 1 rectangle from sub_from, graph 0 to min(sub_to, 360 - half), graph 1 behind fc rgb "#fff1c4" fs solid 1.0 noborder
        if (sub_to > 360 - half) {
            set object 2 rectangle from -half, graph 0 to sub_to - 360, graph 1 behind fc rgb "#fff1c4" fs solid 1.0 noborder
        }
    }
}
set bmargin 6
set key at screen 0.5, screen 0.01 center bottom horizontal maxrows 2
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    plot for [j = 0:ne - 1] cf using (imcm((j + 0.5) / ne) > 0 ? bx(column("beta_deg")) : NaN):((j + 0.5) / ne):(half):(0.5 / ne) \
             with boxxyerror lc rgb "#e8a0a0" fs solid 1.0 border notitle, \
         keyentry with boxes fs solid 1.0 noborder lc rgb "#e8a0a0" title "Im C_M(η) > 0: flutter", \
         cf using (bx(column("beta_deg"))):(inunit(root(1))) with points pt 9 ps 1.3 lc rgb "#000000" title "Im C_M(η) = 0, Eq. (3)", \
         cf using (bx(column("beta_deg"))):(inunit(root(-1))) with points pt 9 ps 1.3 lc rgb "#000000" notitle, \
         keyentry with lines dt 2 lw 1.5 lc rgb "#c07000" title (have_res ? "resonance phase, Eq. (4) (top axis)" : ""), \
         keyentry with boxes fs solid 1.0 noborder lc rgb "#fff1c4" title (have_res ? "subresonant arc" : "")
    unset output
}
)GP";

// Figs. 4, 7, 14, 18: the least stable mode y_k against blade number. Rows
// f*N+1..(f+1)*N of the eigenvector are family f+1 (tables.cpp): IBLADE = 2's
// h and alpha, IBLADE = 3's modes 1..NMODE; each family is one curve.
const char* const mode_shape = R"GP(
md = '%{PRE}modes.csv'
by_mode = %{BY_MODE}
fam(row) = int(row / nblade) + 1
family(m) = ndof < 2 ? "" : by_mode ? sprintf("mode %d", m) : (m == 1 ? "h" : "alpha")
eig = '%{PRE}eigenvalues.csv'
stats md using (column("index") == 1 ? column("amp") : NaN) nooutput prefix "AM"
stats md using (column("index") == 1 ? column("phase_deg") : NaN) nooutput prefix "PH"
stats md using (column("index") == 1 ? column("blade") : NaN) nooutput prefix "BL"
stats eig using (column("index") == 1 ? column("p_re") : NaN) nooutput prefix "L1"
least_re = L1_max
stats eig using (column("index") == 1 ? column("p_im") : NaN) nooutput prefix "L1"
least_im = L1_max
stats eig using (column("index") == 1 ? column("freq_hz") : NaN) nooutput prefix "L1"
least_hz = L1_max
if (check) {
    set print out.".check"
    print sprintf("records %d", AM_records)
    print sprintf("sum_amp %.17g", AM_sum)
    print sprintf("sum_phase %.17g", PH_sum)
    print sprintf("sum_blade %.17g", BL_sum)
    do for [m = 1:ndof] {
        stats md using (column("index") == 1 && fam($0) == m ? column("amp") : NaN) \
            nooutput prefix "FA"
        print sprintf("family_%d_records %d", m, FA_records)
        print sprintf("family_%d_sum_amp %.17g", m, FA_sum)
    }
    unset print
    set print out.".labels"
    do for [m = 1:ndof] { print family(m) }
    unset print
}
page = case_title.sprintf("\nLeast stable mode, p = %.4f %s %.4fi, f = %.1f Hz", \
    least_re, least_im < 0 ? "−" : "+", abs(least_im), least_hz)
set xrange [0.5 : nblade + 0.5]
if (step > 0) { set xtics 1, step, nblade } else { set xtics }
set xlabel "blade k"
unset key
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    set multiplot layout 2,1 title page noenhanced
    set yrange [0:1.1]
    set ytics 0, 0.2, 1
    set ylabel "amplitude |y_k|   (largest 1)"
    if (ndof > 1) { set key top right } else { unset key }
    plot for [m = 1:ndof] md \
         using (column("index") == 1 && fam($0) == m ? column("blade") : NaN):"amp" \
         with linespoints pt (m == 1 ? 7 : 6) ps 1.1 lw 1.5 dt m lc rgb "#1f4e9c" title family(m)
    set yrange [-180:180]
    set ytics -180, 90, 180
    set ylabel "phase of y_k (deg)"
    plot for [m = 1:ndof] md \
         using (column("index") == 1 && fam($0) == m ? column("blade") : NaN):"phase_deg" \
         with linespoints pt (m == 1 ? 7 : 6) ps 1.1 lw 1.5 dt m lc rgb "#c00000" title family(m)
    unset key
    unset multiplot
    unset output
}
)GP";

// Figs. 5, 15, 19: harmonic content |u_r| of the least stable mode.
const char* const harmonic_strength = R"GP(
hm = '%{PRE}harmonics.csv'
eig = '%{PRE}eigenvalues.csv'
kind(n) = (n == 0 || 2 * n == nblade) ? 0 : (n > 0 ? 1 : -1)
is(k) = column("index") == 1 && kind(int(column("nd"))) == k
pick(k) = is(k) ? column("nd") : NaN
stats hm using (column("index") == 1 ? column("strength") : NaN) nooutput prefix "ST"
stats hm using (is(1) ? column("strength") : 0) nooutput prefix "FW"
stats hm using (is(-1) ? column("strength") : 0) nooutput prefix "BW"
stats eig using (column("index") == 1 ? column("p_re") : NaN) nooutput prefix "L1"
least_re = L1_max
stats eig using (column("index") == 1 ? column("p_im") : NaN) nooutput prefix "L1"
least_im = L1_max
if (check) {
    set print out.".check"
    print sprintf("records %d", ST_records)
    print sprintf("sum_strength %.17g", ST_sum)
    print sprintf("sum_forward %.17g", FW_sum)
    print sprintf("sum_backward %.17g", BW_sum)
    unset print
}
set title case_title.sprintf("\nHarmonics of the least stable mode, p = %.4f %s %.4fi", \
    least_re, least_im < 0 ? "−" : "+", abs(least_im)) noenhanced
set xlabel "signed nodal diameter   (< 0 backward, > 0 forward travelling wave)"
set ylabel "harmonic strength |u_r|   (largest 1)"
nh = floor(nblade / 2.0)
set xrange [-nh - 1 : nh + 1]
if (step > 0) { set xtics -nh, step, nh } else { set xtics }
set yrange [0:1.25]
set ytics 0, 0.2, 1
set boxwidth 0.7
set style fill solid 0.85 noborder
set key top center horizontal
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    plot hm using (pick(-1)):"strength" with boxes lc rgb "#c00000" title "backward", \
         hm using (pick(1)):"strength" with boxes lc rgb "#1f4e9c" title "forward", \
         hm using (pick(0)):"strength" with boxes lc rgb "#808080" title "standing (0, N/2)"
    unset output
}
)GP";

// Ring frequencies of eq. (6) and the characterisation frequency.
const char* const ring_freq = R"GP(
rg = '%{PRE}ring.csv'
fring = %{FRING}
fref = %{FREF}
stats rg using "n" nooutput prefix "RN"
stats rg using "freq_hz" nooutput prefix "RF"
if (check) {
    set print out.".check"
    print sprintf("records %d", RF_records)
    print sprintf("sum_n %.17g", RN_sum)
    print sprintf("sum_freq %.17g", RF_sum)
    print sprintf("fring %.17g", fring)
    unset print
}
set title case_title."\nShroud-ring natural frequencies, eq. (6)" noenhanced
set xlabel "ring harmonic n (nodal diameters)"
set ylabel "ring frequency (Hz)"
set xrange [RN_min - 0.5 : RN_max + 1.2]
set yrange [0 : max(RF_max, max(fring, fref)) * 1.08]
if (RN_max <= 24) { set xtics 0, 1 } else { set xtics 0, 2 }
few = (RF_records <= 16)
set key top left
do for [ext in "png svg"] {
    eval term_cmd(ext)
    set output out.".".ext
    plot rg using "n":"freq_hz" with linespoints pt 7 ps 1.2 lw 1.5 lc rgb "#1f4e9c" title "ring frequency", \
         rg using "n":(few ? column("freq_hz") : NaN):(sprintf("%.1f", column("freq_hz"))) \
             with labels left offset char 0.6,-0.6 font ",8" notitle, \
         fring with lines dt 2 lw 2 lc rgb "#c00000" title sprintf("FRING = %.1f Hz (ring characterised here%s)", fring, fref == fring ? " = FREF" : ""), \
         (fref != fring ? fref : NaN) with lines dt 3 lw 1.5 lc rgb "#404040" \
             title (fref != fring ? sprintf("FREF = %.1f Hz (reference blade)", fref) : "")
    unset output
}
)GP";

// True when the blades differ from one another or the support couples them,
// so that the tuned aerodynamics-only eigenvalues are a different system.
bool differs_from_tuned(const Case& c)
{
    for (int k = 1; k < c.nblade; ++k)
        if (c.gamma[k] != c.gamma[0] || c.dpi[k] != c.dpi[0] || c.jrat[k] != c.jrat[0]) return true;
    return c.imech > 0 || c.gamma[0] != 0.0 || c.dpi[0] != 0.0 || c.jrat[0] != 1.0;
}

}  // namespace

namespace plots_detail {
std::string number(double v)
{
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

// Replaces every %{KEY} of text by values[KEY]; a key without a value is a
// programming error.
std::string fill(const std::string& text, const std::map<std::string, std::string>& values)
{
    std::string out;
    std::size_t i = 0;
    while (i < text.size()) {
        const std::size_t at = text.find("%{", i);
        if (at == std::string::npos) {
            out.append(text, i, std::string::npos);
            break;
        }
        const std::size_t end = text.find('}', at);
        const std::string key = text.substr(at + 2, end - at - 2);
        const auto v = values.find(key);
        if (end == std::string::npos || v == values.end())
            throw std::logic_error("plots: no value for %{" + key + "}");
        out.append(text, i, at - i);
        out += v->second;
        i = end + 1;
    }
    return out;
}

// The %{KEY} values every script of a case uses.
std::map<std::string, std::string> case_values(const Case& c)
{
    std::map<std::string, std::string> v;
    v["PRE"] = case_file_prefix(c.number);
    v["NUMBER"] = std::to_string(c.number);
    v["TITLE"] = gnuplot_quote("Case " + std::to_string(c.number) + ": " + c.title);
    v["NBLADE"] = std::to_string(c.nblade);
    v["NDOF"] = std::to_string(c.iblade == 3 ? c.nmode : c.iblade == 2 ? 2 : 1);  // per blade
    v["BY_MODE"] = c.iblade == 3 ? "1" : "0";  // families named by mode number
    return v;
}

}  // namespace plots_detail

std::string gnuplot_quote(const std::string& text)
{
    std::string q = "'";
    for (unsigned char ch : text) {
        if (ch == '\'')
            q += "''";
        else if (ch < 0x20 || ch == 0x7f)
            q += ' ';
        else if (ch >= 0x80)
            q += '?';
        else
            q += static_cast<char>(ch);
    }
    return q + "'";
}

std::map<std::string, std::string> case_plot_scripts(const Case& c, const CaseResult& r)
{
    const std::string pre = case_file_prefix(c.number);
    std::map<std::string, std::string> v = case_values(c);
    v["LAM"] = number(c.rfreq);
    v["ETA"] = number(c.eta);
    v["FRING"] = number(c.fring_hz);
    v["FREF"] = number(c.fref_hz);
    v["HAVE_RES"] = r.have_resonance ? "1" : "0";
    {
        char b[160];
        if (c.iaero == 1)
            std::snprintf(b, sizeof b, "Smith: s/c = %g, stagger %g°, M = %g, λ = %g, η = %g",
                          c.soverc, c.staggr_deg, c.mach, c.rfreq, c.eta);
        else if (c.iaero == 3)
            std::snprintf(b, sizeof b, "LE coefficients supplied, λ = %g, η = %g", c.rfreq, c.eta);
        else
            std::snprintf(b, sizeof b, "C_M(η) supplied, λ = %g", c.rfreq);
        v["AERO"] = b;
    }
    v["OVERLAY"] = !r.tuned_p.empty() && differs_from_tuned(c) ? "1" : "0";
    if (!r.eigen.modes.empty()) eigen_locus_labels(c, r, v["OVERLAY"] == "1", v);
    if (c.iaero > 0 && !r.phases.empty()) coeff_locus_labels(c, r, v);

    std::map<std::string, std::string> scripts;
    auto add = [&](const std::string& what, const std::string& description, const char* body,
                   bool resonance) {
        v["NAME"] = pre + what;
        v["WHAT"] = description;
        std::string text = preamble;
        if (resonance) text += resonance_reader;
        text += body;
        scripts[pre + what + ".gp"] = fill(text, v);
    };
    const bool have_vector = c.ivec >= 1 && !r.eigen.modes.empty() &&
        !r.eigen.modes[0].shape.empty();
    bool have_le = !r.phases.empty();
    for (const PhaseResult& ph : r.phases) have_le = have_le && ph.have_le;

    if (!r.eigen.modes.empty())
        add("eigen_locus", "eigenvalue locus, Im p against Re p (report Figs. 2, 3, 6, 13, 17)",
            eigen_locus, false);
    if (c.iaero > 0 && !r.phases.empty()) {
        add("coeff_locus", "C_M(eta) over the phases (report Figs. 9, 10, 20)", coeff_locus, true);
        add("coeff_phase", "C_M(eta) against interblade phase, resonance phases", coeff_phase,
            true);
    }
    if (have_le)
        add("flutter_map", "incipient flutter in (beta, eta), Eq. (3) (report Fig. 11)",
            flutter_map, true);
    if (have_vector) {
        add("mode_shape", "least stable mode against blade (report Figs. 4, 7, 14, 18)", mode_shape,
            false);
        add("harmonic_strength", "harmonics of the least stable mode (report Figs. 5, 15, 19)",
            harmonic_strength, false);
    }
    if ((c.imech == 1 || c.imech == 2) && !r.ring_hz.empty())
        add("ring_freq", "shroud-ring frequencies, eq. (6), and FRING", ring_freq, false);
    return scripts;
}

}  // namespace mistflut
