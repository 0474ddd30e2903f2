// The safeguarded secant for a frequency-consistent fixed point lam = g(lam),
// one step at a time (docs/theory.md §8.1): the p-k iteration (pk.cpp,
// pk_next_lam) and the forced response's consistent pole (forced_pk.cpp).
// The caller evaluates f(lam) = g(lam) - lam, stops on its own tolerance and
// iteration cap, and asks fixed_point_next for the next lam.
#pragma once

namespace mistflut {

// The search so far: the last point, the bracket (once f has changed sign:
// f(a), f(b) of opposite signs), the Illinois halving flags. A caller may
// seed (lam_prev, f_prev) with a point that is a secant point but never a
// bracket end (evaluated false: the p-k report form, whose mode is the start,
// not yet the followed one).
struct FixedPointSearch {
    double lam_prev = 0.0, f_prev = 0.0;
    bool evaluated = false;  // (lam_prev, f_prev) is an evaluation of the followed mode
    bool bracket = false;
    double a = 0.0, fa = 0.0, b = 0.0, fb = 0.0;
    int side = 0;       // which end was kept last (Illinois: -1 a, +1 b)
    bool jump = false;  // the bracket closed with f of one sign at each end
    // A slope df/dlam known before the first evaluation (0: none; the p-k
    // search on Smith's coefficients takes that of its search on the
    // interpolated ones): the first step is then Newton's, lam - f/slope.
    double slope = 0.0;
};

// In:  the search, the evaluation (lam, f) just made (|f| above the caller's
//      tolerance), the tolerance (relative, on lam).
// Out: the next lam. The secant through the last two points (before any
//      evaluation, with a known slope, the Newton step); without a
//      bracket it is replaced by the fixed-point step lam + f when it is not
//      finite and positive, longer than 2|f| (|g'| > 1/2), or the residual
//      did not halve (the secant cycling across a kink of g); with a bracket
//      by the Illinois step when the secant leaves the bracket or the
//      residual did not halve. A bracket narrower than the tolerance with f
//      of one sign at each end is a jump of g, no fixed point: jump is set
//      and the result is NaN (the bracket [a, b] says where).
double fixed_point_next(FixedPointSearch& r, double lam, double f, double tolerance);

}  // namespace mistflut
