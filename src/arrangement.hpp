// The arrangement of given blades round the disk (IARR = 1; docs/theory.md
// §8.4): which order of the deck's blades over the N slots gives the largest
// least damping max(min Im p), or with IFORCE = 1 the smallest amplification
// factor AF (score -AF). Rotating an arrangement changes no eigenvalue
// (every coupling is circulant), so slot 1 keeps deck blade 1 and there are
// (N-1)! distinct arrangements: all of them are evaluated when (N-1)! <=
// max_exhaustive_arrangements (N <= 9), otherwise a seeded search (pairwise
// swaps, simulated annealing, restarts) runs. Results are the same for any
// thread count.
#pragma once

#include "analysis.hpp"
#include "deck.hpp"
#include "sweep.hpp"

#include <functional>
#include <vector>

namespace mistflut {

// An arrangement: order[slot] = the deck blade (0-based) fitted at that slot,
// slot = 0..N-1; the deck's own arrangement is 0, 1, .., N-1.
using Arrangement = std::vector<int>;

// The case with its blades fitted as order says: every per-blade input (GAMMA,
// DPI, JRAT; IBLADE = 2: GAMMAB, DPIB; IBLADE = 3: GAMMAM(k,m), DPIM(k,m) of
// every mode) of slot s is that of blade order[s].
// The one place that says which inputs travel with a blade. c.arrangement
// records the deck blades (1-based) at each slot (composed when c is arranged
// already). Throws std::invalid_argument when order is not a permutation of 0..N-1.
Case arranged_case(const Case& c, const Arrangement& order);

// The score of an arrangement, larger is better (the least damping min Im p;
// an amplification factor would enter as its negative). Called from several
// threads at once, so it must not change shared state.
using ArrangementObjective = std::function<double(const Arrangement&)>;

// The least damping of each arrangement of case c, with the coefficients and
// support of base (computed once: a permutation changes neither). Report
// form: Z = (D + S)(M + A) with D, M the blades' compliance diagonal and mass
// blocks, permuted, and S A formed once, so one evaluation costs an O((MN)^2)
// assembly and one eigenvalues-only zgeev. IPK = 1: each arrangement's modes
// made consistent (pk.hpp), as the case's own run. IBLADE = 3: D from the
// strips' modal blades (case_flutter_input), S the IMECH = 4 family support.
// Throws std::logic_error when the blade compliance is not diagonal.
ArrangementObjective least_damping_objective(const Case& c, const CaseResult& base);

// IFORCE = 1: score = -AF, the amplification factor of the arranged rotor by
// forced_response (forced.hpp; one zgeev with left and right vectors plus the
// tuned wave's M x M problem per evaluation).
ArrangementObjective amplification_objective(const Case& c, const CaseResult& base);

// The objective of IARR = 1: amplification_objective when IFORCE = 1, else
// least_damping_objective.
ArrangementObjective arrangement_objective(const Case& c, const CaseResult& base);

// The least stable mode of an arrangement (min Im p, frequency, nodal
// diameter) through the case's own eigen driver on arranged_case(c, order).
LeastStable arrangement_least(const Case& c, const CaseResult& base, const Arrangement& order);

// (N-1)! up to this is enumerated: 8! = 40320 (N <= 9), about 25 s of one core
// at N = 9 for torsion blades; above it the seeded search runs.
constexpr long long max_exhaustive_arrangements = 40320;

// The seeded search (used when (N-1)! > max_exhaustive_arrangements, or when
// a test forces it): `restarts` independent annealing runs for the best and as
// many for the worst, each of `steps` pairwise swaps (0: search_steps(N)).
struct ArrangementOptions {
    bool force_search = false;  // test hook: search even when enumeration is possible
    int restarts = 4;
    int steps = 0;
};
int search_steps(int nblade);  // 40 N, at least 400

struct ArrangementResult {
    bool exhaustive = false;         // every arrangement evaluated: best and worst proved
    long long evaluations = 0;       // objective calls of the search (NARR sample included)
    int restarts = 0, steps = 0;     // of the seeded search
    Arrangement given, best, worst;  // slot 0 holds blade 0
    double given_score = 0.0, best_score = 0.0, worst_score = 0.0;
    LeastStable given_least, best_least, worst_least;
    // NARR random arrangements (slot 0 blade 0, the others uniformly shuffled).
    std::vector<double> random_scores;  // sample 1..NARR
    double mean = 0.0, stddev = 0.0, p05 = 0.0, p50 = 0.0, p95 = 0.0;
    int unstable = 0;  // random arrangements with min Im p < 0
    double flutter_probability = 0.0;
    double flutter_lower = 0.0, flutter_upper = 0.0;  // 95 % Wilson interval
    int better_than_given = 0;  // random arrangements scoring above the as-given one
};

// Random arrangement `sample` (1-based) of N blades: std::mt19937_64 seeded
// with splitmix64(splitmix64(ISEED) + 0x4152520000000000 + sample), a
// Fisher-Yates shuffle of slots 1..N-1, index floor(u (i + 1)) with u the top
// 53 bits of one draw over 2^53. Slot 0 keeps blade 0.
Arrangement random_arrangement(long long iseed, long long sample, int nblade);

// Search and distribution with the objective score (ArrangementResult; the
// LeastStable fields are left for the caller). Deterministic for any nthreads.
ArrangementResult search_arrangements(const Case& c, const ArrangementObjective& score,
                                      const ArrangementOptions& options, int nthreads);

// IARR = 1 for case c with its own result base: the search with
// arrangement_objective (least damping, or -AF when IFORCE = 1), and the least stable modes of the as-given, best and worst arrangements.
ArrangementResult arrange_blades(const Case& c, const CaseResult& base, int nthreads,
                                 const ArrangementOptions& options = {});

// Makes the best arrangement the case: c becomes arranged_case(c, a.best) and
// r its result (the coefficients of r reused), so that the case's listing,
// tables and further studies are of the best arrangement.
void adopt_best_arrangement(const ArrangementResult& a, Case& c, CaseResult& r);

}  // namespace mistflut
