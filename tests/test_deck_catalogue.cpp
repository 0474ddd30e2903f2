// Tests of the deck layer (src/deck*.cpp), continued from test_deck.cpp: batch
// decks, the catalogue of bad decks in tests/bad_decks (messages and exit
// statuses in bad_decks/EXPECTED), and the one table of deck variables behind
// docs/deck.md, the defaults, --help and --ncoll.
#include "deck_test_util.hpp"

#include "deck.hpp"
#include "deck_check_detail.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using mistflut::Case;
using mistflut::read_deck;
using namespace deck_test;

// ---- Batch decks ----

// Expected: cases numbered from first_number in deck order (docs/deck.md: cases run
// in order; main numbers across decks), forms mixed freely, blank lines
// between cases skipped, titles kept without trailing blanks.
TEST(Deck, BatchOfMixedForms)
{
    const std::string deck =
        "\n\nFIRST   \n&CASE NBLADE=2, FREF=1., IAERO=0 /\n\n"
        "SECOND, CARDS\n" +
        i5(3) + i5(0) + "\n" + blank(60) + f("2.") +
        "\n\n\n\n   \nTHIRD\n$case nblade=4, fref=3., iaero=0 $end\n";
    const std::vector<Case> cs = read_deck(deck, "b.deck", 7);
    ASSERT_EQ(cs.size(), 3u);
    EXPECT_EQ(cs[0].number, 7);
    EXPECT_EQ(cs[0].title, "FIRST");
    EXPECT_EQ(cs[0].where.line, 3);
    EXPECT_EQ(cs[1].number, 8);
    EXPECT_TRUE(cs[1].card_form);
    EXPECT_EQ(cs[1].nblade, 3);
    EXPECT_EQ(cs[1].fref_hz, 2.0);
    EXPECT_EQ(cs[2].number, 9);
    EXPECT_EQ(cs[2].title, "THIRD");
    EXPECT_EQ(cs[2].nblade, 4);
    EXPECT_EQ(cs[2].where.file, "b.deck");
}

// Expected: the title is columns 1-80 (A80); columns 81- are dropped.
TEST(Deck, TitleIsEightyColumns)
{
    const std::string t(85, 'X');
    EXPECT_EQ(one(t + "\n&CASE NBLADE=2, FREF=1., IAERO=0 /\n").title, std::string(80, 'X'));
}

// Expected: a swept variable need not be given and starts at SWFROM
// (namelist/README.md "Checks"); here RFREQ, required for IAERO = 2, comes from the sweep.
TEST(Deck, SweptVariableStartsAtSwfrom)
{
    const Case c =
        one("S\n&CASE NBLADE=2, FREF=1., IAERO=2, AMU=1., CMETA=(0,0),(0,0),\n"
            " SWEEP=' rfreq ', SWFROM=0.5, SWTO=2., NSWEEP=4 /\n");
    EXPECT_EQ(c.sweep, "RFREQ");
    EXPECT_EQ(c.rfreq, 0.5);
    EXPECT_EQ(c.swto, 2.0);
}

// NBLADE at the top of the range (max_blades = 2000): the deck layer sizes
// the per-blade vectors, no allocation failure (docs/deck.md: N x N matrices later).
TEST(Deck, LargestNblade)
{
    const Case c = one("BIG\n&CASE NBLADE=2000, FREF=1., IAERO=0, GAMMA(2000)=0.5 /\n");
    EXPECT_EQ(c.gamma.size(), 2000u);
    EXPECT_EQ(c.gamma[1999], 0.5);
}

// ---- The catalogue of bad decks ----

// Each line of tests/bad_decks/EXPECTED: FILE <TAB> EXIT STATUS <TAB> MESSAGE.
// The message is exactly what read_deck throws (with the file's name as
// given, bad_decks/FILE); exit status 2 is docs/deck.md's "bad input".
TEST(Deck, BadDeckCatalogue)
{
    const std::string dir = std::string(MF_SOURCE_DIR) + "/tests/bad_decks/";
    std::ifstream manifest(dir + "EXPECTED");
    ASSERT_TRUE(manifest) << dir << "EXPECTED";
    struct Entry {
        std::string file;
        int status;
        std::string message;
    };
    std::vector<Entry> entries;
    std::string line;
    while (std::getline(manifest, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (line.compare(0, 2, "\t\t") == 0) {  // a further line of the entry's message
            ASSERT_FALSE(entries.empty()) << line;
            entries.back().message += "\n" + line.substr(2);
            continue;
        }
        const std::size_t t1 = line.find('\t'), t2 = line.find('\t', t1 + 1);
        ASSERT_NE(t2, std::string::npos) << line;
        entries.push_back(
            {line.substr(0, t1), std::stoi(line.substr(t1 + 1, t2 - t1 - 1)), line.substr(t2 + 1)});
    }
    for (const Entry& e : entries) {
        std::ifstream in(dir + e.file, std::ios::binary);
        ASSERT_TRUE(in) << e.file;
        std::ostringstream text;
        text << in.rdbuf();
        mistflut::DeckOptions options;
        options.strict = e.file.rfind("strict_", 0) == 0;  // run_catalogue.sh: --strict
        int got_status = 0;
        std::string got;
        try {
            read_deck(text.str(), "bad_decks/" + e.file, 1, options);
        } catch (const nml::Error& x) {
            got_status = 2;
            got = x.what();
        } catch (const std::exception& x) {
            got_status = 99;
            got = std::string("not an nml::Error: ") + x.what();
        }
        EXPECT_EQ(got_status, e.status) << e.file << ": " << got;
        EXPECT_EQ(got, e.message) << e.file;
    }
    EXPECT_GE(entries.size(), 40u);
}

// ---- One table: the reference document, --help and --ncoll ----

// The text of docs/deck.md ("" when it cannot be read).
static std::string deck_md()
{
    std::ifstream in(std::string(MF_SOURCE_DIR) + "/docs/deck.md");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Expected: docs/deck.md's variable table (between its two markers) is the
// table of the code, character for character (issue 13: one source of truth;
// the document is checked against the code). On failure the code's table is
// printed to paste into docs/deck.md.
TEST(Deck, ReferenceTableIsTheCodes)
{
    const std::string doc = deck_md();
    ASSERT_FALSE(doc.empty()) << "docs/deck.md";
    const std::string begin = "<!-- deck table begin -->\n", end = "<!-- deck table end -->";
    const std::size_t b = doc.find(begin), e = doc.find(end);
    ASSERT_NE(b, std::string::npos);
    ASSERT_NE(e, std::string::npos);
    EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), mistflut::deck_reference_table())
        << "the code's table:\n"
        << mistflut::deck_reference_table();
}

// Expected: docs/deck.md's "does not use" rule names exactly the variables
// whose row says, through used_when, which IAERO or IMECH uses them (the
// builder's check_no_effect reads the same rows), so the list cannot drift.
TEST(Deck, NoEffectListIsTheTables)
{
    const std::string doc = deck_md();
    ASSERT_FALSE(doc.empty()) << "docs/deck.md";
    const std::size_t b = doc.find("* A variable the case's IAERO or IMECH does not use");
    ASSERT_NE(b, std::string::npos);
    const std::string rule = doc.substr(b, doc.find("\n* ", b + 1) - b);
    std::set<std::string> listed, table;
    for (std::size_t at = rule.find('`'); at != std::string::npos; at = rule.find('`', at + 1)) {
        const std::size_t e = rule.find('`', at + 1);
        const std::string name = rule.substr(at + 1, e - at - 1);
        if (mistflut::find_deck_variable(name)) listed.insert(name);
        at = e;
    }
    for (const mistflut::DeckVariable& v : mistflut::deck_variables())
        if (mistflut::deck_detail::used_when(v)) table.insert(v.name);
    EXPECT_EQ(listed, table);
}

// Expected: the table's defaults are what the builder applies: a case giving
// only NBLADE, FREF and IAERO = 0 has, for every scalar integer or real
// variable with a typed default, that default in the Case (checked through
// the echoing names below), and a deck variable row for every name of the
// NAMELIST group.
TEST(Deck, TableDefaultsAreApplied)
{
    const Case c = one("T\n&CASE NBLADE = 3, FREF = 10., IAERO = 0 /\n");
    auto dflt = [](const char* name) { return mistflut::find_deck_variable(name)->value; };
    EXPECT_EQ(c.mach, dflt("MACH"));
    EXPECT_EQ(c.ncoll, dflt("NCOLL"));
    EXPECT_EQ(c.iconv, dflt("ICONV"));
    EXPECT_EQ(c.atol, dflt("ATOL"));
    EXPECT_EQ(c.imech, dflt("IMECH"));
    EXPECT_EQ(c.ksupp, dflt("KSUPP"));
    EXPECT_EQ(c.nharm, dflt("NHARM"));
    EXPECT_EQ(c.ivec, dflt("IVEC"));
    EXPECT_EQ(c.nmc, dflt("NMC"));
    EXPECT_EQ(c.sigmaf, dflt("SIGMAF"));
    EXPECT_EQ(c.iseed, dflt("ISEED"));
    EXPECT_EQ(c.iterf, dflt("ITERF"));
    EXPECT_EQ(c.gamma, std::vector<double>(3, dflt("GAMMA")));
    EXPECT_EQ(c.dpi, std::vector<double>(3, dflt("DPI")));
    EXPECT_EQ(c.jrat, std::vector<double>(3, dflt("JRAT")));
    EXPECT_EQ(c.fring_hz, c.fref_hz);  // the rule "FREF"
}

// Expected: --ncoll takes exactly the deck's NCOLL range (2..50), the same
// constants the table's row holds.
TEST(Deck, NcollRangeIsTheTables)
{
    EXPECT_FALSE(mistflut::ncoll_allowed(mistflut::ncoll_min - 1));
    EXPECT_TRUE(mistflut::ncoll_allowed(mistflut::ncoll_min));
    EXPECT_TRUE(mistflut::ncoll_allowed(mistflut::ncoll_max));
    EXPECT_FALSE(mistflut::ncoll_allowed(mistflut::ncoll_max + 1));
    EXPECT_EQ(mistflut::allowed_text(*mistflut::find_deck_variable("NCOLL")), "2 <= NCOLL <= 50");
    EXPECT_EQ(error_of("T\n&CASE NBLADE=2, FREF=1., IAERO=0, NCOLL=51 /\n"),
              "t.deck:2:41: error: NCOLL = 51 is out of range; allowed 2 <= NCOLL <= 50");
}

// Expected: --help's summary has one line per variable (the long meanings
// wrapped onto lines that start blank), no line beyond 100 columns, and its
// columns aligned: every meaning, first or continued, starts in one column
// (GAMMAM(k,m) and the longest defaults once pushed theirs right).
TEST(Deck, HelpSummaryFromTable)
{
    std::istringstream in(mistflut::deck_summary());
    std::string line;
    std::size_t named = 0, indent = 0;
    std::vector<std::string> firsts;
    while (std::getline(in, line)) {
        EXPECT_LE(line.size(), 100u) << line;
        if (line.compare(0, 3, "   ") != 0) {
            ++named;
            firsts.push_back(line);
        } else {
            const std::size_t at = line.find_first_not_of(' ');
            if (indent == 0) indent = at;
            EXPECT_EQ(at, indent) << line;
        }
    }
    EXPECT_EQ(named, mistflut::deck_variables().size());
    ASSERT_GT(indent, 0u);
    for (const std::string& f : firsts) {
        ASSERT_GT(f.size(), indent) << f;
        EXPECT_EQ(f[indent - 1], ' ') << f;
        EXPECT_NE(f[indent], ' ') << f;
    }
}

// Expected: an enumeration's words for one value, from the table's meaning.
TEST(Deck, ChoiceText)
{
    const auto& iaero = *mistflut::find_deck_variable("IAERO");
    EXPECT_EQ(mistflut::choice_text(iaero, 1), "Smith's cascade theory");
    EXPECT_EQ(mistflut::choice_text(iaero, 0), "no aerodynamic coupling");
    EXPECT_EQ(mistflut::choice_text(*mistflut::find_deck_variable("ICONV"), 1),
              "converged solution to ATOL");
}
