// Blade arrangements (arrangement.hpp; docs/theory.md §8.4): the permuted
// case, the least-damping objective with its cheap report-form assembly, and
// the IARR = 1 driver.
#include "arrangement.hpp"

#include "failure.hpp"
#include "forced.hpp"
#include "pk.hpp"
#include "strips.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

namespace mistflut {

namespace {

// v permuted by order: slot s takes v[order[s]]; an empty v stays empty.
template <class T>
std::vector<T> permuted(const std::vector<T>& v, const Arrangement& order)
{
    if (v.empty()) return v;
    if (v.size() != order.size())
        throw std::invalid_argument("arranged_case: a per-blade input is not of size N");
    std::vector<T> out(v.size());
    for (std::size_t s = 0; s < order.size(); ++s) out[s] = v[order[s]];
    return out;
}

// A modal per-blade input (mode-major, [m N + k]) permuted blade by blade
// within each mode: slot s of mode m takes v[m N + order[s]].
std::vector<double> permuted_modal(const std::vector<double>& v, const Arrangement& order)
{
    const std::size_t n = order.size();
    if (v.empty()) return v;
    if (n == 0 || v.size() % n != 0)
        throw std::invalid_argument("arranged_case: a per-blade modal input is not of size M N");
    std::vector<double> out(v.size());
    for (std::size_t m = 0; m < v.size() / n; ++m)
        for (std::size_t s = 0; s < n; ++s) out[m * n + s] = v[m * n + order[s]];
    return out;
}

// The least damping min Im p of the eigenvalues 1 + nu of Z (p = -nu/(1+nu)).
double least_damping_of(const std::vector<cplx>& values)
{
    double least = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double d = (-(values[i] - 1.0) / values[i]).imag();
        if (i == 0 || d < least) least = d;
    }
    return least;
}

// The report-form least damping of any arrangement of one case. With abar =
// D + S (D the blades' compliance diagonal, S the support on the twist) and B
// = M + A (M the blades' mass blocks, A the aerodynamic circulants times
// mu/lam^2), Z = D (M + A) + S A + S M. A permutation of the blades permutes D
// and the blocks of M only; A and S, hence S A, stay. So an evaluation is
// Z_ij = d_i A_ij + (S A)_ij plus the mass terms, O((MN)^2), and zgeev.
// The blades' D and M come from flutter_input of the case without support,
// so whatever per-blade data that input holds travels with its blade.
class ReportFormLeastDamping {
public:
    ReportFormLeastDamping(const Case& c, const CaseResult& base)
    {
        FlutterInput in = blade_input(c, base);
        n_ = in.nblade;
        m_ = in.nmode;
        dim_ = static_cast<std::size_t>(n_) * m_;
        diag_.resize(dim_);
        for (std::size_t i = 0; i < dim_; ++i)
            for (std::size_t j = 0; j < dim_; ++j) {
                const cplx a = in.abar[i * dim_ + j];
                if (i == j)
                    diag_[i] = a;
                else if (a != cplx(0.0, 0.0))
                    throw std::logic_error("arrangement: the blade compliance is not diagonal");
            }
        mass_ = m_ == 1 ? in.jrat : in.mass;
        // A alone: unit compliance, zero masses (adding 0 keeps A's entries exact).
        FlutterInput aero = in;
        std::fill(aero.jrat.begin(), aero.jrat.end(), 0.0);
        std::fill(aero.mass.begin(), aero.mass.end(), 0.0);
        std::fill(aero.abar.begin(), aero.abar.end(), cplx(0.0, 0.0));
        for (std::size_t i = 0; i < dim_; ++i) aero.abar[i * dim_ + i] = 1.0;
        aero_ = assemble_z(aero);
        support_ = support_of(c, base);
        if (support_.empty()) return;
        support_aero_.assign(dim_ * dim_, cplx(0.0, 0.0));
        for (std::size_t i = 0; i < dim_; ++i)
            for (std::size_t k = 0; k < dim_; ++k) {
                const cplx s = support_[i * dim_ + k];
                if (s == cplx(0.0, 0.0)) continue;
                for (std::size_t j = 0; j < dim_; ++j)
                    support_aero_[i * dim_ + j] += s * aero_[k * dim_ + j];
            }
    }

    double operator()(const Arrangement& order) const
    {
        const std::size_t n = static_cast<std::size_t>(n_), m = static_cast<std::size_t>(m_);
        std::vector<cplx> d(dim_);
        for (std::size_t i = 0; i < dim_; ++i) d[i] = diag_[(i / n) * n + order[i % n]];
        std::vector<cplx> z(dim_ * dim_);
        for (std::size_t i = 0; i < dim_; ++i)
            for (std::size_t j = 0; j < dim_; ++j) z[i * dim_ + j] = d[i] * aero_[i * dim_ + j];
        // The mass of slot l couples its own modes: M_(a l),(b l) = mass of blade order[l].
        auto mass = [&](std::size_t l, std::size_t a, std::size_t b) {
            return mass_[(static_cast<std::size_t>(order[l]) * m + a) * m + b];
        };
        for (std::size_t l = 0; l < n; ++l)
            for (std::size_t a = 0; a < m; ++a)
                for (std::size_t b = 0; b < m; ++b)
                    z[(a * n + l) * dim_ + b * n + l] += d[a * n + l] * mass(l, a, b);
        if (!support_.empty()) {
            for (std::size_t i = 0; i < dim_ * dim_; ++i) z[i] += support_aero_[i];
            for (std::size_t i = 0; i < dim_; ++i)
                for (std::size_t l = 0; l < n; ++l)
                    for (std::size_t a = 0; a < m; ++a) {
                        const cplx s = support_[i * dim_ + a * n + l];
                        if (s == cplx(0.0, 0.0)) continue;
                        for (std::size_t b = 0; b < m; ++b)
                            z[i * dim_ + b * n + l] += s * mass(l, a, b);
                    }
        }
        for (const cplx& v : z)
            if (!std::isfinite(v.real()) || !std::isfinite(v.imag()))
                throw NumericalFailure("arrangement: Z has a non-finite entry");
        std::vector<cplx> values, vectors;
        complex_eigen(static_cast<int>(dim_), z, false, values, vectors);
        return least_damping_of(values);
    }

private:
    // The case's flutter input without its support: the blade compliance D
    // alone (IBLADE = 3: the modal blades on the case's strips, IMECH 0).
    static FlutterInput blade_input(const Case& c, const CaseResult& base)
    {
        if (c.iblade != 3) return flutter_input(c, base.phases, {}, 1.0);
        Case free = c;
        free.imech = 0;
        return case_flutter_input(free, base, {}, 1.0);
    }

    // S, (MN)^2 row-major, empty without support (IBLADE = 3: IMECH = 4's family support).
    static std::vector<cplx> support_of(const Case& c, const CaseResult& base)
    {
        if (c.iblade == 3) return c.imech == 4 ? family_support(c) : std::vector<cplx>{};
        if (base.support.empty()) return {};
        return support_on_twist(c, base.support);
    }

    int n_ = 0, m_ = 1;
    std::size_t dim_ = 0;
    std::vector<cplx> diag_;          // D of the deck's blades, mode-major
    std::vector<double> mass_;        // blade k's M x M block at (k M + a) M + b
    std::vector<cplx> aero_;          // (mu/lam^2) Abar, (MN)^2 row-major
    std::vector<cplx> support_;       // S, empty without support
    std::vector<cplx> support_aero_;  // S (mu/lam^2) Abar
};

// The eigen driver's least stable mode of the arranged case (report form, and
// with IPK = 1 its modes made consistent).
CaseResult arranged_result(const Case& s, const CaseResult& base)
{
    CaseResult r;
    r.phases = base.phases;  // the report form's coefficients (reuse, the screen's series)
    r.eigen = flutter_eigen(case_flutter_input(s, base, base.support, 1.0));
    if (s.ipk == 1) make_frequency_consistent(s, base.support, r);
    return r;
}

}  // namespace

Case arranged_case(const Case& c, const Arrangement& order)
{
    const std::size_t n = static_cast<std::size_t>(c.nblade);
    std::vector<bool> seen(n, false);
    if (order.size() != n) throw std::invalid_argument("arranged_case: order is not of size N");
    for (int b : order) {
        if (b < 0 || static_cast<std::size_t>(b) >= n || seen[b])
            throw std::invalid_argument("arranged_case: order is not a permutation of the blades");
        seen[b] = true;
    }
    Case s = c;
    s.gamma = permuted(c.gamma, order);
    s.dpi = permuted(c.dpi, order);
    s.jrat = permuted(c.jrat, order);
    s.gammab = permuted(c.gammab, order);
    s.dpib = permuted(c.dpib, order);
    s.gammam = permuted_modal(c.gammam, order);
    s.dpim = permuted_modal(c.dpim, order);
    std::vector<int> deck(n);
    for (std::size_t k = 0; k < n; ++k)
        deck[k] = c.arrangement.empty() ? static_cast<int>(k) + 1 : c.arrangement[k];
    s.arrangement = permuted(deck, order);
    return s;
}

ArrangementObjective amplification_objective(const Case& c, const CaseResult& base)
{
    // IPK = 1: the held-speed loads of the deck's own forced response, once
    // (every arrangement's band clipped to their domain).
    std::shared_ptr<const FrequencyLoads> loads;
    if (c.ipk == 1) loads = forced_response(c, base).loads;
    return [c, &base, loads](const Arrangement& order) {
        return -forced_response(arranged_case(c, order), base, loads).amp.af;
    };
}

ArrangementObjective arrangement_objective(const Case& c, const CaseResult& base)
{
    if (c.iforce == 1) return amplification_objective(c, base);
    return least_damping_objective(c, base);
}

ArrangementObjective least_damping_objective(const Case& c, const CaseResult& base)
{
    if (c.ipk == 1)
        return [c, &base](const Arrangement& order) {
            return least_stable(arranged_result(arranged_case(c, order), base)).min_damping;
        };
    const auto eval = std::make_shared<const ReportFormLeastDamping>(c, base);
    return [eval](const Arrangement& order) { return (*eval)(order); };
}

LeastStable arrangement_least(const Case& c, const CaseResult& base, const Arrangement& order)
{
    return least_stable(arranged_result(arranged_case(c, order), base));
}

ArrangementResult arrange_blades(const Case& c, const CaseResult& base, int nthreads,
                                 const ArrangementOptions& options)
{
    ArrangementResult a = search_arrangements(c, arrangement_objective(c, base), options, nthreads);
    a.given_least = arrangement_least(c, base, a.given);
    a.best_least = arrangement_least(c, base, a.best);
    a.worst_least = arrangement_least(c, base, a.worst);
    return a;
}

void adopt_best_arrangement(const ArrangementResult& a, Case& c, CaseResult& r)
{
    c = arranged_case(c, a.best);
    r = analyse_case(c, &r);
}

}  // namespace mistflut
