// The per-item cost of spreading a study over MPI ranks (src/distributed.cpp)
// against the item itself, one 38-blade Monte Carlo sample (TP125-like, the
// flutter eigenproblem of src/studies.cpp). Run under mpirun with 2 ranks:
//   mpirun -np 2 bench_distributed
// BM_round_trip: a distributed loop over items whose body does nothing and
// whose result is one Monte Carlo sample's (a LeastStable, 24 bytes): the
// wall time per item is the scheduling round trip, the messages, the bytes
// and the final broadcast; counters give messages and bytes per item.
// BM_monte_carlo_sample: one sample of monte_carlo on one rank, one thread.
// The goal: the first under 1 % of the second. Every rank runs the
// loops: rank 0 broadcasts each loop's item count, the others follow until 0.
#include "analysis.hpp"
#include "bench_cases.hpp"
#include "distributed.hpp"
#include "parallel.hpp"
#include "studies.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

using namespace mistflut;

namespace {

constexpr int items_per_loop = 2000;

// items results of a sample's size, through every rank; rank 0 only
// schedules, so every item makes the round trip.
void distributed_loop(int items)
{
    std::vector<LeastStable> out(static_cast<std::size_t>(items));
    const DistributedLoop loop{items,
                               1,
                               [&](int i) {
                                   out[i] = LeastStable{1.0 * i, 2.0, i};
                               },
                               [&](int i, Bytes& b) { b.put(out[i]); },
                               [&](int i, Bytes& b) { b.get(out[i]); },
                               false};
    run_distributed(loop);
    benchmark::DoNotOptimize(out.data());
}

void BM_round_trip(benchmark::State& state)
{
    const DistributionTraffic before = distribution_traffic();
    long long items = 0;
    for (auto _ : state) {
        broadcast_text(std::to_string(items_per_loop));
        distributed_loop(items_per_loop);
        items += items_per_loop;
    }
    const DistributionTraffic after = distribution_traffic();
    state.SetItemsProcessed(items);
    state.counters["ranks"] = rank_count();
    state.counters["messages/item"] = static_cast<double>(after.messages - before.messages) / items;
    state.counters["bytes/item"] = static_cast<double>(after.bytes - before.bytes) / items;
    state.counters["bcast_bytes/item"] =
        static_cast<double>(after.broadcast_bytes - before.broadcast_bytes) / items;
    state.counters["s/item"] = benchmark::Counter(
        static_cast<double>(items), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_round_trip)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_monte_carlo_sample(benchmark::State& state)
{
    const Case c = mistflut_bench::tp125_like(50);
    const CaseResult base = analyse_case(c);
    for (auto _ : state) {
        // Inside a local loop, so the samples stay on this rank and thread.
        parallel_for(1, 1, [&](int) {
            const MonteCarloResult mc = monte_carlo(c, base, 1);
            benchmark::DoNotOptimize(mc.mean);
        });
    }
    state.SetItemsProcessed(state.iterations() * c.nmc);
    state.counters["s/item"] =
        benchmark::Counter(static_cast<double>(state.iterations() * c.nmc),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_monte_carlo_sample)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv)
{
    DistributedSession session(argc, argv);
    if (rank_index() != 0) {  // follow rank 0's loops until it sends 0
        for (int n; (n = std::stoi(broadcast_text(""))) > 0;) distributed_loop(n);
        return 0;
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    broadcast_text("0");
    return 0;
}
