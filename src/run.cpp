// One mistflut run: decks in, listing, tables and pictures out (run.hpp).
#include "run.hpp"

#include "analysis.hpp"
#include "deck.hpp"
#include "distributed.hpp"
#include "failure.hpp"
#include "listing.hpp"
#include "files.hpp"
#include "interrupt.hpp"
#include "parallel.hpp"
#include "plots.hpp"
#include "progress.hpp"
#include "strip_plots.hpp"
#include "studies.hpp"
#include "tables.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

namespace mistflut {

namespace {

// Rethrows a routine's exception with the case named: a routine's
// std::invalid_argument is bad input (exit 2), anything else (NumericalFailure,
// std::bad_alloc, ...) fails the computation of that case (exit 3).
[[noreturn]] void rethrow_for_case(const Case& c, const std::exception_ptr& error)
{
    const std::string name = "case " + std::to_string(c.number) + " (" + c.title + "): ";
    try {
        std::rethrow_exception(error);
    } catch (const std::invalid_argument& e) {
        throw BadInput{nml::format_pos(c.where) + ": error: case " + std::to_string(c.number) +
                       ": " + e.what()};
    } catch (const std::exception& e) {
        throw NumericalFailure(name + e.what());
    } catch (...) {
        throw NumericalFailure(name + "unknown exception");
    }
}

// dir/name, without a doubled slash when dir ends in one.
std::string in_dir(const std::string& dir, const std::string& name)
{
    return !dir.empty() && dir.back() == '/' ? dir + name : dir + "/" + name;
}

// Every case of every deck, numbered across the decks, with the command
// line's overrides; each deck file's identity is added to inputs, and every
// deck warning (FILE:LINE:COL: warning: ...) to messages.
// text_of(d) is deck d's text.
std::vector<Case> read_cases(const RunOptions& opt,
                             const std::function<std::string(const std::string&)>& text_of,
                             std::string& messages)
{
    std::vector<Case> cases;
    DeckOptions deck_options;
    deck_options.strict = opt.strict;
    for (const std::string& d : opt.decks) {
        const std::string name = d == "-" ? "<stdin>" : d;
        const std::string text = text_of(d);
        std::vector<Case> more =
            read_deck(text, name, static_cast<int>(cases.size()) + 1, deck_options);
        for (const Case& c : more)
            for (const nml::Warning& w : c.warnings) messages += w.text() + "\n";
        cases.insert(cases.end(), more.begin(), more.end());
    }
    for (Case& c : cases) {
        if (opt.ncoll > 0) c.ncoll = opt.ncoll;
        if (opt.legacy_error) c.legacy_error = true;
        if (opt.converged) {
            c.iconv = 1;
            c.converged_by_option = true;
        }
    }
    return cases;
}

// Every case analysed with nthreads workers, then its studies, case by case
// with every thread. The first failure in case order is rethrown, naming its
// case, so the message does not depend on the thread count.
void compute(std::vector<Case>& cases, int nthreads, std::vector<CaseResult>& results,
             std::vector<Studies>& studies)
{
    const long n = static_cast<long>(cases.size());
    results.assign(cases.size(), CaseResult{});
    studies.assign(cases.size(), Studies{});
    progress_begin("cases analysed", n);
    parallel_for(static_cast<int>(n), nthreads, [&](int i) {
        try {
            results[i] = analyse_case(cases[i], nullptr, n == 1 ? nthreads : 1);
        } catch (...) {
            rethrow_for_case(cases[i], std::current_exception());
        }
        progress_step("cases analysed", n);
    });
    progress_begin("cases studied", n);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        try {
            // IARR = 1: the case becomes its best arrangement before its other studies.
            ArrangementResult arranged;
            if (cases[i].iarr == 1) {
                arranged = arrange_blades(cases[i], results[i], nthreads);
                adopt_best_arrangement(arranged, cases[i], results[i]);
            }
            studies[i] = run_studies(cases[i], results[i], nthreads);
            studies[i].have_arrangement = cases[i].iarr == 1;
            studies[i].arrangement = std::move(arranged);
        } catch (...) {
            rethrow_for_case(cases[i], std::current_exception());
        }
        progress_step("cases studied", n);
    }
}

// The listing, and every file of the run: path -> content. The CSV tables of
// each case are built once and go to --csv and to --plot (where the scripts
// read them); scripts receives the plot scripts' names, in case order.
std::string build_outputs(const RunOptions& opt, const std::vector<Case>& cases,
                          const std::vector<CaseResult>& results,
                          const std::vector<Studies>& studies,
                          std::map<std::string, std::string>& files,
                          std::vector<std::string>& scripts)
{
    std::string listing = listing_banner(opt.version);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        listing += case_listing(cases[i], results[i]);
        listing += studies_listing(cases[i], studies[i]);
        if (opt.csv_dir.empty() && opt.plot_dir.empty()) continue;
        std::map<std::string, std::string> tables = case_tables(cases[i], results[i]);
        for (auto& f : study_tables(cases[i], studies[i])) tables.insert(std::move(f));
        if (!opt.plot_dir.empty()) {
            for (const auto& f : tables) files[in_dir(opt.plot_dir, f.first)] = f.second;
            std::map<std::string, std::string> gp = case_plot_scripts(cases[i], results[i]);
            for (auto& f : study_plot_scripts(cases[i], studies[i])) gp.insert(std::move(f));
            for (auto& f : strip_plot_scripts(cases[i], results[i])) gp.insert(std::move(f));
            for (auto& f : gp) {
                scripts.push_back(f.first);
                files[in_dir(opt.plot_dir, f.first)] = std::move(f.second);
            }
        }
        if (!opt.csv_dir.empty())
            for (auto& f : tables) files[in_dir(opt.csv_dir, f.first)] = std::move(f.second);
    }
    listing += "\n END OF LISTING, " + std::to_string(cases.size()) + " CASE" +
        (cases.size() == 1 ? "" : "S") + "\n";
    return listing;
}

// The pictures a script draws beside it: caseNN_<what>.png and .svg (plots.hpp).
std::vector<std::string> pictures_of(const std::string& dir,
                                     const std::vector<std::string>& scripts)
{
    std::vector<std::string> out;
    for (const std::string& s : scripts) {
        const std::string stem = in_dir(dir, s.substr(0, s.rfind('.')));
        out.push_back(stem + ".png");
        out.push_back(stem + ".svg");
    }
    return out;
}

// gnuplot draws every script in plot_dir, after every file is in place.
// Returns exit_done, or exit_numerical with the message when a script fails;
// gnuplot missing from PATH is bad input.
int draw_pictures(const std::string& plot_dir, const std::vector<std::string>& scripts,
                  std::string& messages)
{
    const char* path = std::getenv("PATH");
    const std::string gnuplot = find_gnuplot(path ? path : "");
    if (gnuplot.empty())
        throw BadInput{
            "mistflut: error: --plot needs gnuplot (pngcairo and svg terminals), "
            "which is not on PATH; the CSV tables and the scripts are in " +
            plot_dir +
            ": there, run gnuplot caseNN_<picture>.gp once it is "
            "installed"};
    for (const std::string& script : scripts) {
        std::string why;
        const int rc = run_gnuplot(gnuplot, plot_dir, script, false, &why);
        if (rc != 0) {
            messages += "mistflut: error: gnuplot failed on " + in_dir(plot_dir, script) + " (" +
                (why.empty() ? "exit status " + std::to_string(rc) : why) + ")\n";
            return exit_numerical;
        }
    }
    return exit_done;
}

// Everything before the computing, with its bad input found on rank 0 alone
// (directories made, decks read from files and standard input, the listing's
// place checked); every rank then has rank 0's verdict, its deck texts and
// its thread count, and reads the same cases from the same texts.
std::vector<Case> prepare(const RunOptions& opt, std::vector<std::string>& made,
                          std::string& messages, InputFiles& inputs, int& nthreads)
{
    Bytes shared;
    std::vector<Case> cases;
    std::exception_ptr failure;
    if (rank_index() == 0) {
        try {
            if (!opt.csv_dir.empty()) make_output_dir(opt.csv_dir, "--csv", made);
            if (!opt.plot_dir.empty()) make_output_dir(opt.plot_dir, "--plot", made);
            remove_dirs_on_stop(made);  // a SIGTERM before the outputs are in place
            if (!opt.listing_path.empty()) check_listing_dir(opt.listing_path);
            std::vector<std::string> texts;
            auto text_of = [&](const std::string& d) {
                texts.push_back(read_deck_text(d, opt.in ? *opt.in : std::cin, inputs));
                return texts.back();
            };
            cases = read_cases(opt, text_of, messages);
            if (!opt.listing_path.empty()) refuse_input(opt.listing_path, inputs);
            shared.put(nthreads);
            shared.put(texts.size());
            for (const std::string& t : texts) shared.put(t);
        } catch (...) {
            failure = std::current_exception();
        }
        if (rank_count() == 1 && failure) std::rethrow_exception(failure);
    }
    if (rank_count() == 1) return cases;
    Bytes verdict{broadcast_text(failure ? "bad" : shared.data), 0};
    if (failure) std::rethrow_exception(failure);
    if (verdict.data == "bad") throw BadInput{"mistflut: error: rank 0 found bad input"};
    if (rank_index() == 0) return cases;
    std::vector<std::string> texts;
    verdict.get(nthreads);
    verdict.get(texts);
    std::size_t next = 0;
    return read_cases(
        opt, [&](const std::string&) { return texts[next++]; }, messages);
}

// run_decks without the catching of failures; directories it creates are
// added to made (removed again by the caller on failure). The progress line
// is erased once the computing is over, before the listing can reach the
// same terminal.
int run_or_throw(const RunOptions& opt, ProgressReporter* progress, std::vector<std::string>& made,
                 std::string& messages)
{
    int nthreads = opt.nthreads > 0
        ? opt.nthreads
        : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (opt.decks.empty()) throw BadInput{"mistflut: error: no deck given (mistflut --help)"};
    // Fail before computing, not after.
    InputFiles inputs;
    std::vector<Case> cases = prepare(opt, made, messages, inputs, nthreads);

    std::vector<CaseResult> results;
    std::vector<Studies> studies;
    compute(cases, nthreads, results, studies);
    if (progress) progress->finish();
    if (rank_index() != 0) return exit_done;  // rank 0 writes every output

    std::map<std::string, std::string> files;
    std::vector<std::string> scripts;
    const std::string listing = build_outputs(opt, cases, results, studies, files, scripts);
    for (const auto& f : files) refuse_input(f.first, inputs);
    const std::vector<std::string> pictures = pictures_of(opt.plot_dir, scripts);
    for (const std::string& p : pictures) refuse_input(p, inputs);
    if (!opt.listing_path.empty()) {
        const std::string where = resolved_path(opt.listing_path);
        for (const auto& f : files)
            if (resolved_path(f.first) == where)
                throw BadInput{opt.listing_path + ": error: -o: the same file as the table " +
                               f.first};
        for (const std::string& p : pictures)  // gnuplot would overwrite the listing
            if (resolved_path(p) == where)
                throw BadInput{opt.listing_path + ": error: -o: the same file as the picture " + p};
        files[opt.listing_path] = listing;
    }
    write_all(files);
    made.clear();  // the directories now hold the outputs
    keep_dirs_on_stop();
    std::ostream& out = opt.out ? *opt.out : std::cout;
    if (opt.listing_path.empty() && !(out << listing << std::flush))
        throw BadInput{"<stdout>: error: writing the listing failed: " +
                       std::string(std::strerror(errno))};
    return opt.plot_dir.empty() ? exit_done : draw_pictures(opt.plot_dir, scripts, messages);
}

// The progress reporter of a run: the test's sink, else standard error when
// it is a terminal; none with --quiet.
std::unique_ptr<ProgressReporter> progress_for(const RunOptions& opt)
{
    if (opt.quiet || rank_index() != 0) return nullptr;
    if (opt.progress_sink) {
        std::string* sink = opt.progress_sink;
        return std::make_unique<ProgressReporter>([sink](const std::string& s) { *sink += s; },
                                                  opt.progress_delay_s, opt.progress_interval_s);
    }
    if (!isatty(STDERR_FILENO)) return nullptr;
    return std::make_unique<ProgressReporter>(
        [](const std::string& s) { std::fwrite(s.data(), 1, s.size(), stderr); },
        opt.progress_delay_s, opt.progress_interval_s);
}

}  // namespace

RunResult run_decks(const RunOptions& opt)
{
    RunResult res;
    std::vector<std::string> made;
    const std::unique_ptr<ProgressReporter> progress = progress_for(opt);
    progress_install(progress.get());
    try {
        res.status = run_or_throw(opt, progress.get(), made, res.messages);
    } catch (const BadInput& e) {
        res = RunResult{exit_bad_input, res.messages + e.message + "\n"};
    } catch (const nml::Error& e) {
        res = RunResult{exit_bad_input, res.messages + e.what() + "\n"};
    } catch (const NumericalFailure& e) {
        res = RunResult{exit_numerical,
                        res.messages + "mistflut: numerical failure: " + e.what() + "\n"};
    } catch (const std::exception& e) {
        res = RunResult{exit_numerical, res.messages + "mistflut: error: " + e.what() + "\n"};
    } catch (...) {
        res = RunResult{exit_numerical, res.messages + "mistflut: error: unknown exception\n"};
    }
    progress_install(nullptr);
    if (progress) progress->finish();
    remove_made_dirs(made);
    keep_dirs_on_stop();
    return res;
}

}  // namespace mistflut
