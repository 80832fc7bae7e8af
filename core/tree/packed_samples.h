// Trajectory samples packed for the gap kernel.
#pragma once

#include <cstddef>
#include <vector>

#include "core/traj/trajectory.h"

namespace gdch {

/// The axis-aligned box around the centre positions of a chunk of consecutive samples [m],
/// world frame.
struct ChunkBox {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
};

/// Many sample sequences (a level's steps, or the last level's continuations) stored one
/// after another, each as four runs (centre x, centre y [m], world frame; cos and sin of the
/// heading), with one ChunkBox per kChunk consecutive samples. The gap kernel reads a pair's
/// positions from two contiguous blocks instead of whole sample records, and a pair's far
/// test from the two sequences' bounds, else from two short runs of boxes.
class PackedSamples {
 public:
  /// Samples per chunk box.
  static constexpr int kChunk = 5;

  /// Room for `sequences` more sequences of `samples` samples in all (no reallocation while
  /// they are added).
  void Reserve(int sequences, size_t samples);
  /// Appends a sequence; its index is the number of sequences before it.
  void Add(const std::vector<TrajectorySample>& samples);
  /// Number of sequences.
  int size() const { return static_cast<int>(sample_count_.size()); }
  /// Samples of sequence q, and its number of chunk boxes (samples / kChunk rounded up).
  int samples(int q) const { return sample_count_[q]; }
  int chunks(int q) const { return (sample_count_[q] + kChunk - 1) / kChunk; }
  /// The runs of sequence q, each samples(q) long.
  const double* x(int q) const { return values_.data() + value_begin_[q]; }
  const double* y(int q) const { return x(q) + sample_count_[q]; }
  const double* cos(int q) const { return y(q) + sample_count_[q]; }
  const double* sin(int q) const { return cos(q) + sample_count_[q]; }
  /// The chunk boxes of sequence q, chunks(q) of them.
  const ChunkBox* boxes(int q) const { return boxes_.data() + box_begin_[q]; }
  /// The box around every centre of sequence q (around all its chunk boxes).
  const ChunkBox& bounds(int q) const { return bounds_[size_t(q)]; }

 private:
  std::vector<int> sample_count_;
  std::vector<size_t> value_begin_, box_begin_;
  std::vector<double> values_;
  std::vector<ChunkBox> boxes_;
  std::vector<ChunkBox> bounds_;  // [q]
};

/// Sequences packed once each: the trajectories many histories reach (a vehicle that stands
/// still, paths that merge) have the same samples bit for bit, and the gap kernel gives the
/// same results for the same inputs, so a pair table is computed over the distinct sequences
/// and spread to the copies.
struct DistinctPackedSamples {
  /// The distinct sequences, in the order of their first appearance.
  PackedSamples packed;
  /// [k] the index in `packed` of the k-th sequence given to PackDistinct.
  std::vector<int> index;
};

/// Packs each distinct sequence of `sequences` once. Two sequences are the same when they
/// have the same number of samples and the same bits of every sample's centre and heading
/// (cos and sin), the fields the gap kernel reads.
DistinctPackedSamples PackDistinct(
    const std::vector<const std::vector<TrajectorySample>*>& sequences);

}  // namespace gdch
