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
        if (opt.ncoll > 0) {
            c.ncoll = opt.ncoll;
            c.ncoll_by_option = true;
        }
        if (opt.legacy_error) c.legacy_error = true;
        if (opt.converged) {
            c.iconv = 1;
            c.converged_by_option = true;
        }
    }
    return cases;
}

// A case's part of the outputs, rendered where the case was computed: its
// listing and its files by name (CSV tables, plot scripts), each in name
// order; or, status != 0, how the case failed (rethrow_for_case's exit status
// and message).
struct CaseOutput {
    std::string listing;
    std::vector<std::string> table_names, tables, script_names, scripts;
    int status = exit_done;
    std::string failure;
};

// CaseOutput's fields in their byte order, f(fields...) (for distributed_for).
template <class O, class F>
void output_fields(O& o, F&& f)
{
    f(o.listing, o.table_names, o.tables, o.script_names, o.scripts, o.status, o.failure);
}

// Case c's listing, and with --csv or --plot its tables (built once, for
// both), with --plot its plot scripts.
CaseOutput render_case(const RunOptions& opt, const Case& c, const CaseResult& r, const Studies& st)
{
    CaseOutput out;
    out.listing = case_listing(c, r) + studies_listing(c, st);
    if (opt.csv_dir.empty() && opt.plot_dir.empty()) return out;
    std::map<std::string, std::string> tables = case_tables(c, r);
    for (auto& f : study_tables(c, st)) tables.insert(std::move(f));
    for (auto& f : tables) {
        out.table_names.push_back(f.first);
        out.tables.push_back(std::move(f.second));
    }
    if (opt.plot_dir.empty()) return out;
    std::map<std::string, std::string> gp = case_plot_scripts(c, r);
    for (auto& f : study_plot_scripts(c, st)) gp.insert(std::move(f));
    for (auto& f : strip_plot_scripts(c, r)) gp.insert(std::move(f));
    for (auto& f : gp) {
        out.script_names.push_back(f.first);
        out.scripts.push_back(std::move(f.second));
    }
    return out;
}

// Case c's failure into out, as rethrow_for_case words it.
void record_failure(const Case& c, const std::exception_ptr& error, CaseOutput& out)
{
    try {
        rethrow_for_case(c, error);
    } catch (const BadInput& e) {
        out.status = exit_bad_input;
        out.failure = e.message;
    } catch (const NumericalFailure& e) {
        out.status = exit_numerical;
        out.failure = e.what();
    }
}

[[noreturn]] void throw_failure(const CaseOutput& out)
{
    if (out.status == exit_bad_input) throw BadInput{out.failure};
    throw NumericalFailure(out.failure);
}

// The cases below `below`, in case order, that have loops of their own
// (has_item_loops) when own, that have none (the items of the run's loop
// over its cases) when not.
std::vector<int> cases_with(const std::vector<Case>& cases, bool own, int below)
{
    std::vector<int> out;
    for (int i = 0; i < below; ++i)
        if (has_item_loops(cases[i]) == own) out.push_back(i);
    return out;
}

// The lowest failing case of outputs at idx (as rank 0 holds them) on every
// rank, with its failure; the case count when none fails.
int lowest_failure(const std::vector<int>& idx, std::vector<CaseOutput>& outputs)
{
    Bytes found;
    if (rank_index() == 0) {
        int f = static_cast<int>(outputs.size());
        for (int i : idx)
            if (outputs[i].status != exit_done) {
                f = i;
                break;
            }
        found.put(f);
        if (f < static_cast<int>(outputs.size()))
            found.put_each(outputs[f].failure, outputs[f].status);
    }
    Bytes all{broadcast_text(found.data), 0};
    int f = 0;
    all.get(f);
    if (f < static_cast<int>(outputs.size()) && rank_index() != 0)
        all.get_each(outputs[f].failure, outputs[f].status);
    return f;
}

// The analysis of every case with loops of its own (own), each into its slot
// of results, on every rank; a failure goes to the case's output. Those
// without strips at once on nthreads, then each strip case by itself, its
// strips spread (strip_aerodynamics).
void analyse_own(const std::vector<Case>& cases, const std::vector<int>& own, int nthreads,
                 std::vector<CaseResult>& results, std::vector<CaseOutput>& outputs)
{
    const long n = static_cast<long>(own.size());
    std::vector<int> whole, strips;
    for (int i : own) (cases[i].iblade == 3 ? strips : whole).push_back(i);
    auto analyse = [&](int i, int threads) {
        try {
            results[i] = analyse_case(cases[i], nullptr, threads);
        } catch (...) {
            record_failure(cases[i], std::current_exception(), outputs[i]);
        }
        progress_step("cases analysed", n);
    };
    if (n > 0) progress_begin("cases analysed", n);
    parallel_for(static_cast<int>(whole.size()), nthreads, [&](int k) { analyse(whole[k], 1); });
    for (int i : strips) analyse(i, nthreads);
}

// Every case computed and rendered (rank 0 holds the outputs). The cases
// with loops of their own (has_item_loops) are analysed first (analyse_own);
// the cases without are the items of one distributed loop: analysed, studied
// (ITERF) and rendered wherever they land, one thread each. Then each case
// with loops of its own is studied by every rank together with nthreads, its
// items spread, in case order. A failure is the lowest failing case's, on
// every rank, whatever the thread and rank count; cases above a failure
// known already are not computed.
std::vector<CaseOutput> compute(const RunOptions& opt, std::vector<Case>& cases, int nthreads)
{
    const int n = static_cast<int>(cases.size());
    std::vector<CaseOutput> outputs(cases.size());
    std::vector<CaseResult> results(cases.size());
    const std::vector<int> own = cases_with(cases, true, n);
    analyse_own(cases, own, nthreads, results, outputs);
    const int failed_own = lowest_failure(own, outputs);
    const std::vector<int> items = cases_with(cases, false, failed_own);
    progress_begin("cases studied", n);
    distributed_for(
        static_cast<int>(items.size()), nthreads,
        [&](int k) {
            const int i = items[k];
            try {
                const CaseResult r = analyse_case(cases[i], nullptr, 1);
                outputs[i] = render_case(opt, cases[i], r, run_studies(cases[i], r, 1));
            } catch (...) {
                record_failure(cases[i], std::current_exception(), outputs[i]);
            }
            progress_step("cases studied", n);
        },
        [&](int k, Bytes& b) {
            output_fields(outputs[items[k]], [&](const auto&... v) { b.put_each(v...); });
        },
        [&](int k, Bytes& b) {
            output_fields(outputs[items[k]], [&](auto&... v) { b.get_each(v...); });
        },
        DistributedOptions{"cases studied", true});
    const int failed = std::min(failed_own, lowest_failure(items, outputs));
    std::vector<Studies> studies(cases.size());
    for (int i : own) {
        if (i >= failed) break;
        Studies& st = studies[i];
        try {
            // IARR = 1: the case becomes its best arrangement before its other studies.
            ArrangementResult arranged;
            if (cases[i].iarr == 1) {
                arranged = arrange_blades(cases[i], results[i], nthreads);
                adopt_best_arrangement(arranged, cases[i], results[i]);
            }
            st = run_studies(cases[i], results[i], nthreads);
            st.have_arrangement = cases[i].iarr == 1;
            st.arrangement = std::move(arranged);
        } catch (...) {
            rethrow_for_case(cases[i], std::current_exception());
        }
        progress_step("cases studied", n);
    }
    if (failed < n) throw_failure(outputs[failed]);
    // Rendered after the last loop over the ranks, so that nothing rank 0
    // alone does can stop it short of one the others wait in.
    if (rank_index() == 0)
        for (int i : own) outputs[i] = render_case(opt, cases[i], results[i], studies[i]);
    return outputs;
}

// The listing, and every file of the run: path -> content. The CSV tables of
// each case go to --csv and to --plot (where the scripts read them); scripts
// receives the plot scripts' names, in case order.
std::string build_outputs(const RunOptions& opt, const std::vector<Case>& cases,
                          const std::vector<CaseOutput>& outputs,
                          std::map<std::string, std::string>& files,
                          std::vector<std::string>& scripts)
{
    std::string listing = listing_banner(opt.version, cases);
    for (const CaseOutput& o : outputs) {
        listing += o.listing;
        for (std::size_t k = 0; k < o.tables.size(); ++k) {
            if (!opt.plot_dir.empty()) files[in_dir(opt.plot_dir, o.table_names[k])] = o.tables[k];
            if (!opt.csv_dir.empty()) files[in_dir(opt.csv_dir, o.table_names[k])] = o.tables[k];
        }
        for (std::size_t k = 0; k < o.scripts.size(); ++k) {
            scripts.push_back(o.script_names[k]);
            files[in_dir(opt.plot_dir, o.script_names[k])] = o.scripts[k];
        }
    }
    listing += "\n END OF LISTING, " + std::to_string(outputs.size()) + " CASE" +
        (outputs.size() == 1 ? "" : "S") + "\n";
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

// A warning for each output directory holding caseNN_ files this run did not write (an
// earlier run's, with more cases or other studies): they are left as they were, and a
// reader of the directory should know which files are this run's. written: the run's files
// (path -> text) and pictures.
void warn_stale_files(const RunOptions& opt, const std::map<std::string, std::string>& written,
                      const std::vector<std::string>& pictures, std::string& messages)
{
    for (const std::string* dir : {&opt.csv_dir, &opt.plot_dir}) {
        if (dir->empty()) continue;
        std::vector<std::string> stale;
        for (const std::string& name : case_files(*dir)) {
            const std::string path = in_dir(*dir, name);
            if (!written.count(path) &&
                std::find(pictures.begin(), pictures.end(), path) == pictures.end())
                stale.push_back(name);
        }
        if (stale.empty()) continue;
        std::string names;
        for (std::size_t k = 0; k < stale.size() && k < 5; ++k) names += (k ? ", " : "") + stale[k];
        if (stale.size() > 5) names += " and " + std::to_string(stale.size() - 5) + " more";
        messages += "mistflut: warning: " + *dir + " also holds " + std::to_string(stale.size()) +
            " file" + (stale.size() == 1 ? "" : "s") +
            " this run did not write (an earlier run's), left as they were: " + names + "\n";
    }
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

    const std::vector<CaseOutput> outputs = compute(opt, cases, nthreads);
    if (progress) progress->finish();
    if (rank_index() != 0) return exit_done;  // rank 0 writes every output

    std::map<std::string, std::string> files;
    std::vector<std::string> scripts;
    const std::string listing = build_outputs(opt, cases, outputs, files, scripts);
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
    warn_stale_files(opt, files, pictures, messages);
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
