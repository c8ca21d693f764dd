#pragma once
// The names of the regularised delta kernels, parsed once into an enum (see
// delta_kernels.hpp for the kernels themselves).

#include <string>
#include <string_view>

namespace ib {

enum class KernelType {
  ib4,       // Peskin's 4-point kernel (default)
  ib3,       // Roma-Peskin-Berger 3-point kernel
  ib6,       // Bao-Peskin-Yuan (2016) 6-point kernel, C3, non-negative
  bspline4,  // cubic B-spline (4 points)
};

// "ib4", "ib3", "ib6", "bspline4" -> KernelType; throws std::invalid_argument naming the
// value and the accepted names otherwise (callers with a file context rethrow it as
// fg::InputError).
KernelType parse_kernel_type(std::string_view name);
std::string to_string(KernelType kernel);
int kernel_support(KernelType kernel);  // width in grid cells: 3, 4 or 6

}  // namespace ib
