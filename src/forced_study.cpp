// Monte Carlo amplification factors and the worst-case mistuning search
// (forced_study.hpp; docs/theory.md §8.3).
#include "forced_study.hpp"

#include "failure.hpp"
#include "parallel.hpp"
#include "progress.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <cstdio>
#include <string>

namespace mistflut {

namespace {

constexpr int max_moves = 300;  // compass-search steps of the worst-case search

// gamma_k = (1 + eps_k)^2 - 1; throws NumericalFailure for 1 + eps_k <= 0.
std::vector<double> gamma_of(const std::vector<double>& eps, const std::string& what)
{
    std::vector<double> g(eps.size());
    for (std::size_t k = 0; k < eps.size(); ++k) {
        const double ratio = 1.0 + eps[k];
        if (!(ratio > 0.0))
            throw NumericalFailure(what + ": blade frequency ratio " + std::to_string(ratio) +
                                   " <= 0 (SIGMAF too large)");
        g[k] = ratio * ratio - 1.0;
    }
    return g;
}

// The deviations eps_k = SIGMAF z_k of Monte Carlo sample s (1-based).
std::vector<double> sample_deviation(const Case& c, int s)
{
    std::vector<double> eps = sample_normals(c.iseed, s, c.nblade);
    for (double& e : eps) e *= c.sigmaf;
    return eps;
}

void summarise(ForcedMonteCarlo& mc, double aflim)
{
    std::vector<double> af;
    for (const Amplification& a : mc.samples) af.push_back(a.af);
    mc.mean = sample_mean(af);
    mc.stddev = sample_stddev(af);
    mc.largest = 1;
    mc.exceeding = 0;
    for (std::size_t i = 0; i < af.size(); ++i) {
        if (af[i] > af[mc.largest - 1]) mc.largest = static_cast<int>(i) + 1;
        mc.exceeding += af[i] > aflim ? 1 : 0;
    }
    const long long n = static_cast<long long>(af.size());
    mc.exceed_probability = static_cast<double>(mc.exceeding) / static_cast<double>(n);
    mc.exceed_interval = wilson_interval(mc.exceeding, n);
    std::sort(af.begin(), af.end());
    mc.percentiles.clear();
    for (double q : {0.50, 0.95, 0.99}) mc.percentiles.push_back(percentile_estimate(af, q));
}

// The AF of each pattern, evaluated in parallel (per-index results).
std::vector<double> evaluate(const SampleSystem& s, const Case& c,
                             const std::vector<std::vector<double>>& patterns, double tuned_amp,
                             int nthreads)
{
    std::vector<double> af(patterns.size());
    distributed_for(
        static_cast<int>(patterns.size()), nthreads,
        [&](int i) {
            af[i] =
                sample_amplification(s, c, gamma_of(patterns[i], "worst-case search"), tuned_amp)
                    .af;
        },
        [&](int i, Bytes& b) { b.put(af[i]); }, [&](int i, Bytes& b) { b.get(af[i]); });
    return af;
}

// The starts of the search: alternating, two seeded random, and the worst
// three Monte Carlo samples clipped to +-SIGMAF.
std::vector<std::vector<double>> starts(const Case& c, const ForcedMonteCarlo* mc)
{
    const int n = c.nblade;
    const double sig = c.sigmaf;
    std::vector<std::vector<double>> out;
    std::vector<double> alt(n);
    for (int k = 0; k < n; ++k) alt[k] = k % 2 == 0 ? sig : -sig;
    out.push_back(alt);
    std::mt19937_64 gen(splitmix64(splitmix64(static_cast<std::uint64_t>(c.iseed)) ^
                                   0x5752535443415345ULL));  // a stream of its own
    for (int s = 0; s < 2; ++s) {
        std::vector<double> e(n);
        for (double& v : e)
            v = sig * (2.0 * static_cast<double>(gen() >> 11) / 9007199254740992.0 - 1.0);
        out.push_back(e);
    }
    if (mc && !mc->samples.empty()) {
        std::vector<int> order(mc->samples.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
        std::stable_sort(order.begin(), order.end(),
                         [&](int a, int b) { return mc->samples[a].af > mc->samples[b].af; });
        for (std::size_t i = 0; i < std::min<std::size_t>(3, order.size()); ++i) {
            std::vector<double> e = sample_deviation(c, order[i] + 1);
            for (double& v : e) v = std::max(-sig, std::min(sig, v));
            out.push_back(e);
        }
    }
    return out;
}

}  // namespace

PercentileEstimate percentile_estimate(const std::vector<double>& ascending, double q)
{
    const int n = static_cast<int>(ascending.size());
    // log P(K = k), K ~ binomial(n, q): the samples below the true percentile
    auto log_pmf = [&](int k) {
        return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) +
            k * std::log(q) + (n - k) * std::log1p(-q);
    };
    int r = 0;  // the largest r with P(K <= r - 1) <= tail, 0: none
    for (double below = std::exp(log_pmf(0)); r < n && below <= percentile_tail;)
        below += std::exp(log_pmf(++r));
    int s = n + 1;  // the smallest s with P(K >= s) <= tail, n + 1: none
    for (double above = std::exp(log_pmf(n)); s > 1 && above <= percentile_tail;)
        above += std::exp(log_pmf(--s - 1));
    PercentileEstimate p;
    p.q = q;
    p.value = percentile(ascending, q);
    const double inf = std::numeric_limits<double>::infinity();
    p.interval = Interval{r >= 1 ? ascending[r - 1] : -inf, s <= n ? ascending[s - 1] : inf};
    return p;
}

ForcedMonteCarlo forced_monte_carlo(const Case& c, const CaseResult& base, double tuned_amp,
                                    int nthreads, const FrequencyLoads* loads)
{
    ForcedMonteCarlo mc;
    mc.samples.resize(c.nmc);
    const SampleSystem sys(c, base, loads);
    distributed_for(
        c.nmc, nthreads,
        [&](int i) {
            const std::vector<double> gamma =
                gamma_of(sample_deviation(c, i + 1), "Monte Carlo sample " + std::to_string(i + 1));
            mc.samples[i] = sample_amplification(sys, c, gamma, tuned_amp);
            progress_step("forced response samples", c.nmc);
        },
        [&](int i, Bytes& b) { b.put(mc.samples[i]); },
        [&](int i, Bytes& b) { b.get(mc.samples[i]); },
        DistributedOptions{"forced response samples"});
    summarise(mc, c.aflim);
    return mc;
}

WorstCase worst_case(const Case& c, const CaseResult& base, double tuned_amp,
                     const ForcedMonteCarlo* mc, int nthreads, const FrequencyLoads* loads)
{
    const SampleSystem sys(c, base, loads);
    const int n = c.nblade;
    WorstCase w;
    const std::vector<std::vector<double>> first = starts(c, mc);
    const std::vector<double> af0 = evaluate(sys, c, first, tuned_amp, nthreads);
    w.evaluations = static_cast<int>(first.size());
    w.start = static_cast<int>(std::max_element(af0.begin(), af0.end()) - af0.begin());
    std::vector<double> eps = first[w.start];
    double best = af0[w.start];
    for (double h = 0.5 * c.sigmaf;
         h >= c.sigmaf * 1e-4 && w.evaluations < max_moves * (2 * n + 1);) {
        std::vector<std::vector<double>> moves;
        for (int k = 0; k < n; ++k)
            for (double sgn : {1.0, -1.0}) {
                std::vector<double> e = eps;
                e[k] = std::max(-c.sigmaf, std::min(c.sigmaf, e[k] + sgn * h));
                moves.push_back(e);
            }
        std::vector<double> af = evaluate(sys, c, moves, tuned_amp, nthreads);
        w.evaluations += static_cast<int>(moves.size());
        // Every coordinate's better improving move at once, as one more candidate.
        std::vector<double> joint = eps;
        for (int k = 0; k < n; ++k) {
            const int i = af[2 * k] >= af[2 * k + 1] ? 2 * k : 2 * k + 1;
            if (af[i] > best) joint[k] = moves[i][k];
        }
        moves.push_back(joint);
        af.push_back(evaluate(sys, c, {joint}, tuned_amp, 1)[0]);
        ++w.evaluations;
        const std::size_t i = std::max_element(af.begin(), af.end()) - af.begin();
        if (af[i] > best * (1.0 + 1e-12)) {
            // Along the move while it improves, doubling (ridges need long steps).
            std::vector<double> d(n);
            for (int k = 0; k < n; ++k) d[k] = moves[i][k] - eps[k];
            best = af[i];
            eps = moves[i];
            for (double stretch = 1.0; stretch < 64.0; stretch *= 2.0) {
                std::vector<double> e = eps;
                for (int k = 0; k < n; ++k)
                    e[k] = std::max(-c.sigmaf, std::min(c.sigmaf, e[k] + stretch * d[k]));
                const double a = evaluate(sys, c, {e}, tuned_amp, 1)[0];
                ++w.evaluations;
                if (!(a > best * (1.0 + 1e-12))) break;
                best = a;
                eps = e;
            }
            h = std::min(2.0 * h, 0.5 * c.sigmaf);
        } else {
            h *= 0.5;
        }
    }
    w.deviation = eps;
    w.amp = sample_amplification(sys, c, gamma_of(eps, "worst-case search"), tuned_amp);
    return w;
}

ForcedStudy forced_study(const Case& c, const CaseResult& base, int nthreads)
{
    ForcedStudy st;
    if (!base.eigen.modes.empty()) st.least_damping = base.eigen.modes.front().p.imag();
    st.deck = forced_response(c, base, nullptr, nthreads);
    const FrequencyLoads* loads = st.deck.loads.get();  // IPK = 1
    const double tuned = st.deck.tuned.peak.amp;
    if (c.nmc > 0) {
        st.have_monte_carlo = true;
        st.monte_carlo = forced_monte_carlo(c, base, tuned, nthreads, loads);
    }
    if (c.iworst == 1) {
        st.have_worst = true;
        st.worst = worst_case(c, base, tuned, st.have_monte_carlo ? &st.monte_carlo : nullptr,
                              nthreads, loads);
    }
    return st;
}

}  // namespace mistflut
