// CSV tables (docs/deck.md "CSV files"): coefficients, eigenvalues, modes,
// harmonics, ring, support; and, beyond the deck reference, tuned and
// resonance. Written from the same CaseResult as the listing.
#include "tables.hpp"

#include "failure.hpp"
#include "listing_forced.hpp"
#include "vg_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mistflut {

namespace {

std::string num(double v)
{
    if (!std::isfinite(v)) throw NumericalFailure("tables: a value is not finite");
    if (v == 0.0) v = 0.0;  // no negative zero
    char b[40];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

std::string cnum(cplx z) { return num(z.real()) + "," + num(z.imag()); }

}  // namespace

std::string case_file_prefix(int number)
{
    char prefix[32];
    std::snprintf(prefix, sizeof prefix, "case%02d_", number);
    return prefix;
}

namespace {

// caseNN_coefficients.csv: the coefficients at each interblade phase.
std::string coefficients_table(const CaseResult& r)
{
    std::string s =
        "r,beta_deg,CFa_re,CFa_im,CMa_re,CMa_im,CFq_re,CFq_im,CMq_re,CMq_im,CMeta_re,CMeta_im\n";
    for (const PhaseResult& ph : r.phases) {
        s += std::to_string(ph.r) + "," + num(ph.beta * 180.0 / pi) + ",";
        if (ph.have_le) {
            const LeCoefficients& k = ph.smith.c;
            s += cnum(k.cfa) + "," + cnum(k.cma) + "," + cnum(k.cfq) + "," + cnum(k.cmq);
        } else {
            s += ",,,,,,,";  // IAERO=2: only C_M(eta) was supplied
        }
        s += "," + cnum(ph.cm) + "\n";
    }
    return s;
}

// caseNN_eigenvalues.csv, caseNN_modes.csv and caseNN_harmonics.csv (the
// modes and harmonics of the eigenvectors IVEC prints).
void eigen_tables(const Case& c, const CaseResult& r, const std::string& pre,
                  std::map<std::string, std::string>& files)
{
    std::string& ev = files[pre + "eigenvalues.csv"];
    std::string& md = files[pre + "modes.csv"];
    std::string& hm = files[pre + "harmonics.csv"];
    ev = "index,nu_re,nu_im,p_re,p_im,freq_hz,logdec,stable,nd\n";
    // IBLADE > 1: a trailing dof column, h (translation q/c) or alpha (twist),
    // or IBLADE = 3's mode number.
    const bool dof = c.iblade > 1;
    md = dof ? "index,blade,amp,phase_deg,dof\n" : "index,blade,amp,phase_deg\n";
    hm = "index,r,nd,strength\n";
    const std::size_t shown = c.ivec == 0 ? 0 : c.ivec == 1 ? 1 : r.eigen.modes.size();
    if (c.ipk == 1) {  // the modes made frequency-consistent, by their index in the table
        std::string& pk = files[pre + "pk.csv"];
        pk = "index,iterations,rfreq_mode,p_re,p_im,freq_hz\n";
        for (std::size_t i = 0; i < r.eigen.modes.size(); ++i) {
            const FlutterMode& m = r.eigen.modes[i];
            if (m.pk_iterations == 0) continue;
            pk += std::to_string(i + 1) + "," + std::to_string(m.pk_iterations) + "," +
                num(m.rfreq_mode) + "," + cnum(m.p) + "," + num(m.freq_hz) + "\n";
        }
    }
    for (std::size_t i = 0; i < r.eigen.modes.size(); ++i) {
        const FlutterMode& m = r.eigen.modes[i];
        const std::string idx = std::to_string(i + 1);
        ev += idx + "," + cnum(m.nu) + "," + cnum(m.p) + "," + num(m.freq_hz) + "," +
            num(m.logdec) + "," + (m.stable ? "1" : "0") + "," + std::to_string(m.nd) + "\n";
        if (i >= shown) continue;
        for (std::size_t k = 0; k < m.shape.size(); ++k) {
            const cplx y = m.shape[k];
            const double phase = phase_degrees(y);
            const std::size_t n = static_cast<std::size_t>(c.nblade);
            md += idx + "," + std::to_string(k % n + 1) + "," + num(std::abs(y)) + "," +
                num(phase) +
                (!dof                ? ""
                     : c.iblade == 3 ? "," + std::to_string(k / n + 1)  // the mode number
                     : k < n         ? ",h"
                                     : ",alpha") +
                "\n";
        }
        for (std::size_t h = 0; h < m.harmonics.size(); ++h)
            hm += idx + "," + std::to_string(h + 1) + "," +
                std::to_string(signed_nodal_diameter(static_cast<int>(h + 1), c.nblade)) + "," +
                num(m.harmonics[h]) + "\n";
    }
}

// Beyond the deck reference, for the pictures: the Eq. (4) resonance phases and
// the subresonant arc, from sub_from increasing to sub_to [deg] (sub_to -
// sub_from in [0, 360]; 0: no arc). Eq. (4) unreduced: beta_minus < 0 <
// beta_plus, and some acoustic mode propagates for beta in [beta_minus,
// beta_plus] mod 360 (the m = 0 mode at beta = 0), so the rest of the circle,
// of width 360 - (beta_plus - beta_minus), is subresonant (docs/theory.md).
std::string resonance_table(const Case& c, const CaseResult& r)
{
    const double xi = (90.0 - c.staggr_deg) * pi / 180.0;
    const double m2 = c.mach * c.mach, cx = std::cos(xi);
    const double width = 2.0 * c.soverc * c.rfreq * c.mach * std::sqrt(1.0 - m2 * cx * cx) /
        (1.0 - m2) * 180.0 / pi;
    const double plus = r.resonance.beta_plus * 180.0 / pi;
    const double minus = r.resonance.beta_minus * 180.0 / pi;
    const double sub = std::max(0.0, 360.0 - width);
    std::string s = "which,beta_deg\n";
    s += "plus," + num(plus) + "\nminus," + num(minus) + "\n";
    s += "sub_from," + num(plus) + "\nsub_to," + num(plus + sub) + "\n";
    return s;
}

}  // namespace

std::map<std::string, std::string> case_tables(const Case& c, const CaseResult& r)
{
    std::map<std::string, std::string> files;
    const std::string pre = case_file_prefix(c.number);
    const int n = c.nblade;
    if (c.iaero > 0) files[pre + "coefficients.csv"] = coefficients_table(r);
    eigen_tables(c, r, pre, files);
    if (!r.tuned_p.empty()) {
        // Beyond the deck reference: the tuned, aerodynamics-only eigenvalues.
        std::string& s = files[pre + "tuned.csv"];
        s = "r,nd,p_re,p_im\n";
        for (std::size_t k = 0; k < r.tuned_p.size(); ++k)
            s += std::to_string(k + 1) + "," +
                std::to_string(signed_nodal_diameter(static_cast<int>(k + 1), n)) + "," +
                cnum(r.tuned_p[k]) + "\n";
    }
    if (r.have_resonance) files[pre + "resonance.csv"] = resonance_table(c, r);
    if (c.imech == 1 || c.imech == 2) {
        std::string& s = files[pre + "ring.csv"];
        s = "n,freq_hz\n";
        for (std::size_t h = 0; h < r.ring_hz.size(); ++h)
            s += std::to_string(h) + "," + num(r.ring_hz[h]) + "\n";
    }
    if (c.imech > 0) {
        std::string& s = files[pre + "support.csv"];
        s = "k,l,re,im\n";
        for (int k = 0; k < n; ++k)
            for (int l = 0; l < n; ++l)
                s += std::to_string(k + 1) + "," + std::to_string(l + 1) + "," +
                    num(r.support[static_cast<std::size_t>(k) * n + l]) + ",0\n";
    }
    return files;
}

std::map<std::string, std::string> study_tables(const Case& c, const Studies& st)
{
    std::map<std::string, std::string> files;
    const std::string pre = case_file_prefix(c.number);
    if (st.have_monte_carlo) {
        std::string& s = files[pre + "montecarlo.csv"];
        s = "sample,min_damping,freq_hz,nd\n";
        for (std::size_t i = 0; i < st.monte_carlo.samples.size(); ++i) {
            const LeastStable& l = st.monte_carlo.samples[i];
            s += std::to_string(i + 1) + "," + num(l.min_damping) + "," + num(l.freq_hz) + "," +
                std::to_string(l.nd) + "\n";
        }
    }
    if (st.have_arrangement) {  // the best arrangement: c is the case in it
        std::string& s = files[pre + "arrangement.csv"];
        s = "slot,blade,gamma,dpi,jrat\n";
        for (int k = 0; k < c.nblade; ++k)
            s += std::to_string(k + 1) + "," + std::to_string(c.arrangement[k]) + "," +
                num(c.gamma[k]) + "," + num(c.dpi[k]) + "," + num(c.jrat[k]) + "\n";
    }
    if (st.have_sweep) {
        std::string& s = files[pre + "sweep.csv"];
        s = "value,min_damping,freq_hz,nd\n";
        for (const SweepPoint& p : st.sweep.points)
            s += num(p.value) + "," + num(p.least.min_damping) + "," + num(p.least.freq_hz) + "," +
                std::to_string(p.least.nd) + "\n";
        std::string& b = files[pre + "boundary.csv"];
        b = "value,freq_hz,nd\n";
        for (const Boundary& x : st.sweep.boundaries)
            b += num(x.value) + "," + num(x.freq_hz) + "," + std::to_string(x.nd) + "\n";
        const std::string modes = sweep_modes_table(st.sweep);  // V-g picture's table
        if (!modes.empty()) files[pre + "sweep_modes.csv"] = modes;
    }
    if (st.forced) files.merge(forced_tables(c, *st.forced));
    return files;
}

}  // namespace mistflut
