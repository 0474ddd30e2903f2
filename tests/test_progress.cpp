// Tests of the progress line (src/progress.cpp): its duration format, the
// nested fraction and time left, open loops, counting from several threads and
// the delay before anything is printed. Each expected value is computed by hand
// in the test's comment.
#include "parallel.hpp"
#include "progress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

using namespace mistflut;

// Expected: whole seconds rounded up below a minute, then minutes and
// zero-padded seconds, then hours and minutes (progress.hpp); negative and
// non-finite estimates print as 0 s rather than garbage.
TEST(Progress, DurationFormat)
{
    EXPECT_EQ(format_duration(0.0), "0 s");
    EXPECT_EQ(format_duration(0.2), "1 s");
    EXPECT_EQ(format_duration(59.0), "59 s");
    EXPECT_EQ(format_duration(59.5), "1 min 00 s");
    EXPECT_EQ(format_duration(61.0), "1 min 01 s");
    EXPECT_EQ(format_duration(3599.0), "59 min 59 s");
    EXPECT_EQ(format_duration(3600.0), "1 h 00 min");
    EXPECT_EQ(format_duration(3725.0), "1 h 02 min");
    EXPECT_EQ(format_duration(-5.0), "0 s");
    EXPECT_EQ(format_duration(std::nan("")), "0 s");
}

// Expected: the nested share f = (d1 + d2/N2)/N1 (progress.hpp): 1 of 4 cases
// done and half the samples of the next, f = (1 + 50/100)/4 = 0.375; after
// 30 s the time left is 30 (1 - f)/f = 50 s exactly. Exact in binary, so
// compared with ==.
TEST(Progress, FractionAndTimeLeft)
{
    const std::vector<ProgressLoop> loops = {{"cases studied", 1, 4, {}},
                                             {"Monte Carlo samples", 50, 100, {}}};
    EXPECT_EQ(fraction_done(loops), 0.375);
    EXPECT_EQ(progress_text(loops, 30.0),
              "mistflut: cases studied 1/4, Monte Carlo samples 50/100; about 50 s left");
    // Nothing done yet: no estimate; a loop of one item is not shown.
    EXPECT_EQ(progress_text({{"cases studied", 0, 1, {}}, {"sweep points", 0, 20, {}}}, 9.0),
              "mistflut: sweep points 0/20");
    EXPECT_EQ(progress_text({{"cases studied", 0, 1, {}}}, 9.0), "");  // nothing to print
    EXPECT_EQ(fraction_done({}), 0.0);
    // A line wider than a terminal row is cut to 79 characters.
    const std::vector<ProgressLoop> wide = {{std::string(90, 'x'), 1, 2, {}}};
    EXPECT_EQ(progress_text(wide, 1.0).size(), 79u);
}

// Expected: an open loop (a sweep's batch of nodes, refinement rounds may
// follow) promises no time left: whatever its share, the line gives the time
// so far (40 s, the elapsed time passed in) instead, so an estimate cannot
// jump when the next round starts. The share itself is unchanged (1/2 of 1/3).
TEST(Progress, OpenLoopGivesTimeSoFarNotTimeLeft)
{
    const std::vector<ProgressLoop> loops = {{"cases studied", 1, 3, {}},
                                             {"sweep nodes", 6, 12, {}, true}};
    EXPECT_EQ(fraction_done(loops), 0.5);
    EXPECT_EQ(progress_text(loops, 40.0),
              "mistflut: cases studied 1/3, sweep nodes 6/12, more may follow; 40 s so far");
    // Shown even when its batch is a single node.
    EXPECT_EQ(progress_text({{"sweep nodes", 0, 1, {}, true}}, 2.0),
              "mistflut: sweep nodes 0/1, more may follow; 2 s so far");
}

// Expected: with no delay and no interval every step prints one line, under
// the reporter's lock: 1000 steps from 4 threads print the counts 1..1000,
// each once (a lost update would repeat or skip a count), the loop closes at
// its total, and finish erases the line.
TEST(Progress, ThreadSafeCounting)
{
    std::vector<std::string> lines;
    ProgressReporter reporter([&](const std::string& s) { lines.push_back(s); }, 0.0, 0.0);
    parallel_for(1000, 4, [&](int) { reporter.step("samples", 1000); });
    ASSERT_EQ(lines.size(), 1000u);
    std::set<std::string> counts;
    for (const std::string& l : lines) {
        ASSERT_EQ(l.substr(0, 19), "\rmistflut: samples ");
        ASSERT_EQ(l.substr(l.size() - 3), "\x1b[K");
        counts.insert(l.substr(19, l.find('/') - 19));
    }
    EXPECT_EQ(counts.size(), 1000u);
    EXPECT_EQ(counts.count("1"), 1u);
    EXPECT_EQ(counts.count("1000"), 1u);
    reporter.finish();
    EXPECT_EQ(lines.back(), "\r\x1b[K");
}

// Expected: nothing is printed before the delay (here far longer than the
// test), and finish then prints nothing either: a short run shows no line.
// A step of an outer loop closes the loops inside it.
TEST(Progress, QuietBeforeTheDelayAndNesting)
{
    std::string text;
    {
        ProgressReporter slow([&](const std::string& s) { text += s; }, 1e9, 0.0);
        slow.step("samples", 10);
        slow.finish();
    }
    EXPECT_EQ(text, "");
    std::vector<std::string> lines;
    ProgressReporter r([&](const std::string& s) { lines.push_back(s); }, 0.0, 0.0);
    r.begin("sweep points", 3);
    r.step("samples", 10);
    EXPECT_NE(lines.back().find("sweep points 0/3, samples 1/10"), std::string::npos);
    r.step("sweep points", 3);  // the samples of point 1 are over
    EXPECT_NE(lines.back().find("sweep points 1/3; about"), std::string::npos);
    r.step("samples", 10);  // point 2's samples start again from 1
    EXPECT_NE(lines.back().find("sweep points 1/3, samples 1/10"), std::string::npos);
}
