// The listing and the CSV tables (src/listing.cpp, src/tables.cpp), the run's
// promises (src/run.cpp, through run_decks and through the binary) and the
// progress line (src/progress.cpp): the page width, the deck reference's file
// names and columns to the letter, Fortran edit rules, results that do not
// depend on the thread count, outputs that never replace an input, progress
// arithmetic and its absence from every output.
#include "analysis.hpp"
#include "deck.hpp"
#include "listing.hpp"
#include "parallel.hpp"
#include "progress.hpp"
#include "run.hpp"
#include "studies.hpp"
#include "tables.hpp"
#include "test_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <dirent.h>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <sys/stat.h>

using namespace mistflut;

namespace {

using test_files::slurp;

std::vector<std::string> reference_decks()
{
    std::vector<std::string> decks;
    const std::string dir = std::string(MF_SOURCE_DIR) + "/reference_cases";
    DIR* d = opendir(dir.c_str());
    if (!d) return decks;
    while (const dirent* e = readdir(d)) {
        const std::string name = e->d_name;
        if (name.size() > 4 &&
            (name.substr(name.size() - 4) == ".nml" || name.substr(name.size() - 4) == ".crd"))
            decks.push_back(dir + "/" + name);
    }
    closedir(d);
    return decks;
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

// Expected: a line-printer page is 132 columns (issue "Foundation"); no value
// prints as nan or inf (fortran_f throws instead). Every reference deck, the
// studies included, is listed and measured.
TEST(Listing, ReferenceListingsFitTheLinePrinterPage)
{
    const std::vector<std::string> decks = reference_decks();
    ASSERT_GE(decks.size(), 10u);
    for (const std::string& path : decks) {
        for (const Case& c : read_deck(slurp(path), path, 1)) {
            const CaseResult r = analyse_case(c);
            const std::string text = listing_banner("0.0.0", {c}) + case_listing(c, r) +
                studies_listing(c, run_studies(c, r, 2));
            std::istringstream lines(text);
            std::string line;
            int number = 0;
            while (std::getline(lines, line)) {
                ++number;
                EXPECT_LE(line.size(), 132u) << path << " case " << c.number << " line " << number;
                EXPECT_EQ(line.find("nan"), std::string::npos) << path << ": " << line;
                EXPECT_EQ(line.find("inf"), std::string::npos) << path << ": " << line;
            }
        }
    }
}

// Expected: docs/deck.md "CSV files", the header rows as printed there, for a case
// that has every table (Smith aerodynamics, ring, vectors, Monte Carlo and a
// sweep: fig17's deck with studies added here).
TEST(Tables, FileNamesAndColumnsAreDeckMd)
{
    const std::string path = std::string(MF_SOURCE_DIR) + "/reference_cases/fig17_tp125_ring.nml";
    Case c = read_deck(slurp(path), path, 1).at(0);
    c.nmc = 4;
    c.sigmaf = 0.01;
    c.sweep = "AMU";
    c.swfrom = 0.7;
    c.swto = 0.8;
    c.nsweep = 2;
    const CaseResult r = analyse_case(c);
    auto files = case_tables(c, r);
    for (auto& f : study_tables(c, run_studies(c, r, 1))) files.insert(f);
    const std::map<std::string, std::string> deck_md = {
        {"case01_coefficients.csv",
         "r,beta_deg,CFa_re,CFa_im,CMa_re,CMa_im,CFq_re,CFq_im,CMq_re,CMq_im,CMeta_re,CMeta_im"},
        {"case01_eigenvalues.csv", "index,nu_re,nu_im,p_re,p_im,freq_hz,logdec,stable,nd"},
        {"case01_modes.csv", "index,blade,amp,phase_deg"},
        {"case01_harmonics.csv", "index,r,nd,strength"},
        {"case01_ring.csv", "n,freq_hz"},
        {"case01_support.csv", "k,l,re,im"},
        {"case01_montecarlo.csv", "sample,min_damping,freq_hz,nd"},
        {"case01_sweep.csv", "value,min_damping,freq_hz,nd"},
        {"case01_boundary.csv", "value,freq_hz,nd"},
    };
    for (const auto& want : deck_md) {
        ASSERT_EQ(files.count(want.first), 1u) << want.first;
        EXPECT_EQ(first_line(files.at(want.first)), want.second) << want.first;
    }
    // One row per phase, per eigenvalue, per support entry.
    auto rows = [&](const std::string& name) {
        const std::string& t = files.at(name);
        return static_cast<int>(std::count(t.begin(), t.end(), '\n')) - 1;
    };
    EXPECT_EQ(rows("case01_coefficients.csv"), 38);
    EXPECT_EQ(rows("case01_eigenvalues.csv"), 38);
    EXPECT_EQ(rows("case01_support.csv"), 38 * 38);
    EXPECT_EQ(rows("case01_montecarlo.csv"), 4);
}

// Expected: Fortran's Fw.d output rules (F77 13.5.9.2.1): a value too wide for
// its field prints as w asterisks; a value that rounds to zero prints without
// a minus sign here (a documented choice, so listings diff clean); E is
// 1PEw.d-like with a two-digit exponent.
TEST(Listing, FortranEditRules)
{
    EXPECT_EQ(fortran_f(1.25, 8, 3), "   1.250");
    EXPECT_EQ(fortran_f(-0.00004, 8, 4), "  0.0000");
    EXPECT_EQ(fortran_f(123456.0, 6, 2), "******");
    EXPECT_EQ(fortran_e(1098.0, 14, 6), "  1.098000E+03");
    EXPECT_EQ(fortran_e(-0.0, 10, 2), "  0.00E+00");
}

// Expected: a real negative component has phase 180 deg, whichever sign
// roundoff gives its zero imaginary part (arg = -180 for -1 - 0i).
TEST(Listing, PhaseOfANegativeComponentIs180)
{
    EXPECT_EQ(phase_degrees(cplx(-1.0, -0.0)), 180.0);
    EXPECT_NEAR(phase_degrees(cplx(-1.0, -1e-17)), 180.0, 1e-12);
    EXPECT_NEAR(phase_degrees(cplx(0.0, -1.0)), -90.0, 1e-12);
    EXPECT_EQ(phase_degrees(cplx(0.0, 0.0)), 0.0);
}

// Expected: docs/deck.md "--threads N: results identical for any N". The studies
// deck (a sweep, Monte Carlo and ITERF) run by the real binary with 1 and 2
// threads gives byte-identical listings and CSV files.
TEST(Driver, ThreadCountDoesNotChangeAnyOutput)
{
    const std::string bin = std::string(MF_BINARY_DIR) + "/mistflut";
    const std::string deck = std::string(MF_SOURCE_DIR) + "/reference_cases/study_tp125.nml";
    const std::string out = std::string(MF_BINARY_DIR) + "/test_run_threads";
    ASSERT_EQ(
        std::system(("rm -rf '" + out + "' && mkdir -p '" + out + "/t1' '" + out + "/t2'").c_str()),
        0);
    for (const char* t : {"1", "2"}) {
        const std::string cmd = "'" + bin + "' --threads " + t + " --csv '" + out + "/t" + t +
            "' -o '" + out + "/t" + t + "/listing' '" + deck + "'";
        ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    }
    for (const char* f : {"listing", "case01_sweep.csv", "case01_boundary.csv",
                          "case02_montecarlo.csv", "case03_eigenvalues.csv"}) {
        const std::string a = slurp(out + "/t1/" + f), b = slurp(out + "/t2/" + f);
        EXPECT_FALSE(a.empty()) << f;
        EXPECT_EQ(a, b) << f;
    }
}

// Expected: a SUMMARY resting on legacy coefficients more than kLegacyWarn
// (1e-2) off the converged ones says so, with the count of such phases and
// the largest offset taken here from the phases themselves (the accuracy
// table's legacy_difference, computed beside the legacy solution wherever the
// cheap indicator fires); the converged run (ICONV = 1) has no such note. The
// TP125 deck: its phase next to the resonance is 1.73e-2 off.
TEST(Listing, SummarySaysWhenLegacyCoefficientsAreOff)
{
    const std::string path = std::string(MF_SOURCE_DIR) + "/reference_cases/fig09_tp125.nml";
    Case c = read_deck(slurp(path), path, 1).at(0);
    ASSERT_EQ(c.iconv, 0);
    const CaseResult r = analyse_case(c);
    int off = 0;
    for (const PhaseResult& ph : r.phases)
        off += (ph.smith.legacy_difference >= 0.0 ? ph.smith.legacy_difference
                                                  : ph.smith.legacy_indicator) > kLegacyWarn;
    ASSERT_GT(off, 0);
    const std::string text = case_listing(c, r);
    const std::string summary = text.substr(text.find(" SUMMARY\n"));
    EXPECT_NE(summary.find("THIS ANSWER RESTS ON LEGACY COEFFICIENTS (NCOLL = 5)"),
              std::string::npos);
    EXPECT_NE(summary.find("AT " + std::to_string(off) + " OF 38 PHASES"), std::string::npos)
        << summary;
    c.iconv = 1;
    const std::string converged = case_listing(c, analyse_case(c));
    EXPECT_EQ(converged.find("RESTS ON LEGACY"), std::string::npos);
}

// Expected: the three aerodynamic paths feed one eigenproblem, so the same
// coefficients give the same eigenvalues: IAERO = 1 (Smith, fig09's TP125
// deck), IAERO = 3 with Smith's LE coefficients supplied (Eq. 13 applied by
// the program), IAERO = 2 with the resulting C_M(eta) supplied. The values
// pass through no text here, so they agree to rounding (1e-13).
TEST(Driver, SuppliedCoefficientsGiveTheSmithEigenvalues)
{
    const std::string path = std::string(MF_SOURCE_DIR) + "/reference_cases/fig09_tp125.nml";
    Case smith = read_deck(slurp(path), path, 1).at(0);
    smith.gamma[3] = 0.01;  // a little mistuning, so that the modes mix phases
    smith.dpi.assign(smith.nblade, 0.001);
    const CaseResult rs = analyse_case(smith);
    Case le = smith, cm = smith;
    le.iaero = 3;
    cm.iaero = 2;
    for (const PhaseResult& ph : rs.phases) {
        le.cfa.push_back(ph.smith.c.cfa);
        le.cma.push_back(ph.smith.c.cma);
        le.cfq.push_back(ph.smith.c.cfq);
        le.cmq.push_back(ph.smith.c.cmq);
        cm.cmeta.push_back(ph.cm);
    }
    for (const Case* other : {&le, &cm}) {
        const CaseResult ro = analyse_case(*other);
        ASSERT_EQ(ro.eigen.modes.size(), rs.eigen.modes.size());
        for (std::size_t i = 0; i < rs.eigen.modes.size(); ++i)
            EXPECT_LT(std::abs(ro.eigen.modes[i].p - rs.eigen.modes[i].p), 1e-13)
                << "IAERO " << other->iaero << " mode " << i + 1;
    }
}

namespace {

// A fresh, empty directory below the build tree for one test.
std::string scratch_dir(const std::string& name)
{
    const std::string dir = std::string(MF_BINARY_DIR) + "/test_run_" + name;
    EXPECT_EQ(std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()), 0);
    return dir;
}

void write_text(const std::string& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary) << text;
}

bool exists(const std::string& path)
{
    struct stat st;
    return stat(path.c_str(), &st) == 0;
}

// Four uncoupled blades (IAERO = 0, IMECH = 0): every routine accepts it.
const char* const four_blades =
    "FOUR BLADES, NO COUPLING\n"
    "&CASE NBLADE = 4, FREF = 100., IAERO = 0, IMECH = 0, GAMMA = 0.01, -0.01, 0.02, 0,\n"
    "      DPI = 4*0.001 /\n";

// Twelve blades with supplied C_M(eta) and NMC Monte Carlo samples.
std::string monte_carlo_deck(int nmc)
{
    return "MONTE CARLO, TWELVE BLADES\n"
           "&CASE NBLADE = 12, FREF = 100., IAERO = 2, RFREQ = 1.5, AMU = 0.8, IVEC = 0,\n"
           "      CMETA = 12*(0.1,-0.05), DPI = 12*0.001, NMC = " +
        std::to_string(nmc) + ", SIGMAF = 0.01 /\n";
}

}  // namespace

// Expected: run_decks (run.hpp) with progress as a terminal would receive it
// (no delay, no interval) reports the Monte Carlo samples of case 1 and the
// sweep nodes of case 2 inside the count of cases; with quiet it reports nothing;
// the listing is the same either way, with no trace of the progress line
// (no carriage return, no escape). The listing is written to the stream given.
TEST(Run, ProgressReachesOnlyTheTerminal)
{
    const std::string dir = scratch_dir("progress");
    write_text(dir + "/mc.deck",
               monte_carlo_deck(50) +
                   "A SWEEP OF AMU\n"
                   "&CASE NBLADE = 4, FREF = 100., IAERO = 2, RFREQ = 1.5,\n"
                   "      AMU = 0.8, CMETA = 4*(0.1,-0.05), SWEEP = 'AMU',\n"
                   "      SWFROM = 0.5, SWTO = 1.0, NSWEEP = 5 /\n");
    std::string progress, quiet_progress;
    std::ostringstream out, quiet_out;
    RunOptions opt;
    opt.decks = {dir + "/mc.deck"};
    opt.nthreads = 2;
    opt.out = &out;
    opt.progress_sink = &progress;
    opt.progress_delay_s = 0.0;
    opt.progress_interval_s = 0.0;
    const RunResult shown = run_decks(opt);
    opt.quiet = true;
    opt.out = &quiet_out;
    opt.progress_sink = &quiet_progress;
    const RunResult quiet = run_decks(opt);
    ASSERT_EQ(shown.status, exit_done) << shown.messages;
    ASSERT_EQ(quiet.status, exit_done) << quiet.messages;
    EXPECT_EQ(shown.messages, "");
    EXPECT_NE(progress.find("Monte Carlo samples 1/50"), std::string::npos) << progress;
    EXPECT_NE(progress.find("cases studied 1/2, sweep nodes 1/5"), std::string::npos) << progress;
    EXPECT_EQ(progress.substr(progress.size() - 4), "\r\x1b[K");  // erased at the end
    EXPECT_EQ(quiet_progress, "");
    EXPECT_EQ(out.str(), quiet_out.str());
    EXPECT_NE(out.str().find("END OF LISTING, 2 CASES"), std::string::npos);
    EXPECT_EQ(out.str().find_first_of("\r\x1b"), std::string::npos);
}

// Expected: the run options that change a case's numbers leave their mark in its INPUT echo,
// as --converged does ("set by --converged"), so that a listing says how it was made: a
// deck's NCOLL replaced by --ncoll reads "set by --ncoll", and --legacy-error on the legacy
// solution says the converged one was computed beside it. Without the options, neither.
TEST(Run, OptionsThatChangeTheNumbersAreEchoed)
{
    const std::string dir = scratch_dir("echo");
    write_text(dir + "/tp.nml",
               "TP125 LEGACY\n&CASE NBLADE = 4, FREF = 100., IAERO = 1, SOVERC = 0.8134,\n"
               "      STAGGR = 29.75, MACH = 0.795, RFREQ = 1.79, ETA = 0.44, AMU = 0.76 /\n");
    for (bool with : {false, true}) {
        std::ostringstream out;
        RunOptions opt;
        opt.decks = {dir + "/tp.nml"};
        opt.out = &out;
        opt.quiet = true;
        if (with) {
            opt.ncoll = 4;
            opt.legacy_error = true;
        }
        const RunResult r = run_decks(opt);
        ASSERT_EQ(r.status, exit_done) << r.messages;
        EXPECT_EQ(out.str().find("NCOLL                 4") != std::string::npos,
                  with);  // default 5
        EXPECT_EQ(out.str().find("set by --ncoll") != std::string::npos, with);
        EXPECT_EQ(out.str().find("beside it at every phase (--legacy-error)") != std::string::npos,
                  with);
    }
}

// Expected: a value the deck left out and the table's rule made is marked in the INPUT echo
// with that rule, in the deck reference's words: FREF, not given beside FBLADE, is their mean
// (99 + 100 + 101 + 104)/4 = 101 Hz exactly (the sum and the quotient are exact in binary),
// and FRING, not given, is FREF. The same case with FREF and FRING given marks neither.
TEST(Run, ValuesFromTheirRuleAreMarkedInTheEcho)
{
    const std::string dir = scratch_dir("by_rule");
    const std::string ring =
        "IMECH = 1, EIRING = 8863.7, RRING = 0.5, RGYR = 0.02343162,\n"
        "      RMASS = 0.13933304, KBLADE = 2000., IVEC = 0,\n";
    for (bool given : {false, true}) {
        write_text(dir + "/f.nml",
                   "FBLADE\n&CASE NBLADE = 4, IAERO = 0, " + ring +
                       "      FBLADE = 99., 100., 101., 104.," +
                       (given ? " FREF = 101., FRING = 101." : "") + " /\n");
        std::ostringstream out;
        RunOptions opt;
        opt.decks = {dir + "/f.nml"};
        opt.out = &out;
        opt.quiet = true;
        const RunResult r = run_decks(opt);
        ASSERT_EQ(r.status, exit_done) << r.messages;
        const std::string fref =
                              "  FREF       1.010000E+02 Hz       reference (datum) blade "
                              "frequency w0/2pi",
                          fring =
                              "  FRING      1.010000E+02 Hz       frequency at which the "
                              "ring is characterised";
        const std::string mark_fref = given ? "\n" : ", default: mean of FBLADE\n",
                          mark_fring = given ? "\n" : ", default: FREF\n";
        EXPECT_NE(out.str().find(fref + mark_fref), std::string::npos) << out.str();
        EXPECT_NE(out.str().find(fring + mark_fring), std::string::npos) << out.str();
    }
}

// Expected: a --csv directory that an earlier run filled with more cases keeps those files
// (nothing is deleted), and the run says which files are not its own, naming them; a run
// into a fresh directory, or one that writes every file there, says nothing.
TEST(Run, EarlierRunsFilesInTheCsvDirectoryAreNamed)
{
    const std::string dir = scratch_dir("stale");
    write_text(dir + "/one.nml", four_blades);
    write_text(dir + "/two.nml", std::string(four_blades) + four_blades);
    auto run = [&](const std::string& deck) {
        RunOptions opt;
        opt.decks = {dir + "/" + deck};
        opt.csv_dir = dir + "/csv";
        opt.listing_path = dir + "/out.lst";
        opt.quiet = true;
        return run_decks(opt);
    };
    const RunResult first = run("two.nml");
    ASSERT_EQ(first.status, exit_done) << first.messages;
    EXPECT_EQ(first.messages.find("also holds"), std::string::npos) << first.messages;
    const RunResult again = run("two.nml");
    EXPECT_EQ(again.messages.find("also holds"), std::string::npos) << again.messages;
    const RunResult second = run("one.nml");
    ASSERT_EQ(second.status, exit_done) << second.messages;
    EXPECT_NE(second.messages.find("also holds"), std::string::npos) << second.messages;
    EXPECT_NE(second.messages.find("case02_eigenvalues.csv"), std::string::npos) << second.messages;
    EXPECT_EQ(second.messages.find("case01_"), std::string::npos) << second.messages;
    EXPECT_FALSE(slurp(dir + "/csv/case02_eigenvalues.csv").empty());  // left as it was
}

// Expected (README "Running"): an output that is the same file as an input
// deck -- the deck itself, a hard link to it, a symbolic link to it -- is bad
// input, exit 2 with "PATH: error: output would overwrite the input deck
// DECK", and the deck is left as it was.
TEST(Run, OutputNeverOverwritesADeck)
{
    const std::string dir = scratch_dir("overwrite");
    const std::string deck = dir + "/victim.nml";
    write_text(deck, four_blades);
    ASSERT_EQ(std::system(("ln '" + deck + "' '" + dir + "/hard.lst' && ln -s victim.nml '" + dir +
                           "/soft.lst'")
                              .c_str()),
              0);
    for (const std::string& out : {deck, dir + "/hard.lst", dir + "/soft.lst"}) {
        RunOptions opt;
        opt.decks = {deck};
        opt.listing_path = out;
        const RunResult r = run_decks(opt);
        EXPECT_EQ(r.status, exit_bad_input) << out;
        EXPECT_EQ(r.messages,
                  out + ": error: output would overwrite the input deck " + deck + "\n");
        EXPECT_EQ(slurp(deck), four_blades);
    }
    // And a different file beside it is written: the refusal is the deck's.
    RunOptions opt;
    opt.decks = {deck};
    opt.listing_path = dir + "/other.lst";
    ASSERT_EQ(run_decks(opt).status, exit_done);
    EXPECT_NE(slurp(dir + "/other.lst").find("END OF LISTING, 1 CASE"), std::string::npos);
}

// Expected: --csv creates the missing directory and its parents; when the run
// then fails (a bad second deck), the directories it made are removed again,
// so "nothing written" holds for directories too.
TEST(Run, CsvDirectoryIsCreatedAndRemovedOnFailure)
{
    const std::string dir = scratch_dir("mkdir");
    write_text(dir + "/good.deck", four_blades);
    write_text(dir + "/bad.deck", "NO NBLADE\n&CASE FREF = 100., IAERO = 0 /\n");
    RunOptions opt;
    opt.decks = {dir + "/good.deck", dir + "/bad.deck"};
    opt.csv_dir = dir + "/a/b/c";
    std::ostringstream out;
    opt.out = &out;
    const RunResult failed = run_decks(opt);
    EXPECT_EQ(failed.status, exit_bad_input);
    EXPECT_FALSE(exists(dir + "/a")) << failed.messages;
    EXPECT_EQ(out.str(), "");
    opt.decks = {dir + "/good.deck"};
    const RunResult done = run_decks(opt);
    ASSERT_EQ(done.status, exit_done) << done.messages;
    EXPECT_TRUE(exists(dir + "/a/b/c/case01_eigenvalues.csv"));
}

// Expected (README "Exit status", "Running on a cluster"): when several cases
// fail, the message is the lowest-numbered failing case's, whether it fails in
// its analysis (a plain case, one item of the loop over the cases) or in its
// study (a Monte Carlo case, run by itself after the items), for 1 and 2
// threads, and nothing is listed. The failures are those of run_faults.sh: a
// ring characterised on its own n = 2 frequency (34.841239136929367 Hz for
// that ring), and a Monte Carlo of SIGMAF = 0.6 (a blade ratio 1 + 0.6 z <= 0
// for z < -1.67, 4.8 % of the 40 x 4 draws; sample 3 has one).
TEST(Run, LowestFailingCaseNamedWhereverItFails)
{
    const std::string dir = scratch_dir("lowest_failure");
    const std::string plain = "FOUR BLADES\n&CASE NBLADE = 4, FREF = 100., IAERO = 0 /\n";
    const std::string ring =
        "RING ON ITS N=2 FREQUENCY\n"
        "&CASE NBLADE = 12, FREF = 100., IAERO = 0, IMECH = 2, EIRING = 1000., RRING = 0.5,\n"
        "      RGYR = 0.01, RMASS = 2., KSUPP = 0., KBLADE = 5000., FRING = 34.841239136929367 /\n";
    const std::string scatter =
        "WIDE SCATTER\n&CASE NBLADE = 4, FREF = 100., IAERO = 0, NMC = 40, SIGMAF = 0.6 /\n";
    write_text(dir + "/item_first.deck", plain + ring + scatter + plain);
    write_text(dir + "/study_first.deck", plain + scatter + ring + plain);
    for (int threads : {1, 2}) {
        for (const char* deck : {"item_first", "study_first"}) {
            std::ostringstream out;
            RunOptions opt;
            opt.decks = {dir + "/" + deck + ".deck"};
            opt.nthreads = threads;
            opt.out = &out;
            const RunResult r = run_decks(opt);
            const std::string title =
                std::string(deck) == "item_first" ? "RING ON ITS N=2 FREQUENCY" : "WIDE SCATTER";
            EXPECT_EQ(r.status, exit_numerical) << deck;
            EXPECT_EQ(r.messages.rfind("mistflut: numerical failure: case 2 (" + title + "): ", 0),
                      0u)
                << deck << ": " << r.messages;
            EXPECT_EQ(out.str(), "") << deck;
        }
    }
}

// Expected: the banner names the aerodynamics and the supports the listing's cases use,
// each once in case order, in the deck table's words (upper case, without the variable
// lists): a deck of a Smith case, an uncoupled one with the report's ring and a Smith case
// again reads "SMITH'S CASCADE THEORY; NO AERODYNAMIC COUPLING" and "NO MECHANICAL
// COUPLING; SHROUD RING, REPORT'S DISCRETISATION"; supplied coefficients are not called
// Smith's theory. No line passes the 132-column page.
TEST(Listing, BannerNamesTheModelsTheCasesUse)
{
    Case smith, ring, supplied;
    smith.iaero = 1;
    ring.iaero = 0;
    ring.imech = 1;
    supplied.iaero = 3;
    const std::string mixed = listing_banner("0.0.0", {smith, ring, smith});
    EXPECT_NE(mixed.find("AERODYNAMICS: SMITH'S CASCADE THEORY; NO AERODYNAMIC COUPLING."),
              std::string::npos)
        << mixed;
    EXPECT_NE(mixed.find("SUPPORT: NO MECHANICAL COUPLING; SHROUD RING, REPORT'S DISCRETISATION."),
              std::string::npos)
        << mixed;
    const std::string own = listing_banner("0.0.0", {supplied});
    EXPECT_NE(own.find("AERODYNAMICS: SUPPLIED LE COEFFICIENTS."), std::string::npos) << own;
    EXPECT_EQ(own.find("SMITH"), std::string::npos) << own;
    std::istringstream lines(mixed + own);
    for (std::string line; std::getline(lines, line);) EXPECT_LE(line.size(), 132u) << line;
}

// Expected: the eigenvalue table says when eigenvalues coincide, from closed
// forms: identical uncoupled blades (IAERO = 0, IMECH = 0) have every nu = 0;
// the tuned ring of the report's Fig. 1, without aerodynamics, has nu_r
// proportional to its support's circulant eigenvalue s_r = sum_l a(1, l)
// cos(2 pi r (l - 1)/N) (symmetric, so s_r = s_(N-r): pairs of +ND and -ND),
// so the rows that share their nu are those whose s_r another r shares,
// counted here from the support (1e-9 relative, the note's threshold; all 12
// here: ND 0 and ND 6 both have s = 0 as well); the mistuned TP125 deck's
// eigenvalues are all distinct, and its table has no such note.
TEST(Listing, CoincidingEigenvaluesAreNoted)
{
    const Case lone =
        read_deck("UNCOUPLED\n&CASE NBLADE = 4, FREF = 1000., IAERO = 0 /\n", "t.nml", 1).at(0);
    const std::string all = case_listing(lone, analyse_case(lone));
    EXPECT_NE(all.find("ALL EIGENVALUES COINCIDE"), std::string::npos);
    const std::string dir = std::string(MF_SOURCE_DIR) + "/reference_cases/";
    const Case ring = read_deck(slurp(dir + "fig01_ring12.nml"), "fig01", 1).at(0);
    const CaseResult rr = analyse_case(ring);
    const int n = ring.nblade;
    std::vector<double> s(n, 0.0);
    double big = 0.0;
    for (int r = 0; r < n; ++r) {
        for (int l = 0; l < n; ++l) s[r] += rr.support[l] * std::cos(2.0 * pi * r * l / n);
        big = std::max(big, std::fabs(s[r]));
    }
    int expected = 0, paired = 0;
    for (int r = 0; r < n; ++r)
        for (int q = 0; q < n; ++q)
            if (q != r && std::fabs(s[r] - s[q]) <= 1e-9 * big) {
                ++expected;
                break;
            }
    double scale = 1.0;
    for (const FlutterMode& a : rr.eigen.modes) scale = std::max(scale, std::abs(a.nu));
    for (const FlutterMode& a : rr.eigen.modes) {
        int same = 0;
        for (const FlutterMode& b : rr.eigen.modes) same += std::abs(a.nu - b.nu) <= 1e-9 * scale;
        paired += same >= 2;
    }
    EXPECT_EQ(paired, expected);
    EXPECT_GE(expected, 10);
    const std::string pairs = case_listing(ring, rr);
    EXPECT_NE(pairs.find("ROWS WITH THE SAME NU ARE ONE EIGENVALUE"), std::string::npos);
    EXPECT_EQ(pairs.find("ALL EIGENVALUES COINCIDE"), std::string::npos);
    const Case mistuned = read_deck(slurp(dir + "fig13_tp125_mistuned.nml"), "fig13", 1).at(0);
    const std::string none = case_listing(mistuned, analyse_case(mistuned));
    EXPECT_EQ(none.find("ONE EIGENVALUE OF SEVERAL MODES"), std::string::npos);
    EXPECT_EQ(none.find("ALL EIGENVALUES COINCIDE"), std::string::npos);
}

// Expected: a single case shows progress too: its coefficient sets (38 for
// the TP125 deck, one per phase) are a counted loop of the progress line,
// while the deck's one case is not shown; the listing is the one --quiet
// writes.
TEST(Run, ProgressOfASingleCaseCountsItsCoefficientSets)
{
    std::string progress, quiet_progress;
    std::ostringstream out, quiet_out;
    RunOptions opt;
    opt.decks = {std::string(MF_SOURCE_DIR) + "/reference_cases/fig09_tp125.nml"};
    opt.out = &out;
    opt.progress_sink = &progress;
    opt.progress_delay_s = 0.0;
    opt.progress_interval_s = 0.0;
    ASSERT_EQ(run_decks(opt).status, exit_done);
    opt.quiet = true;
    opt.out = &quiet_out;
    opt.progress_sink = &quiet_progress;
    ASSERT_EQ(run_decks(opt).status, exit_done);
    EXPECT_NE(progress.find("mistflut: coefficient sets 1/38"), std::string::npos) << progress;
    EXPECT_NE(progress.find("coefficient sets 37/38"), std::string::npos) << progress;
    EXPECT_EQ(progress.find("cases analysed"), std::string::npos) << progress;
    EXPECT_EQ(quiet_progress, "");
    EXPECT_EQ(out.str(), quiet_out.str());
}
