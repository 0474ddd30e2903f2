// Case driver (report "Calculation procedure"): coefficients at beta_r = 2 pi r/N,
// transfer to the elastic axis (Eq. 13), blade and support compliance
// (Appendix A Eq. 16-19, Appendix B), eigenvalues (Appendix A Eq. 21).
#include "analysis.hpp"

#include "failure.hpp"
#include "pk.hpp"
#include "progress.hpp"
#include "strips.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mistflut {

namespace {}  // namespace

Ring case_ring(const Case& c)
{
    Ring ring;
    ring.ei = c.eiring;
    ring.radius = c.rring;
    ring.gyration_radius = c.rgyr;
    ring.mass_per_radian = c.rmass;
    ring.foundation_stiffness = c.ksupp;
    return ring;
}

Cascade case_cascade(const Case& c)
{
    Cascade cascade;
    cascade.gap_chord = c.soverc;
    cascade.stagger_xi = (90.0 - c.staggr_deg) * rad_per_deg;
    cascade.mach = c.mach;
    cascade.reduced_frequency = c.rfreq;
    return cascade;
}

SmithOptions case_smith_options(const Case& c)
{
    SmithOptions options;
    options.ncoll = c.ncoll;
    options.converged = c.iconv == 1;
    options.atol = c.atol;
    options.legacy_error = c.legacy_error;
    return options;
}

// The phases of c; with reuse, those of reuse->phases except where fresh
// (size N) is nonzero.
static std::vector<PhaseResult> aerodynamics(const Case& c, const CaseResult* reuse,
                                             CaseResult& out,
                                             const std::vector<char>* fresh = nullptr)
{
    const int n = c.nblade;
    std::vector<PhaseResult> phases(n);
    const Cascade cascade = case_cascade(c);
    const SmithOptions options = case_smith_options(c);
    if (c.iaero == 1) {
        out.have_resonance = true;
        out.resonance = acoustic_resonance(cascade);
    }
    for (int r = 1; r <= n; ++r) {
        PhaseResult& ph = phases[r - 1];
        if (reuse && reuse->phases.size() == phases.size() && !(fresh && (*fresh)[r - 1])) {
            ph = reuse->phases[r - 1];
        } else {
            ph.r = r;
            ph.beta = 2.0 * pi * r / n;
            if (c.iaero == 1) {
                ph.smith = smith_coefficients(cascade, ph.beta, options);
                ph.have_le = true;
                // a whole set (the case's own, a sweep node's): a long single case shows it
                if (!reuse) progress_step("coefficient sets", n);
                ph.subresonant = subresonant(cascade, ph.beta);
                for (double b : {out.resonance.beta_plus, out.resonance.beta_minus}) {
                    const double d = std::fabs(std::remainder(ph.beta - b, 2.0 * pi));
                    if (d <= 1.0 * rad_per_deg) ph.near_resonance = true;
                }
            } else if (c.iaero == 3) {
                ph.smith.c = LeCoefficients{c.cfa[r - 1], c.cma[r - 1], c.cfq[r - 1], c.cmq[r - 1]};
                ph.have_le = true;
            }
        }
        if (ph.have_le) {
            ph.cm = moment_about_axis(ph.smith.c, c.eta, c.rfreq);
            ph.flutter_axes = incipient_flutter_axes(ph.smith.c, c.rfreq);
        } else {
            ph.cm = c.cmeta[r - 1];
        }
    }
    return phases;
}

std::vector<PhaseResult> case_phases(const Case& c)
{
    CaseResult scratch;
    return aerodynamics(c, nullptr, scratch);
}

std::vector<PhaseResult> case_phases(const Case& c, const std::vector<PhaseResult>& reuse,
                                     const std::vector<char>& fresh)
{
    if (fresh.size() != static_cast<std::size_t>(c.nblade))
        throw std::invalid_argument("case_phases: fresh needs one flag per phase");
    CaseResult scratch, old;
    old.phases = reuse;
    return aerodynamics(c, &old, scratch, &fresh);
}

std::vector<double> support_compliance(const Case& c, double fring_hz)
{
    if (c.imech == 1 || c.imech == 2) {
        const RingModel model = c.imech == 1 ? RingModel::Legacy : RingModel::Exact;
        return ring_influence(case_ring(c), fring_hz, c.nblade, c.kblade, model, c.nharm);
    }
    if (c.imech == 3) return c.asup;
    if (c.imech == 4) return tuned_frequency_support(c.fref_hz, c.fnd, c.nblade);
    return {};
}

// K0 a^s = E diag(s_r) E^-1 with s_r = (FREF/f_nd)^2 - 1, nd = min(r, N - r)
// (docs/theory.md §5.8): the circulant whose first column is the inverse DFT
// of s_r. s_r = s_{N-r}, so the circulant is real and symmetric; the imaginary
// parts left are rounding and are dropped.
std::vector<double> tuned_frequency_support(double fref_hz, const std::vector<double>& fnd,
                                            int nblade)
{
    const int n = nblade;
    if (n < 1 || fnd.size() != static_cast<std::size_t>(n / 2 + 1))
        throw std::invalid_argument("tuned_frequency_support: FND needs nd = 0..N/2");
    std::vector<cplx> s(static_cast<std::size_t>(n));
    for (int r = 1; r <= n; ++r) {
        const double ratio = fref_hz / fnd[std::min(r % n, n - r % n)];
        s[r - 1] = ratio * ratio - 1.0;
    }
    const std::vector<cplx> h = aerodynamic_circulant(s);
    std::vector<double> a(static_cast<std::size_t>(n) * n);
    for (int k = 0; k < n; ++k)
        for (int l = 0; l < n; ++l)
            a[static_cast<std::size_t>(k) * n + l] = h[((k - l) % n + n) % n].real();
    return a;
}

std::vector<BladeModeShape> blade_modes(const Case& c)
{
    if (c.iblade == 2) return {BladeModeShape{1.0, 0.0}, BladeModeShape{0.0, 1.0}};
    return {BladeModeShape{0.0, 1.0}};
}

std::array<cplx, 4> strip_load_matrix(const LeCoefficients& le, double eta, double lam)
{
    const cplx il(0.0, lam);
    return {il * le.cfq, le.cfa - il * eta * le.cfq, il * (le.cmq - eta * le.cfq),
            moment_about_axis(le, eta, lam)};
}

std::vector<cplx> blade_compliance_diagonal(const Case& c, const std::vector<double>& gamma,
                                            double damping_frequency_ratio)
{
    if (c.iblade == 3) return modal_compliance_diagonal(c, gamma, damping_frequency_ratio);
    std::vector<double> g = c.dpi;
    for (double& x : g) x *= damping_frequency_ratio;
    std::vector<cplx> twist = blade_compliance(gamma, c.jrat, g);
    if (c.iblade != 2) return twist;
    // Bending spring per reference-blade inertia: j_k sigma^2 / r_a^2, with its
    // own frequency departure and loss factor.
    const double sigma = c.fbend_hz / c.fref_hz;
    std::vector<double> jb = c.jrat, gb = c.dpib;
    for (double& x : jb) x *= sigma * sigma / (c.ralpha * c.ralpha);
    for (double& x : gb) x *= damping_frequency_ratio;
    std::vector<cplx> d = blade_compliance(c.gammab, jb, gb);
    d.insert(d.end(), twist.begin(), twist.end());
    return d;
}

std::vector<cplx> support_on_twist(const Case& c, const std::vector<double>& support)
{
    if (c.iblade == 3) return family_support(c);
    const std::vector<BladeModeShape> modes = blade_modes(c);
    const std::size_t n = static_cast<std::size_t>(c.nblade), dim = n * modes.size();
    std::vector<cplx> a(dim * dim, cplx(0.0, 0.0));
    if (support.empty()) return a;
    for (std::size_t i = 0; i < modes.size(); ++i) {
        if (modes[i].h != 0.0) continue;  // the support turns the twist only
        for (std::size_t k = 0; k < n; ++k)
            for (std::size_t l = 0; l < n; ++l)
                a[(i * n + k) * dim + i * n + l] = support[k * n + l];
    }
    return a;
}

// The reference strip of IBLADE = 1 and 2 (docs/theory.md §8.2): weight 1
// (the scale mu/lam^2 is FlutterInput's), the case's ETA and RFREQ, and the
// blade modes' shapes there.
static StripModes reference_strip(const Case& c)
{
    StripModes s;
    s.weight = 1.0;
    s.eta = c.eta;
    s.lam = c.rfreq;
    s.shapes = blade_modes(c);
    return s;
}

// IBLADE = 2: per blade the mass block j_k [[1/r_a^2, x_a/r_a^2], [x_a/r_a^2, 1]]
// in the unknowns (h, alpha), M = 2.
static std::vector<double> section_masses(const Case& c)
{
    const double ra2 = c.ralpha * c.ralpha;
    std::vector<double> mass;
    for (int k = 0; k < c.nblade; ++k) {
        const double j = c.jrat[k];
        for (double v : {1.0 / ra2, c.xalpha / ra2, c.xalpha / ra2, 1.0}) mass.push_back(j * v);
    }
    return mass;
}

FlutterInput flutter_input(const Case& c, const std::vector<PhaseResult>& phases,
                           const std::vector<double>& support, double damping_frequency_ratio)
{
    const int n = c.nblade;
    FlutterInput in;
    in.nblade = n;
    in.nmode = static_cast<int>(blade_modes(c).size());
    // The blade's viscous damping term i g_k (w/w_k) of Appendix A Eq. (16),
    // w/w_k = (w/w0)/sqrt(1+gamma_k): scaling g by w/w0 gives it.
    in.abar = support_on_twist(c, support);
    const std::vector<cplx> blade = blade_compliance_diagonal(c, c.gamma, damping_frequency_ratio);
    const std::size_t dim = blade.size();
    for (std::size_t k = 0; k < dim; ++k) in.abar[k * dim + k] += blade[k];
    in.jrat = c.jrat;
    if (c.iblade == 2) in.mass = section_masses(c);
    if (c.iaero > 0) {
        // The one assembly of every blade model: here a single strip.
        const std::vector<cplx> q = generalised_loads({reference_strip(c)}, {&phases});
        (c.iblade == 2 ? in.qaero : in.cm) = q;
    }
    in.mu = c.amu;
    in.reduced_frequency = c.rfreq > 0.0 ? c.rfreq : 1.0;
    in.fref_hz = c.fref_hz;
    in.vectors = 2;  // nodal diameter of every eigenvalue; IVEC decides what is printed
    return in;
}

FlutterInput case_flutter_input(const Case& c, const CaseResult& r,
                                const std::vector<double>& support, double damping_frequency_ratio)
{
    if (c.iblade == 3) return strip_flutter_input(c, r.strips, 1.0, damping_frequency_ratio);
    return flutter_input(c, r.phases, support, damping_frequency_ratio);
}

CaseResult analyse_case(const Case& c, const CaseResult* reuse, int nthreads)
{
    if (c.iblade == 3) return analyse_strip_case(c, reuse, nthreads);
    CaseResult out;
    if (c.iaero > 0) out.phases = aerodynamics(c, reuse, out);
    if (c.imech == 1 || c.imech == 2) {
        const Ring ring = case_ring(c);
        const int listed = c.nharm > 0 ? c.nharm : c.nblade;
        for (int h = 0; h <= listed; ++h) out.ring_hz.push_back(ring_frequency_hz(ring, h));
    }
    out.support = support_compliance(c, c.fring_hz);
    const FlutterInput in = flutter_input(c, out.phases, out.support, 1.0);
    out.eigen = flutter_eigen(in);
    if (c.ipk == 1) make_frequency_consistent(c, out.support, out);
    for (const cplx& cm : in.cm) {
        const cplx nu = c.amu / (c.rfreq * c.rfreq) * cm;
        out.tuned_p.push_back(-nu / (1.0 + nu));
    }
    return out;
}

UnstableCount unstable_count(const CaseResult& r)
{
    UnstableCount n;
    for (const FlutterMode& x : r.eigen.modes) {
        const bool followed = x.pk_iterations > 0;
        ++n.modes;
        n.unstable += x.stable ? 0 : 1;
        n.consistent += followed ? 1 : 0;
        n.consistent_unstable += followed && !x.stable ? 1 : 0;
    }
    return n;
}

}  // namespace mistflut
