// One mistflut run after its command line is parsed (main.cpp): read every
// deck, validate every case, compute every case and its studies, then write
// the listing, the CSV tables and the pictures. Callable from tests without
// spawning the binary.
// Promises (README "Running"): exit 0 done; 2 bad input, 3 numerical failure,
// and with 2 or 3 no output file is written (with the two exceptions README
// names: a failing standard output, and gnuplot, which runs last). Every deck
// is read and every case validated before any computation, every case is
// computed before any output, and outputs go to temporary files renamed into
// place only when all of them were written whole. No output may be the same
// file as an input deck (same device and inode: links count): exit 2.
// --csv and --plot directories are created with their parents when missing,
// only once every file is ready to be written.
// In an MPI job (distributed.hpp) every rank computes, rank 0 alone reads the
// decks (the others parse its texts), makes the directories and writes; every
// rank returns the same status, but for a failure in writing (rank 0 alone).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace mistflut {

constexpr int exit_done = 0;
constexpr int exit_bad_input = 2;
constexpr int exit_numerical = 3;

struct RunOptions {
    std::vector<std::string> decks;  // paths, in order; "-" reads `in`
    std::string listing_path;        // empty: the listing goes to `out`
    std::string csv_dir;             // empty: no CSV tables
    std::string plot_dir;            // empty: no pictures
    int ncoll = 0;                   // > 0: NCOLL of every case
    bool converged = false;          // ICONV = 1 for every case
    bool strict = false;             // deck warnings are errors
    bool legacy_error = false;       // legacy coefficients' difference to the converged ones
    int nthreads = 0;                // workers; 0: every core
    bool quiet = false;              // no progress line
    std::string version = "0";       // printed in the listing's banner
    std::istream* in = nullptr;      // the "-" deck; nullptr: std::cin
    std::ostream* out = nullptr;     // the listing without listing_path; nullptr: std::cout
    // The progress line is written to stderr when it is a terminal; tests set
    // progress_sink to receive it as a terminal would (quiet still wins).
    std::string* progress_sink = nullptr;
    double progress_delay_s = 2.0;     // run time before the first progress line
    double progress_interval_s = 0.5;  // least time between two progress lines
};

struct RunResult {
    int status = exit_done;  // exit_done, exit_bad_input or exit_numerical
    std::string messages;    // for standard error, each line ending in '\n'
};

// The whole run; never throws (every failure is a status and a message).
RunResult run_decks(const RunOptions& options);

}  // namespace mistflut
