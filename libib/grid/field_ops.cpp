#include "grid/field_ops.hpp"

#include <stdexcept>

namespace ib {

void average_in_place(VectorField& a, const VectorField& b, ThreadPool& pool) {
  if (a.size() != b.size()) throw std::invalid_argument("average_in_place: the fields differ in size");
  pool.parallel_for(a.size(), [&](Index begin, Index end, int) {
    for (int d = 0; d < 3; ++d) {
      double* x = a[d].data();
      const double* y = b[d].data();
      for (Index c = begin; c < end; ++c) x[c] = 0.5 * (x[c] + y[c]);
    }
  });
}

}  // namespace ib
