#pragma once
// An open-addressing hash map from undirected mesh edges {a, b} to an index: the edge
// numbering that shares midpoints between neighbouring quads (Eq. 6) and finds the
// neighbours of a quad. std::unordered_map costs ~3x the time and memory at 4e6 edges
// (one node allocation per entry), which matters for the 1e6-quad benchmark.

#include "mesh/quad_mesh.hpp"

#include <bit>
#include <cstdint>
#include <utility>
#include <vector>

namespace fg {

class EdgeMap {
 public:
  explicit EdgeMap(std::size_t expected_edges = 16) {
    const std::size_t capacity = std::bit_ceil(2 * expected_edges + 16);
    keys_.assign(capacity, empty_key);
    values_.resize(capacity);
    shift_ = 64 - std::countr_zero(capacity);
  }

  // The value stored for {a, b}, inserting `value` if the edge is new; .second says whether it was.
  std::pair<MeshIndex, bool> try_emplace(MeshIndex a, MeshIndex b, MeshIndex value) {
    if (2 * (size_ + 1) > keys_.size()) grow();
    const std::uint64_t key = key_of(a, b);
    for (std::size_t slot = slot_of(key);; slot = (slot + 1) & (keys_.size() - 1)) {
      if (keys_[slot] == key) return {values_[slot], false};
      if (keys_[slot] == empty_key) {
        keys_[slot] = key;
        values_[slot] = value;
        ++size_;
        return {value, true};
      }
    }
  }

  // The value for {a, b}, or -1 if absent.
  MeshIndex find(MeshIndex a, MeshIndex b) const {
    const std::uint64_t key = key_of(a, b);
    for (std::size_t slot = slot_of(key);; slot = (slot + 1) & (keys_.size() - 1)) {
      if (keys_[slot] == key) return values_[slot];
      if (keys_[slot] == empty_key) return -1;
    }
  }

  std::size_t size() const { return size_; }

 private:
  static constexpr std::uint64_t empty_key = ~std::uint64_t{0};

  static std::uint64_t key_of(MeshIndex a, MeshIndex b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
  }
  std::size_t slot_of(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  void grow() {
    std::vector<std::uint64_t> keys = std::move(keys_);
    std::vector<MeshIndex> values = std::move(values_);
    keys_.assign(2 * keys.size(), empty_key);
    values_.resize(2 * keys.size());
    --shift_;
    size_ = 0;
    for (std::size_t k = 0; k < keys.size(); ++k) {
      if (keys[k] == empty_key) continue;
      std::size_t slot = slot_of(keys[k]);
      while (keys_[slot] != empty_key) slot = (slot + 1) & (keys_.size() - 1);
      keys_[slot] = keys[k];
      values_[slot] = values[k];
      ++size_;
    }
  }

  std::vector<std::uint64_t> keys_;
  std::vector<MeshIndex> values_;
  int shift_ = 0;
  std::size_t size_ = 0;
};

}  // namespace fg
