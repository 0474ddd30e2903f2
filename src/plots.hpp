// Pictures for the flutter analyst (mistflut --plot DIR): plain gnuplot
// scripts that read the CSV tables of the same case (tables.hpp) and draw
// caseNN_<what>.png (pngcairo) and caseNN_<what>.svg, both 800x600:
//   eigen_locus        Im p against Re p, flutter half-plane shaded, points
//                      labelled with their nodal diameter, tuned overlay
//                      (report Figs. 2, 3, 6, 13, 17)
//   coeff_locus        Im C_M(eta) against Re C_M(eta) over the phases,
//                      subresonant points and Eq. (4) phases (Figs. 9, 10, 20)
//   coeff_phase        Re and Im C_M(eta) against beta, resonance phases and
//                      the subresonant arc
//   flutter_map        (beta, eta) cells with Im C_M(eta) > 0, Eq. (3) roots
//                      and the resonance phases (Fig. 11)
//   mode_shape         amplitude and phase of the least stable mode against
//                      blade number (Figs. 4, 7, 14, 18)
//   harmonic_strength  |u_r| against signed nodal diameter, forward and
//                      backward waves apart (Figs. 5, 15, 19)
//   ring_freq          ring frequencies (eq. 6) against harmonic, FRING marked
//   sweep, montecarlo  the studies (study_plot_scripts)
//   forced, amplification  the forced response (forced_plots.hpp)
//   arrangement        IARR = 1 (arrangement_plot_scripts)
// Each script runs by hand in DIR: gnuplot caseNN_<what>.gp. With the gnuplot
// variable mf_check defined (gnuplot -e mf_check=1 ...) it also writes
// caseNN_<what>.check, "name value" lines: the number of records and the
// sums of what it read and plotted (for tests). Labels are placed by mistflut
// so that none overlaps (plot_labels.hpp). Files: plots.cpp (case scripts),
// locus_labels.cpp, study_plots.cpp (sweep, Monte Carlo), gnuplot.cpp.
#pragma once

#include "analysis.hpp"
#include "deck.hpp"
#include "studies.hpp"

#include <map>
#include <string>

namespace mistflut {

// The scripts of one case, "caseNN_<what>.gp" -> text, for the pictures whose
// data exist (coefficients: IAERO > 0; map: LE coefficients, IAERO 1 or 3;
// mode and harmonics: IVEC >= 1; ring: IMECH 1 or 2).
std::map<std::string, std::string> case_plot_scripts(const Case& c, const CaseResult& r);

// The scripts of the studies a case asked for: caseNN_sweep (least damping
// at every sweep node against the swept variable, boundaries marked, one
// rotated label per group of boundaries closer than 16 px; reads
// caseNN_sweep.csv and caseNN_boundary.csv) and caseNN_montecarlo (histogram of the samples' least
// damping with zero and the tuned value marked; reads caseNN_montecarlo.csv).
std::map<std::string, std::string> study_plot_scripts(const Case& c, const Studies& st);

// IARR = 1: caseNN_arrangement, the histogram of the least damping of the
// random arrangements with the as-given, best and worst marked
// (arrangement_plots.cpp; the sample is a data block in the script).
std::map<std::string, std::string> arrangement_plot_scripts(const Case& c, const Studies& st);

// A text as a gnuplot single-quoted string literal (quotes included): quotes
// doubled, control characters and non-ASCII bytes replaced so that the SVG
// stays valid. Use with noenhanced text.
std::string gnuplot_quote(const std::string& text);

// Full path of the gnuplot executable on the colon-separated search path
// path_env (the value of PATH); empty when there is none.
std::string find_gnuplot(const std::string& path_env);

// Runs "gnuplot [-e mf_check=1] script" with DIR as the working directory
// (fork and exec, no shell). Returns the exit status, or -1 with *why set
// when gnuplot could not be started or did not exit normally.
int run_gnuplot(const std::string& gnuplot, const std::string& dir, const std::string& script,
                bool check, std::string* why);

}  // namespace mistflut
