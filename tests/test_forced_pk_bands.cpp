// Tests of the held-speed forced response's bands (src/forced_pk.cpp,
// src/listing_forced.cpp; docs/theory.md §8.3): the interpolation through a
// resonance crossing and a band that holds no peak, on the six torsion blades
// of test_forced_pk.cpp.
#include "forced_pk.hpp"
#include "forced_study.hpp"
#include "listing_forced.hpp"

#include "forced_pk_test_cases.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace mistflut;

// (10) Panels next to a resonance crossing reach the tolerance: (9)'s rotor over
// the band of the forced_held_speed listing, Omega 0.9342278 to 1.0587085 (FREF
// 1000 Hz), which holds the crossing at 1034.439 Hz. Expected: every panel's
// bound at most held_speed_tolerance (1e-6), the converged flag set. The series
// of a function analytic in each panel's s reaches it; it stopped at 64
// intervals with 1.08e-3 while Smith's routine returned the resonance limit
// within 1e-6 rad of Eq. (4), a jump of a sqrt|d| that the finest nodes next
// to the crossing straddled (docs/theory.md §4.12).
TEST(ForcedPk, PanelsNextToACrossingReachTheTolerance)
{
    const Case c = neutral_rotor(1018.0, 1032.0);  // the band of the loads below is its own
    const FrequencyLoads l = interpolate_loads(c, 0.9342278, 1.0587085);
    EXPECT_FALSE(l.crossings.empty());
    EXPECT_TRUE(l.converged);
    EXPECT_LE(l.bound, held_speed_tolerance);
}

// (11) A band holding no resonance peak says so: (9)'s rotor over 1040-1050
// Hz, above its peaks near 1025 Hz. Every blade's amplitude falls into the
// band from its lower end (|y_k| at 1040 Hz above that at 1040.1 Hz, the
// deck's own response evaluated here), so its largest in the band is that end
// and the listing must flag all six; (9)'s band 1018-1032 Hz, which holds the
// peaks, has no such note.
TEST(ForcedPk, BandWithoutAPeakIsFlagged)
{
    Case c = neutral_rotor(1040.0, 1050.0);
    const ForcedStudy st = forced_study(c, report_base(c), 1);
    const double lo = 1040.0 / c.fref_hz, in = 1040.1 / c.fref_hz;
    for (int k = 0; k < c.nblade; ++k)
        EXPECT_GT(blade_amplitude(st.deck.rotor, k, lo), blade_amplitude(st.deck.rotor, k, in))
            << "blade " << k + 1;
    const std::string s = forced_listing(c, st, nullptr);
    EXPECT_NE(s.find("*** 6 OF 6 BLADES' LARGEST AMPLITUDE IS AT AN END OF THE BAND"),
              std::string::npos)
        << s;
    Case inside = c;
    inside.frfrom_hz = 1018.0;
    inside.frto_hz = 1032.0;
    const std::string t =
        forced_listing(inside, forced_study(inside, report_base(inside), 1), nullptr);
    EXPECT_EQ(t.find("AT AN END OF THE BAND"), std::string::npos);
}
