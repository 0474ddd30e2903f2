// Blade modes on aerodynamic strips (strips.hpp; docs/theory.md §8.2).
#include "strips.hpp"

#include "failure.hpp"
#include "parallel.hpp"
#include "pk.hpp"
#include "progress.hpp"

#include <cmath>
#include <stdexcept>

namespace mistflut {

namespace {

bool same_cascade(const Cascade& a, const Cascade& b)
{
    return a.gap_chord == b.gap_chord && a.stagger_xi == b.stagger_xi && a.mach == b.mach &&
        a.reduced_frequency == b.reduced_frequency;
}

// A strip's phase's fields in their byte order, f(fields...) (distributed_for in
// strip_aerodynamics).
template <class P, class F>
void phase_fields(P& ph, F&& f)
{
    f(ph.r, ph.beta, ph.have_le, ph.smith, ph.cm, ph.subresonant, ph.near_resonance,
      ph.flutter_axes);
}
}  // namespace

// In:  strips (weight, eta, lam, one shape per mode), each with its N phases.
// Out: q_ij(beta_r) = sum_s w_s phi_i^T A_s phi_j, [(i M + j) N + r - 1]; a
//      single strip of weight 1 gives phi_i^T A phi_j to the last bit (0 + 1 x = x).
std::vector<cplx> generalised_loads(const std::vector<StripModes>& strips,
                                    const std::vector<const std::vector<PhaseResult>*>& phases)
{
    if (strips.empty() || phases.size() != strips.size())
        throw std::invalid_argument("generalised_loads: one phase set per strip needed");
    const std::size_t m = strips[0].shapes.size(), n = phases[0]->size();
    std::vector<cplx> q(m * m * n, cplx(0.0, 0.0));
    for (std::size_t s = 0; s < strips.size(); ++s) {
        const StripModes& st = strips[s];
        if (st.shapes.size() != m || phases[s]->size() != n)
            throw std::invalid_argument("generalised_loads: strips differ in modes or phases");
        for (std::size_t r = 0; r < n; ++r) {
            const PhaseResult& ph = (*phases[s])[r];
            const std::array<cplx, 4> a = ph.have_le
                ? strip_load_matrix(ph.smith.c, st.eta, st.lam)
                : std::array<cplx, 4>{cplx(0.0, 0.0), cplx(0.0, 0.0), cplx(0.0, 0.0), ph.cm};
            for (std::size_t i = 0; i < m; ++i)
                for (std::size_t j = 0; j < m; ++j) {
                    const BladeModeShape& u = st.shapes[i];
                    const BladeModeShape& v = st.shapes[j];
                    const cplx load = u.h * (a[0] * v.h + a[1] * v.alpha) +
                        u.alpha * (a[2] * v.h + a[3] * v.alpha);
                    q[(i * m + j) * n + r] += st.weight * load;
                }
        }
    }
    return q;
}

Cascade strip_cascade(const Case& c, int j, double ratio)
{
    const int tip = c.nstrip - 1;
    Cascade cascade;
    cascade.gap_chord = c.ssoverc[j] * (c.soverc / c.ssoverc[tip]);
    cascade.stagger_xi = (90.0 - (c.sstaggr[j] + (c.staggr_deg - c.sstaggr[tip]))) * rad_per_deg;
    cascade.mach = c.smach[tip] > 0.0 ? c.smach[j] * (c.mach / c.smach[tip]) : c.smach[j];
    cascade.reduced_frequency = ratio * (c.srfreq[j] * (c.rfreq / c.srfreq[tip]));
    return cascade;
}

std::vector<StripModes> strip_modes(const Case& c, double ratio)
{
    const int tip = c.nstrip - 1;
    std::vector<StripModes> strips(static_cast<std::size_t>(c.nstrip));
    const double density_scale = c.amu / c.amu_reference;
    for (int j = 0; j < c.nstrip; ++j) {
        StripModes& s = strips[j];
        const double lam0 = c.srfreq[j] * (c.rfreq / c.srfreq[tip]);
        const double chord = c.schord[j];
        s.weight = c.sdr[j] * pi * c.srho[j] * density_scale * std::pow(chord, 4) /
            (lam0 * lam0 * c.gmass[0]);
        s.eta = c.seta[j];
        s.lam = ratio * lam0;
        for (int m = 0; m < c.nmode; ++m) {
            const std::size_t at = static_cast<std::size_t>(m) * c.nstrip + j;
            s.shapes.push_back(BladeModeShape{c.qmode[at] / chord, c.amode[at]});
        }
    }
    return strips;
}

namespace {

// Strip j's phase r (1..N) on its cascade: Smith's coefficients (IAERO = 3:
// the supplied ones), C_M about its axis and the incipient-flutter axes.
PhaseResult strip_phase(const Case& c, int j, int r, const Cascade& cascade,
                        const SmithOptions& options)
{
    const int n = c.nblade;
    PhaseResult ph;
    ph.r = r;
    ph.beta = 2.0 * pi * r / n;
    if (c.iaero == 3) {
        const std::size_t at = static_cast<std::size_t>(j) * n + (r - 1);
        ph.smith.c = LeCoefficients{c.scfa[at], c.scma[at], c.scfq[at], c.scmq[at]};
    } else {
        ph.smith = smith_coefficients(cascade, ph.beta, options);
        ph.subresonant = subresonant(cascade, ph.beta);
    }
    ph.have_le = true;
    ph.cm = moment_about_axis(ph.smith.c, c.seta[j], cascade.reduced_frequency);
    ph.flutter_axes = incipient_flutter_axes(ph.smith.c, cascade.reduced_frequency);
    return ph;
}

}  // namespace

std::vector<std::vector<PhaseResult>> strip_aerodynamics(
    const Case& c, double ratio, int nthreads, const std::vector<Cascade>* reuse_cascades,
    const std::vector<std::vector<PhaseResult>>* reuse)
{
    const int n = c.nblade, ns = c.nstrip;
    std::vector<std::vector<PhaseResult>> out(static_cast<std::size_t>(ns),
                                              std::vector<PhaseResult>(n));
    std::vector<Cascade> cascades;
    std::vector<bool> reused(static_cast<std::size_t>(ns), false);
    for (int j = 0; j < ns; ++j) {
        cascades.push_back(strip_cascade(c, j, ratio));
        if (reuse && reuse_cascades && j < static_cast<int>(reuse->size()) &&
            j < static_cast<int>(reuse_cascades->size()) &&
            (*reuse)[j].size() == static_cast<std::size_t>(n) &&
            same_cascade(cascades[j], (*reuse_cascades)[j])) {
            out[j] = (*reuse)[j];
            reused[j] = true;
        }
    }
    const SmithOptions options = case_smith_options(c);
    // The outermost loop of a strip case: over the ranks too (a reused strip
    // travels as nothing).
    distributed_for(
        ns * n, nthreads,
        [&](int i) {
            const int j = i / n, r = i % n + 1;
            if (!reused[j]) out[j][r - 1] = strip_phase(c, j, r, cascades[j], options);
            progress_step("coefficient sets", ns * n);
        },
        [&](int i, Bytes& b) {
            if (!reused[i / n])
                phase_fields(out[i / n][i % n], [&](const auto&... v) { b.put_each(v...); });
        },
        [&](int i, Bytes& b) {
            if (!reused[i / n])
                phase_fields(out[i / n][i % n], [&](auto&... v) { b.get_each(v...); });
        },
        DistributedOptions{"coefficient sets"});
    return out;
}

std::vector<PhaseResult> strip_phases(const Case& c, int j, double ratio)
{
    const Cascade cascade = strip_cascade(c, j, ratio);
    const SmithOptions options = case_smith_options(c);
    std::vector<PhaseResult> out;
    for (int r = 1; r <= c.nblade; ++r) out.push_back(strip_phase(c, j, r, cascade, options));
    return out;
}

std::vector<cplx> modal_compliance_diagonal(const Case& c, const std::vector<double>& gamma,
                                            double damping_frequency_ratio)
{
    const std::size_t n = static_cast<std::size_t>(c.nblade);
    std::vector<cplx> d;
    for (int m = 0; m < c.nmode; ++m) {
        const double f = c.fmode[m] / c.fref_hz;
        std::vector<double> g(n), loss(n), stiff(n, c.gmass[m] / c.gmass[0] * f * f);
        for (std::size_t k = 0; k < n; ++k) {
            g[k] = gamma.empty() ? c.gammam[m * n + k] : gamma[k];
            loss[k] = c.dpim[m * n + k] * damping_frequency_ratio;
        }
        const std::vector<cplx> b = blade_compliance(g, stiff, loss);
        d.insert(d.end(), b.begin(), b.end());
    }
    return d;
}

std::vector<cplx> family_support(const Case& c)
{
    const std::size_t n = static_cast<std::size_t>(c.nblade), dim = n * c.nmode;
    std::vector<cplx> a(dim * dim, cplx(0.0, 0.0));
    if (c.imech != 4) return a;
    const std::size_t nd = n / 2 + 1;
    for (int m = 0; m < c.nmode; ++m) {
        const std::vector<double> fnd(c.fndm.begin() + m * nd, c.fndm.begin() + (m + 1) * nd);
        const std::vector<double> s = tuned_frequency_support(c.fmode[m], fnd, c.nblade);
        const double f = c.fref_hz / c.fmode[m];
        const double scale = c.gmass[0] / c.gmass[m] * f * f;
        for (std::size_t k = 0; k < n; ++k)
            for (std::size_t l = 0; l < n; ++l)
                a[(m * n + k) * dim + m * n + l] = scale * s[k * n + l];
    }
    return a;
}

FlutterInput strip_flutter_input(const Case& c, const std::vector<std::vector<PhaseResult>>& strips,
                                 double ratio, double damping_frequency_ratio,
                                 const std::vector<double>& gamma)
{
    const int n = c.nblade, nm = c.nmode;
    FlutterInput in;
    in.nblade = n;
    in.nmode = nm;
    in.abar = family_support(c);
    const std::vector<cplx> blade = modal_compliance_diagonal(c, gamma, damping_frequency_ratio);
    const std::size_t dim = blade.size();
    for (std::size_t k = 0; k < dim; ++k) in.abar[k * dim + k] += blade[k];
    in.jrat = c.jrat;
    in.mass.assign(static_cast<std::size_t>(n) * nm * nm, 0.0);
    for (int k = 0; k < n; ++k)
        for (int m = 0; m < nm; ++m)
            in.mass[(static_cast<std::size_t>(k) * nm + m) * nm + m] = c.gmass[m] / c.gmass[0];
    if (c.iaero > 0) {
        const std::vector<StripModes> model = strip_modes(c, ratio);
        std::vector<const std::vector<PhaseResult>*> sets;
        for (const std::vector<PhaseResult>& s : strips) sets.push_back(&s);
        in.qaero = generalised_loads(model, sets);
        if (nm == 1) in.cm = in.qaero;
    }
    in.mu = 1.0;
    in.reduced_frequency = 1.0;
    in.fref_hz = c.fref_hz;
    in.vectors = 2;
    return in;
}

std::vector<double> modal_departures(const Case& c, const std::vector<double>& gamma)
{
    std::vector<double> g;
    for (int m = 0; m < c.nmode; ++m) g.insert(g.end(), gamma.begin(), gamma.end());
    return g;
}

CaseResult analyse_strip_case(const Case& c, const CaseResult* reuse, int nthreads)
{
    CaseResult out;
    if (c.iaero > 0) {
        out.strips = strip_aerodynamics(c, 1.0, nthreads, reuse ? &reuse->strip_cascades : nullptr,
                                        reuse ? &reuse->strips : nullptr);
        for (int j = 0; j < c.nstrip; ++j) out.strip_cascades.push_back(strip_cascade(c, j));
        out.phases = out.strips.back();
        out.have_resonance = c.iaero == 1;  // supplied coefficients (3): no cascade
        if (c.iaero == 1) out.resonance = acoustic_resonance(out.strip_cascades.back());
        for (PhaseResult& ph : out.have_resonance ? out.phases : std::vector<PhaseResult>{})
            for (double b : {out.resonance.beta_plus, out.resonance.beta_minus})
                if (std::fabs(std::remainder(ph.beta - b, 2.0 * pi)) <= 1.0 * rad_per_deg)
                    ph.near_resonance = true;
    }
    if (c.imech == 4) {
        const std::vector<double> fnd(c.fndm.begin(), c.fndm.begin() + c.nblade / 2 + 1);
        out.support = tuned_frequency_support(c.fmode[0], fnd, c.nblade);
    }
    out.eigen = flutter_eigen(strip_flutter_input(c, out.strips, 1.0, 1.0));
    if (c.ipk == 1) make_frequency_consistent(c, out.support, out);
    return out;
}

}  // namespace mistflut
