#include "kernels/kernel_type.hpp"

#include <fmt/format.h>

#include <array>
#include <stdexcept>
#include <utility>

namespace ib {

namespace {
constexpr std::array<std::pair<std::string_view, KernelType>, 4> kernel_names{{
    {"ib4", KernelType::ib4},
    {"ib3", KernelType::ib3},
    {"ib6", KernelType::ib6},
    {"bspline4", KernelType::bspline4},
}};
}  // namespace

KernelType parse_kernel_type(std::string_view name) {
  for (const auto& [text, type] : kernel_names)
    if (text == name) return type;
  throw std::invalid_argument(
      fmt::format("unknown delta kernel \"{}\", expected one of ib4, ib3, ib6, bspline4", name));
}

std::string to_string(KernelType kernel) {
  for (const auto& [text, type] : kernel_names)
    if (type == kernel) return std::string(text);
  return "ib4";
}

int kernel_support(KernelType kernel) {
  switch (kernel) {
    case KernelType::ib3: return 3;
    case KernelType::ib6: return 6;
    case KernelType::ib4:
    case KernelType::bspline4: return 4;
  }
  return 4;
}

}  // namespace ib
