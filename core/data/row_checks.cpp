#include "core/data/row_checks.h"

#include <cmath>
#include <cstdio>

#include "core/base/input_error.h"

namespace gdch {

namespace {

std::string Shown(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

double RowChecks::Bounded(int column, double scale, double lo, double hi, const char* what,
                          const char* unit) const {
  const double value = in_.Number(column) * scale;
  if (!(value >= lo && value <= hi))
    in_.Fail(column, std::string("expected ") + what + " in [" + Shown(lo) + ", " + Shown(hi) +
                         "] " + unit + ", found " + std::string(in_.Text(column)) +
                         (scale != 1.0 ? " (" + Shown(value) + " " + unit + ")" : ""));
  return value;
}

double RowChecks::Speed(int column, double scale) const {
  const double v = Bounded(column, scale, 0.0, kMaxRecordedSpeed_mps, "a speed", "m/s");
  if (v > kPlausibleSpeed_mps) Warn("speed above 40 m/s");
  return v;
}

double RowChecks::CheckSpeed(double speed_mps, int column) const {
  if (!(speed_mps >= 0.0 && speed_mps <= kMaxRecordedSpeed_mps))
    in_.Fail(column, "expected a speed in [0, 70] m/s, found " + Shown(speed_mps) + " m/s");
  if (speed_mps > kPlausibleSpeed_mps) Warn("speed above 40 m/s");
  return speed_mps;
}

double RowChecks::Heading(int column, double turn) const {
  const double h = in_.Number(column);
  if (!(std::fabs(h) <= turn * (1.0 + 1e-9)))
    in_.Fail(column, "expected a heading within one turn of 0 ([-" + Shown(turn) + ", " +
                         Shown(turn) + "]), found " + std::string(in_.Text(column)));
  return h;
}

double RowChecks::Velocity(int column, double scale) const {
  return Bounded(column, scale, -kMaxRecordedSpeed_mps, kMaxRecordedSpeed_mps,
                 "a velocity component", "m/s");
}

double RowChecks::Length(int column, double scale) const {
  const double l =
      Bounded(column, scale, kMinVehicleLength_m, kMaxVehicleLength_m, "a vehicle length", "m");
  if (l > kPlausibleLength_m) Warn("vehicle length above 20 m");
  return l;
}

double RowChecks::Width(int column, double scale) const {
  return Bounded(column, scale, kMinVehicleWidth_m, kMaxVehicleWidth_m, "a vehicle width", "m");
}

double RowChecks::Coordinate(int column, double scale) const {
  return Bounded(column, scale, -kMaxRecordedCoordinate_m, kMaxRecordedCoordinate_m,
                 "a position within 1000 km of the origin", "m");
}

double RowChecks::Acceleration(int column, double scale) const {
  const double a = in_.Number(column) * scale;
  if (std::fabs(a) > kPlausibleAcceleration_mps2) Warn("acceleration beyond 10 m/s^2");
  return a;
}

int64_t RowChecks::Frame(int column) const {
  const int64_t frame = in_.Integer(column);
  if (frame < 0) in_.Fail(column, "expected a frame number >= 0, found " + std::to_string(frame));
  return frame;
}

void RowChecks::Warn(const std::string& kind) const { ++recording_.warnings[kind]; }

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
  for (size_t k = 0; k < a.size(); ++k)
    if (lower(a[k]) != lower(b[k])) return false;
  return true;
}

bool IsKnownClass(std::string_view name, const std::vector<std::string>& known) {
  for (const std::string& k : known)
    if (EqualsIgnoringCase(name, k)) return true;
  return false;
}

std::string ClassList(const std::vector<std::string>& known) {
  std::string out;
  for (const std::string& k : known) out += (out.empty() ? "" : ", ") + k;
  return out;
}

void RequireRows(const CsvStream& in) {
  if (in.rows() == 0)
    throw InputError(in.source(), "no rows after the header (an empty recording)");
}

void FrameGrid::Check(const CsvStream& in, int frame_column, int64_t frame, double time_ms) {
  const double offset = time_ms - static_cast<double>(frame) * period_ms_;
  if (!set_) {
    set_ = true;
    offset_ms_ = offset;
    return;
  }
  // (half a millisecond: the timestamps are whole milliseconds)
  if (std::fabs(offset - offset_ms_) > 0.5)
    in.Fail(frame_column, "frame " + std::to_string(frame) + " at " + Shown(time_ms) +
                              " ms is off the file's grid of one frame per " + Shown(period_ms_) +
                              " ms (its first row puts frame 0 at " + Shown(offset_ms_) + " ms)");
}

}  // namespace gdch
