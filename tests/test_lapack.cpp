// Tests of the checked LU factorisation and solve (lapack.hpp, LuFactors).
// LAPACK TESTING style: each test states the formula it checks, where the
// expected value comes from, and why its threshold is that size.
#include "failure.hpp"
#include "lapack.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <complex>
#include <string>
#include <vector>

namespace {

using cplx = std::complex<double>;
constexpr double eps = DBL_EPSILON;  // LAPACK's ulp, dlamch('P') = 2^-52

}  // namespace

// The checked LU pair (lapack.hpp, LuFactors): A x = B for a 3x3 complex A and
// two right-hand sides B = A X (X exact small integers, so B is exact). LU with
// partial pivoting is backward stable: the residual of each column obeys
// ||A x - b||_inf <= c n eps ||A||_inf ||x||_inf with c of the order of the
// growth factor (at most 2^(n-1) = 4 here) times a small constant; 10 n eps
// is the bound LAPACK TESTING's zget02 ratio would call 10.
TEST(LuFactors, SolvesAKnownComplexSystemToTheBackwardErrorBound)
{
    constexpr int n = 3;
    // Row-major for reading; the solver takes column-major.
    const cplx arow[n][n] = {{{2.0, 1.0}, {-1.0, 0.5}, {0.0, 3.0}},
                             {{4.0, -2.0}, {1.0, 1.0}, {-2.0, 0.0}},
                             {{-1.0, 0.0}, {3.0, -1.0}, {1.0, 2.0}}};
    const cplx xcol[2][n] = {{{1.0, 0.0}, {-2.0, 1.0}, {0.0, -1.0}},
                             {{3.0, 2.0}, {0.0, 0.0}, {-1.0, 1.0}}};
    std::vector<cplx> a(n * n), b(2 * n, cplx(0.0, 0.0));
    double anorm = 0.0;  // ||A||_inf, the largest row sum of |a_ij|
    for (int i = 0; i < n; ++i) {
        double row = 0.0;
        for (int j = 0; j < n; ++j) {
            a[i + j * n] = arow[i][j];
            row += std::abs(arow[i][j]);
            for (int r = 0; r < 2; ++r) b[i + r * n] += arow[i][j] * xcol[r][j];
        }
        anorm = std::max(anorm, row);
    }
    mistflut::LuFactors lu(n, a);
    EXPECT_EQ(lu.factor("test system"), 0);
    std::vector<cplx> x = b;
    lu.solve(x.data(), 2, "test system");
    for (int r = 0; r < 2; ++r) {
        double res = 0.0, xnorm = 0.0;
        for (int i = 0; i < n; ++i) {
            cplx ax(0.0, 0.0);
            for (int j = 0; j < n; ++j) ax += arow[i][j] * x[j + r * n];
            res = std::max(res, std::abs(ax - b[i + r * n]));
            xnorm = std::max(xnorm, std::abs(x[i + r * n]));
        }
        EXPECT_LE(res, 10.0 * n * eps * anorm * xnorm) << "column " << r;
        // And the solution itself: kappa_inf(A) = 4.27 (A^-1 by Gauss-Jordan,
        // computed once outside the test), so the forward error is at most
        // kappa times the relative residual bound above, 4.27 * 10 n eps.
        for (int i = 0; i < n; ++i)
            EXPECT_LE(std::abs(x[i + r * n] - xcol[r][i]), 100.0 * n * eps * xnorm);
    }
}

// A singular A (its second column zero, so U(2,2) = 0 exactly and zgetrf's
// INFO = 2): Singular::fail throws NumericalFailure naming the caller's
// context and the INFO; Singular::report returns the INFO for the caller.
TEST(LuFactors, SingularMatrixIsThrownOrReportedWithTheContext)
{
    constexpr int n = 3;
    const std::vector<cplx> a = {{1.0, 1.0}, {2.0, 0.0}, {0.0, -1.0},  // column 1
                                 {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0},   // column 2
                                 {3.0, 0.0}, {1.0, 2.0}, {-1.0, 0.0}};
    mistflut::LuFactors lu(n, a);
    try {
        lu.factor("the test's matrix");
        FAIL() << "no exception";
    } catch (const mistflut::NumericalFailure& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind("the test's matrix: zgetrf info = 2", 0), 0u) << what;
        EXPECT_NE(what.find("singular"), std::string::npos) << what;
    }
    mistflut::LuFactors again(n, a);
    EXPECT_EQ(again.factor("the test's matrix", mistflut::Singular::report), 2);
}
