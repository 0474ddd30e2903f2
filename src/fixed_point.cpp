// The safeguarded secant for lam = g(lam) (fixed_point.hpp).
#include "fixed_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mistflut {

namespace {

// Adds the evaluation (lam, f) to the bracket.
void record(FixedPointSearch& r, double lam, double f)
{
    if (!r.bracket) {
        if (r.evaluated && r.f_prev != 0.0 && (f > 0.0) != (r.f_prev > 0.0)) {
            r.bracket = true;
            r.a = std::min(lam, r.lam_prev);
            r.fa = lam < r.lam_prev ? f : r.f_prev;
            r.b = std::max(lam, r.lam_prev);
            r.fb = lam < r.lam_prev ? r.f_prev : f;
        }
        return;
    }
    if ((f > 0.0) == (r.fa > 0.0)) {
        r.a = lam;
        r.fa = f;
        if (r.side == -1) r.fb *= 0.5;  // Illinois: b kept twice, halve its weight
        r.side = -1;
    } else {
        r.b = lam;
        r.fb = f;
        if (r.side == 1) r.fa *= 0.5;
        r.side = 1;
    }
}

}  // namespace

double fixed_point_next(FixedPointSearch& r, double lam, double f, double tolerance)
{
    const bool shrank = std::fabs(f) <= 0.5 * std::fabs(r.f_prev);
    double secant = std::numeric_limits<double>::quiet_NaN();
    const bool newton = !r.evaluated && r.slope != 0.0;
    if (newton)
        secant = lam - f / r.slope;
    else if (f != r.f_prev)
        secant = lam - f * (lam - r.lam_prev) / (f - r.f_prev);
    const bool was_bracketed = r.bracket;
    record(r, lam, f);
    r.evaluated = true;
    r.f_prev = f;
    r.lam_prev = lam;
    if (!r.bracket) {
        if (std::isfinite(secant) && secant > 0.0 &&
            std::fabs(secant - lam) <= 2.0 * std::fabs(f) && (shrank || newton))
            return secant;
        return lam + f;
    }
    if (r.b - r.a <= tolerance * r.b) {
        r.jump = true;
        return std::numeric_limits<double>::quiet_NaN();
    }
    if (was_bracketed && shrank && std::isfinite(secant) && secant > r.a && secant < r.b)
        return secant;
    const double x = r.a - r.fa * (r.b - r.a) / (r.fb - r.fa);
    return x > r.a && x < r.b ? x : 0.5 * (r.a + r.b);
}

}  // namespace mistflut
