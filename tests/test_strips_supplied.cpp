// Supplied strip coefficients (IAERO = 3 with IBLADE = 3, docs/theory.md
// §8.2). The expected eigenvalues are the computed case's (IAERO = 1): the
// supplied values are Smith's coefficients at each strip, computed here
// through smith.hpp from the strip's own cascade; the refusals are the deck
// rules of docs/deck.md.
#include "analysis.hpp"
#include "constants.hpp"
#include "deck.hpp"
#include "smith.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

using namespace mistflut;

namespace {

constexpr int nblade = 6, nstrip = 3;

// Strip j (1-based) of a 2-mode blade: chord, s/c, stagger, Mach, lam, eta.
struct Strip {
    double chord, soverc, staggr, mach, rfreq, eta;
};
Strip strip(int j)
{
    return {0.1 + 0.01 * j, 0.7 + 0.1 * j, 30.0 + 2 * j, 0.5, 1.2 + 0.2 * j, 0.4};
}

// The deck: IAERO = 1 with the cascades, or IAERO = 3 with Smith's values
// supplied and no cascade; extra is added to the group.
std::string deck(bool supplied, const std::string& extra = "")
{
    std::ostringstream s;
    s.precision(17);
    s << "SUPPLIED\n&CASE NBLADE = " << nblade << ", FREF = 1000., IBLADE = 3, NSTRIP = " << nstrip
      << ", NMODE = 2, IAERO = " << (supplied ? 3 : 1) << ",\n"
      << " FMODE(1) = 400., GMASS(1) = 0.002, FMODE(2) = 900., GMASS(2) = 0.003,\n";
    SmithOptions options;
    for (int j = 1; j <= nstrip; ++j) {
        const Strip v = strip(j);
        s << " SDR(" << j << ") = 0.1, SCHORD(" << j << ") = " << v.chord << ", SRHO(" << j
          << ") = 1.2, SRFREQ(" << j << ") = " << v.rfreq << ", SETA(" << j << ") = " << v.eta
          << ",\n QMODE(" << j << ",1) = " << 0.01 * j << ", AMODE(" << j << ",1) = " << 0.02 * j
          << ", QMODE(" << j << ",2) = " << -0.005 * j << ", AMODE(" << j << ",2) = " << 0.1 * j
          << ",\n";
        if (!supplied) {
            s << " SSOVERC(" << j << ") = " << v.soverc << ", SSTAGGR(" << j << ") = " << v.staggr
              << ", SMACH(" << j << ") = " << v.mach << ",\n";
            continue;
        }
        const Cascade cascade{v.soverc, (90.0 - v.staggr) * (pi / 180.0), v.mach, v.rfreq};
        for (int r = 1; r <= nblade; ++r) {
            const LeCoefficients k = smith_coefficients(cascade, 2.0 * pi * r / nblade, options).c;
            auto z = [&](const char* name, cplx x) {
                s << " " << name << "(" << j << "," << r << ") = (" << x.real() << "," << x.imag()
                  << "),";
            };
            z("SCFA", k.cfa), z("SCMA", k.cma), z("SCFQ", k.cfq), z("SCMQ", k.cmq);
            s << "\n";
        }
    }
    s << extra << " /\n";
    return s.str();
}

// The deck's error message, empty when it reads.
std::string errors(const std::string& text)
{
    try {
        read_deck(text, "test.nml", 1);
    } catch (const nml::Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

// Supplied coefficients that are Smith's values give the computed case's
// eigenvalues. Both paths put the same doubles (17 digits round-trip) into
// the one load assembly, so only the deck's decimal round trip could differ:
// 1e-12 relative is some 4000 eps, far above that and far below any
// physical difference.
TEST(StripsSupplied, SmithsValuesSuppliedGiveTheComputedEigenvalues)
{
    const Case computed = read_deck(deck(false), "a.nml", 1).at(0);
    const Case supplied = read_deck(deck(true), "b.nml", 1).at(0);
    ASSERT_EQ(supplied.iaero, 3);
    const CaseResult a = analyse_case(computed, nullptr, 1), b = analyse_case(supplied, nullptr, 1);
    ASSERT_EQ(a.eigen.modes.size(), static_cast<std::size_t>(2 * nblade));
    ASSERT_EQ(b.eigen.modes.size(), a.eigen.modes.size());
    for (const auto& x : a.eigen.modes) {
        double best = 1e300;
        for (const auto& y : b.eigen.modes) best = std::min(best, std::abs(x.p - y.p));
        EXPECT_LE(best, 1e-12 * std::abs(x.p)) << x.p;
    }
    EXPECT_FALSE(b.have_resonance);
}

// The rules: every SCFA .. SCMQ(j,r) with IAERO = 3 and IBLADE = 3, none with
// IAERO = 1 or IBLADE = 1, the single cascade's CFA not beside strips, no
// IPK = 1 (supplied values cannot follow the frequency).
TEST(StripsSupplied, DeckRefusesMissingOrMeaninglessCoefficients)
{
    EXPECT_EQ(errors(deck(true)), "");
    std::string missing = deck(true);
    const std::size_t at = missing.find(" SCMQ(2,3) =");
    ASSERT_NE(at, std::string::npos);
    missing.erase(at, missing.find(',', missing.find(')', at + 12) + 1) + 1 - at);
    EXPECT_NE(errors(missing).find("SCMQ(2,3) is missing"), std::string::npos) << errors(missing);
    EXPECT_NE(errors(deck(false, " SCFA(1,1) = (1.,0.),"))
                  .find("SCFA(1,1) = (1,0) has no effect when IAERO = 1; allowed IAERO = 3 with "
                        "SCFA, or no SCFA"),
              std::string::npos)
        << errors(deck(false, " SCFA(1,1) = (1.,0.),"));
    EXPECT_NE(errors(deck(true, " CFA(1) = (1.,0.),")).find("has no effect when IBLADE = 3"),
              std::string::npos);
    EXPECT_NE(errors(deck(true, " IPK = 1,")).find("allowed IPK = 1 with IAERO = 1"),
              std::string::npos);
    EXPECT_NE(errors("T\n&CASE NBLADE = 6, FREF = 1000., SOVERC = 1., STAGGR = 30., RFREQ = 1.,"
                     " ETA = 0.4, AMU = 0.5, SCFA(1,1) = (1.,0.), /\n")
                  .find("has no effect unless IBLADE = 3"),
              std::string::npos);
}
