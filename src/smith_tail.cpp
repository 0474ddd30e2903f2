// The part of the kernel's modal tail that the phases of one cascade share (smith_kernel.hpp,
// docs/theory.md §4.5): at a point x of the blade, q = e^w with w linear in x and fixed by the
// geometry, and, where the tail is summed directly, the sums S_j = sum_{N >= n1} q^N/N^j. A
// phase weights them by its own F_j(y) h^-j, so the samples of the kernel fits are tabulated
// once per geometry and (n1, jt) and read by every phase instead of being summed again.
#include <array>
#include <map>
#include <mutex>

#include "smith_kernel.hpp"

namespace mistflut {
namespace smith_detail {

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

TailSample tail_sample(const Flow& f, double x, int si)
{
    const double sigma = si == 0 ? 1.0 : -1.0;
    const double t = f.sx * x / f.a2, y = f.cx * f.bm * std::abs(x) / f.a2;
    TailSample ts;
    ts.w = kI * sigma * f.h * cplx(t, sigma * y);
    const double aq = std::exp(ts.w.real());
    ts.q = std::polar(aq, ts.w.imag());
    const bool shifted = std::abs(ts.w.imag()) >= pi;
    ts.direct = f.n1 <= kDoubleTail && (aq < kDirectQ || (shifted && aq < kShiftedDirectQ));
    if (ts.direct) direct_sums(ts.q, f.n1, f.jt, ts.s);
    return ts;
}

// The samples of one key, level by level: at[l][(side * n + k) * 2 + si], n = 27 * 3^l; the
// points a level shares with the one before (k % 3 == 1) are never asked for and left empty.
class SharedTail {
public:
    std::once_flag built[kFitLevels];
    std::vector<TailSample> at[kFitLevels];
};

namespace {

// Geometries, (n1, jt) pairs kept: a run meets a few (TP125: n1 = 3 to 6 over the phases;
// p-k moves n1 with lam). Beyond, the kernel computes its samples itself.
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
                a[(size_t(side) * n + k) * 2 + si] = tail_sample(f, x, si);
        }
    }
}

}  // namespace

std::shared_ptr<SharedTail> shared_tail(const Flow& f)
{
    if (f.n1 > kDoubleTail) return nullptr;
    using Key = std::array<double, 6>;
    static std::mutex mutex;
    static std::map<Key, std::shared_ptr<SharedTail>> cache;
    const Key key = {f.s, f.sx, f.cx, f.M, double(f.n1), double(f.jt)};
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    if (cache.size() >= kSharedTails) return nullptr;
    return cache.emplace(key, std::make_shared<SharedTail>()).first->second;
}

const TailSample* shared_samples(SharedTail& t, const Flow& f, int l, int side, int k)
{
    std::call_once(t.built[l], [&] { build_level(t, f, l); });
    return &t.at[l][(size_t(side) * fit_level(l).n + k) * 2];
}

}  // namespace smith_detail
}  // namespace mistflut
