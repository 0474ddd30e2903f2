// The flutter eigenproblem (report Appendix A Eq. 21; docs/theory.md §6):
// Z y = (1 + nu) y, Z = abar (Jbar + (mu/lam^2) E C E^-1), p = -nu/(1+nu),
// solved with LAPACK zgeev.
#pragma once

#include "constants.hpp"

#include <complex>
#include <vector>

namespace mistflut {

// Degrees of freedom: each blade has nmode modes (IBLADE = 1: one, the twist;
// IBLADE = 2: two, the translation h = q/c and the twist; docs/theory.md §8.1).
// The unknowns are ordered mode-major, y = (mode 1 of blades 1..N, mode 2 of
// blades 1..N, ...), so for IBLADE = 2 y = (h_1..h_N, alpha_1..alpha_N), and
// Z = abar (Mbar + (mu/lam^2) Abar), Abar's block (i, j) the circulant of
// qaero_ij(beta_r). With nmode = 1, Mbar = Jbar and qaero = cm (section 3 of
// the theory: Z = abar (Jbar + (mu/lam^2) E C E^-1)).
struct FlutterInput {
    int nblade = 0;
    int nmode = 1;             // degrees of freedom per blade, M
    std::vector<cplx> abar;    // (MN)^2 row-major: blade + support compliance (dimensionless)
    std::vector<double> jrat;  // J_k/J0, size N (nmode = 1: the mass)
    std::vector<cplx> cm;      // C_M(eta; beta_r), r = 1..N; empty: no aerodynamics (nmode 1)
    // nmode > 1 only: blade k's M x M mass block, mass[(k M + i) M + j], and the
    // generalised load of mode j on mode i at phase r, qaero[(i M + j) N + r - 1]
    // (empty: no aerodynamics).
    std::vector<double> mass;
    std::vector<cplx> qaero;
    double mu = 0.0;                 // inertia ratio
    double reduced_frequency = 1.0;  // lam
    double fref_hz = 0.0;            // reference frequency [Hz]
    int vectors = 1;                 // 0 none, 1 least stable only, 2 all
};

struct FlutterMode {
    cplx nu, p;
    double freq_hz = 0.0;     // FREF Re sqrt(1+p)
    double logdec = 0.0;      // 2 pi Im sqrt(1+p) / Re sqrt(1+p)
    bool stable = true;       // Im p >= 0
    int nd = 0;               // signed nodal diameter of the largest harmonic (0 if no vector)
    std::vector<cplx> shape;  // y, size MN, largest component 1+0i (empty if not computed)
    std::vector<double> harmonics;  // |u_r|, r = 1..N, largest 1 (empty if not computed)
    // The share of each mode family in sum |y|^2 (sums to 1; {1} for one
    // family), kept for every eigenvalue whose vector was computed.
    std::vector<double> share;
    int pk_iterations = 0;    // IPK = 1: iterations that made it consistent (0: report form)
    int pk_carried = 0;       // IPK = 1: coefficient sets its exact passes carried, not computed
    double rfreq_mode = 0.0;  // IPK = 1: the lam of its coefficients, RFREQ Re sqrt(1+p)
};

struct FlutterResult {
    std::vector<FlutterMode> modes;  // sorted by Im p ascending, then Re p ascending
    std::vector<cplx> z;             // the assembled Z, N*N row-major (for checks)
};

// Phase of a mode-shape component [deg] in (-180, 180]; a component whose
// phase is within 1e-6 deg of -180 (roundoff of a real negative value) is
// given as +180, so listings do not flip sign on the last bit; 0 for zero.
double phase_degrees(cplx y);

// How alike two mode shapes are: |a^H b| / (|a| |b|), in [0, 1] (1: the same
// shape up to a complex factor); -1 when they cannot be compared (sizes
// differ, one is empty or zero). Used to follow a mode from one system to the
// next (p-k iterations, sweep nodes).
double shape_overlap(const std::vector<cplx>& a, const std::vector<cplx>& b);

// Signed nodal diameter of harmonic r (1..N): r for r <= N/2, else r - N.
int signed_nodal_diameter(int r, int nblade);

// Assembles Z and solves. Throws NumericalFailure (zgeev info != 0, non-finite Z).
FlutterResult flutter_eigen(const FlutterInput& in);

// --- Pieces of flutter_eigen, exposed for tests, benchmarks and Monte Carlo ---
// Normalisation detail: components (harmonics) within 1e-10 relative of the
// largest magnitude count as ties and the lowest blade (harmonic) index wins,
// so equal-amplitude travelling waves are pivoted on blade 1 regardless of the
// last bits; the others may then exceed 1 by at most 1e-10. vectors = 0 is the
// eigenvalues-only path (zgeev JOBVR='N', about half the cost at N = 38); its
// eigenvalues agree with vectors = 1, 2 to zgeev's backward error (bitwise in the
// cases measured at N = 38, but LAPACK does not promise it).

// E C E^-1 with C = diag(cm), E_kr = exp(i k beta_r), beta_r = 2 pi r/N,
// k, r = 1..N: a circulant, (E C E^-1)_kl = h[(k - l) mod N]. Returns h, the
// inverse DFT h[m] = (1/N) sum_r cm_r exp(i m beta_r), m = 0..N-1 (O(N^2)).
std::vector<cplx> aerodynamic_circulant(const std::vector<cplx>& cm);

// Z = abar (Mbar + (mu/lam^2) Abar), (MN)^2 row-major (nmode = 1:
// abar (Jbar + (mu/lam^2) E C E^-1)). Throws
// std::invalid_argument for inconsistent sizes, NumericalFailure naming the
// first non-finite entry.
std::vector<cplx> assemble_z(const FlutterInput& in);

// The frequency-consistent (p-k) matrix of docs/theory.md §8.1:
// with the loads of `in` at lam = in.reduced_frequency and the flow speed
// held at U/c = w0/lam0, (Kbar - (mu/lam0^2) Abar(lam)) y = Omega^2 Mbar y,
// i.e. Z = (I - abar (mu/lam0^2) Abar)^-1 abar Mbar with Z y = (1 + nu) y,
// 1 + nu = 1/Omega^2 (so p = -nu/(1+nu) as in the report form). Throws
// NumericalFailure on a singular system or a non-finite entry.
std::vector<cplx> assemble_z_pk(const FlutterInput& in, double lam0);

// The pair behind that Z, L = I - abar (mu/lam0^2) Abar and R = abar Mbar
// (N*N row-major each), Z = L^-1 R: Z y = rho y is R y = rho L y.
void pk_pencil(const FlutterInput& in, double lam0, std::vector<cplx>& l, std::vector<cplx>& r);
// Z = L^-1 R of such a pair (what assemble_z_pk returns).
std::vector<cplx> pencil_z(const std::vector<cplx>& l, const std::vector<cplx>& r);
// The eigenvalue of R y = rho L y (n x n row-major; Z y = rho y, Z = L^-1 R)
// that Rayleigh-quotient iteration reaches from the vector y of a mode of a
// nearby pair: w = (R - rho L)^-1 L y, y = w/|w|, rho = (L y)^H R y / |L y|^2,
// until |R y - rho L y| <= residual |R|_F |y| (y then unit 2-norm). The
// factors of R - rho L are kept while a step lowers the residual tenfold
// (inverse iteration with that shift) and renewed at the new rho otherwise:
// at most max_steps factorisations and 4 max_steps solves (then the last rho;
// converged false). A singular R - rho L makes rho exact.
cplx rayleigh_eigenvalue(int n, const std::vector<cplx>& r, const std::vector<cplx>& l,
                         std::vector<cplx>& y, double residual, int max_steps,
                         bool* converged = nullptr);

// The outputs of flutter_eigen for a given Z (eigenvalues, shapes, harmonics,
// shares, sorted) and the sort it uses.
FlutterResult eigen_of(const FlutterInput& in, std::vector<cplx> z);
void sort_modes(std::vector<FlutterMode>& modes);

// zgeev on an n x n row-major matrix: eigenvalues, and if want_vectors the
// right eigenvectors column-major (vector j is vectors[j*N .. j*N+N-1],
// unit 2-norm as zgeev returns them). Throws NumericalFailure on info != 0.
void complex_eigen(int n, const std::vector<cplx>& a_rowmajor, bool want_vectors,
                   std::vector<cplx>& values, std::vector<cplx>& vectors_colmajor);

// |u_r|, r = 1..N, of u = E^-1 y, normalised so the largest is 1.
// Throws NumericalFailure if y is zero or not finite.
std::vector<double> harmonic_strengths(const std::vector<cplx>& y);

// The same for nmode families (y of size nmode N, mode-major): strength r is
// sqrt(sum_i |u_{i,r}|^2), the harmonics of each family combined; largest 1.
std::vector<double> harmonic_strengths(const std::vector<cplx>& y, int nmode);

// The share of each of the nmode families of y (mode-major) in sum |y|^2
// (FlutterMode::share).
std::vector<double> family_shares(const std::vector<cplx>& y, int nmode);

// nu, p, frequency, log decrement and stability of one eigenvalue given p
// (docs/theory.md §6.3: f = FREF Re sqrt(1+p), delta = 2 pi Im sqrt(1+p)/Re sqrt(1+p)).
// Throws NumericalFailure when they are not finite (p = -1, Re sqrt(1+p) = 0).
FlutterMode flutter_mode_from_p(cplx p, double fref_hz);

// m's shape from an eigenvector v (nblade x nmode entries, mode-major): v over
// its largest component (ties to the lowest index), that component exactly 1;
// then its harmonics, signed nodal diameter and family shares. Throws
// NumericalFailure for a zero vector.
void set_mode_shape(const FlutterInput& in, const cplx* v, FlutterMode& m);

}  // namespace mistflut
