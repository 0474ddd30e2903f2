// Cases the p-k tests share (tests/test_pk.cpp, tests/test_pk_screen.cpp).
#pragma once

#include "analysis.hpp"
#include "deck.hpp"
#include "flutter.hpp"
#include "tp125_deck.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using mistflut::Case;

// A nearly tuned six-blade row at the TP125 cascade (s/c 0.8134, stagger
// 29.75 deg, M 0.795, lam0 1.79, eta 0.44, mu 0.76; the report's Table 2
// values, six blades instead of 38), blade frequencies 1 + 1e-4 x (1, -1,
// 0.5, -0.3, 0.2, 0): its least stable mode's p-k map has an acoustic
// resonance crossing near lam = 1.8507 (g jumps by 0.02 there), on which the
// plain secant cycled for 100 passes.
inline Case six_blade_case(int npk)
{
    Case c;
    c.number = 1;
    c.title = "SIX";
    c.nblade = 6;
    c.fref_hz = 1000.0;
    tp125_deck::assign_cascade(c);
    const double x[6] = {1.0, -1.0, 0.5, -0.3, 0.2, 0.0};
    for (double v : x) c.gamma.push_back(std::pow(1.0 + 1e-4 * v, 2) - 1.0);
    c.dpi.assign(6, 0.0);
    c.jrat.assign(6, 1.0);
    c.ipk = 1;
    c.npk = npk;
    return c;
}

// Case `index` of a reference deck (reference_cases/), with IPK = 1 and NPK.
inline Case reference_pk_case(const std::string& deck, int index, int npk)
{
    const std::string path = std::string(MF_SOURCE_DIR) + "/reference_cases/" + deck;
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    Case c = mistflut::read_deck(text.str(), path, 1).at(index - 1);
    c.ipk = 1;
    c.npk = npk;
    return c;
}

// The p-k eigenproblem of c (RFREQ = lam0) rebuilt from scratch at the lam
// of a consistent mode m (every phase computed, the support given), and in
// nearest the index of its eigenvalue nearest m.p.
inline mistflut::FlutterResult rebuilt_at_own_lam(const Case& c, const std::vector<double>& support,
                                                  const mistflut::FlutterMode& m,
                                                  std::size_t& nearest)
{
    Case s = c;
    s.rfreq = m.rfreq_mode;
    const mistflut::FlutterInput in =
        mistflut::flutter_input(s, mistflut::case_phases(s), support, 1.0);
    mistflut::FlutterResult e = mistflut::eigen_of(in, mistflut::assemble_z_pk(in, c.rfreq));
    nearest = 0;
    for (std::size_t j = 1; j < e.modes.size(); ++j)
        if (std::abs(e.modes[j].p - m.p) < std::abs(e.modes[nearest].p - m.p)) nearest = j;
    return e;
}

}  // namespace
