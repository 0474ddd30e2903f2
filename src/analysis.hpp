// One case from deck to result: Smith's coefficients (or supplied ones) at the
// N phases, the blade and support compliance, and the eigen driver. Pure: no
// I/O, so cases may run on any thread in any order.
#pragma once

#include "deck.hpp"
#include "flutter.hpp"
#include "ring.hpp"
#include "smith.hpp"

#include <array>
#include <vector>

namespace mistflut {

// Aerodynamics at one interblade phase beta_r = 2 pi r / N.
struct PhaseResult {
    int r = 0;
    double beta = 0.0;                 // [rad]
    bool have_le = false;              // LE coefficients known (IAERO 1 and 3)
    SmithResult smith;                 // IAERO=1 (IAERO=3: c holds the supplied values)
    cplx cm;                           // C_M(eta), Eq. (13) or supplied (IAERO=2)
    bool subresonant = false;          // on the subresonant arc (IAERO=1)
    bool near_resonance = false;       // within 1 deg of an Eq. (4) phase (IAERO=1)
    std::vector<double> flutter_axes;  // Eq. (3) roots in [0, 1]
};

struct CaseResult {
    // Aerodynamics (empty when IAERO = 0)
    std::vector<PhaseResult> phases;
    bool have_resonance = false;  // IAERO=1
    Resonance resonance;          // Eq. (4), [rad]
    // Mechanical coupling
    std::vector<double> ring_hz;  // eq. (6), n = 0..size-1 (IMECH 1, 2)
    std::vector<double> support;  // K0 a^s, N*N row-major (IMECH > 0)
    // Eigenproblem
    FlutterResult eigen;
    // The tuned blade row of the same case, aerodynamics only (docs/theory.md §6.5:
    // p_r = -nu_r/(1+nu_r), nu_r = (mu/lam^2) C_M(beta_r)), r = 1..N; empty
    // when IAERO = 0. Drawn beside a mistuned locus.
    std::vector<cplx> tuned_p;
    // IBLADE = 3 (docs/theory.md §8.2): every strip's phases (phases above are
    // the reference, last, strip's) and the cascades they were computed for
    // (the key under which a later analysis reuses a strip's set).
    std::vector<std::vector<PhaseResult>> strips;
    std::vector<Cascade> strip_cascades;
};

// The eigenvalues of a result with Im p < 0 (FlutterMode::stable false), of
// how many, and among them the frequency-consistent ones (IPK = 1:
// pk_iterations > 0; the rest are at the report form). What the verdicts
// count (a case's SUMMARY, a sweep's at the deck's own value).
struct UnstableCount {
    int modes = 0, unstable = 0;
    int consistent = 0, consistent_unstable = 0;
};
UnstableCount unstable_count(const CaseResult& r);

// Runs the case. Throws NumericalFailure (exit 3) or std::invalid_argument
// (inputs outside a routine's theory, reported as bad input). With reuse,
// the leading-edge coefficients (and, for IAERO=2, C_M) of reuse->phases are
// taken instead of being recomputed (a study that changed no aerodynamic input
// of the coefficients; Eq. 13 is always re-applied with the case's ETA).
// IBLADE = 3 reuses each strip whose cascade is unchanged, and computes the
// others' coefficients with nthreads workers (results identical for any count).
CaseResult analyse_case(const Case& c, const CaseResult* reuse = nullptr, int nthreads = 1);

// A blade mode's shape at the reference strip: translation h = q/c (towards
// +Y) and twist alpha about the elastic axis. IBLADE = 1 has one mode, (0, 1);
// IBLADE = 2 two, (1, 0) and (0, 1) (docs/theory.md §8.1).
struct BladeModeShape {
    double h = 0.0, alpha = 1.0;
};
std::vector<BladeModeShape> blade_modes(const Case& c);

// The per-phase load matrix of a strip, unknowns (h, alpha), row-major:
// (F c, M_axis) = pi rho U^2 c^2 A (h, alpha), A = [[i lam C_Fq, C_Fa - i lam
// eta C_Fq], [i lam (C_Mq - eta C_Fq), C_M(eta)]], C_M(eta) as Eq. (13).
std::array<cplx, 4> strip_load_matrix(const LeCoefficients& le, double eta, double lam);

// The diagonal of the blade compliance Kbar^-1, size M N mode-major (IBLADE =
// 1: blade_compliance; IBLADE = 2: bending then torsion), with the torsion
// frequencies gamma (a Monte Carlo sample's, or the case's) and the damping
// terms at damping_frequency_ratio = w/w0.
std::vector<cplx> blade_compliance_diagonal(const Case& c, const std::vector<double>& gamma,
                                            double damping_frequency_ratio);

// The support compliance K0 a^s (N*N) placed on the twist of every blade in
// the M N unknowns ((MN)^2 row-major; zero elsewhere).
std::vector<cplx> support_on_twist(const Case& c, const std::vector<double>& support);

// The eigenproblem input of a case: abar = blade compliance (damping term
// evaluated at damping_frequency_ratio = w/w0, 1 in the report) + support,
// Jbar (IBLADE = 2: the blades' mass blocks), and the loads of the phases
// (C_M(eta; beta_r); IBLADE = 2: every pair of blade modes).
FlutterInput flutter_input(const Case& c, const std::vector<PhaseResult>& phases,
                           const std::vector<double>& support, double damping_frequency_ratio);

// flutter_input for any blade model: IBLADE = 3 takes r.strips (its support is
// always the family support of IMECH = 4, support is then unused), the others
// r.phases.
FlutterInput case_flutter_input(const Case& c, const CaseResult& r,
                                const std::vector<double>& support, double damping_frequency_ratio);

// The aerodynamics of the case's N phases at its RFREQ (Smith's or the
// supplied coefficients), as analyse_case computes them.
std::vector<PhaseResult> case_phases(const Case& c);
// The same with the coefficients of reuse (N phases) kept where fresh[r-1] is
// 0 and recomputed at c's RFREQ where it is not (Eq. 13 reapplied to all).
std::vector<PhaseResult> case_phases(const Case& c, const std::vector<PhaseResult>& reuse,
                                     const std::vector<char>& fresh);

// Support compliance K0 a^s of the case at ring frequency fring_hz (empty for
// IMECH=0), and the ring frequencies listed.
std::vector<double> support_compliance(const Case& c, double fring_hz);

// IMECH = 4: the support compliance K0 a^s (N*N row-major, real symmetric
// circulant) whose tuned, air-free eigenvalues are 1 + p = (f_nd/FREF)^2,
// fnd[nd] for nd = 0..N/2. Throws std::invalid_argument on a wrong size.
std::vector<double> tuned_frequency_support(double fref_hz, const std::vector<double>& fnd,
                                            int nblade);

// Dimensionless ring characterisation frequency and stiffness of a case.
Ring case_ring(const Case& c);

// The cascade of a case for Smith's theory: s/c, xi = 90 deg - STAGGR, M, lam.
Cascade case_cascade(const Case& c);
// The coefficient routine's options of c (NCOLL, ICONV, ATOL, --legacy-error).
SmithOptions case_smith_options(const Case& c);

}  // namespace mistflut
