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

std::string LowerAscii(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

bool IsKnownClass(std::string_view name, const std::vector<std::string>& known) {
  const std::string lower = LowerAscii(name);
  for (const std::string& k : known)
    if (lower == k) return true;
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

void CheckFrameGrid(const CsvStream& in, int frame_column, int64_t frame, double time_ms,
                    double period_ms, bool* have_first, double* first_offset_ms) {
  const double offset = time_ms - static_cast<double>(frame) * period_ms;
  if (!*have_first) {
    *have_first = true;
    *first_offset_ms = offset;
    return;
  }
  // (half a millisecond: the timestamps are whole milliseconds)
  if (std::fabs(offset - *first_offset_ms) > 0.5)
    in.Fail(frame_column, "frame " + std::to_string(frame) + " at " + Shown(time_ms) +
                              " ms is off the file's grid of one frame per " + Shown(period_ms) +
                              " ms (its first row puts frame 0 at " + Shown(*first_offset_ms) +
                              " ms)");
}

}  // namespace gdch
