#include "core/data/recording.h"

#include <algorithm>
#include <cmath>

#include "core/base/input_error.h"
#include "core/geom/path.h"

namespace gdch {

void FinalizeRecording(Recording* recording, const std::string& source) {
  std::sort(recording->tracks.begin(), recording->tracks.end(),
            [](const RecordedTrack& a, const RecordedTrack& b) { return a.id < b.id; });
  for (RecordedTrack& track : recording->tracks) {
    const std::string where = source + ": track " + std::to_string(track.id);
    if (!(track.length_m > 0.0) || !(track.width_m > 0.0))
      throw InputError(where, "footprint must be positive, found length " +
                                  std::to_string(track.length_m) + " m and width " +
                                  std::to_string(track.width_m) + " m");
    std::stable_sort(
        track.samples.begin(), track.samples.end(),
        [](const RecordedSample& a, const RecordedSample& b) { return a.t_s < b.t_s; });
    for (size_t k = 1; k < track.samples.size(); ++k)
      if (track.samples[k].t_s - track.samples[k - 1].t_s < 1e-6)
        throw InputError(
            where, "two samples at the same time " + std::to_string(track.samples[k].t_s) + " s");
    for (const RecordedSample& s : track.samples) {
      if (s.speed_mps < 0.0)
        throw InputError(where, "negative speed at t = " + std::to_string(s.t_s) + " s");
      // beyond this no path can be built (and no intersection is this large)
      if (std::fabs(s.x_m) > kMaxCoordinate_m || std::fabs(s.y_m) > kMaxCoordinate_m)
        throw InputError(where, "position (" + std::to_string(s.x_m) + ", " +
                                    std::to_string(s.y_m) + ") m at t = " + std::to_string(s.t_s) +
                                    " s is beyond the supported 1000 km of the origin");
    }
  }
}

void DeriveHeadingFromMotion(RecordedTrack* track, double min_step_m) {
  std::vector<RecordedSample>& s = track->samples;
  const size_t n = s.size();
  if (n == 0) return;
  // heading at k: direction from the last sample at least min_step/2 behind to the first
  // at least min_step/2 ahead, so standing still or jitter does not spin it
  std::vector<double> heading(n, 0.0);
  std::vector<bool> known(n, false);
  for (size_t k = 0; k < n; ++k) {
    size_t a = k, b = k;
    auto dist = [&](size_t i, size_t j) {
      return std::hypot(s[j].x_m - s[i].x_m, s[j].y_m - s[i].y_m);
    };
    while (a > 0 && dist(a, k) < 0.5 * min_step_m) --a;
    while (b + 1 < n && dist(k, b) < 0.5 * min_step_m) ++b;
    if (dist(a, b) >= 0.5 * min_step_m) {
      heading[k] = std::atan2(s[b].y_m - s[a].y_m, s[b].x_m - s[a].x_m);
      known[k] = true;
    }
  }
  // standing samples hold the nearest known heading (the previous, else the next)
  double last = 0.0;
  bool have = false;
  for (size_t k = 0; k < n; ++k) {
    if (known[k]) {
      last = heading[k];
      have = true;
    } else if (have) {
      heading[k] = last;
      known[k] = true;
    }
  }
  for (size_t k = n; k-- > 0;) {
    if (known[k])
      last = heading[k];
    else
      heading[k] = last;
  }
  for (size_t k = 0; k < n; ++k) s[k].heading_rad = heading[k];
}

void DeriveAccelerationFromSpeed(RecordedTrack* track) {
  std::vector<RecordedSample>& s = track->samples;
  const size_t n = s.size();
  for (size_t k = 0; k < n; ++k) {
    const size_t a = k > 0 ? k - 1 : k, b = k + 1 < n ? k + 1 : k;
    const double dt = s[b].t_s - s[a].t_s;
    s[k].accel_mps2 = dt > 0.0 ? (s[b].speed_mps - s[a].speed_mps) / dt : 0.0;
  }
}

std::string FileStem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = base.rfind('.');
  return dot == std::string::npos ? base : base.substr(0, dot);
}

size_t RecordingBytes(const Recording& recording) {
  size_t bytes = sizeof(Recording);
  for (const RecordedTrack& t : recording.tracks)
    bytes += sizeof(RecordedTrack) + t.agent_class.capacity() +
             t.samples.capacity() * sizeof(RecordedSample);
  return bytes;
}

}  // namespace gdch
