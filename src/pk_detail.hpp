// What the p-k follow (pk.cpp) and its screen (pk_screen.cpp) share.
#pragma once

#include "analysis.hpp"
#include "fixed_point.hpp"
#include "pk.hpp"

#include <vector>

namespace mistflut {
namespace pk_detail {

// The root search on f(lam) = g(lam) - lam (fixed_point.hpp).
using PkRoot = FixedPointSearch;

// The next lam of the search (fixed_point_next, to pk_tolerance); a jump of g
// (no fixed point) is a numerical failure naming the bracket.
double pk_next_lam(PkRoot& r, double lam, double f);

// In:  the case, its support compliance, the lam of the coefficients
//      (IBLADE = 3: the frequency ratio of every strip's), with reuse and
//      fresh the phases to keep (fresh[r - 1] = 0) and those to recompute.
// Out: the eigenproblem input at lam with the flow speed held (its Z is
//      assemble_z_pk(in, lam0), lam0 = RFREQ; IBLADE = 3: 1); with used
//      (IBLADE 1, 2), the phases it was made of.
FlutterInput pk_input(const Case& c, const std::vector<double>& support, double lam,
                      double damping_frequency_ratio, const std::vector<PhaseResult>* reuse,
                      const std::vector<char>& fresh, std::vector<PhaseResult>* used = nullptr);

// The report form's phases may stand in for the phases a mode lacks (IBLADE
// 1, 2 with the case's own N phases and a mode whose harmonics are known).
bool can_reuse(const Case& c, const FlutterMode& m, const std::vector<PhaseResult>* reuse);

}  // namespace pk_detail
}  // namespace mistflut
