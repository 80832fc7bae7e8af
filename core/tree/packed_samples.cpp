#include "core/tree/packed_samples.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <unordered_map>

namespace gdch {

void PackedSamples::Reserve(int sequences, size_t samples) {
  sample_count_.reserve(sample_count_.size() + sequences);
  value_begin_.reserve(value_begin_.size() + sequences);
  box_begin_.reserve(box_begin_.size() + sequences);
  bounds_.reserve(bounds_.size() + sequences);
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
  // the chunk boxes' box (a sequence without samples has an empty box at the origin)
  ChunkBox all;
  for (size_t c = box_begin_.back(); c < boxes_.size(); ++c) {
    const ChunkBox& b = boxes_[c];
    if (c == box_begin_.back()) {
      all = b;
      continue;
    }
    all.min_x = std::min(all.min_x, b.min_x);
    all.min_y = std::min(all.min_y, b.min_y);
    all.max_x = std::max(all.max_x, b.max_x);
    all.max_y = std::max(all.max_y, b.max_y);
  }
  bounds_.push_back(all);
}

namespace {

// the bits the gap kernel reads from a sample, in the order they are hashed and compared
constexpr int kReadFields = 4;
void ReadBits(const TrajectorySample& s, uint64_t* out) {
  const double fields[kReadFields] = {s.x_m, s.y_m, s.cos_heading, s.sin_heading};
  std::memcpy(out, fields, sizeof(fields));
}

// FNV-1a over a sequence's length and the bits the kernel reads
uint64_t HashOf(const std::vector<TrajectorySample>& seq) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](uint64_t v) {
    h ^= v;
    h *= 1099511628211ull;
  };
  mix(seq.size());
  uint64_t bits[kReadFields];
  for (const TrajectorySample& s : seq) {
    ReadBits(s, bits);
    for (uint64_t b : bits) mix(b);
  }
  return h;
}

bool SameBitsRead(const std::vector<TrajectorySample>& a, const std::vector<TrajectorySample>& b) {
  if (a.size() != b.size()) return false;
  uint64_t ba[kReadFields], bb[kReadFields];
  for (size_t k = 0; k < a.size(); ++k) {
    ReadBits(a[k], ba);
    ReadBits(b[k], bb);
    if (std::memcmp(ba, bb, sizeof(ba)) != 0) return false;
  }
  return true;
}

}  // namespace

DistinctPackedSamples PackDistinct(
    const std::vector<const std::vector<TrajectorySample>*>& sequences) {
  DistinctPackedSamples out;
  out.index.reserve(sequences.size());
  // the first sequence of each distinct one, by hash (equal hashes compared in full)
  std::vector<const std::vector<TrajectorySample>*> firsts;
  std::unordered_multimap<uint64_t, int> by_hash;
  by_hash.reserve(sequences.size());
  for (size_t k = 0; k < sequences.size(); ++k) {
    const std::vector<TrajectorySample>& seq = *sequences[k];
    const uint64_t h = HashOf(seq);
    int found = -1;
    const auto range = by_hash.equal_range(h);
    for (auto it = range.first; it != range.second && found < 0; ++it)
      if (SameBitsRead(*firsts[size_t(it->second)], seq)) found = it->second;
    if (found < 0) {
      found = static_cast<int>(firsts.size());
      firsts.push_back(&seq);
      by_hash.emplace(h, found);
    }
    out.index.push_back(found);
  }
  size_t samples = 0;
  for (const auto* seq : firsts) samples += seq->size();
  out.packed.Reserve(static_cast<int>(firsts.size()), samples);
  for (const auto* seq : firsts) out.packed.Add(*seq);
  return out;
}

}  // namespace gdch
