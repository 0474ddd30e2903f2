// The V-g / V-f picture of a sweep (src/vg_plots.hpp): its table holds the
// sweep's eigenvalues, the mode tracking keeps a mode across a crossing, the
// picture draws the boundaries of caseNN_boundary.csv.
#include "analysis.hpp"
#include "deck.hpp"
#include "plots.hpp"
#include "plots_test_case.hpp"
#include "studies.hpp"
#include "sweep.hpp"
#include "tables.hpp"
#include "vg_plots.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace mistflut;

namespace {

// The picture tests' shared helpers (plots_test_case.hpp).
using plots_test::fresh_dir;
using plots_test::gnuplot_path;
using plots_test::read_check;
using plots_test::slurp;
using plots_test::spit;

struct Row {
    double value = 0.0;
    int rank = 0;
    cplx p;
    double freq_hz = 0.0, logdec = 0.0;
    int nd = 0, curve = 0;
};

// The rows of caseNN_sweep_modes.csv (header checked).
std::vector<Row> parse_modes(const std::string& csv)
{
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "value,rank,p_re,p_im,freq_hz,logdec,nd,curve");
    std::vector<Row> rows;
    while (std::getline(in, line)) {
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream ls(line);
        Row r;
        double re = 0.0, im = 0.0;
        ls >> r.value >> r.rank >> re >> im >> r.freq_hz >> r.logdec >> r.nd >> r.curve;
        EXPECT_TRUE(ls) << line;
        r.p = cplx(re, im);
        rows.push_back(r);
    }
    return rows;
}

// The first case of reference_cases/study_tp125.nml: the TP125 tuned row
// swept in ETA (coefficients computed once, so the sweep is quick).
Case study_eta_case()
{
    const std::string path = std::string(MF_SOURCE_DIR) + "/reference_cases/study_tp125.nml";
    return read_deck(slurp(path), path, 1).at(0);
}

// A hand-made node with modes of the given p and shape.
SweepPoint node(double x, std::vector<SweepMode> modes)
{
    SweepPoint p;
    p.value = x;
    p.least = LeastStable{modes.front().p.imag(), modes.front().freq_hz, modes.front().nd};
    p.modes = std::move(modes);
    return p;
}

}  // namespace

// Expected: every row of the table is an eigenvalue of the case rerun at the
// row's value (analyse_case at with_sweep_value, an independent run): p,
// frequency, log decrement and nodal diameter of modes[rank - 1], to 1e-9
// relative (the %.10g of the table); every node's 4 least stable modes are in
// the table (a drawn curve holds every mode of rank <= 4). The tuned row's
// modes are single travelling waves (docs/theory.md §6.5), so the followed
// curves each hold one nodal diameter, and one of them is least stable at one
// node and not at another: the curves cross and are not swapped.
TEST(VgPlots, TableHoldsTheSweepsEigenvaluesAndCurvesKeepTheirMode)
{
    const Case c = study_eta_case();
    const CaseResult base = analyse_case(c);
    const SweepResult sw = sweep(c, base, 1);
    const std::vector<Row> rows = parse_modes(sweep_modes_table(sw));
    std::map<double, CaseResult> runs;
    int top_rows = 0;
    std::map<int, std::set<int>> nd_of_curve, rank_of_curve;
    for (const Row& r : rows) {
        if (!runs.count(r.value)) runs[r.value] = analyse_case(with_sweep_value(c, r.value), &base);
        const FlutterMode& m = runs[r.value].eigen.modes.at(static_cast<std::size_t>(r.rank - 1));
        EXPECT_NEAR(r.p.real(), m.p.real(), 1e-9 * std::abs(m.p)) << r.value << " " << r.rank;
        EXPECT_NEAR(r.p.imag(), m.p.imag(), 1e-9 * std::abs(m.p)) << r.value << " " << r.rank;
        EXPECT_NEAR(r.freq_hz, m.freq_hz, 1e-9 * m.freq_hz);
        EXPECT_NEAR(r.logdec, m.logdec, 1e-9 * std::fabs(m.logdec) + 1e-15);
        EXPECT_EQ(r.nd, m.nd);
        top_rows += r.rank <= vg_modes ? 1 : 0;
        nd_of_curve[r.curve].insert(r.nd);
        rank_of_curve[r.curve].insert(r.rank);
    }
    EXPECT_EQ(top_rows, vg_modes * static_cast<int>(sw.points.size()));
    bool crossed = false;
    for (const auto& k : nd_of_curve) {
        EXPECT_EQ(k.second.size(), 1u) << "curve " << k.first << " changes its nodal diameter";
        const std::set<int>& ranks = rank_of_curve[k.first];
        crossed = crossed || (ranks.count(1) && ranks.size() > 1);
    }
    EXPECT_TRUE(crossed) << "no curve changes rank: the test does not see a crossing";
}

// Expected (constructed): two modes with orthogonal shapes whose dampings
// cross at x = 0.5 (Im p = 0.01 - 0.02 x and -0.01 + 0.02 x, so ranks swap)
// stay on their own curves, by eigenvector and, without shapes, by nearest
// eigenvalue (their frequencies differ by far more than a step moves them);
// two modes of one shape are ambiguous, so every node's modes start new
// curves (drawn as points).
TEST(VgTracking, KeepsAModeAcrossACrossing)
{
    for (bool shapes : {true, false}) {
        std::vector<SweepPoint> pts;
        for (int i = 0; i <= 10; ++i) {
            const double x = 0.1 * i;
            SweepMode a{cplx(0.10, 0.01 - 0.02 * x), 1100.0, 0.0, 1, {}};
            SweepMode b{cplx(-0.10, -0.01 + 0.02 * x), 1000.0, 0.0, 2, {}};
            if (shapes) {
                a.shape = {cplx(1.0, 0.0), cplx(0.0, 0.05 * x)};
                b.shape = {cplx(0.0, -0.05 * x), cplx(1.0, 0.0)};
            }
            // Least stable first, as the sweep keeps them.
            pts.push_back(a.p.imag() < b.p.imag() ? node(x, {a, b}) : node(x, {b, a}));
        }
        const std::vector<std::vector<int>> curve = track_sweep_modes(pts);
        std::set<int> of_a, of_b;
        for (std::size_t i = 0; i < pts.size(); ++i)
            for (std::size_t j = 0; j < 2; ++j)
                (pts[i].modes[j].nd == 1 ? of_a : of_b).insert(curve[i][j]);
        EXPECT_EQ(of_a.size(), 1u) << (shapes ? "by shape" : "by eigenvalue");
        EXPECT_EQ(of_b.size(), 1u) << (shapes ? "by shape" : "by eigenvalue");
        EXPECT_NE(of_a, of_b);
    }
    std::vector<SweepPoint> same;
    for (int i = 0; i < 3; ++i) {
        const std::vector<cplx> y = {cplx(1.0, 0.0), cplx(0.5, 0.0)};
        same.push_back(node(i,
                            {SweepMode{cplx(0.0, -0.01), 1000.0, 0.0, 1, y},
                             SweepMode{cplx(0.0, 0.01), 1000.0, 0.0, 1, y}}));
    }
    const std::vector<std::vector<int>> curve = track_sweep_modes(same);
    std::set<int> ids;
    for (const std::vector<int>& row : curve) ids.insert(row.begin(), row.end());
    EXPECT_EQ(ids.size(), 6u);
}

// Expected: what gnuplot read and drew (the script's .check, mf_check): the
// record count and sums of the modes table as parsed here, and the
// boundaries of caseNN_boundary.csv as the sweep found them (count and sum of
// their values, 1e-9 relative: %.10g). For the TP125 ETA sweep the one
// boundary is the Eq. (3) root 0.527124 (docs/theory.md §7.2).
TEST(VgPlots, PictureDrawsTheTableAndTheBoundaries)
{
    const std::string gp = gnuplot_path();
    if (gp.empty()) GTEST_SKIP() << "gnuplot is not on PATH; the pictures cannot be drawn";
    const Case c = study_eta_case();
    Studies st;
    st.have_sweep = true;
    st.sweep = sweep(c, analyse_case(c), 1);
    const std::string dir = fresh_dir("vg_study_eta");
    for (const auto& f : study_tables(c, st)) spit(dir + "/" + f.first, f.second);
    const auto scripts = vg_plot_scripts(c, st.sweep);
    ASSERT_EQ(scripts.size(), 1u);
    const std::string name = scripts.begin()->first;
    EXPECT_EQ(name, "case01_vg.gp");
    spit(dir + "/" + name, scripts.begin()->second);
    std::string why;
    ASSERT_EQ(run_gnuplot(gp, dir, name, true, &why), 0) << why;
    const auto got = read_check(dir + "/case01_vg.check");
    const std::vector<Row> rows = parse_modes(slurp(dir + "/case01_sweep_modes.csv"));
    double sx = 0.0, sim = 0.0, sf = 0.0;
    for (const Row& r : rows) {
        sx += r.value;
        sim += r.p.imag();
        sf += r.freq_hz;
    }
    EXPECT_EQ(got.at("records"), static_cast<double>(rows.size()));
    EXPECT_NEAR(got.at("sum_x"), sx, 1e-9 * std::fabs(sx));
    EXPECT_NEAR(got.at("sum_p_im"), sim, 1e-9 * (std::fabs(sim) + 1.0));
    EXPECT_NEAR(got.at("sum_freq"), sf, 1e-9 * sf);
    ASSERT_EQ(st.sweep.boundaries.size(), 1u);
    EXPECT_EQ(got.at("boundaries"), 1.0);
    EXPECT_NEAR(got.at("sum_boundary_x"), st.sweep.boundaries[0].value, 1e-9);
    EXPECT_NEAR(st.sweep.boundaries[0].value, 0.527124, 1e-6);
    struct stat png;
    EXPECT_EQ(stat((dir + "/case01_vg.png").c_str(), &png), 0);
    EXPECT_EQ(stat((dir + "/case01_vg.svg").c_str(), &png), 0);
}

// Expected: a sweep of RFREQ with IPK = 1 is drawn against the flow speed
// U/U0 = RFREQ0/RFREQ, titled as the one consistent mode it keeps (NPK = 1): the boundaries the script draws are RFREQ0 over those
// of caseNN_boundary.csv (here 1.79/0.9 + 1.79/1.2, 1e-9 relative), the
// nodes' x likewise, and the axis says so. Hand-made sweep: the drawing, not
// the sweep, is under test.
TEST(VgPlots, RfreqSweepWithPkIsDrawnAgainstFlowSpeed)
{
    const std::string gp = gnuplot_path();
    if (gp.empty()) GTEST_SKIP() << "gnuplot is not on PATH; the pictures cannot be drawn";
    Case c;
    c.number = 4;
    c.title = "P-K SPEED SWEEP";
    c.nblade = 6;
    c.sweep = "RFREQ";
    c.rfreq = 1.79;
    c.ipk = 1;
    Studies st;
    st.have_sweep = true;
    double sx = 0.0;
    for (int i = 0; i <= 8; ++i) {
        const double lam = 0.6 + 0.1 * i;
        st.sweep.points.push_back(node(
            lam, {SweepMode{cplx(0.1, 0.02 * (lam - 1.0)), 1000.0, 0.0, 1, {cplx(1.0, 0.0)}}}));
        sx += c.rfreq / lam;
    }
    st.sweep.boundaries = {Boundary{0.9, 1000.0, 1}, Boundary{1.2, 1000.0, 1}};
    const std::string dir = fresh_dir("vg_speed");
    for (const auto& f : study_tables(c, st)) spit(dir + "/" + f.first, f.second);
    const auto scripts = vg_plot_scripts(c, st.sweep);
    ASSERT_EQ(scripts.size(), 1u);
    EXPECT_NE(scripts.begin()->second.find("flow speed U/U0 = RFREQ0/RFREQ"), std::string::npos);
    // NPK = 1 (the default): one consistent mode per node, and the title says so
    EXPECT_NE(scripts.begin()->second.find("the least stable consistent mode against flow speed"),
              std::string::npos);
    spit(dir + "/case04_vg.gp", scripts.begin()->second);
    std::string why;
    ASSERT_EQ(run_gnuplot(gp, dir, "case04_vg.gp", true, &why), 0) << why;
    const auto got = read_check(dir + "/case04_vg.check");
    EXPECT_EQ(got.at("records"), 9.0);
    EXPECT_NEAR(got.at("sum_x"), sx, 1e-9 * sx);
    EXPECT_EQ(got.at("boundaries"), 2.0);
    const double want = c.rfreq / 0.9 + c.rfreq / 1.2;
    EXPECT_NEAR(got.at("sum_boundary_x"), want, 1e-9 * want);
}
