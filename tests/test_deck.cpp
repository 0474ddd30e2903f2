// Tests of the deck layer (src/deck*.cpp): docs/deck.md defaults, FBLADE -> GAMMA,
// the NAMELIST and card forms of one case giving the same Case (the report's
// 12-blade Table I case and TP125), the builder, warnings and --strict; batch
// decks, the catalogue of bad decks and the one table are in test_deck_catalogue.cpp.
#include "deck_test_util.hpp"

#include "deck.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using mistflut::Case;
using mistflut::GivenValue;
using mistflut::read_deck;
using namespace deck_test;

namespace {

// Every field of Case except card_form and where (docs/deck.md: both forms of one
// case give identical listings, so they must give identical Cases).
void expect_same(const Case& a, const Case& b)
{
    EXPECT_EQ(a.number, b.number);
    EXPECT_EQ(a.title, b.title);
    EXPECT_EQ(a.nblade, b.nblade);
    EXPECT_EQ(a.fref_hz, b.fref_hz);
    EXPECT_EQ(a.gamma, b.gamma);
    EXPECT_EQ(a.dpi, b.dpi);
    EXPECT_EQ(a.jrat, b.jrat);
    EXPECT_EQ(a.iaero, b.iaero);
    EXPECT_EQ(a.soverc, b.soverc);
    EXPECT_EQ(a.staggr_deg, b.staggr_deg);
    EXPECT_EQ(a.mach, b.mach);
    EXPECT_EQ(a.rfreq, b.rfreq);
    EXPECT_EQ(a.eta, b.eta);
    EXPECT_EQ(a.amu, b.amu);
    EXPECT_EQ(a.ncoll, b.ncoll);
    EXPECT_EQ(a.iconv, b.iconv);
    EXPECT_EQ(a.atol, b.atol);
    EXPECT_EQ(a.cmeta, b.cmeta);
    EXPECT_EQ(a.cfa, b.cfa);
    EXPECT_EQ(a.cma, b.cma);
    EXPECT_EQ(a.cfq, b.cfq);
    EXPECT_EQ(a.cmq, b.cmq);
    EXPECT_EQ(a.imech, b.imech);
    EXPECT_EQ(a.eiring, b.eiring);
    EXPECT_EQ(a.rring, b.rring);
    EXPECT_EQ(a.rgyr, b.rgyr);
    EXPECT_EQ(a.rmass, b.rmass);
    EXPECT_EQ(a.ksupp, b.ksupp);
    EXPECT_EQ(a.kblade, b.kblade);
    EXPECT_EQ(a.fring_hz, b.fring_hz);
    EXPECT_EQ(a.nharm, b.nharm);
    EXPECT_EQ(a.asup, b.asup);
    EXPECT_EQ(a.ivec, b.ivec);
    EXPECT_EQ(a.nmc, b.nmc);
    EXPECT_EQ(a.sigmaf, b.sigmaf);
    EXPECT_EQ(a.iseed, b.iseed);
    EXPECT_EQ(a.sweep, b.sweep);
    EXPECT_EQ(a.swfrom, b.swfrom);
    EXPECT_EQ(a.swto, b.swto);
    EXPECT_EQ(a.nsweep, b.nsweep);
    EXPECT_EQ(a.iterf, b.iterf);
}

// The report's TABLE I (from Whitehead's figure 18): gamma_k and delta_k/pi, k = 1..12.
const char* const table1_gamma[12] = {"0",      "-0.0055", "-0.0015", "-0.0008",
                                      "0",      "0.0013",  "0.0010",  "0.0002",
                                      "0.0002", "0",       "0.0019",  "0.0034"};
const char* const table1_dpi[12] = {"0.0025", "0.0040", "0.0020", "0.0026", "0.0025", "0.0022",
                                    "0.0029", "0.0052", "0.0052", "0.0056", "0.0055", "0.0055"};

// With --strict the deck is an error, the first at line:col.
void expect_strict_error_at(const std::string& deck, int line, int col)
{
    mistflut::DeckOptions strict;
    strict.strict = true;
    try {
        mistflut::read_deck(deck, "t.deck", 1, strict);
        ADD_FAILURE() << "--strict read the deck";
    } catch (const nml::Error& e) {
        EXPECT_EQ(e.pos.line, line);
        EXPECT_EQ(e.pos.col, col);
    }
}

}  // namespace

// ---- Defaults ----

// Expected: every default of docs/deck.md's table (IAERO 1, MACH 0, NCOLL 5,
// ICONV 0, ATOL 1e-8, GAMMA 0, DPI 0, JRAT 1, IMECH 0, KSUPP 0, FRING = FREF,
// NHARM 0 = the routine's default, IVEC 1, NMC 0, SIGMAF 0, ISEED 1, SWEEP
// off, ITERF 0) for a deck giving only what IAERO = 1 requires.
TEST(Deck, DefaultsOfDeckMd)
{
    const Case c =
        one("DEFAULTS\n&CASE NBLADE = 4, FREF = 100., SOVERC = 1., STAGGR = 30.,\n"
            "      RFREQ = 1., ETA = 0.4, AMU = 1. /\n");
    EXPECT_EQ(c.number, 1);
    EXPECT_EQ(c.title, "DEFAULTS");
    EXPECT_FALSE(c.card_form);
    EXPECT_EQ(c.where.line, 1);
    EXPECT_EQ(c.nblade, 4);
    EXPECT_EQ(c.fref_hz, 100.0);
    EXPECT_EQ(c.iaero, 1);
    EXPECT_EQ(c.mach, 0.0);
    EXPECT_EQ(c.ncoll, 5);
    EXPECT_EQ(c.iconv, 0);
    EXPECT_EQ(c.atol, 1e-8);
    EXPECT_EQ(c.gamma, std::vector<double>(4, 0.0));
    EXPECT_EQ(c.dpi, std::vector<double>(4, 0.0));
    EXPECT_EQ(c.jrat, std::vector<double>(4, 1.0));
    EXPECT_EQ(c.imech, 0);
    EXPECT_EQ(c.ksupp, 0.0);
    EXPECT_EQ(c.fring_hz, 100.0);
    EXPECT_EQ(c.nharm, 0);
    EXPECT_TRUE(c.asup.empty());
    EXPECT_TRUE(c.cmeta.empty());
    EXPECT_TRUE(c.cfa.empty());
    EXPECT_EQ(c.ivec, 1);
    EXPECT_EQ(c.nmc, 0);
    EXPECT_EQ(c.sigmaf, 0.0);
    EXPECT_EQ(c.iseed, 1);
    EXPECT_EQ(c.sweep, "");
    EXPECT_EQ(c.iterf, 0);
}

// Expected: the same defaults from an all-blank card case (namelist/README.md: a blank
// field is "not given", so blank IAERO is 1, blank NCOLL 5, blank IVEC 1,
// blank ISEED 1, blank ATOL 1e-8), identical to the NAMELIST case above.
TEST(Deck, BlankCardFieldsAreDefaults)
{
    const std::string cards = "DEFAULTS\n" + i5(4) + "\n" + f("1.") + f("30.") + blank(10) +
        f("1.") + f("0.4") + f("1.") + f("100.") + "\n\n\n";
    const Case c = one(cards);
    EXPECT_TRUE(c.card_form);
    const Case n =
        one("DEFAULTS\n&CASE NBLADE = 4, FREF = 100., SOVERC = 1., STAGGR = 30.,\n"
            "      RFREQ = 1., ETA = 0.4, AMU = 1. /\n");
    expect_same(c, n);
}

// Expected: a NAMELIST value overrides the default (docs/deck.md: defaults apply
// only to variables not given); MACH = 0 given explicitly equals the default.
TEST(Deck, GivenValuesOverrideDefaults)
{
    const Case c =
        one("T\n&CASE NBLADE=3, FREF=50., IAERO=0, NCOLL=4, ICONV=1, ATOL=1D-10,\n"
            " IVEC=2, ISEED=77, ITERF=1, NMC=10, SIGMAF=0.01, JRAT(2)=1.5 /\n");
    EXPECT_EQ(c.iaero, 0);
    EXPECT_EQ(c.ncoll, 4);
    EXPECT_EQ(c.iconv, 1);
    EXPECT_EQ(c.atol, 1e-10);
    EXPECT_EQ(c.ivec, 2);
    EXPECT_EQ(c.iseed, 77);
    EXPECT_EQ(c.iterf, 1);
    EXPECT_EQ(c.nmc, 10);
    EXPECT_EQ(c.sigmaf, 0.01);
    EXPECT_EQ(c.jrat, (std::vector<double>{1.0, 1.5, 1.0}));
}

// ---- FBLADE -> GAMMA, FREF ----

// Expected: docs/deck.md "FREF: mean of FBLADE" = (1000 + 1100 + 900 + 1000)/4 = 1000,
// and docs/theory.md gamma_k = (w_k/w_0)^2 - 1 = (f_k/FREF)^2 - 1 = 0, 0.21, -0.19, 0
// (to rounding of the division and square: 1e-15).
TEST(Deck, FbladeGivesGammaAndMeanFref)
{
    const Case c = one("F\n&CASE NBLADE=4, IAERO=0, FBLADE = 1000., 1100., 900., 1000. /\n");
    EXPECT_EQ(c.fref_hz, 1000.0);
    ASSERT_EQ(c.gamma.size(), 4u);
    EXPECT_EQ(c.gamma[0], 0.0);
    EXPECT_NEAR(c.gamma[1], 0.21, 1e-15);
    EXPECT_NEAR(c.gamma[2], -0.19, 1e-15);
    EXPECT_EQ(c.gamma[3], 0.0);
    EXPECT_EQ(c.fring_hz, 1000.0);  // docs/deck.md: FRING defaults to FREF
}

// Expected: with FREF given, docs/deck.md's gamma uses it, not the mean:
// (1100/1000)^2 - 1 = 0.21 and (1210/1000)^2 - 1 = 0.4641.
TEST(Deck, FbladeWithGivenFref)
{
    const Case c = one("F\n&CASE NBLADE=2, IAERO=0, FREF=1000., FBLADE = 1100., 1210. /\n");
    EXPECT_EQ(c.fref_hz, 1000.0);
    EXPECT_NEAR(c.gamma[0], 0.21, 1e-15);
    EXPECT_NEAR(c.gamma[1], 0.4641, 1e-15);
}

// Expected: the card form with IFREQ = 1 gives the same Case as FBLADE in
// NAMELIST (namelist/README.md: blade cards give FBLADE(K) when IFREQ = 1).
TEST(Deck, FbladeCardsEqualNamelist)
{
    std::string cards = "F\n" + i5(4) + i5(0) + blank(30) + i5(1) + i5(4) + "\n\n\n\n";
    const char* fb[] = {"1000.", "1100.", "900.", "1000."};
    for (int k = 4; k >= 1; --k) cards += i5(k) + f(fb[k - 1]) + "\n";  // any order
    expect_same(one(cards),
                one("F\n&CASE NBLADE=4, IAERO=0, FBLADE = 1000., 1100., 900., 1000. /\n"));
}

// ---- The same case in both forms ----

// The report's 12-blade verification case: TABLE I gamma_k and delta_k/pi,
// datum frequency 1098 Hz, (EI)ring = 8863.7 N m^2 (report, Table I page).
// The ring's R, r, m are not printed in the report; they are chosen to fit
// docs/theory.md's EI/(m R^3) = 5.089e5 s^-2 and r/R = 0.0469 with R = 0.5 m
// (m = 8863.7/(5.089e5 * 0.125) = 0.13934 kg/rad, r = 0.02345 m); KBLADE is
// illustrative. The deck layer only carries these numbers.
TEST(Deck, Table1CaseBothForms)
{
    std::string nl =
        "TWELVE BLADES, REPORT TABLE I MISTUNING, SHROUD RING\n&CASE\n"
        "  NBLADE = 12, FREF = 1098., IAERO = 0, IMECH = 1, IVEC = 2,\n"
        "  EIRING = 8863.7, RRING = 0.5, RGYR = 0.02345, RMASS = 0.13934,\n"
        "  KBLADE = 5.0E4,\n  GAMMA =";
    for (int k = 0; k < 12; ++k) nl += std::string(" ") + table1_gamma[k] + ",";
    nl += "\n  DPI =";
    for (int k = 0; k < 12; ++k) nl += std::string(" ") + table1_dpi[k] + (k < 11 ? "," : "");
    nl += "\n/\n";

    std::string cd = "TWELVE BLADES, REPORT TABLE I MISTUNING, SHROUD RING\n";
    cd += i5(12) + i5(0) + blank(10) + i5(1) + blank(10) + i5(2) + i5(0) + i5(12) + "\n";
    cd += blank(60) + f("1098.") + "\n";
    cd += f("8863.7") + f("0.5") + f("0.02345") + f("0.13934") + blank(10) + f("5.0E4") + "\n";
    cd += "\n";
    for (int k = 1; k <= 12; ++k)
        cd += i5(k) + f(table1_gamma[k - 1]) + f(table1_dpi[k - 1]) + "\n";

    const Case a = one(nl), b = one(cd);
    expect_same(a, b);
    EXPECT_FALSE(a.card_form);
    EXPECT_TRUE(b.card_form);
    // Table I, spot values: gamma_2 = -0.0055, delta_10/pi = 0.0056; FRING = FREF = 1098.
    EXPECT_EQ(a.gamma[1], -0.0055);
    EXPECT_EQ(a.gamma[11], 0.0034);
    EXPECT_EQ(a.dpi[9], 0.0056);
    EXPECT_EQ(a.fring_hz, 1098.0);
    EXPECT_EQ(a.imech, 1);
    EXPECT_EQ(a.ivec, 2);
}

// TP125 (report figures 9-11: s/c = 0.8134, stagger 29.75 deg, M = 0.795,
// lam = 1.79, eta = 0.44, mu = 0.76; 38 blades, 1098 Hz mean frequency, ring
// foundation 139.931 N/m/rad) in both forms; ICONV = 1 and a Mach sweep to
// exercise the control and study cards.
TEST(Deck, Tp125BothForms)
{
    const std::string nl =
        "TP125 TIP SECTION, 38 BLADES\n"
        " $CASE NBLADE = 38, SOVERC = 0.8134, STAGGR = 29.75, MACH = 0.795,\n"
        "       RFREQ = 1.79, ETA = 0.44, AMU = 0.76, FREF = 1098., NCOLL = 4,\n"
        "       IMECH = 2, EIRING = 8863.7, RRING = 0.5, RGYR = 0.02345, RMASS = 0.13934,\n"
        "       KSUPP = 139.931, KBLADE = 5.0E4, FRING = 1100., NHARM = 200,\n"
        "       SWEEP = 'mach', SWFROM = 0.78, SWTO = 0.81, NSWEEP = 7, ISEED = 12345,\n"
        "       ICONV = 1, ATOL = 1.0D-9, SIGMAF = 0.01, NMC = 10\n $END\n";
    // Control card: NBLADE, IAERO blank (1), NCOLL, ICONV, IMECH, NHARM, five
    // blank fields (ITERF, IVEC, IFREQ, NKCARD, NACARD), ATOL in columns 56-65.
    const std::string cd = "TP125 TIP SECTION, 38 BLADES\n" + i5(38) + blank(5) + i5(4) + i5(1) +
        i5(2) + i5(200) + blank(25) + f("1.0D-9") + "\n" + f("0.8134") + f("29.75") + f("0.795") +
        f("1.79") + f("0.44") + f("0.76") + f("1098.") + "\n" + f("8863.7") + f("0.5") +
        f("0.02345") + f("0.13934") + f("139.931") + f("5.0E4") + f("1100.") + "\n" + "   mach   " +
        f("0.78") + f("0.81") + f("7") + f("0.01") + f("10") + f("12345") + "\n";
    const Case a = one(nl), b = one(cd);
    expect_same(a, b);
    EXPECT_EQ(a.nblade, 38);
    EXPECT_EQ(a.soverc, 0.8134);
    EXPECT_EQ(a.staggr_deg, 29.75);
    EXPECT_EQ(a.mach, 0.795);
    EXPECT_EQ(a.rfreq, 1.79);
    EXPECT_EQ(a.eta, 0.44);
    EXPECT_EQ(a.amu, 0.76);
    EXPECT_EQ(a.ksupp, 139.931);
    EXPECT_EQ(a.sweep, "MACH");  // docs/deck.md SWEEP: a name, upper-cased
    EXPECT_EQ(a.nsweep, 7);
    EXPECT_EQ(a.atol, 1e-9);
    EXPECT_EQ(a.iseed, 12345);  // with NMC > 0: ISEED alone would do nothing
    EXPECT_EQ(a.nmc, 10);
}

// Supplied coefficients and support compliance in both forms: IAERO = 2
// (CMETA(r)), IAERO = 3 (CFA..CMQ(r)), IMECH = 3 (ASUP, entries not given
// are zero; docs/deck.md, namelist/README.md). Values are arbitrary but distinct so that a
// swapped real/imaginary part or index shows.
TEST(Deck, SuppliedCoefficientsAndAsupBothForms)
{
    const Case a2 =
        one("C2\n&CASE NBLADE=3, FREF=10., IAERO=2, RFREQ=1., AMU=0.5,\n"
            " CMETA = (0.1,-0.2), (0.3,0.4), (-0.5,6E-1),\n"
            " IMECH=3, ASUP(1,1)=0.01, ASUP(2,3)=-0.02, ASUP(3,2)=0.03 /\n");
    const std::string c2 = "C2\n" + i5(3) + i5(2) + blank(10) + i5(3) + blank(25) + i5(3) + "\n" +
        blank(30) + f("1.") + blank(10) + f("0.5") + f("10.") + "\n\n\n" + i5(2) + f("0.3", 15) +
        f("0.4", 15) + "\n" + i5(1) + f("0.1", 15) + f("-0.2", 15) + "\n" + i5(3) + f("-0.5", 15) +
        f("6E-1", 15) + "\n" + i5(1) + i5(1) + f("0.01") + "\n" + i5(2) + i5(2) + blank(10) +
        f("-0.02") + "\n" + i5(3) + i5(2) + f("0.03") + "\n";
    expect_same(a2, one(c2));
    ASSERT_EQ(a2.cmeta.size(), 3u);
    EXPECT_EQ(a2.cmeta[2], mistflut::cplx(-0.5, 0.6));
    // ASUP row-major, asup[(k-1)*N + (l-1)]: ASUP(2,3) at 5, ASUP(3,2) at 7.
    EXPECT_EQ(a2.asup, (std::vector<double>{0.01, 0, 0, 0, 0, -0.02, 0, 0.03, 0}));

    const Case a3 =
        one("C3\n&CASE NBLADE=2, FREF=10., IAERO=3, RFREQ=1., AMU=0.5, ETA=0.3,\n"
            " CFA=(1,2),(3,4), CMA=(5,6),(7,8), CFQ=(9,10),(11,12),\n"
            " CMQ=(13,14),(15,16) /\n");
    const std::string c3 = "C3\n" + i5(2) + i5(3) + "\n" + blank(30) + f("1.") + f("0.3") +
        f("0.5") + f("10.") + "\n\n\n" + i5(1) + f("1", 15) + f("2", 15) + f("5", 15) + f("6", 15) +
        "\n" + i5(2) + f("3", 15) + f("4", 15) + f("7", 15) + f("8", 15) + "\n" + i5(1) +
        f("9", 15) + f("10", 15) + f("13", 15) + f("14", 15) + "\n" + i5(2) + f("11", 15) +
        f("12", 15) + f("15", 15) + f("16", 15) + "\n";
    expect_same(a3, one(c3));
    EXPECT_EQ(a3.cmq[1], mistflut::cplx(15, 16));
    EXPECT_TRUE(a3.cmeta.empty());
}

// ---- The builder directly: values no text parser would produce ----

// Expected: NaN and Inf are rejected for every real and complex variable
// (brief: "NaN and Inf rejected everywhere"), even if a reader let them through.
TEST(Deck, NonFiniteRejectedByBuilder)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (const mistflut::DeckVariable& v : mistflut::deck_variables()) {
        if (v.type != nml::Type::Real && v.type != nml::Type::Complex) continue;
        for (double bad : {nan, inf, -inf}) {
            std::vector<GivenValue> given(2);
            given[0].name = "NBLADE";
            given[0].value.type = nml::Type::Integer;
            given[0].value.i = 2;
            given[0].value.pos = {"x", 1, 1};
            given[1].name = v.name;
            given[1].k = v.rank ? 1 : 0;
            given[1].l = v.rank == 2 ? 1 : 0;
            given[1].value.type = v.type;
            given[1].value.r = bad;
            given[1].value.z = {0.0, bad};
            given[1].value.pos = {"x", 2, 5};
            try {
                mistflut::case_from_values(1, "T", {"x", 1, 0}, false, given, {"x", 3, 1});
                ADD_FAILURE() << v.name << " = " << bad << " accepted";
            } catch (const nml::Error& e) {
                EXPECT_EQ(e.pos.line, 2) << e.what();
                EXPECT_EQ(e.pos.col, 5) << e.what();
                EXPECT_NE(std::string(e.what()).find(v.name), std::string::npos) << e.what();
            }
        }
    }
}

// Expected: every violation is reported, in text order, whatever the order of
// the checks (issue 12: every error of a deck at once, FILE:LINE:COL each).
TEST(Deck, EveryViolationInTextOrder)
{
    EXPECT_EQ(error_of("T\n&CASE NBLADE=2, FREF=1., IAERO=0,\n ETA=2., MACH=1.5,\n"
                       " AMU=-1. /\n"),
              "t.deck:3:6: error: ETA = 2 is out of range; allowed 0 <= ETA <= 1\n"
              "t.deck:3:15: error: MACH = 1.5 is out of range; allowed 0 <= MACH < 1\n"
              "t.deck:4:6: error: AMU = -1 is out of range; allowed AMU > 0");
}

// The deck variables listed for the input echo: docs/deck.md's table plus ATOL.
TEST(Deck, VariableTableHasDeckMdNames)
{
    std::vector<std::string> names;
    for (const auto& v : mistflut::deck_variables()) names.push_back(v.name);
    for (const char* n :
         {"NBLADE", "FREF",   "IAERO",   "SOVERC",  "STAGGR", "MACH",   "RFREQ",   "ETA",
          "AMU",    "NCOLL",  "ICONV",   "ATOL",    "CMETA",  "CFA",    "CMA",     "CFQ",
          "CMQ",    "GAMMA",  "FBLADE",  "DPI",     "JRAT",   "IMECH",  "EIRING",  "RRING",
          "RGYR",   "RMASS",  "KSUPP",   "KBLADE",  "FRING",  "NHARM",  "ASUP",    "IVEC",
          "NMC",    "SIGMAF", "ISEED",   "SWEEP",   "SWFROM", "SWTO",   "NSWEEP",  "ITERF",
          "FND",    "IBLADE", "FBEND",   "XALPHA",  "RALPHA", "GAMMAB", "FBLADEB", "DPIB",
          "IPK",    "NPK",    "IFORCE",  "EO",      "FEXCH",  "FEXCA",  "FRFROM",  "FRTO",
          "NFRF",   "IWORST", "AFLIM",   "IARR",    "NARR",   "NSTRIP", "NMODE",   "SDR",
          "SCHORD", "SRHO",   "SSOVERC", "SSTAGGR", "SMACH",  "SRFREQ", "SETA",    "FMODE",
          "GMASS",  "QMODE",  "AMODE",   "GAMMAM",  "DPIM",   "FNDM",   "FEXCM",   "SCFA",
          "SCMA",   "SCFQ",   "SCMQ"})
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    EXPECT_EQ(names.size(), 83u);
}

// ---- NAMELIST ASUP sizing (deck.cpp pre-scans NBLADE to declare ASUP N x N) ----

// Expected: ASUP read whatever way NBLADE is spelt. "NBLADE = 1*4" (a repeat
// count, Fortran list-directed input) defeats the pre-scan, which then
// declares ASUP max_namelist_asup_blades square; the Case is the same as with
// the plain spelling (row-major asup[(k-1)*N + (l-1)], docs/deck.md: entries not
// given are zero).
TEST(Deck, AsupWhateverNbladeSpelling)
{
    const std::string tail = ", FREF=1., IAERO=0, IMECH=3, ASUP(4,4)=0.5, ASUP(1,2)=-0.25 /\n";
    const Case plain = one("A\n&CASE NBLADE=4" + tail);
    const Case repeat = one("A\n&CASE NBLADE=1*4" + tail);
    expect_same(plain, repeat);
    std::vector<double> expected(16, 0.0);
    expected[15] = 0.5;
    expected[1] = -0.25;
    EXPECT_EQ(plain.asup, expected);
}

// Expected: card columns 73-80 are ignored (cards.hpp: sequence numbers), and
// CRLF line ends read as LF (namelist.hpp split_lines); the case equals the
// NAMELIST one.
TEST(Deck, SequenceNumbersAndCrlf)
{
    const std::string seq = "\r\n";
    const std::string cards = "SEQ" + seq + i5(2) + i5(0) + std::string(62, ' ') + "MF000001" +
        seq + blank(60) + f("50.") + blank(2) + "MF000002" + seq + std::string(72, ' ') +
        "MF000003" + seq + seq;
    expect_same(one(cards), one("SEQ\n&CASE NBLADE=2, IAERO=0, FREF=50. /\n"));
}

// ---- Every error at once, warnings, --strict ----

// Expected: a UTF-8 byte-order mark before the title is skipped: the same
// Case (title included) as without it.
TEST(Deck, ByteOrderMarkSkipped)
{
    const std::string deck = "BOM\n&CASE NBLADE=2, IAERO=0, FREF=50. /\n";
    expect_same(one("\xEF\xBB\xBF" + deck), one(deck));
}

// Expected: the thrown DeckErrors holds each error with its position, the
// first one also as the base nml::Error (callers that read e.pos keep working).
TEST(Deck, DeckErrorsListEveryError)
{
    try {
        read_deck("T\n&CASE NBLADE=2, FREF=1., IAERO=0, IVEC=3,\n NMC=-1 /\n", "t.deck", 1);
        FAIL() << "read";
    } catch (const mistflut::DeckErrors& e) {
        ASSERT_EQ(e.errors.size(), 2u);
        EXPECT_EQ(e.pos.line, 2);
        EXPECT_EQ(e.pos.col, 40);
        EXPECT_EQ(e.errors[1].pos.line, 3);
        EXPECT_FALSE(e.cut);
    }
}

// Expected: an indexed assignment of a single blade stays allowed (issue 12),
// and a list of all N values is allowed; only a shorter plain list is not.
TEST(Deck, IndexedGammaAllowed)
{
    const Case c = one("T\n&CASE NBLADE=30, FREF=1., IAERO=0, GAMMA(5) = 0.01 /\n");
    EXPECT_EQ(c.gamma[4], 0.01);
    EXPECT_EQ(c.gamma[0], 0.0);
    const Case d = one("T\n&CASE NBLADE=3, FREF=1., IAERO=0, GAMMA = 0.01, 0.02, 0.03 /\n");
    EXPECT_EQ(d.gamma, (std::vector<double>{0.01, 0.02, 0.03}));
    EXPECT_NE(error_of("T\n&CASE NBLADE=3, FREF=1., IAERO=0, DPI = 0.01, 0.02 /\n")
                  .find("DPI = 2 values for NBLADE = 3"),
              std::string::npos);
}

// Expected: the study rules in the card form too (the study card's fields):
// SWFROM in columns 11-20 with a blank SWEEP, and NMC without SIGMAF (line 5:
// title, control, cascade, ring, study).
TEST(Deck, StudyRulesOnCards)
{
    const std::string head = "S\n" + i5(2) + i5(0) + "\n" + blank(60) + f("50.") + "\n\n";
    EXPECT_EQ(error_of(head + blank(10) + f("0.5") + "\n"),
              "t.deck:5:11: error: case 1 ('S'), study card: SWFROM = 0.5 has no effect without "
              "SWEEP; allowed SWEEP = 'name' with SWFROM, SWTO and NSWEEP, or no SWFROM");
    EXPECT_EQ(error_of(head + blank(50) + f("10") + "\n"),
              "t.deck:5:51: error: case 1 ('S'), study card: NMC = 10 with SIGMAF = 0 draws the "
              "tuned rotor every time; allowed SIGMAF > 0 with NMC > 0, or SWEEP = 'SIGMAF'");
    EXPECT_EQ(one(head + blank(40) + f("0.01") + f("10") + "\n").nmc, 10);
}

// Expected: without --strict the card warnings are on the Case (position and
// text) and the case reads; with it the same deck is an error at that field.
TEST(Deck, CardWarningsAndStrict)
{
    const std::string deck = "W\n" + i5(2) + i5(0) + "\n" + blank(60) + f("5 0.") + "\n\n\n";
    const Case c = one(deck);
    EXPECT_EQ(c.fref_hz, 50.0);  // Fortran BN: the blank is ignored
    ASSERT_EQ(c.warnings.size(), 1u);
    EXPECT_EQ(c.warnings[0].text(),
              "t.deck:3:61: warning: case 1 ('W'), cascade card: blank inside the number '5 0.' "
              "in columns 61-70, read as '50.' (blanks ignored); allowed a number without blanks");
    expect_strict_error_at(deck, 3, 61);
    EXPECT_TRUE(one("N\n&CASE NBLADE=2, IAERO=0, FREF=50. /\n").warnings.empty());
}

// Expected: a card whose bad value a warning explains keeps that warning with
// its error, in deck order (a new user saw only "MACH = 795 is out of range"
// for '0 795'); with --strict the warning is an error and the range error is
// listed once, not twice; the warnings of a good card come in column order
// (the blank at column 61 before the text after the last field).
TEST(Deck, WarningsExplainTheirErrorsInDeckOrder)
{
    const std::string bad = "W\n" + i5(2) + i5(0) + "\n" + blank(20) + f("0 795") + blank(30) +
        f("50.") + "\n\n\n";
    const std::string warn =
        "t.deck:3:21: warning: case 1 ('W'), cascade card: blank inside the number '0 795' in "
        "columns 21-30, read as '0795' (blanks ignored); allowed a number without blanks";
    try {
        read_deck(bad, "t.deck", 1);
        ADD_FAILURE() << "the deck read";
    } catch (const nml::Error& e) {
        const std::string text = e.what();
        EXPECT_EQ(text.find(warn + "\nt.deck:3:21: error: "), 0u) << text;
    }
    mistflut::DeckOptions strict;
    strict.strict = true;
    try {
        read_deck(bad, "t.deck", 1, strict);
        ADD_FAILURE() << "--strict read the deck";
    } catch (const mistflut::DeckErrors& e) {
        EXPECT_EQ(e.errors.size(), 2u) << e.what();  // the blank, then the range, once each
    }
    const std::string two = "W\n" + i5(2) + i5(0) + "\n" + blank(60) + f("5 0.") + " x\n\n\n";
    const Case c = one(two);
    ASSERT_EQ(c.warnings.size(), 2u);
    EXPECT_EQ(c.warnings[0].pos.col, 61);
    EXPECT_EQ(c.warnings[1].pos.col, 72);
}

// Expected: NAMELIST takes the last of a scalar's repeated assignments (the
// value read is 120), and the reader warns at the last one, naming both
// (a new user's FREF given twice was taken silently); with --strict it is an
// error there; an array element assigned twice is no such case.
TEST(Deck, RepeatedScalarWarnsAndStrictRefuses)
{
    const std::string deck =
        "T\n&CASE NBLADE = 4, FREF = 100., IAERO = 0, IMECH = 0,\n"
        "  FREF = 120. /\n";
    const Case c = one(deck);
    EXPECT_EQ(c.fref_hz, 120.0);
    ASSERT_EQ(c.warnings.size(), 1u);
    EXPECT_EQ(c.warnings[0].text(),
              "t.deck:3:3: warning: FREF is given 2 times (2:19 and 3:3): the last value is "
              "taken; allowed each variable once");
    expect_strict_error_at(deck, 3, 3);
    EXPECT_TRUE(one("T\n&CASE NBLADE = 2, FREF = 100., IAERO = 0, IMECH = 0, GAMMA(1) = 0.1,\n"
                    "  GAMMA(1) = 0.2 /\n")
                    .warnings.empty());
}

// Expected: a deck without NBLADE still says which other required scalars it
// lacks (all errors at once, docs/deck.md; a new user saw them only after
// adding NBLADE); the arrays, whose range NBLADE decides, are not checked.
TEST(Deck, MissingNbladeHidesNoOtherMissingScalar)
{
    const std::string e = error_of("T\n&CASE FREF = 100., SOVERC = 0.8 /\n");
    EXPECT_EQ(e.find("t.deck:2:33: error: NBLADE is missing;"), 0u) << e;
    EXPECT_NE(e.find("STAGGR is missing (required when IAERO = 1)"), std::string::npos) << e;
    EXPECT_NE(e.find("AMU is missing (required when IAERO = 1)"), std::string::npos) << e;
    EXPECT_EQ(e.find("SOVERC is missing"), std::string::npos) << e;
}

// Expected: a card has 80 columns, so text past column 80 of a title card is
// not part of the title: the title is columns 1-80, and the rest is a warning
// at column 81 naming the columns cut (81-85 here: 85 characters); with
// --strict it is an error there. A title of exactly 80 columns (and trailing
// blanks past 80) gives nothing.
TEST(Deck, LongTitleWarnsAndStrictRefuses)
{
    const std::string title80(80, 'T');
    const std::string group = "\n&CASE NBLADE=2, IAERO=0, FREF=50. /\n";
    const Case c = one(title80 + "CUT!!" + group);
    EXPECT_EQ(c.title, title80);
    ASSERT_EQ(c.warnings.size(), 1u);
    EXPECT_EQ(c.warnings[0].text(),
              "t.deck:1:81: warning: the title card has text past column 80 (columns 81-85 are "
              "not part of the title); allowed a title of at most 80 columns");
    EXPECT_TRUE(one(title80 + "     " + group).warnings.empty());
    expect_strict_error_at(title80 + "CUT!!" + group, 1, 81);
}

// Expected: a misspelt name gone past, then a syntax error in the same group:
// both reported (line 2 then line 3), and the reading stops there (the next
// case's error is not reached). A malformed number is not a syntax error:
// it is reported and the reading goes on, to the next case's error.
TEST(Deck, RecoveredNameThenSyntaxError)
{
    EXPECT_EQ(error_of("T\n&CASE NBLADE=2, FREF=1., IAERO=0, IVECC=1,\n MACH=) /\n"
                       "U\n&CASE NBLADE=1 /\n"),
              "t.deck:2:35: error: unknown variable 'IVECC' in group &CASE; did you mean IVEC?\n"
              "t.deck:3:7: error: unbalanced parentheses: ')' without '('");
    EXPECT_EQ(error_of("T\n&CASE NBLADE=2, FREF=1., IAERO=0,\n MACH=1..2 /\n"
                       "U\n&CASE NBLADE=1, FREF=1., IAERO=0 /\n"),
              "t.deck:3:7: error: expected a real value for 'MACH', found the malformed number "
              "'1..2' (forms: 2, -1.5, .5, 1., 1.5E-3, 1.5D-3, 1.5-3)\n"
              "t.deck:5:14: error: NBLADE = 1 is out of range; allowed 2 <= NBLADE <= 2000");
}
