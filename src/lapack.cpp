// The checked LU factorisation and solve (lapack.hpp).
#include "lapack.hpp"

#include "failure.hpp"

#include <utility>

namespace mistflut {

LuFactors::LuFactors(int n_, std::vector<std::complex<double>> a_) : n(n_), a(std::move(a_)) {}

int LuFactors::factor(const std::string& context, Singular on_singular)
{
    ipiv.resize(static_cast<std::size_t>(n));
    int info = 0;
    zgetrf_(&n, &n, a.data(), &n, ipiv.data(), &info);
    if (info > 0 && on_singular == Singular::report) return info;
    if (info != 0)
        throw NumericalFailure(context + ": zgetrf info = " + std::to_string(info) +
                               (info > 0 ? " (the matrix is singular)" : ""));
    return 0;
}

void LuFactors::solve(std::complex<double>* b, int nrhs, const std::string& context) const
{
    int info = 0;
    zgetrs_("N", &n, &nrhs, a.data(), &n, ipiv.data(), b, &n, &info, 1);
    if (info != 0) throw NumericalFailure(context + ": zgetrs info = " + std::to_string(info));
}

}  // namespace mistflut
