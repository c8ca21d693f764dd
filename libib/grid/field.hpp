#pragma once
// Grid fields: ScalarField (one double per node) and VectorField (three ScalarFields,
// structure of arrays, so that each component is one FFTW array). Layout: x fastest, see
// grid.hpp. Storage is 64-byte aligned so that every field has the alignment the FFTW
// plans were made with (FFTW's new-array execute requires it).

#include "grid/grid.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <new>
#include <vector>

namespace ib {

template <class T, std::size_t Alignment = 64>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U, Alignment>&) noexcept {}
  template <class U>
  struct rebind {
    using other = AlignedAllocator<U, Alignment>;
  };
  T* allocate(std::size_t count) {
    return static_cast<T*>(::operator new(count * sizeof(T), std::align_val_t{Alignment}));
  }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{Alignment}); }
  friend bool operator==(const AlignedAllocator&, const AlignedAllocator&) { return true; }
};

using AlignedVector = std::vector<double, AlignedAllocator<double>>;

class ScalarField {
 public:
  ScalarField() = default;
  explicit ScalarField(const Grid& grid, double value = 0.0)
      : n_(grid.n), data_(std::size_t(grid.size()), value) {}

  double& operator[](Index c) { return data_[std::size_t(c)]; }
  double operator[](Index c) const { return data_[std::size_t(c)]; }
  double& operator()(int i, int j, int k) { return data_[std::size_t(i + Index(n_[0]) * (j + Index(n_[1]) * k))]; }
  double operator()(int i, int j, int k) const { return data_[std::size_t(i + Index(n_[0]) * (j + Index(n_[1]) * k))]; }

  double* data() { return data_.data(); }
  const double* data() const { return data_.data(); }
  Index size() const { return Index(data_.size()); }
  const std::array<int, 3>& dims() const { return n_; }
  void fill(double value) { std::fill(data_.begin(), data_.end(), value); }

  friend bool operator==(const ScalarField&, const ScalarField&) = default;

 private:
  std::array<int, 3> n_{};
  AlignedVector data_;
};

struct VectorField {
  std::array<ScalarField, 3> c;  // components x, y, z

  VectorField() = default;
  explicit VectorField(const Grid& grid, double value = 0.0)
      : c{ScalarField(grid, value), ScalarField(grid, value), ScalarField(grid, value)} {}

  ScalarField& operator[](int d) { return c[std::size_t(d)]; }
  const ScalarField& operator[](int d) const { return c[std::size_t(d)]; }
  Index size() const { return c[0].size(); }
  void fill(double value) {
    for (auto& s : c) s.fill(value);
  }

  friend bool operator==(const VectorField&, const VectorField&) = default;
};

}  // namespace ib
