// Tests of the pictures (src/plots.hpp): which scripts a case gets, titles,
// gnuplot's failures, --plot, the study pictures, every reference case's
// pictures from the binary, and the label placement. The scripts of the
// hand-made case (plots_test_case.hpp) are drawn by the real gnuplot, and what
// each read (its .check side file, written by gnuplot's own stats over the same
// using-expressions it plots) is compared with the values the CSV tables were
// written from, in test_plots_drawn.cpp.
//
// Tolerances: the tables print %.10g (relative rounding <= 5e-11 per value);
// a sum of at most 40 such values, compared relative to the sum of the
// magnitudes, stays below 1e-9.
#include "plots_test_case.hpp"

#include "analysis.hpp"
#include "deck.hpp"
#include "flutter.hpp"
#include "plot_labels.hpp"
#include "plots.hpp"
#include "tables.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <dirent.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace mistflut;
using namespace plots_test;

// Expected: the scripts for exactly the pictures whose data exist. The
// mistuned, ring-coupled IAERO=1 case has all seven; an IAERO=2 case (C_M
// supplied, no LE columns, so no Eq. (3) map), IVEC=0 (no mode table) and
// IMECH=0 (no ring) has only the locus and the two coefficient pictures.
TEST(Plots, ScriptsExactlyWhereTheDataExist)
{
    Case c;
    CaseResult r;
    make_case(c, r);
    std::set<std::string> names;
    for (const auto& f : case_plot_scripts(c, r)) names.insert(f.first);
    EXPECT_EQ(names,
              (std::set<std::string>{"case01_coeff_locus.gp", "case01_coeff_phase.gp",
                                     "case01_eigen_locus.gp", "case01_flutter_map.gp",
                                     "case01_harmonic_strength.gp", "case01_mode_shape.gp",
                                     "case01_ring_freq.gp"}));
    c.iaero = 2;
    c.ivec = 0;
    c.imech = 0;
    c.number = 7;
    r.have_resonance = false;
    for (PhaseResult& ph : r.phases) ph.have_le = false;
    names.clear();
    for (const auto& f : case_plot_scripts(c, r)) names.insert(f.first);
    EXPECT_EQ(names,
              (std::set<std::string>{"case07_coeff_locus.gp", "case07_coeff_phase.gp",
                                     "case07_eigen_locus.gp"}));
}

// Expected: a title is one single-quoted gnuplot string in which a quote is
// doubled (gnuplot's only escape in '...') and nothing else is special; line
// breaks and non-ASCII bytes become harmless so the SVG stays well formed.
TEST(Plots, TitleQuoting)
{
    EXPECT_EQ(gnuplot_quote("a'b"), "'a''b'");
    EXPECT_EQ(gnuplot_quote("x\ny\t\\ @v _^{}&<"), "'x y \\ @v _^{}&<'");
    EXPECT_EQ(gnuplot_quote("\xc3\xa9"),
              "'?"
              "?'");  // split: no trigraph
}

// into exit 3 naming the script); a missing directory is reported, not run.
TEST(Plots, GnuplotFailureIsReported)
{
    const std::string gp = gnuplot_path();
    if (gp.empty()) GTEST_SKIP() << "gnuplot is not on PATH";
    const std::string dir = fresh_dir("bad");
    spit(dir + "/bad.gp", "plot sin(x) with no_such_style\n");
    std::string why;
    EXPECT_NE(run_gnuplot(gp, dir, "bad.gp", false, &why), 0);
    EXPECT_NE(run_gnuplot(gp, dir + "/no_such_dir", "bad.gp", false, &why), 0);
    EXPECT_NE(why.find("no_such_dir"), std::string::npos) << why;
}

// Expected: gnuplot is found as an executable regular file named gnuplot in
// a PATH entry, in order; not found when no entry holds one (then main
// exits 2 after writing the tables); an empty entry is the current
// directory (POSIX XBD 8.3).
TEST(Plots, FindGnuplotOnPath)
{
    const std::string dir = fresh_dir("path");
    const std::string bin = dir + "/bin", noexec = dir + "/noexec";
    mkdir(bin.c_str(), 0777);
    mkdir(noexec.c_str(), 0777);
    spit(bin + "/gnuplot", "#!/bin/sh\nexit 0\n");
    chmod((bin + "/gnuplot").c_str(), 0755);
    spit(noexec + "/gnuplot", "not executable\n");
    chmod((noexec + "/gnuplot").c_str(), 0644);
    EXPECT_EQ(find_gnuplot("/no/such/dir:" + noexec), "");
    EXPECT_EQ(find_gnuplot(noexec + ":" + bin), bin + "/gnuplot");
    EXPECT_EQ(find_gnuplot("/no/such/dir:" + bin + ":/usr/bin"), bin + "/gnuplot");
    EXPECT_EQ(find_gnuplot(""), find_gnuplot("."));
}

// The real program, when it is built: --plot with no gnuplot on PATH exits 2
// with a message naming gnuplot and the directory, after the tables and the
// scripts were written (README: the pictures need gnuplot; the tables do
// not); with a gnuplot that fails, exit 3 naming the script; with the real
// gnuplot, exit 0 and the pictures. An IAERO=0 deck keeps the case free of
// Smith's routine: its pictures are the locus, the mode and the harmonics.
TEST(Plots, MistflutPlotOption)
{
    const std::string exe = std::string(MF_BINARY_DIR) + "/mistflut";
    if (access(exe.c_str(), X_OK) != 0)
        GTEST_SKIP() << exe << " is not built (build the mistflut target to run this test)";
    const std::string dir = fresh_dir("mistflut");
    const std::string out = dir + "/out", fake = dir + "/fake";
    mkdir(out.c_str(), 0777);
    mkdir(fake.c_str(), 0777);
    spit(dir + "/np.deck",
         "NO AERO, 4 BLADES\n"
         "&CASE NBLADE=4, FREF=1000., IAERO=0, GAMMA=0.01,-0.01,0.02,0.0,\n"
         "  DPI=4*0.0044 /\n");
    spit(fake + "/gnuplot", "#!/bin/sh\nexit 1\n");
    chmod((fake + "/gnuplot").c_str(), 0755);
    auto run = [&](const std::string& path) {
        const std::string cmd = "cd '" + dir + "' && env -i PATH='" + path + "' '" + exe +
            "' --plot out np.deck >stdout.txt 2>stderr.txt";
        const int st = std::system(cmd.c_str());
        return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    };

    EXPECT_EQ(run(dir + "/no_such_dir"), 2);
    const std::string err = slurp(dir + "/stderr.txt");
    EXPECT_NE(err.find("needs gnuplot"), std::string::npos) << err;
    EXPECT_NE(err.find("out"), std::string::npos) << err;
    EXPECT_NE(slurp(out + "/case01_eigenvalues.csv").find("index,nu_re"), std::string::npos);
    EXPECT_FALSE(slurp(out + "/case01_eigen_locus.gp").empty());
    EXPECT_NE(slurp(dir + "/stdout.txt").find("END OF LISTING"), std::string::npos);

    EXPECT_EQ(run(fake), 3);
    EXPECT_NE(slurp(dir + "/stderr.txt").find("case01_"), std::string::npos);

    const std::string gp = gnuplot_path();
    if (gp.empty()) return;
    EXPECT_EQ(run(gp.substr(0, gp.rfind('/'))), 0) << slurp(dir + "/stderr.txt");
    for (const char* what : {"eigen_locus", "mode_shape", "harmonic_strength"}) {
        expect_png_800x600(out + "/case01_" + std::string(what) + ".png");
        expect_svg_800x600(out + "/case01_" + std::string(what) + ".svg");
    }
}

// Expected: the study pictures read exactly the study tables: the sweep
// script's record count and sums equal those of the SweepResult written to
// caseNN_sweep.csv, the Monte Carlo script's those of the samples (1e-9
// relative: %.10g in the CSV). The studies here are filled by hand: the
// drawing, not the studies, is under test (tests/test_studies.cpp).
TEST(Plots, StudyPicturesDrawTheStudyTables)
{
    const std::string gp = gnuplot_path();
    if (gp.empty()) GTEST_SKIP() << "gnuplot is not on PATH; the pictures cannot be drawn";
    Case c;
    c.number = 3;
    c.title = "SWEEP AND MONTE CARLO";
    c.nblade = 12;
    c.sweep = "AMU";
    c.nmc = 40;
    Studies st;
    st.have_sweep = st.have_monte_carlo = true;
    double sum_value = 0.0, sum_damping = 0.0;
    for (int i = 0; i < 9; ++i) {
        const double v = 0.1 * i, d = 0.01 - 0.004 * i;
        st.sweep.points.push_back(
            SweepPoint{v, LeastStable{d, 1000.0 + i, 2}, NodeKind::Grid, "", {}});
        sum_value += v;
        sum_damping += d;
    }
    st.sweep.boundaries.push_back(Boundary{0.25, 1002.5, 2});
    double sum_mc = 0.0;
    for (int i = 0; i < 40; ++i) {
        const double d = 0.001 * std::sin(0.7 * i);
        st.monte_carlo.samples.push_back(LeastStable{d, 1100.0, -3});
        sum_mc += d;
    }
    st.monte_carlo.tuned = LeastStable{-0.002, 1100.0, -3};
    const std::string dir = fresh_dir("studies");
    for (const auto& f : study_tables(c, st)) spit(dir + "/" + f.first, f.second);
    const auto scripts = study_plot_scripts(c, st);
    ASSERT_EQ(scripts.size(), 2u);
    for (const auto& f : scripts) {
        spit(dir + "/" + f.first, f.second);
        std::string why;
        EXPECT_EQ(run_gnuplot(gp, dir, f.first, true, &why), 0) << f.first << " " << why;
        const std::string stem = dir + "/" + f.first.substr(0, f.first.size() - 3);
        expect_png_800x600(stem + ".png");
        expect_svg_800x600(stem + ".svg");
    }
    const auto sw = read_check(dir + "/case03_sweep.check");
    expect_sum(sw, "records", 9, 9);
    expect_sum(sw, "sum_value", sum_value, 3.6);
    expect_sum(sw, "sum_damping", sum_damping, 0.2);
    const auto mc = read_check(dir + "/case03_montecarlo.check");
    expect_sum(mc, "records", 40, 40);
    expect_sum(mc, "sum_damping", sum_mc, 0.04);
}

// Expected: the Monte Carlo histogram's "tuned blades" label starts at the
// tuned line and runs away from the zero line (the user review found it
// across that line in reference_cases/pictures): right-aligned, ending half a
// character left of the tuned line, when the tuned damping is below zero;
// left-aligned after it otherwise.
TEST(Plots, TunedLabelStaysOnItsSideOfZero)
{
    Case c;
    c.number = 4;
    c.title = "MONTE CARLO";
    c.nblade = 12;
    c.nmc = 10;
    Studies st;
    st.have_monte_carlo = true;
    const std::string at = "at tuned, graph 0.90 ";
    for (double tuned : {-0.0012, 0.0, 0.0035}) {
        st.monte_carlo.tuned.min_damping = tuned;
        const std::string script = study_plot_scripts(c, st).at("case04_montecarlo.gp");
        const std::string side = tuned < 0 ? "right offset char -0.5,0" : "left offset char 0.5,0";
        EXPECT_NE(script.find(at + side + " front"), std::string::npos) << tuned;
        EXPECT_EQ(script.find("%{"), std::string::npos);
    }
}

namespace {

// Sum and count of a named column of a CSV table (header row first).
std::pair<int, double> csv_column_sum(const std::string& path, const std::string& column)
{
    std::istringstream in(slurp(path));
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    std::stringstream hs(line);
    for (std::string f; std::getline(hs, f, ',');) names.push_back(f);
    const auto at = std::find(names.begin(), names.end(), column) - names.begin();
    int rows = 0;
    double sum = 0.0;
    while (std::getline(in, line)) {
        std::stringstream ls(line);
        std::string f;
        for (long i = 0; i <= at; ++i) std::getline(ls, f, ',');
        sum += std::stod(f);
        ++rows;
    }
    return {rows, sum};
}

}  // namespace

// Expected: every picture of every reference case is produced by the real
// binary (mistflut --plot), as a valid 800x600 PNG and SVG beside its script;
// and what gnuplot read (its .check file, the script rerun with mf_check) is
// what the CSV beside it holds: the record count and the column sum, parsed
// here from the CSV text (1e-9 relative: the sums are of the same %.10g
// numbers, gnuplot adding in a different order).
TEST(Plots, EveryReferenceCasePictureFromTheBinary)
{
    const std::string gp = gnuplot_path();
    if (gp.empty()) GTEST_SKIP() << "gnuplot is not on PATH; the pictures cannot be drawn";
    const std::string bin = std::string(MF_BINARY_DIR) + "/mistflut";
    struct Check {
        const char* script;
        const char* csv;
        const char* column;
        const char* key;
    };
    const Check checks[] = {
        {"eigen_locus", "eigenvalues", "p_re", "sum_p_re"},
        {"coeff_locus", "coefficients", "CMeta_im", "sum_cm_im"},
        {"ring_freq", "ring", "freq_hz", "sum_freq"},
        {"sweep", "sweep", "min_damping", "sum_damping"},
        {"montecarlo", "montecarlo", "min_damping", "sum_damping"},
        {"forced", "forced", "amp", "sum_amp"},
        {"amplification", "amplification", "af", "sum_af"},
        {"vg", "sweep_modes", "p_im", "sum_p_im"},
    };
    // Pictures per deck, from the data its cases have (plots.hpp): fig01
    // (IAERO 0, IVEC 0, ring) locus + ring; fig02 case 1 all six aerodynamic
    // and modal ones, case 2 (IAERO 0, IVEC 0) the locus; fig09 six; fig17
    // six + ring; study_tp125: three IVEC 0 cases of four each, + sweep and
    // its V-g picture, + Monte Carlo, + ring; forced_tp125 fig09's six + Monte
    // Carlo + forced response + amplification histogram.
    const std::vector<std::pair<std::string, int>> decks = {
        {"fig01_ring12", 2},     {"fig02_table1", 7}, {"fig09_tp125", 6},
        {"fig17_tp125_ring", 7}, {"study_tp125", 16}, {"forced_tp125", 9}};
    for (const auto& d : decks) {
        const std::string dir = fresh_dir("reference_" + d.first);
        const std::string deck = std::string(MF_SOURCE_DIR) + "/reference_cases/" + d.first +
            ".nml";
        const std::string cmd = "'" + bin + "' --plot '" + dir + "' -o '" + dir + "/listing' '" +
            deck + "' > /dev/null";
        ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
        DIR* dp = opendir(dir.c_str());
        ASSERT_NE(dp, nullptr);
        std::vector<std::string> scripts;
        while (const dirent* e = readdir(dp)) {
            const std::string n = e->d_name;
            if (n.size() > 3 && n.substr(n.size() - 3) == ".gp") scripts.push_back(n);
        }
        closedir(dp);
        EXPECT_EQ(static_cast<int>(scripts.size()), d.second) << d.first;
        for (const std::string& s : scripts) {
            const std::string stem = dir + "/" + s.substr(0, s.size() - 3);
            expect_png_800x600(stem + ".png");
            expect_svg_800x600(stem + ".svg");
            for (const Check& k : checks) {
                const std::string tail = std::string("_") + k.script + ".gp";
                if (s.size() < tail.size() || s.compare(s.size() - tail.size(), tail.size(), tail))
                    continue;
                const std::string prefix = s.substr(0, s.size() - tail.size());  // caseNN
                std::string why;
                ASSERT_EQ(run_gnuplot(gp, dir, s, true, &why), 0) << s << " " << why;
                const auto got = read_check(stem + ".check");
                const auto want =
                    csv_column_sum(dir + "/" + prefix + "_" + k.csv + ".csv", k.column);
                expect_sum(got, "records", want.first, want.first);
                expect_sum(got, k.key, want.second, std::fabs(want.second) + 1.0);
            }
        }
    }
}

// Expected: by construction of the placement (plot_labels.hpp), for the
// crowded locus of the report's Fig. 13 case (38 eigenvalues, TP125 mistuned):
// no two label boxes intersect and no box covers an eigenvalue's marker, in
// the pixel geometry the script fixes with its margins; every eigenvalue is
// named by exactly one placed label or counted as omitted. Boxes from the
// label font (6.5 x 12 px a character); markers 5 px (the first 10 px).
TEST(PlotLabels, EigenvalueLabelsDoNotOverlap)
{
    const std::string path = std::string(MF_SOURCE_DIR) +
        "/reference_cases/fig13_tp125_mistuned.nml";
    const Case c = read_deck(slurp(path), path, 1).at(0);
    const CaseResult r = analyse_case(c);
    std::vector<double> x, y;
    std::vector<std::string> text;
    for (const FlutterMode& m : r.eigen.modes) {
        x.push_back(m.p.real());
        y.push_back(m.p.imag());
        text.push_back(std::to_string(m.nd));
    }
    PlotFrame f;
    f.xlo = -0.05;
    f.xhi = 0.15;
    f.ylo = -0.012;
    f.yhi = 0.072;
    std::vector<double> marker(x.size(), 5.0);
    marker[0] = 10.0;
    const LabelPlacement lp = place_point_labels(x, y, text, marker, f);
    auto px = [&](double v) { return (v - f.xlo) / (f.xhi - f.xlo) * f.width_px; };
    auto py = [&](double v) { return (v - f.ylo) / (f.yhi - f.ylo) * f.height_px; };
    struct B {
        double x0, y0, x1, y1;
    };
    std::vector<B> boxes;
    std::vector<int> named(x.size(), 0);
    for (const PointLabel& l : lp.labels) {
        const double w = f.char_w_px * l.text.size() + 2.0, h = f.char_h_px;
        boxes.push_back({px(l.x) - w / 2, py(l.y) - h / 2, px(l.x) + w / 2, py(l.y) + h / 2});
        for (std::size_t i : l.points) ++named[i];
    }
    auto cut = [](const B& a, const B& b) {
        return a.x0 < b.x1 - 1e-9 && b.x0 < a.x1 - 1e-9 && a.y0 < b.y1 - 1e-9 && b.y0 < a.y1 - 1e-9;
    };
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        for (std::size_t j = i + 1; j < boxes.size(); ++j) EXPECT_FALSE(cut(boxes[i], boxes[j]));
        for (std::size_t k = 0; k < x.size(); ++k) {
            const double rr = k == 0 ? 10.0 : 5.0;
            EXPECT_FALSE(
                cut(boxes[i], {px(x[k]) - rr, py(y[k]) - rr, px(x[k]) + rr, py(y[k]) + rr}))
                << lp.labels[i].text << " covers eigenvalue " << k + 1;
        }
    }
    std::size_t unnamed = 0;
    for (int n : named) {
        EXPECT_LE(n, 1);
        unnamed += n == 0;
    }
    EXPECT_LE(lp.omitted, unnamed);
    EXPECT_EQ(lp.omitted, 0u);  // this locus has room for every label
}

// Expected: boundary values closer than the gap share one label and the
// groups' label positions (centres of their extent) are at least the gap
// apart: the pairs 0.852060/0.854818 (0.0028 apart) group, the next
// window 0.14 away does not, at a gap of 16 px on a 1.9-wide axis (0.044).
TEST(PlotLabels, SweepBoundaryGroupsAreApart)
{
    const std::vector<double> b = {0.491291, 0.568713, 0.570077, 0.710517, 0.71249,
                                   0.85206,  0.854818, 0.993283, 0.997044};
    const double gap = 16.0 / 684.0 * 1.9;
    const auto g = cluster_values(b, gap);
    ASSERT_EQ(g.size(), 5u);
    EXPECT_EQ(g[3], (std::vector<double>{0.85206, 0.854818}));
    for (std::size_t i = 1; i < g.size(); ++i)
        EXPECT_GE(0.5 * (g[i].front() + g[i].back()) - 0.5 * (g[i - 1].front() + g[i - 1].back()),
                  gap);
}
