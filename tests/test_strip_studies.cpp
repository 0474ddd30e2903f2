// The studies (src/studies.cpp, src/sweep.cpp) on the modal blade on
// aerodynamic strips (IBLADE = 3, docs/theory.md §8.2). Each expected value
// comes from a second route written here: the whole analysis rerun on a deck
// that states the study's change itself (a sample's GAMMAM(k,m), a sweep
// node's scaled SRFREQ, ITERF's damping frequency).
#include "analysis.hpp"
#include "deck.hpp"
#include "flutter.hpp"
#include "strips.hpp"
#include "studies.hpp"

#include "boundary_bisection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace mistflut;

namespace {

// Six blades, two strips, two modes (a flap-like mode 1 and a twist-like
// mode 2 of strip_fan.nml's kind); blade 2's mode 1 and blade 1's mode 2
// mistuned and damped, so that the samples start from a mistuned rotor.
const char* const strip_case = R"(STRIPS
&CASE NBLADE = 6, FREF = 1000., IBLADE = 3, NSTRIP = 2, NMODE = 2, IVEC = 1,
 FMODE = 400., 1000., GMASS = 0.2, 0.01, DPIM(1,2) = 0.003,
 SDR = 0.5, 0.5, SCHORD = 1., 1., SRHO = 0.3, 0.3, SSOVERC = 0.7, 0.8134,
 SSTAGGR = 35., 29.75, SMACH = 0.6, 0.795, SRFREQ = 2.2, 1.79, SETA = 0.44, 0.44,
 QMODE(1:2,1) = 0.25, 0.5, AMODE(1:2,2) = 0.5, 1.0,
)";

Case one_case(const std::string& extra)
{
    const std::vector<Case> cases =
        read_deck(std::string(strip_case) + extra + " /\n", "strips.nml", 1);
    EXPECT_EQ(cases.size(), 1u);
    return cases.at(0);
}

}  // namespace

// Expected: sample i of the Monte Carlo is the whole analysis of the deck
// with GAMMAM(k,m) = gamma_k for every mode m of blade k (docs/theory.md
// §8.2: a sample's gamma_k mistunes every mode of blade k), gamma_k =
// (1 + SIGMAF z_k)^2 - 1 from the same normals (sample_normals(ISEED, i, N),
// the stream studies.cpp draws). The Monte Carlo forms Z = D (Jbar + A) +
// S (Jbar + A) once for all samples, the rerun the product abar (Jbar + A)
// itself: two roundings of one 12 x 12 matrix of norm ~10, so zgeev's
// eigenvalues agree to ~1e3 eps of the norm; 1e-10 (absolute in Im p and
// relative in the frequency) leaves that margin.
TEST(StripStudies, MonteCarloSamplesEqualTheirOwnDecks)
{
    Case c = one_case(" NMC = 3, SIGMAF = 0.02, ISEED = 11,");
    const CaseResult base = analyse_case(c);
    const MonteCarloResult mc = monte_carlo(c, base, 2);
    ASSERT_EQ(mc.samples.size(), 3u);
    const int n = c.nblade;
    for (int i = 0; i < 3; ++i) {
        const std::vector<double> z = sample_normals(c.iseed, i + 1, n);
        Case s = c;
        s.nmc = 0;
        ASSERT_EQ(s.gammam.size(), static_cast<std::size_t>(n * c.nmode));
        for (int m = 0; m < c.nmode; ++m)
            for (int k = 0; k < n; ++k) {
                const double ratio = 1.0 + c.sigmaf * z[k];
                s.gammam[static_cast<std::size_t>(m) * n + k] = ratio * ratio - 1.0;
            }
        const LeastStable own = least_stable(analyse_case(s));
        EXPECT_NEAR(mc.samples[i].min_damping, own.min_damping, 1e-10) << "sample " << i + 1;
        EXPECT_NEAR(mc.samples[i].freq_hz, own.freq_hz, 1e-10 * own.freq_hz) << "sample " << i + 1;
        EXPECT_EQ(mc.samples[i].nd, own.nd) << "sample " << i + 1;
    }
    // The samples differ from the tuned rotor: the mistuning was applied.
    EXPECT_GT(std::fabs(mc.samples[0].min_damping - mc.tuned.min_damping), 1e-6);
}

// Expected: the sweep's boundary in RFREQ (which scales every strip's
// SRFREQ by RFREQ/SRFREQ(NSTRIP), src/strips.cpp) equals the zero found by
// bisected_boundary on reruns of analyse_case whose deck states the scaled
// SRFREQ(j) itself, to the 1e-6 in RFREQ the sweep promises. The range
// 0.65..0.735 holds one boundary of this case (ND 1, near 0.7314).
TEST(StripStudies, RfreqSweepBoundaryEqualsOwnBisection)
{
    const Case c = one_case(" SWEEP = 'RFREQ', SWFROM = 0.65, SWTO = 0.735, NSWEEP = 3,");
    const CaseResult base = analyse_case(c);
    const SweepResult sw = sweep(c, base, 2);
    ASSERT_EQ(sw.boundaries.size(), 1u);
    auto g = [&](double rfreq) {
        Case s = c;
        s.sweep.clear();
        const double scale = rfreq / c.srfreq.back();
        for (double& l : s.srfreq) l *= scale;
        s.rfreq = s.srfreq.back();
        return least_stable(analyse_case(s)).min_damping;
    };
    EXPECT_NEAR(sw.boundaries[0].value, mistflut_test::bisected_boundary(sw, g), 1e-6);
}

// Expected: ITERF applies to IBLADE = 3 (the damping i g_km/sqrt(1 + gamma_km)
// is re-characterised at the least stable frequency; IMECH = 0 or 4 has no
// ring), and its converged answer is a fixed point: the strip system with
// the damping at f itself gives f back, to the 1e-8 relative the iteration
// promises times 10 for the last step's contraction.
TEST(StripStudies, IterfConvergesToAFixedPoint)
{
    const Case c = one_case(" ITERF = 1,");
    const CaseResult one = analyse_case(c);
    const IterfResult it = iterate_frequency(c, one);
    ASSERT_TRUE(it.converged);
    const double f = least_stable(it.consistent).freq_hz;
    const FlutterResult again = flutter_eigen(case_flutter_input(c, one, {}, f / c.fref_hz));
    EXPECT_NEAR(again.modes.front().freq_hz, f, 1e-7 * f);
    // The damping moved the frequency from FRING = FREF, so there was work to do.
    EXPECT_GT(it.history_hz.size(), 2u);
    EXPECT_GT(std::fabs(f - c.fref_hz), 1.0);
}
