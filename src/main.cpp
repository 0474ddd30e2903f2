// mistflut: the command line (docs/deck.md, README "Running").
//   mistflut [options] DECK...      ("-" reads standard input)
// Parses and checks the options, then hands the run to run_decks (run.hpp),
// which reads, computes and writes; its status is the exit status: 0 done,
// 2 bad input (a bad option among them), 3 numerical failure. Long options
// must be spelled out: no abbreviation is taken for another option.
#include "deck.hpp"
#include "distributed.hpp"
#include "run.hpp"

#include <boost/program_options.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#ifndef MISTFLUT_VERSION
#define MISTFLUT_VERSION "0"
#endif

namespace po = boost::program_options;
using namespace mistflut;

namespace {

// --threads above this is refused: results do not depend on it, and tens of
// thousands of threads exhaust the process limit (std::thread then throws).
constexpr int max_threads = 1024;

void usage(std::ostream& os, const po::options_description& opts)
{
    os << "usage: mistflut [options] DECK...   (- reads standard input)\n"
          "Blade torsional flutter of a mistuned rotor with aerodynamic (Smith) and\n"
          "shroud-ring coupling; see README.md and namelist/README.md for the deck.\n\n"
       << opts << "\nDeck variables (docs/deck.md):\n"
       << deck_summary()
       << "\nExit status: 0 done; 2 bad input (FILE:LINE:COL: error: ...), nothing written;\n"
          "3 numerical failure (the case is named), nothing written. With --plot, gnuplot\n"
          "runs after every file is in place: not on PATH, exit 2, a script it rejects,\n"
          "exit 3, the tables and scripts kept to rerun by hand (README.md).\n";
}

// The option values' own checks; an empty string when they pass.
std::string check_options(const po::variables_map& vm, const RunOptions& run)
{
    if (run.decks.empty()) return "mistflut: error: no deck given (mistflut --help)";
    const auto stdin_count = std::count(run.decks.begin(), run.decks.end(), std::string("-"));
    if (stdin_count > 1)
        return "mistflut: error: standard input (-) is given " + std::to_string(stdin_count) +
            " times; allowed '-' once among the decks (standard input can be read only once)";
    const std::pair<const char*, const char*> paths[] = {
        {"listing", "-o (--listing)"}, {"csv", "--csv"}, {"plot", "--plot"}};
    for (const auto& [name, shown] : paths) {
        if (!vm.count(name)) continue;
        const std::string path = vm[name].as<std::string>();
        if (path.empty())
            return std::string("mistflut: error: ") + shown +
                " is given an empty path; allowed a file or directory name";
        // "-o --csv out deck": boost takes the next word as the value, whatever it is
        if (path.size() > 1 && path[0] == '-')
            return std::string("mistflut: error: ") + shown + " is given '" + path +
                "', which reads as an option; allowed a file or directory name (one "
                "beginning with '-' as ./" +
                path + ")";
    }
    // the listing is a file, --csv and --plot directories: one path cannot be both
    for (const auto& [name, shown] : {paths[1], paths[2]}) {
        if (!vm.count("listing") || !vm.count(name)) continue;
        std::error_code e1, e2;
        const std::string listing = vm["listing"].as<std::string>(),
                          other = vm[name].as<std::string>();
        const std::filesystem::path a = std::filesystem::weakly_canonical(listing, e1),
                                    b = std::filesystem::weakly_canonical(other, e2);
        if (e1 || e2 ? listing == other : a == b)
            return std::string("mistflut: error: -o (--listing) and ") + shown +
                " name the same path '" + listing +
                "'; allowed different paths (the listing is a "
                "file, " +
                shown + " a directory)";
    }
    if (vm.count("ncoll") && !ncoll_allowed(run.ncoll))
        return "mistflut: error: --ncoll " + std::to_string(run.ncoll) +
            " is outside the allowed range " + std::to_string(ncoll_min) + ".." +
            std::to_string(ncoll_max);
    if (vm.count("threads") && (run.nthreads < 1 || run.nthreads > max_threads))  // real threads
        return "mistflut: error: --threads " + std::to_string(run.nthreads) +
            " is outside the allowed range 1.." + std::to_string(max_threads);
    return "";
}

// A command-line error of boost::program_options, in main's words. Boost
// names an option by its long form whatever was typed ("-o" alone gives
// "option '--listing'"), so an option with a short form is named by both.
std::string option_error_text(const po::error& e, const po::options_description& opts)
{
    const std::string help = "\n(mistflut --help lists the options)";
    const auto* named = dynamic_cast<const po::error_with_option_name*>(&e);
    const std::string canonical = named ? named->get_option_name() : "";  // "--listing"
    const po::option_description* od =
        canonical.size() > 2 ? opts.find_nothrow(canonical.substr(2), false) : nullptr;
    if (!od) return std::string("mistflut: error: ") + e.what() + help;
    const std::string shown =
        od->canonical_display_name(po::command_line_style::allow_dash_for_short);
    const bool both = shown.size() == 2 && shown[0] == '-';  // "-o"; else the bare long name
    const std::string names = both ? shown + " (" + canonical + ")" : canonical;
    const auto* syntax = dynamic_cast<const po::invalid_command_line_syntax*>(&e);
    if (syntax && syntax->kind() == po::invalid_syntax::missing_parameter) {
        const std::string value = od->semantic()->name();  // "FILE"
        return "mistflut: error: " + names + " is given no " + value + "; allowed " +
            (both ? shown + " " + value + " or " : std::string()) + canonical + " " + value + help;
    }
    std::string text = e.what();
    const std::string quoted = "'" + canonical + "'";
    const std::size_t at = text.find(quoted);
    if (both && at != std::string::npos)
        text.replace(at, quoted.size(), "'" + shown + "' or " + quoted);
    return "mistflut: error: " + text + help;
}

// Where the other ranks' messages go: nowhere (rank 0 prints them).
std::ostream& quiet_stream()
{
    static std::ostream none(nullptr);
    return none;
}

}  // namespace

int main(int argc, char** argv)
{
    const DistributedSession session(argc, argv);  // every rank runs all of this
    std::ostream& err = rank_index() == 0 ? std::cerr : quiet_stream();
    std::ostream& out = rank_index() == 0 ? std::cout : quiet_stream();
    RunOptions run;
    run.version = MISTFLUT_VERSION;
    po::options_description opts("options");
    const std::string ncoll_help = "override NCOLL for every case (" + std::to_string(ncoll_min) +
        ".." + std::to_string(ncoll_max) + ")";
    const std::string threads_help = "worker threads, 1.." + std::to_string(max_threads) +
        " (default all cores); results do not depend on it";
    po::options_description_easy_init add = opts.add_options();
    add("listing,o", po::value(&run.listing_path)->value_name("FILE"),
        "listing to FILE (default standard output); written whole or not at all");
    add("csv", po::value(&run.csv_dir)->value_name("DIR"),
        "write the CSV tables of every case into DIR (created if missing)");
    add("plot", po::value(&run.plot_dir)->value_name("DIR"),
        "draw pictures (PNG and SVG) into DIR (created if missing)");
    add("ncoll", po::value(&run.ncoll)->value_name("N"), ncoll_help.c_str());
    add("converged", po::bool_switch(&run.converged), "set ICONV=1 for every case");
    add("legacy-error", po::bool_switch(&run.legacy_error),
        "list the legacy (ICONV=0) coefficients' difference to the converged ones for every "
        "phase");
    add("strict", po::bool_switch(&run.strict), "treat deck warnings as errors");
    add("threads", po::value(&run.nthreads)->value_name("N"), threads_help.c_str());
    add("quiet,q", po::bool_switch(&run.quiet), "no progress line on standard error");
    add("help,h", "this text");
    add("version", "print the version");
    po::options_description hidden;
    hidden.add_options()("deck", po::value(&run.decks));
    po::options_description all;
    all.add(opts).add(hidden);
    po::positional_options_description pos;
    pos.add("deck", -1);
    const int style = po::command_line_style::default_style &
        ~po::command_line_style::allow_guessing;  // no --thread for --threads

    po::variables_map vm;
    try {
        po::store(
            po::command_line_parser(argc, argv).options(all).positional(pos).style(style).run(),
            vm);
        po::notify(vm);
    } catch (const po::error& e) {
        err << option_error_text(e, opts) << "\n";
        return exit_bad_input;
    }
    if (vm.count("help")) {
        usage(out, opts);
        return exit_done;
    }
    if (vm.count("version")) {
        out << "mistflut " << MISTFLUT_VERSION << "\n";
        return exit_done;
    }
    const std::string wrong = check_options(vm, run);
    if (!wrong.empty()) {
        err << wrong << "\n";
        return exit_bad_input;
    }
    const RunResult result = run_decks(run);
    err << result.messages << std::flush;
    return result.status;
}
