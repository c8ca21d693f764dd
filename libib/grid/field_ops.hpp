#pragma once
// Whole-field operations that run on the thread pool.

#include "grid/field.hpp"
#include "grid/thread_pool.hpp"

namespace ib {

// a = (a + b) / 2, node by node (the IB step's midpoint velocity, when forming it on the
// grid is cheaper than interpolating both fields: IbIntegrator::step).
void average_in_place(VectorField& a, const VectorField& b, ThreadPool& pool);

}  // namespace ib
