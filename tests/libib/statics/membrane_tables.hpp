#pragma once
// Test helper: the clamped-membrane studies shared by the unit tests and the slow
// refinement runs: each solves the nets, prints its table (EXPECTs convergence of each
// solve) and returns the errors where there is a reference.

#include "membrane_cases.hpp"
#include "statics/static_solver.hpp"

#include <vector>

namespace ib::test {

struct Solved {
  double w = 0.0;  // centre deflection [m]
  StaticResult r;
  double seconds = 0.0;
};

void print_log(const StaticResult& r);
Solved solve(MembraneCase& c, const StaticOptions& o = {});
double circle_reference(double a);  // the ODE's centre deflection at 16 kPa [m]

// Polar nets with nr rings (4 nr sectors) against the axisymmetric ODE: relative errors.
std::vector<double> circle_table(const std::vector<int>& rings);
// Square nets n x n (n odd): deflections, differences, observed order, Richardson limit.
void square_table(const std::vector<int>& ns);
// Even split against centre-only pressure on the square: deflection and midpoint bulge.
void split_table(const std::vector<int>& ns);

}  // namespace ib::test
