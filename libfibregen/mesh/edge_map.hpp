#pragma once
// An open-addressing hash map from undirected mesh edges {a, b} to an index: the edge
// numbering that shares midpoints between neighbouring quads (Eq. 6) and finds the
// neighbours of a quad. Flat slots instead of std::unordered_map's one heap node per entry
// (4e6 allocations for a 1e6-quad mesh), which matters for the 1e6-quad benchmark.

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
    slots_.assign(capacity, Slot{});
  }

  // The value stored for {a, b}, inserting `value` if the edge is new; .second says whether it was.
  std::pair<MeshIndex, bool> try_emplace(MeshIndex a, MeshIndex b, MeshIndex value) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    const std::uint64_t key = key_of(a, b);
    for (std::size_t slot = slot_of(key);; slot = (slot + 1) & (slots_.size() - 1)) {
      Slot& s = slots_[slot];
      if (s.key == key) return {s.value, false};
      if (s.key == empty_key) {
        s = {key, value};
        ++size_;
        return {value, true};
      }
    }
  }

  // The value for {a, b}, or -1 if absent.
  MeshIndex find(MeshIndex a, MeshIndex b) const {
    const std::uint64_t key = key_of(a, b);
    for (std::size_t slot = slot_of(key);; slot = (slot + 1) & (slots_.size() - 1)) {
      const Slot& s = slots_[slot];
      if (s.key == key) return s.value;
      if (s.key == empty_key) return -1;
    }
  }

  std::size_t size() const { return size_; }

 private:
  static constexpr std::uint64_t empty_key = ~std::uint64_t{0};

  static std::uint64_t key_of(MeshIndex a, MeshIndex b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
  }
  // Locality-preserving: edge {a, b} (a < b) goes near slot 4a, so the edges of neighbouring
  // quads, whose nodes have nearby numbers in mesh files, land in nearby slots and lookups
  // hit the cache; two hashed bits of b spread a node's edges over its four slots. Against a
  // scattering (Fibonacci) hash at 4e6 edges: mesh checks 760 -> 637 ms, network build
  // 1730 -> 1636 ms of CPU (bench_fibregen, 4 KiB pages; most of the rest is page faults).
  std::size_t slot_of(std::uint64_t key) const {
    const std::uint64_t a = key >> 32, b = key & 0xffffffffull;
    return static_cast<std::size_t>(4 * a + ((b * 0x9E3779B97F4A7C15ull) >> 62)) & (slots_.size() - 1);
  }
  void grow() {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(2 * old.size(), Slot{});
    for (const Slot& s : old) {
      if (s.key == empty_key) continue;
      std::size_t slot = slot_of(s.key);
      while (slots_[slot].key != empty_key) slot = (slot + 1) & (slots_.size() - 1);
      slots_[slot] = s;
    }
  }

  // Key and value side by side: one cache miss per probe.
  struct Slot {
    std::uint64_t key = empty_key;
    MeshIndex value = 0;
  };
  std::vector<Slot> slots_;
  std::size_t size_ = 0;
};

}  // namespace fg
