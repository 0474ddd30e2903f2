// Shared by the picture tests (test_plots.cpp, test_plots_drawn.cpp): the
// hand-made TP125-like case they draw, files below the build tree, and the
// checks of a drawn picture (PNG and SVG 800x600, the .check side files).
//
// Tolerances: the tables print %.10g (relative rounding <= 5e-11 per value);
// a sum of at most 40 such values, compared relative to the sum of the
// magnitudes, stays below 1e-9 (expect_sum).
#pragma once

#include "analysis.hpp"
#include "deck.hpp"
#include "tp125_deck.hpp"
#include "flutter.hpp"
#include "plots.hpp"
#include "tables.hpp"
#include "test_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace plots_test {

using namespace mistflut;

constexpr double deg = pi / 180.0;  // radians per degree (mistflut::pi)

using test_files::slurp;
using test_files::spit;

// A fresh directory below the build tree (kept after the run, so the
// pictures can be looked at: build-dir/test_plots_out/NAME).
inline std::string fresh_dir(const std::string& name)
{
    const std::string root = std::string(MF_BINARY_DIR) + "/test_plots_out";
    const std::string dir = root + "/" + name;
    mkdir(root.c_str(), 0777);
    const std::string clean = "rm -rf '" + dir + "'";
    if (std::system(clean.c_str()) != 0 || mkdir(dir.c_str(), 0777) != 0)
        ADD_FAILURE() << "cannot make a fresh " << dir;
    return dir;
}

inline std::string gnuplot_path()
{
    const char* p = std::getenv("PATH");
    return find_gnuplot(p ? p : "");
}

// The "name value" lines of a .check file.
inline std::map<std::string, double> read_check(const std::string& path)
{
    std::map<std::string, double> m;
    std::istringstream in(slurp(path));
    std::string name;
    double value;
    while (in >> name >> value) m[name] = value;
    return m;
}

// Eq. (13) (docs/theory.md §2.5), written out here independently of smith.cpp.
inline cplx moment_eta(const LeCoefficients& k, double eta, double lam)
{
    const cplx i(0.0, 1.0);
    return k.cma - eta * k.cfa - i * lam * eta * k.cmq + i * lam * eta * eta * k.cfq;
}

// A 12-blade TP125-like case (the report's cascade: s/c 0.8134, stagger
// 29.75 deg, M 0.795, lam 1.79, eta 0.44, mu 0.76), alternate mistuning
// +-2 %, loss factor 0.0044, the report's 12-blade ring frequencies. The LE
// coefficients are synthetic smooth curves in beta (Smith's routine is not
// needed to test pictures): steady limits -1 and -1/4 plus a first harmonic,
// so that Im C_M(eta) changes sign inside the unit interval for some phases.
inline void make_case(Case& c, CaseResult& r)
{
    c.number = 1;
    c.title = "TP125-like <&> 'quoted' _x^2 {a} @b \\ 12 blades";
    c.nblade = 12;
    c.fref_hz = 1098.0;
    tp125_deck::assign_cascade(c);
    c.imech = 1;
    c.fring_hz = 1098.0;
    c.ivec = 1;
    const int n = c.nblade;
    for (int k = 0; k < n; ++k) {
        c.gamma.push_back(k % 2 == 0 ? 0.02 : -0.02);
        c.dpi.push_back(0.0044);
        c.jrat.push_back(1.0);
    }

    // Eq. (4) in xi (docs/theory.md §3.7) for the resonance phases, as smith.cpp will.
    const double xi = (90.0 - c.staggr_deg) * deg, m = c.mach;
    const double f = c.soverc * c.rfreq * m / (1.0 - m * m);
    const double root = std::sqrt(1.0 - m * m * std::cos(xi) * std::cos(xi));
    r.have_resonance = true;
    r.resonance.beta_plus = std::fmod(f * (m * std::sin(xi) + root) + 4 * pi, 2 * pi);
    r.resonance.beta_minus = std::fmod(f * (m * std::sin(xi) - root) + 4 * pi, 2 * pi);

    for (int k = 1; k <= n; ++k) {
        PhaseResult ph;
        ph.r = k;
        ph.beta = 2.0 * pi * k / n;
        ph.have_le = true;
        const cplx e = std::polar(1.0, ph.beta);
        ph.smith.c.cfa = -1.0 + 0.3 * e + cplx(0.0, 0.2);
        ph.smith.c.cma = -0.25 + cplx(0.05, 0.12) * e;
        ph.smith.c.cfq = -1.0 + cplx(0.1, 0.2) * e;
        ph.smith.c.cmq = -0.25 + 0.1 * e;
        ph.cm = moment_eta(ph.smith.c, c.eta, c.rfreq);
        r.phases.push_back(ph);
    }
    for (int h = 0; h <= n; ++h)
        r.ring_hz.push_back(h == 0 ? 0.0 : 391.6 * h * h / (1.0 + 0.3 * h));

    FlutterInput in;
    in.nblade = n;
    in.abar.assign(static_cast<std::size_t>(n) * n, cplx(0.0, 0.0));
    for (int k = 0; k < n; ++k)
        in.abar[static_cast<std::size_t>(k) * n + k] = 1.0 /
            ((1.0 + c.gamma[k]) * cplx(1.0, c.dpi[k] / std::sqrt(1.0 + c.gamma[k])));
    in.jrat = c.jrat;
    for (const PhaseResult& ph : r.phases) in.cm.push_back(ph.cm);
    in.mu = c.amu;
    in.reduced_frequency = c.rfreq;
    in.fref_hz = c.fref_hz;
    in.vectors = 2;
    r.eigen = flutter_eigen(in);
    for (const cplx& cm : in.cm) {
        const cplx nu = c.amu / (c.rfreq * c.rfreq) * cm;
        r.tuned_p.push_back(-nu / (1.0 + nu));
    }
    r.support.assign(static_cast<std::size_t>(n) * n, 0.0);
}

// Writes tables and scripts of one case into dir; returns the script names.
inline std::vector<std::string> write_case(const Case& c, const CaseResult& r,
                                           const std::string& dir)
{
    std::vector<std::string> scripts;
    for (const auto& f : case_tables(c, r)) spit(dir + "/" + f.first, f.second);
    for (const auto& f : case_plot_scripts(c, r)) {
        spit(dir + "/" + f.first, f.second);
        scripts.push_back(f.first);
    }
    return scripts;
}

inline unsigned be32(const std::string& s, std::size_t at)
{
    unsigned v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(s[at + i]);
    return v;
}

// PNG: the 8 signature bytes, then the IHDR chunk (length 13) whose first
// two fields are width and height (PNG specification, section 11.2.2).
inline void expect_png_800x600(const std::string& path)
{
    const std::string s = slurp(path);
    ASSERT_GE(s.size(), 33u) << path;
    EXPECT_EQ(s.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
    EXPECT_EQ(be32(s, 8), 13u) << path;
    EXPECT_EQ(s.substr(12, 4), "IHDR") << path;
    EXPECT_EQ(be32(s, 16), 800u) << path;
    EXPECT_EQ(be32(s, 20), 600u) << path;
}

// SVG: an XML declaration, one <svg element sized 800x600, closed at the end.
inline void expect_svg_800x600(const std::string& path)
{
    const std::string s = slurp(path);
    EXPECT_EQ(s.rfind("<?xml", 0), 0u) << path;
    const std::size_t svg = s.find("<svg");
    ASSERT_NE(svg, std::string::npos) << path;
    const std::size_t close = s.find('>', svg);
    const std::string tag = s.substr(svg, close - svg);
    EXPECT_NE(tag.find("width=\"800\""), std::string::npos) << path;
    EXPECT_NE(tag.find("height=\"600\""), std::string::npos) << path;
    const std::size_t end = s.rfind("</svg>");
    ASSERT_NE(end, std::string::npos) << path;
    EXPECT_EQ(s.find_first_not_of(" \r\n\t", end + 6), std::string::npos) << path;
}

inline void expect_sum(const std::map<std::string, double>& got, const std::string& key, double sum,
                       double magnitude)
{
    const auto v = got.find(key);
    ASSERT_NE(v, got.end()) << key << " missing from the .check file";
    EXPECT_NEAR(v->second, sum, 1e-9 * (magnitude + 1e-300)) << key;
}

}  // namespace plots_test
