#include "core/tree/packed_samples.h"

#include <algorithm>

namespace gdch {

void PackedSamples::Reserve(int sequences, size_t samples) {
  sample_count_.reserve(sample_count_.size() + sequences);
  value_begin_.reserve(value_begin_.size() + sequences);
  box_begin_.reserve(box_begin_.size() + sequences);
  values_.reserve(values_.size() + 4 * samples);
  // a sequence has at most samples / kChunk + 1 chunks
  boxes_.reserve(boxes_.size() + samples / kChunk + sequences);
}

void PackedSamples::Add(const std::vector<TrajectorySample>& s) {
  const size_t n = s.size();
  sample_count_.push_back(static_cast<int>(n));
  value_begin_.push_back(values_.size());
  box_begin_.push_back(boxes_.size());
  // four runs: x, y, cos, sin
  values_.resize(values_.size() + 4 * n);
  double* out = values_.data() + value_begin_.back();
  for (size_t k = 0; k < n; ++k) {
    out[k] = s[k].x_m;
    out[n + k] = s[k].y_m;
    out[2 * n + k] = s[k].cos_heading;
    out[3 * n + k] = s[k].sin_heading;
  }
  // one box per chunk of consecutive centres
  for (size_t begin = 0; begin < n; begin += kChunk) {
    const size_t end = std::min(n, begin + kChunk);
    ChunkBox b{s[begin].x_m, s[begin].y_m, s[begin].x_m, s[begin].y_m};
    for (size_t k = begin + 1; k < end; ++k) {
      b.min_x = std::min(b.min_x, s[k].x_m);
      b.max_x = std::max(b.max_x, s[k].x_m);
      b.min_y = std::min(b.min_y, s[k].y_m);
      b.max_y = std::max(b.max_y, s[k].y_m);
    }
    boxes_.push_back(b);
  }
}

}  // namespace gdch
