// A read-only run of floats kept elsewhere, read like a const vector.
#pragma once

#include <cstddef>
#include <vector>

namespace gdch {

/// Contiguous floats owned by someone else (valid while the owner keeps them): a row of a
/// pooled table handed out without copying. Converts from a vector, so a function taking a
/// FloatSpan takes either.
class FloatSpan {
 public:
  FloatSpan() = default;
  FloatSpan(const float* data, size_t size) : data_(data), size_(size) {}
  FloatSpan(const std::vector<float>& v) : data_(v.data()), size_(v.size()) {}  // NOLINT: implicit by design
  const float* begin() const { return data_; }
  const float* end() const { return data_ + size_; }
  const float* data() const { return data_; }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  float operator[](size_t k) const { return data_[k]; }
  std::vector<float> ToVector() const { return std::vector<float>(begin(), end()); }

 private:
  const float* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace gdch
