// Tests of the modal tail's sums that the phases of one cascade share (src/smith_tail.cpp,
// docs/theory.md §4.5): each sample's S_j = sum_{N >= n1} q^N/N^j against the same sum taken
// term by term in long double (a second method: no polylogarithm expansion, no partial sums
// subtracted), and the kernel's independence of whether the shared table exists.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include "smith.hpp"
#include "smith_kernel.hpp"

using namespace mistflut;
using namespace mistflut::smith_detail;

namespace {

const double kPi = 3.14159265358979323846;
const double kEps = std::numeric_limits<double>::epsilon();

Cascade cascade(double gap, double staggr_deg, double mach, double lam)
{
    Cascade c;
    c.gap_chord = gap;
    c.stagger_xi = (90.0 - staggr_deg) * kPi / 180.0;
    c.mach = mach;
    c.reduced_frequency = lam;
    return c;
}

// A cascade at one interblade phase; TP125's cascade and bench_smith's high-Mach hard point.
struct Phase {
    Cascade c;
    double beta;
};
const Cascade kTp125 = cascade(0.8134, 29.75, 0.795, 1.79);
const Cascade kHighMach = cascade(1.0, 40.0, 0.9, 4.0);

using LCplx = std::complex<long double>;

// sum_{N >= n1} q^N / N^j, j = 0..J, term by term in long double from q = e^w (w as the sample
// has it), until |q^N| < 1e-22; false when that takes more than 4 million terms (|q| too near 1).
bool direct_reference(cplx w, int n1, int J, LCplx out[])
{
    const LCplx q = std::exp(LCplx(w.real(), w.imag()));
    for (int j = 0; j <= J; ++j) out[j] = 0.0L;
    LCplx qn = std::pow(q, n1);
    for (long N = n1; N < n1 + 4000000L; ++N) {
        long double inv = 1.0L;
        for (int j = 0; j <= J; ++j) {
            out[j] += qn * inv;
            inv /= (long double)(N);
        }
        if (std::norm(qn) < 1e-44L) return true;
        qn *= q;
    }
    return false;
}

// Largest scaled difference over the fit points of levels 0 and 1 (27 and 81 points a side),
// both sides and directions, of one phase of cascade c; *checked counts the samples compared.
double worst_ratio(const Cascade& c, double beta, int* checked)
{
    const Flow f = make_flow(c, beta);
    double worst = 0.0;
    *checked = 0;
    for (int l = 0; l < 2; ++l)
        for (int side = 0; side < 2; ++side)
            for (int k = 0; k < fit_level(l).n; ++k) {
                const double lo = side == 0 ? 0.0 : -1.0;
                const double x = fit_point(lo, lo + 1.0, l, k);
                for (int si = 0; si < 2; ++si) {
                    const TailSample ts = tail_sample(f, x, si, false);
                    LCplx ref[kTailOrder + 1];
                    if (!direct_reference(ts.w, f.n1, f.jt, ref)) continue;
                    ++*checked;
                    // the sample leaves out the pole -1/w of Li_0 (ts.pole) and has the log|x|
                    // part w^{j-1}/(j-1)! log|x| of Li_j added (removed from the kernel)
                    cplx logpart = 1.0;
                    const double lx = std::log(std::abs(x));
                    for (int j = 0; j <= f.jt; ++j) {
                        cplx s = ts.s[j] + (j == 0 ? ts.pole : 0.0);
                        if (j >= 1) {
                            s -= logpart * lx;
                            logpart *= ts.w / double(j);
                        }
                        // scale: the terms the sample's method adds up (Li_j's expansion about
                        // w = 0 is bounded by 1 + e^|w|, the explicit modes' partial sums by
                        // sum |q|^N, the pole and log parts by their moduli)
                        const double aq = std::exp(ts.w.real());
                        const double scale = 1.0 + std::exp(std::abs(ts.w)) +
                            aq / std::max(1.0 - aq, 1e-300) + std::abs(ts.pole) +
                            std::abs(logpart * lx) * double(j);
                        const LCplx d = LCplx(s.real(), s.imag()) - ref[j];
                        worst = std::max(worst, double(std::abs(d)) / (kEps * scale));
                    }
                }
            }
    return worst;
}

}  // namespace

// Expected: the shared samples' S_j equal the long-double term-by-term sums. Tolerance:
// |difference| / (eps x scale) below 30 (LAPACK TESTING's threshold for a scaled residual),
// the scale being the size of what the sample's method adds up (its expansion, partial sums,
// pole and log parts); seen: at most 0.57. Points where the long-double sum would need more
// than 4 million terms are left
// out; at least 90 % are checked (all of them here). Geometries: TP125 (n1 = 3 to 6, the
// direct and expansion zones) and the high-Mach hard point of bench_smith (M 0.9, lam 4,
// s/c 1, STAGGR 40: rad/h > 1.25, a lowered tail order).
TEST(SmithTail, SamplesMatchLongDoubleDirectSums)
{
    const Phase cases[] = {{kTp125, 2.0 * kPi * 31.0 / 38.0},
                           {kTp125, 2.0 * kPi * 8.0 / 38.0},
                           {kHighMach, 2.0 * kPi * 3.0 / 8.0 + 0.05}};
    for (const auto& t : cases) {
        int checked = 0;
        const double ratio = worst_ratio(t.c, t.beta, &checked);
        EXPECT_LT(ratio, 30.0) << "beta " << t.beta << " M " << t.c.mach;
        EXPECT_GE(checked, int(0.9 * 2 * 2 * (27 + 81))) << "beta " << t.beta;
    }
}

// Expected: the kernel at a fit point is the same to the last bit whether its tail samples
// come from the shared table or are computed on the spot (the table is a cache: a result
// never depends on which phases ran before, so thread counts and rank counts cannot change
// it). Tolerance: none (bit equality).
TEST(SmithTail, SharedSamplesGiveTheKernelsOwnBits)
{
    const Cascade c = kTp125;
    const Flow f = make_flow(c, 2.0 * kPi * 5.0 / 38.0);
    const std::shared_ptr<SharedTail> table = shared_tail(f, false);
    ASSERT_TRUE(table);
    for (int side = 0; side < 2; ++side)
        for (int k = 0; k < 81; k += 7) {
            if (k % 3 == 1) continue;  // a level-0 point: the fit never samples it at level 1
            const double lo = side == 0 ? 0.0 : -1.0;
            const double x = fit_point(lo, lo + 1.0, 1, k);
            cplx lc_shared, lc_own;
            const cplx shared =
                kernel_regular(f, x, &lc_shared, false, shared_samples(*table, f, 1, side, k));
            const cplx own = kernel_regular(f, x, &lc_own, false, nullptr);
            EXPECT_EQ(shared, own) << "x " << x;
            EXPECT_EQ(lc_shared, lc_own) << "x " << x;
        }
    EXPECT_THROW(shared_samples(*table, f, 1, 0, 4), std::logic_error);
}

// Expected: a sweep of the geometry meets a new table per node; past the cache's 32 the
// oldest is dropped, never refused (no slow path after the 32nd node), and a phase still
// holding a dropped table keeps using it, with the bits of the kernel's own samples.
// Tolerance: none (bit equality).
TEST(SmithTail, OldTablesAreDroppedNotRefused)
{
    const Flow first = make_flow(cascade(0.81, 29.75, 0.795, 1.79), 1.0);
    const std::shared_ptr<SharedTail> held = shared_tail(first, false);
    ASSERT_TRUE(held);
    for (int node = 0; node < 40; ++node) {
        const Flow f = make_flow(cascade(0.82 + 0.01 * node, 29.75, 0.795, 1.79), 1.0);
        EXPECT_TRUE(shared_tail(f, false)) << "node " << node;
    }
    const double x = fit_point(0.0, 1.0, 0, 5);
    cplx lc_held, lc_own;
    const cplx from_held =
        kernel_regular(first, x, &lc_held, false, shared_samples(*held, first, 0, 0, 5));
    EXPECT_EQ(from_held, kernel_regular(first, x, &lc_own, false, nullptr));
    EXPECT_EQ(lc_held, lc_own);
}

// Expected: a point and its mirror made together (kernel_regular_pair, log_coefficient_pair:
// the parts fixed by |x| or changing sign with x computed once) give each point's own bits,
// those of kernel_regular and log_coefficient at that point (whose values test_smith checks
// against the independent lattice methods; this checks that the pair hands each side its own
// samples, polynomials and signs). Geometries: TP125 at an ordinary
// phase (one propagating mode), at r = 31 (eleven explicit modes, all cut off) and at
// beta = 5.0611, close enough to its acoustic resonance for a bordered mode; the high-Mach
// point (five propagating modes); each with the log part subtracted and kept.
// Tolerance: none (bit equality).
TEST(SmithTail, MirroredPointsGiveEachPointsOwnBits)
{
    const Phase cases[] = {{kTp125, 2.0 * kPi * 5.0 / 38.0},
                           {kTp125, 2.0 * kPi * 31.0 / 38.0},
                           {kTp125, 5.0611},
                           {kHighMach, 2.0 * kPi * 3.0 / 8.0 + 0.05}};
    const Flow bordered = make_flow(cases[2].c, cases[2].beta);
    ASSERT_FALSE(bordered.border.empty());
    for (const auto& t : cases)
        for (bool keep : {false, true}) {
            const Flow f = make_flow(t.c, t.beta);
            const std::shared_ptr<SharedTail> table = shared_tail(f, keep);
            for (int k = 0; k < 81; k += 5) {
                if (k % 3 == 1 || 2 * k + 1 >= 81) continue;  // sampled, x > 0
                const double x = fit_point(0.0, 1.0, 1, k);
                const TailSample* plus = shared_samples(*table, f, 1, 0, k);
                const TailSample* minus = shared_samples(*table, f, 1, 1, 80 - k);
                cplx kr[2], lc[2], lc_plus, lc_minus;
                kernel_regular_pair(f, x, keep, plus, minus, kr, lc);
                EXPECT_EQ(kr[0], kernel_regular(f, x, &lc_plus, keep, plus)) << "x " << x;
                EXPECT_EQ(kr[1], kernel_regular(f, -x, &lc_minus, keep, minus)) << "x " << x;
                EXPECT_EQ(lc[0], lc_plus) << "x " << x;
                EXPECT_EQ(lc[1], lc_minus) << "x " << x;
                cplx p[2];
                log_coefficient_pair(f, x, p);
                EXPECT_EQ(p[0], log_coefficient(f, x)) << "x " << x;
                EXPECT_EQ(p[1], log_coefficient(f, -x)) << "x " << x;
            }
        }
}
