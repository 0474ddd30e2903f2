// SIGTERM and SIGINT during a run (interrupt.hpp). The handler only calls
// rmdir, sigaction and raise, all async-signal-safe (POSIX.1-2017 2.4.3); the
// paths it reads are copied into storage that stays put while it is
// installed.
#include "interrupt.hpp"

#include <csignal>
#include <memory>
#include <unistd.h>

namespace mistflut {

namespace {

std::vector<std::string>* stop_paths = nullptr;  // owned; outermost first
const char* const* stop_cstrs = nullptr;         // stop_paths' c_str()s
volatile std::sig_atomic_t stop_count = 0;
struct sigaction old_term, old_int;
bool installed = false;

extern "C" void remove_dirs_and_stop(int sig)
{
    for (std::sig_atomic_t i = stop_count; i > 0; --i) rmdir(stop_cstrs[i - 1]);
    struct sigaction dfl = {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, nullptr);
    raise(sig);
}

void free_paths()
{
    delete[] stop_cstrs;
    delete stop_paths;
    stop_cstrs = nullptr;
    stop_paths = nullptr;
}

}  // namespace

void remove_dirs_on_stop(const std::vector<std::string>& made)
{
    keep_dirs_on_stop();
    if (made.empty()) return;
    auto paths = std::make_unique<std::vector<std::string>>(made);
    auto cstrs = std::make_unique<const char*[]>(paths->size());
    for (std::size_t i = 0; i < paths->size(); ++i) cstrs[i] = (*paths)[i].c_str();
    stop_paths = paths.release();
    stop_cstrs = cstrs.release();
    stop_count = static_cast<std::sig_atomic_t>(stop_paths->size());
    struct sigaction on_stop = {};
    on_stop.sa_handler = remove_dirs_and_stop;
    sigemptyset(&on_stop.sa_mask);
    sigaddset(&on_stop.sa_mask, SIGTERM);  // one handler at a time
    sigaddset(&on_stop.sa_mask, SIGINT);
    // A signal the run was started to ignore (nohup, a background job's SIGINT)
    // stays ignored.
    sigaction(SIGTERM, nullptr, &old_term);
    sigaction(SIGINT, nullptr, &old_int);
    if (old_term.sa_handler != SIG_IGN) sigaction(SIGTERM, &on_stop, nullptr);
    if (old_int.sa_handler != SIG_IGN) sigaction(SIGINT, &on_stop, nullptr);
    installed = true;
}

void keep_dirs_on_stop()
{
    if (!installed) return;
    sigaction(SIGTERM, &old_term, nullptr);
    sigaction(SIGINT, &old_int, nullptr);
    installed = false;
    stop_count = 0;
    free_paths();
}

}  // namespace mistflut
