// The forced-response study of a case (IFORCE = 1; docs/theory.md §8.3): the
// deck's own blades, the amplification factor of every Monte Carlo sample
// (NMC > 0, the flutter Monte Carlo's random streams) and the worst-case
// mistuning search (IWORST = 1). Results do not depend on the thread count.
#pragma once

#include "forced.hpp"
#include "studies.hpp"

#include <vector>

namespace mistflut {

// Percentile q of ascending values (studies.hpp percentile()) with its
// distribution-free interval [x_(r), x_(s)] of at least 95 % coverage: K, the
// number of samples below the true percentile, is binomial(n, q), the interval
// holds it when r <= K <= s - 1, and r - 1 is the largest k with P(K <= k) <=
// percentile_tail, s the smallest with P(K >= s) <= percentile_tail (each tail
// at most 2.5 %). When no rank qualifies ((1 - q)^n or q^n above the tail: too
// few samples) that end is -inf or +inf: the samples bound it on one side only.
constexpr double percentile_tail = 0.025;
struct PercentileEstimate {
    double q = 0.0, value = 0.0;
    Interval interval;
};
PercentileEstimate percentile_estimate(const std::vector<double>& ascending, double q);

struct ForcedMonteCarlo {
    std::vector<Amplification> samples;  // sample 1..NMC
    double mean = 0.0, stddev = 0.0;
    std::vector<PercentileEstimate> percentiles;  // 50, 95, 99 %
    int largest = 0;                              // 1-based sample of the largest AF
    long long exceeding = 0;                      // samples with AF > AFLIM
    double exceed_probability = 0.0;
    Interval exceed_interval;  // 95 % Wilson interval
};

struct WorstCase {
    std::vector<double> deviation;  // w_k/w0 - 1, each within +-SIGMAF
    Amplification amp;
    int evaluations = 0;  // AF evaluations of the search
    int start = 0;        // which start won: 0 alternating, 1.. seeded/Monte Carlo
};

struct ForcedStudy {
    ForcedResult deck;
    bool have_monte_carlo = false;
    ForcedMonteCarlo monte_carlo;
    bool have_worst = false;
    WorstCase worst;
    // The deck's least damping Im p (the case's eigenvalues; with IPK = 1
    // its consistent modes): below zero the rotor flutters, and a forced
    // response has no steady state.
    double least_damping = 0.0;
};

// IPK = 1: loads (the deck's forced response's) make every sample's system the
// held-speed one (forced_pk.hpp).
// AF of every Monte Carlo sample of c (gamma_k = (1 + SIGMAF z_k)^2 - 1 from
// sample_normals(ISEED, s, N), as the flutter Monte Carlo) and its statistics.
ForcedMonteCarlo forced_monte_carlo(const Case& c, const CaseResult& base, double tuned_amp,
                                    int nthreads, const FrequencyLoads* loads = nullptr);

// The worst-case search of docs/theory.md §8.3: starts (the alternating
// pattern, two seeded random patterns, the three worst Monte Carlo samples
// clipped to the bounds), then from the best of them a compass search on
// eps_k = w_k/w0 - 1 in [-SIGMAF, SIGMAF]: the 2N moves eps_k +- h (evaluated
// in parallel) and the joint move of every coordinate's better improving one;
// the best is taken if it improves, then repeated with doubling length while
// it improves, and h doubles (at most SIGMAF/2); else h halves. From h =
// SIGMAF/2 down to 1e-4 SIGMAF, at most 300 steps.
WorstCase worst_case(const Case& c, const CaseResult& base, double tuned_amp,
                     const ForcedMonteCarlo* mc, int nthreads,
                     const FrequencyLoads* loads = nullptr);

// All of it for a case with IFORCE = 1.
ForcedStudy forced_study(const Case& c, const CaseResult& base, int nthreads);

}  // namespace mistflut
