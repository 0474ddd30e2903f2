// Prototypes of the LAPACK routines mistflut calls (Fortran calling
// convention: every argument by address, the hidden lengths of CHARACTER
// arguments last). The LU pair is called through LuFactors below, which
// checks INFO; zgeev's callers check it themselves.
#pragma once

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

extern "C" {
// Eigenvalues and (optionally) left/right eigenvectors of a general complex matrix.
void zgeev_(const char* jobvl, const char* jobvr, const int* n, std::complex<double>* a,
            const int* lda, std::complex<double>* w, std::complex<double>* vl, const int* ldvl,
            std::complex<double>* vr, const int* ldvr, std::complex<double>* work, const int* lwork,
            double* rwork, int* info, std::size_t jobvl_len, std::size_t jobvr_len);
// LU factorisation with partial pivoting, and the solve with its factors.
void zgetrf_(const int* m, const int* n, std::complex<double>* a, const int* lda, int* ipiv,
             int* info);
void zgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<double>* a,
             const int* lda, const int* ipiv, std::complex<double>* b, const int* ldb, int* info,
             std::size_t trans_len);
}

namespace mistflut {

// What factor() does with an exactly singular matrix (zgetrf INFO = i > 0, U(i,i) = 0).
enum class Singular { fail, report };

// The LU factors (zgetrf, partial pivoting) of a square complex matrix and the
// solves with them (zgetrs), INFO checked in one place. Every message starts
// with the caller's context (what was being factored, e.g. "p-k matrix").
struct LuFactors {
    LuFactors() = default;
    // a: the n x n matrix, column-major (a[i + j n] = A(i, j)).
    LuFactors(int n, std::vector<std::complex<double>> a);
    int n = 0;
    std::vector<std::complex<double>> a;  // the matrix; after factor(), L and U
    std::vector<int> ipiv;                // the pivots, after factor()
    // zgetrf on a. Returns 0, or i > 0 (U(i,i) = 0) when on_singular is
    // Singular::report; throws NumericalFailure "<context>: zgetrf info = i"
    // for INFO < 0, and for INFO > 0 under Singular::fail.
    int factor(const std::string& context, Singular on_singular = Singular::fail);
    // zgetrs ("N") with the factors: b (n x nrhs, column-major) becomes A^-1 b;
    // throws NumericalFailure "<context>: zgetrs info = i" for INFO != 0.
    void solve(std::complex<double>* b, int nrhs, const std::string& context) const;
};

}  // namespace mistflut
