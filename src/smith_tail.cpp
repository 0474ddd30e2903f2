// The part of the kernel's modal tail that the phases of one cascade share (smith_kernel.hpp,
// docs/theory.md §4.5): at a point x of the blade, q = e^w with w linear in x and fixed by the
// geometry, and the sums S_j = sum_{N >= n1} q^N/N^j, summed directly or from the expansion of
// Li_j about w = 0. A phase weights them by its own F_j(y) h^-j, so the samples of the kernel
// fits are tabulated once per geometry and (n1, jt) and read by every phase instead of being
// summed again.
#include <array>
#include <deque>
#include <map>
#include <mutex>
#include <stdexcept>

#include "smith_kernel.hpp"

namespace mistflut {
namespace smith_detail {

namespace {

// Where the tail sums switch method, in |q| = e^{Re w}: below kDirectQ the direct sum
// (q^N falls by 4 per term, 1e-18 after 30 terms); where the expansion would need a 2 pi i
// shift (|Im w| >= pi), the direct sum still below kShiftedDirectQ (1e-18 after 40 terms).
constexpr double kDirectQ = 0.25;
constexpr double kShiftedDirectQ = 0.35;
// The direct sums stop when |q^N|^2 falls below this (|q^N| < 1e-18, below rounding).
constexpr double kDirectStop = 1e-36;

// At most this many terms of a direct tail sum.
constexpr int kDirectMax = 200;
// Terms of the Li_j expansion for small |w|: until (|w|/(2 pi))^K < e^-kExpansionLog = 8e-20,
// the long-double rounding (plus two).
constexpr double kExpansionLog = 44.0;

// out[j] += w^{j-1}/(j-1)! log|x|, j >= 1: removes the log part of Li_j.
void add_log_part(cplx w, double ax, int J, cplx out[])
{
    const double lx = std::log(ax);
    cplx wp = 1.0;
    for (int j = 1; j <= J; ++j) {
        out[j] += wp * lx;
        wp *= w / double(j);
    }
}

// S_j = sum_{N >= n1} q^N/N^j, j = 0..J, summed from q^n1 until |q^N| < 1e-18 (at most
// kDirectMax terms).
void direct_sums(cplx q, int n1, int J, cplx out[])
{
    for (int j = 0; j <= J; ++j) out[j] = 0.0;
    cplx qn = std::pow(q, n1);
    for (int N = n1; N < n1 + kDirectMax; ++N) {
        double inv = 1.0;
        const double r = 1.0 / N;
        for (int j = 0; j <= J; ++j) {
            out[j] += qn * inv;
            inv *= r;
        }
        if (std::norm(qn) < kDirectStop) break;
        qn = times(qn, q);
    }
}

// Li_j(e^w) - sum_{N<n1} q^N/N^j, j = 0..jt, from the expansion about w = 0 (K terms):
// Li_j = sum_{k != j-1} zeta(j-k) w^k/k! + w^{j-1}/(j-1)! (H_{j-1} - lg), lg = log(-w) (or its
// part without log|x|); the pole -1/w of Li_0 is left out when separate. In precision T.
template <class T>
void li_expansion(const Flow& f, cplx w, cplx lg, cplx q, int K, bool separate, cplx out[])
{
    const int J = f.jt;
    const KernelZeta& z = zeta();
    T wr[kLiTerms + 1], wi[kLiTerms + 1];  // w^k/k!
    wr[0] = 1;
    wi[0] = 0;
    const T xr = w.real(), xi = w.imag();
    for (int k = 1; k <= K; ++k) {
        wr[k] = (wr[k - 1] * xr - wi[k - 1] * xi) / T(k);
        wi[k] = (wr[k - 1] * xi + wi[k - 1] * xr) / T(k);
    }
    T accr[kTailOrder + 1], acci[kTailOrder + 1];
    T harm = 0;
    for (int j = 0; j <= J; ++j) {
        T sr = 0, si = 0;
        // smallest terms first; zeta vanishes at the negative even integers, and k = j - 1 is
        // the log term below
        for (int k = (K - j) % 2 == 1 ? K : K - 1; k > j; k -= 2) {
            const T zk = T(z(j - k));
            sr += zk * wr[k];
            si += zk * wi[k];
        }
        for (int k = std::min(j, K); k >= 0; --k) {
            if (k == j - 1) continue;
            const T zk = T(z(j - k));
            sr += zk * wr[k];
            si += zk * wi[k];
        }
        if (j >= 1) {
            if (j >= 2) harm += T(1) / T(j - 1);
            const T hr = harm - T(lg.real()), hi = -T(lg.imag());
            sr += wr[j - 1] * hr - wi[j - 1] * hi;
            si += wr[j - 1] * hi + wi[j - 1] * hr;
        }
        accr[j] = sr;
        acci[j] = si;
    }
    if (!separate) {  // -1/w
        const T d = xr * xr + xi * xi;
        accr[0] -= xr / d;
        acci[0] += xi / d;
    }
    const T qr = q.real(), qi = q.imag();
    T pr = qr, pim = qi;  // q^N
    for (int N = 1; N < f.n1; ++N) {
        T inv = 1;
        const T r = T(1) / T(N);
        for (int j = 0; j <= J; ++j) {
            accr[j] -= pr * inv;
            acci[j] -= pim * inv;
            inv *= r;
        }
        const T t = pr * qr - pim * qi;
        pim = pr * qi + pim * qr;
        pr = t;
    }
    for (int j = 0; j <= J; ++j) out[j] = cplx(double(accr[j]), double(acci[j]));
}

// S_j = sum_{N>=n1} q^N/N^j, j = 0..jt, as Li_j(q) - sum_{N<n1} q^N/N^j (long double: the
// partial sums nearly cancel Li_j when n1 is large), or directly when |q| < 1/4. The pole
// -1/w of Li_0 is returned separately in *pole when it is the Cauchy kernel (0 otherwise).
// keep_log: the log|x| part of the Li_j stays in (else it is removed, P log|x| going apart).
void tail_sums(const Flow& f, cplx q, cplx wraw, double ax, cplx out[kTailOrder + 1], cplx* pole,
               bool keep_log)
{
    const double aq = std::abs(q);
    const int J = f.jt;
    *pole = 0.0;
    // Directly also where the sum from n1 is short (many explicit modes: q^n1 tiny): Li_j less
    // its partial sums would leave the rounding of Li_j, amplified by the weights F_j h^-j.
    const bool short_sum = f.n1 > kDoubleTail && std::pow(aq, f.n1 + kDirectMax) < 1e-18;
    if (aq < kDirectQ || (std::abs(wraw.imag()) >= pi && aq < kShiftedDirectQ) || short_sum) {
        direct_sums(q, f.n1, J, out);
        if (!keep_log) add_log_part(wraw, ax, J, out);
        return;
    }
    cplx w = wraw;
    const double shift = std::round(w.imag() / (2.0 * pi));
    w -= kI * (2.0 * pi * shift);
    const bool separate = shift == 0.0;
    const double aw = std::abs(w);
    int K = kLiTerms;
    if (aw < 0.5 * pi)
        K = std::min(kLiTerms,
                     int(std::ceil(-kExpansionLog / std::log(aw / (2.0 * pi) + 1e-300))) + 2);
    K = std::max(K, J + 2);
    const cplx lg = separate && !keep_log ? std::log(-w / ax) : std::log(-w);
    if (f.n1 > kDoubleTail)
        li_expansion<long double>(f, w, lg, q, K, separate, out);
    else
        li_expansion<double>(f, w, lg, q, K, separate, out);
    if (separate) *pole = -1.0 / w;
    if (!separate && !keep_log) add_log_part(wraw, ax, J, out);
}

}  // namespace

TailSample tail_sample(const Flow& f, double x, int si, bool keep_direct_log)
{
    const double sigma = si == 0 ? 1.0 : -1.0;
    double t, y;
    mode_coordinates(f, x, t, y);
    TailSample ts;
    ts.w = kI * sigma * f.h * cplx(t, sigma * y);
    const double aq = std::exp(ts.w.real());
    ts.q = std::polar(aq, ts.w.imag());
    // the unshifted expansion near x = 0 always has its log|x| part taken out (P log|x| is
    // small there); elsewhere it stays in with a truncated P (no large P log|x| subtracted
    // only to be added back, docs/theory.md §4.7)
    const bool expansion = f.n1 <= kDoubleTail && std::abs(ts.w.imag()) < pi && aq >= kDirectQ;
    ts.log_kept = keep_direct_log && !expansion;
    tail_sums(f, ts.q, ts.w, std::abs(x), ts.s, &ts.pole, ts.log_kept);
    for (int j = 0; j <= f.jt; ++j) ts.hs[j] = f.hpow[j] * ts.s[j];
    ts.step = cutoff_step(f, x);
    ts.log_ax = std::log(std::abs(x));
    return ts;
}

// The samples of one key, level by level: at[l][(side * n + k) * 2 + si], n = 27 * 3^l; the
// points a level shares with the one before (k % 3 == 1) are never asked for and left empty.
class SharedTail {
public:
    explicit SharedTail(bool keep) : keep_direct_log(keep) {}
    const bool keep_direct_log;
    std::once_flag built[kFitLevels];
    std::vector<TailSample> at[kFitLevels];
};

namespace {

// Geometries, (n1, jt) pairs kept: a case meets a few (TP125: n1 = 3 to 6 over the phases;
// p-k moves n1 with lam); a sweep of the geometry a new one per node, so beyond this the
// oldest table is dropped (the bits never depend on which tables exist).
constexpr size_t kSharedTails = 32;

void build_level(SharedTail& t, const Flow& f, int l)
{
    const int n = fit_level(l).n;
    std::vector<TailSample>& a = t.at[l];
    a.resize(size_t(2) * n * 2);
    for (int side = 0; side < 2; ++side) {
        const double lo = side == 0 ? 0.0 : -1.0;
        for (int k = 0; k < n; ++k) {
            if (l > 0 && k % 3 == 1) continue;
            const double x = fit_point(lo, lo + 1.0, l, k);
            for (int si = 0; si < 2; ++si)
                a[(size_t(side) * n + k) * 2 + si] = tail_sample(f, x, si, t.keep_direct_log);
        }
    }
}

}  // namespace

std::shared_ptr<SharedTail> shared_tail(const Flow& f, bool keep_direct_log)
{
    using Key = std::array<double, 7>;
    static std::mutex mutex;
    static std::map<Key, std::shared_ptr<SharedTail>> cache;
    static std::deque<Key> order;  // oldest first
    const Key key = {f.s, f.sx, f.cx, f.M, double(f.n1), double(f.jt), double(keep_direct_log)};
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    if (cache.size() >= kSharedTails) {  // a phase still holding the oldest keeps its copy
        cache.erase(order.front());
        order.pop_front();
    }
    order.push_back(key);
    return cache.emplace(key, std::make_shared<SharedTail>(keep_direct_log)).first->second;
}

const TailSample* shared_samples(SharedTail& t, const Flow& f, int l, int side, int k)
{
    if (l > 0 && k % 3 == 1)  // the fit takes that point's value from level l - 1
        throw std::logic_error("shared_samples: point shared with the level before");
    std::call_once(t.built[l], [&] { build_level(t, f, l); });
    return &t.at[l][(size_t(side) * fit_level(l).n + k) * 2];
}

}  // namespace smith_detail
}  // namespace mistflut
