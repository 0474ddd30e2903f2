// The pictures of the hand-made TP125-like case (plots_test_case.hpp) drawn
// by the real gnuplot: every expected picture in both formats at 800x600, and
// the data gnuplot read (record counts and column
// sums of its .check files, written by gnuplot's own stats over the same
// using-expressions it plots) against the same sums over the CaseResult the
// CSV tables came from. Tolerance of each sum: expect_sum (1e-9 of the sum of
// the magnitudes, from the tables' %.10g).
#include "plots_test_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace mistflut;
using namespace plots_test;

namespace {

// Writes the case's tables and scripts into a directory of the test's own
// (ctest runs the tests in parallel); draw() runs gnuplot on one script. A
// test is skipped when gnuplot is not on PATH.
class DrawnPictures : public ::testing::Test {
protected:
    void SetUp() override
    {
        gp_ = gnuplot_path();
        if (gp_.empty()) GTEST_SKIP() << "gnuplot is not on PATH; the pictures cannot be drawn";
        make_case(c_, r_);
        dir_ = fresh_dir(std::string("drawn_") +
                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
        scripts_ = write_case(c_, r_, dir_);
    }
    // Draws case01_NAME.gp; its status must be 0.
    void draw(const std::string& name)
    {
        std::string why;
        const std::string script = "case01_" + name + ".gp";
        EXPECT_EQ(run_gnuplot(gp_, dir_, script, true, &why), 0) << script << " " << why;
    }

    std::string gp_;
    Case c_;
    CaseResult r_;
    std::string dir_;
    std::vector<std::string> scripts_;
};

}  // namespace

// Every expected picture is drawn, in both formats at 800x600.
TEST_F(DrawnPictures, EveryPictureInBothFormats)
{
    ASSERT_EQ(scripts_.size(), 7u);
    for (const std::string& s : scripts_) {
        draw(s.substr(7, s.size() - 10));  // case01_NAME.gp
        const std::string stem = dir_ + "/" + s.substr(0, s.size() - 3);
        expect_png_800x600(stem + ".png");
        expect_svg_800x600(stem + ".svg");
    }
}

// Eigenvalue locus: all N eigenvalues, the least stable first (the
// eigen driver sorts by Im p), and the N tuned ones (the case is
// mistuned, so the overlay is on).
TEST_F(DrawnPictures, EigenLocus)
{
    const Case& c = c_;
    const CaseResult& r = r_;
    const std::string& dir = dir_;
    const int n = c.nblade;
    draw("eigen_locus");
    const auto got = read_check(dir + "/case01_eigen_locus.check");
    double re = 0, im = 0, nd = 0, are = 0, aim = 0, tre = 0, tim = 0, atre = 0, atim = 0;
    for (const FlutterMode& m : r.eigen.modes) {
        re += m.p.real();
        im += m.p.imag();
        nd += m.nd;
        are += std::fabs(m.p.real());
        aim += std::fabs(m.p.imag());
    }
    for (const cplx& p : r.tuned_p) {
        tre += p.real();
        tim += p.imag();
        atre += std::fabs(p.real());
        atim += std::fabs(p.imag());
    }
    EXPECT_EQ(got.at("records"), n);
    expect_sum(got, "sum_p_re", re, are);
    expect_sum(got, "sum_p_im", im, aim);
    EXPECT_EQ(got.at("sum_nd"), nd);
    expect_sum(got, "least_p_re", r.eigen.modes[0].p.real(), std::fabs(r.eigen.modes[0].p.real()));
    expect_sum(got, "least_p_im", r.eigen.modes[0].p.imag(), std::fabs(r.eigen.modes[0].p.imag()));
    EXPECT_EQ(got.at("tuned_records"), n);
    expect_sum(got, "sum_tuned_re", tre, atre);
    expect_sum(got, "sum_tuned_im", tim, atim);
}

// Coefficient locus and phase plot: N phases; the resonance phases as
// Eq. (4) gives them; the subresonant arc from beta_plus up to
// beta_minus + 360 (docs/theory.md §3.8), so the phases on it are counted here
// directly from beta_r = 360 r/N.
TEST_F(DrawnPictures, CoefficientLocusAndPhase)
{
    const Case& c = c_;
    const CaseResult& r = r_;
    const std::string& dir = dir_;
    const int n = c.nblade;
    draw("coeff_locus");
    draw("coeff_phase");
    double re = 0, im = 0, are = 0, aim = 0, beta = 0;
    for (const PhaseResult& ph : r.phases) {
        re += ph.cm.real();
        im += ph.cm.imag();
        beta += ph.beta / deg;
        are += std::fabs(ph.cm.real());
        aim += std::fabs(ph.cm.imag());
    }
    const double plus = r.resonance.beta_plus / deg, minus = r.resonance.beta_minus / deg;
    const double width = std::fmod(minus - plus + 720.0, 360.0);
    int on_arc = 0;
    for (const PhaseResult& ph : r.phases)
        if (std::fmod(ph.beta / deg - plus + 720.0, 360.0) < width) ++on_arc;
    // TP125 (report Fig. 11): a narrow arc, about 29 deg at 290-319 deg,
    // which holds beta = 300 deg (r = 10) of the 12 phases.
    EXPECT_NEAR(width, 28.7, 0.5);
    EXPECT_EQ(on_arc, 1);

    const auto got = read_check(dir + "/case01_coeff_locus.check");
    EXPECT_EQ(got.at("records"), n);
    expect_sum(got, "sum_cm_re", re, are);
    expect_sum(got, "sum_cm_im", im, aim);
    EXPECT_EQ(got.at("subresonant_points"), on_arc);
    expect_sum(got, "beta_plus", plus, plus);
    expect_sum(got, "beta_minus", minus, minus);
    expect_sum(got, "sub_width", width, 360.0);

    const auto ph = read_check(dir + "/case01_coeff_phase.check");
    EXPECT_EQ(ph.at("records"), n);
    expect_sum(ph, "sum_beta", beta, beta);
    expect_sum(ph, "sum_cm_re", re, are);
    expect_sum(ph, "sum_cm_im", im, aim);
}

// Flutter map: the script's Im C_M(eta), built from the LE columns and
// the lam written into it, summed at the case's eta, equals the sum of
// Im C_M(eta) from Eq. (13) (the CMeta column): a wrong sign or a
// missing lam would not. The cells it shades are the (r, j) with
// Im C_M((j + 1/2)/100) > 0, counted here from the same coefficients.
TEST_F(DrawnPictures, FlutterMap)
{
    const Case& c = c_;
    const CaseResult& r = r_;
    const std::string& dir = dir_;
    const int n = c.nblade;
    draw("flutter_map");
    double im = 0, aim = 0;
    int cells = 0;
    for (const PhaseResult& ph : r.phases) {
        im += ph.cm.imag();
        aim += std::fabs(ph.cm.imag());
        for (int j = 0; j < 100; ++j)
            if (moment_eta(ph.smith.c, (j + 0.5) / 100, c.rfreq).imag() > 0) ++cells;
    }
    const auto got = read_check(dir + "/case01_flutter_map.check");
    EXPECT_EQ(got.at("records"), n);
    expect_sum(got, "sum_imcm_at_eta", im, aim);
    EXPECT_EQ(got.at("cells"), 100 * n);
    EXPECT_EQ(got.at("flutter_cells"), cells);
    EXPECT_GT(cells, 0);        // the synthetic curve does flutter somewhere ...
    EXPECT_LT(cells, 100 * n);  // ... and not everywhere, so the map shows a boundary
}

// Mode shape and harmonics of the least stable eigenvalue (index 1).
TEST_F(DrawnPictures, ModeShapeAndHarmonics)
{
    const Case& c = c_;
    const CaseResult& r = r_;
    const std::string& dir = dir_;
    const int n = c.nblade;
    draw("mode_shape");
    draw("harmonic_strength");
    const FlutterMode& m = r.eigen.modes[0];
    double amp = 0, phase = 0, aphase = 0, hs = 0, fw = 0, bw = 0;
    for (const cplx& y : m.shape) {
        amp += std::abs(y);
        const double p = std::abs(y) > 0 ? std::arg(y) / deg : 0.0;
        phase += p;
        aphase += std::fabs(p);
    }
    for (int h = 1; h <= n; ++h) {
        const int nd = signed_nodal_diameter(h, n);
        const double s = m.harmonics[h - 1];
        hs += s;
        if (nd != 0 && 2 * nd != n) (nd > 0 ? fw : bw) += s;
    }
    const auto got = read_check(dir + "/case01_mode_shape.check");
    EXPECT_EQ(got.at("records"), n);
    expect_sum(got, "sum_amp", amp, amp);
    expect_sum(got, "sum_phase", phase, aphase);
    EXPECT_EQ(got.at("sum_blade"), n * (n + 1) / 2);
    const auto hg = read_check(dir + "/case01_harmonic_strength.check");
    EXPECT_EQ(hg.at("records"), n);
    expect_sum(hg, "sum_strength", hs, hs);
    expect_sum(hg, "sum_forward", fw, hs);
    expect_sum(hg, "sum_backward", bw, hs);
}

// Ring: n = 0..N, and FRING as the case holds it.
TEST_F(DrawnPictures, RingFrequencies)
{
    const Case& c = c_;
    const CaseResult& r = r_;
    const std::string& dir = dir_;
    const int n = c.nblade;
    draw("ring_freq");
    double f = 0;
    for (double v : r.ring_hz) f += v;
    const auto got = read_check(dir + "/case01_ring_freq.check");
    EXPECT_EQ(got.at("records"), n + 1);
    EXPECT_EQ(got.at("sum_n"), n * (n + 1) / 2);
    expect_sum(got, "sum_freq", f, f);
    EXPECT_EQ(got.at("fring"), c.fring_hz);
}

// IBLADE = 3 with three modes: every family (rows f*N+1..(f+1)*N of the least
// stable eigenvector, tables.cpp) is one curve, named by its mode number.
// Expected: each family's N amplitudes summed here from the CaseResult the
// table came from; tolerance expect_sum's (the table's %.10g). Labels: exactly
// "mode 1".."mode 3" (the h/alpha names belong to IBLADE = 2 only).
TEST(DrawnStripPictures, ModeShapeDrawsEveryModeFamily)
{
    const std::string gp = gnuplot_path();
    if (gp.empty()) GTEST_SKIP() << "gnuplot is not on PATH; the pictures cannot be drawn";
    const int n = 6, nmode = 3;
    std::string deck =
        "STRIPS\n&CASE NBLADE = 6, FREF = 1000., IBLADE = 3, NSTRIP = 2, "
        "NMODE = 3, IVEC = 1, FMODE = 400., 700., 1000., "
        "GMASS = 0.2, 0.1, 0.01, GAMMAM(2,1) = 0.02,\n";
    for (int j = 1; j <= 2; ++j) {
        const std::string J = std::to_string(j);
        deck += " SDR(" + J + ") = 0.5, SCHORD(" + J + ") = 1., SRHO(" + J + ") = 0.3, SSOVERC(" +
            J + ") = 0.8134, SSTAGGR(" + J + ") = 29.75, SMACH(" + J + ") = 0.795, SRFREQ(" + J +
            ") = 1.79, SETA(" + J + ") = 0.44,\n QMODE(" + J + ",1) = " + std::to_string(0.25 * j) +
            ", QMODE(" + J + ",3) = 0.1, AMODE(" + J + ",2) = " + std::to_string(0.5 * j) +
            ", AMODE(" + J + ",3) = 0.2,\n";
    }
    deck += " /\n";
    const std::vector<Case> cases = read_deck(deck, "strips.nml", 1);
    ASSERT_EQ(cases.size(), 1u);
    const Case& c = cases[0];
    const CaseResult r = analyse_case(c);
    const std::string dir = fresh_dir("drawn_strip_mode_shape");
    write_case(c, r, dir);
    std::string why;
    ASSERT_EQ(run_gnuplot(gp, dir, "case01_mode_shape.gp", true, &why), 0) << why;
    const FlutterMode& m = r.eigen.modes[0];
    ASSERT_EQ(m.shape.size(), static_cast<std::size_t>(n * nmode));
    const auto got = read_check(dir + "/case01_mode_shape.check");
    EXPECT_EQ(got.at("records"), n * nmode);
    std::string labels;
    for (int f = 1; f <= nmode; ++f) {
        double amp = 0;
        for (int k = 0; k < n; ++k) amp += std::abs(m.shape[(f - 1) * n + k]);
        const std::string fam = "family_" + std::to_string(f);
        EXPECT_EQ(got.at(fam + "_records"), n) << fam;
        expect_sum(got, fam + "_sum_amp", amp, amp);
        EXPECT_GT(amp, 0.0) << fam;  // the families are coupled: none is drawn empty
        labels += "mode " + std::to_string(f) + "\n";
    }
    EXPECT_EQ(slurp(dir + "/case01_mode_shape.labels"), labels);
}
