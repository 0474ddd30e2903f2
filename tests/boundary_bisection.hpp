// A second method for a sweep's first flutter boundary, for the tests: the
// pair of neighbouring sweep nodes whose least damping changes sign, then 60
// bisections of g (the least damping as a function of the swept value, run
// independently of the sweep code), so the bracket is (b - a) 2^-60 wide.
#pragma once

#include "studies.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace mistflut_test {

// Midpoint of the bisected bracket; fails the test (returns NaN) when no pair
// of nodes brackets a sign change.
template <class LeastDamping>
double bisected_boundary(const mistflut::SweepResult& sw, LeastDamping g)
{
    double a = 0.0, b = 0.0;
    for (std::size_t i = 0; i + 1 < sw.points.size(); ++i)
        if ((sw.points[i].least.min_damping < 0) != (sw.points[i + 1].least.min_damping < 0)) {
            a = sw.points[i].value;
            b = sw.points[i + 1].value;
        }
    EXPECT_LT(a, b) << "no sign change of the least damping between sweep nodes";
    if (!(a < b)) return std::numeric_limits<double>::quiet_NaN();
    double fa = g(a);
    for (int it = 0; it < 60; ++it) {
        const double m = 0.5 * (a + b), fm = g(m);
        if ((fm < 0) == (fa < 0)) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    return 0.5 * (a + b);
}

}  // namespace mistflut_test
