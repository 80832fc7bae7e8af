// A read-only run of values kept elsewhere, read like a const vector.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace gdch {

/// Contiguous values owned by someone else (valid while the owner keeps them): a run of an
/// arena or a row of a pooled table, handed out without copying. Converts from a vector, so a
/// function taking a span takes either.
template <typename T>
class ConstSpan {
 public:
  ConstSpan() = default;
  ConstSpan(const T* data, size_t size) : data_(data), size_(size) {}
  ConstSpan(const std::vector<T>& v) : data_(v.data()), size_(v.size()) {}  // NOLINT: implicit by design
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }
  const T* data() const { return data_; }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T front() const { return data_[0]; }
  T operator[](size_t k) const { return data_[k]; }
  std::vector<T> ToVector() const { return std::vector<T>(begin(), end()); }
  friend bool operator==(const ConstSpan& a, const ConstSpan& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
  }
  friend bool operator!=(const ConstSpan& a, const ConstSpan& b) { return !(a == b); }

 private:
  const T* data_ = nullptr;
  size_t size_ = 0;
};

/// A run of ints (an IndexArena's).
using IndexSpan = ConstSpan<int>;
/// A run of floats (a row of step safety).
using FloatSpan = ConstSpan<float>;

}  // namespace gdch
