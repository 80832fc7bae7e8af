// The checks every dataset reader applies to every row it uses: physical bounds are errors
// naming the file, line and column; values that are possible but implausible at an
// intersection are counted as warnings; rows of classes the reader does not keep are counted
// by class. docs/data.md lists the bounds and each format's columns.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/data/csv_stream.h"
#include "core/data/recording.h"

namespace gdch {

/// Physical bounds: a value outside is an input error.
inline constexpr double kMaxRecordedSpeed_mps = 70.0;
inline constexpr double kMinVehicleLength_m = 0.5;
inline constexpr double kMaxVehicleLength_m = 30.0;
inline constexpr double kMinVehicleWidth_m = 0.3;
inline constexpr double kMaxVehicleWidth_m = 5.0;
/// Positions within this of the recording's origin [m] (1000 km).
inline constexpr double kMaxRecordedCoordinate_m = 1e6;
/// Plausibility: beyond these a value is possible but odd at an intersection (a warning).
inline constexpr double kPlausibleSpeed_mps = 40.0;
inline constexpr double kPlausibleAcceleration_mps2 = 10.0;
inline constexpr double kPlausibleLength_m = 20.0;

/// Checked reads of the current row of `in`, in SI units after multiplying by `scale` (the
/// format's unit: 1 for metres, 0.3048 for feet). Warnings are counted in `recording`.
class RowChecks {
 public:
  RowChecks(const CsvStream& in, Recording& recording) : in_(in), recording_(recording) {}

  /// A speed in [0, 70] m/s; above 40 m/s a warning.
  double Speed(int column, double scale = 1.0) const;
  /// A speed computed from other columns (at `column`, the first of them) in [0, 70] m/s;
  /// above 40 m/s a warning.
  double CheckSpeed(double speed_mps, int column) const;
  /// A heading within one turn either way of 0, in the format's unit (`turn`: 2 pi for
  /// radians, 360 for degrees), returned in that unit.
  double Heading(int column, double turn) const;
  /// A velocity component in [-70, 70] m/s.
  double Velocity(int column, double scale = 1.0) const;
  /// A footprint length in [0.5, 30] m; above 20 m a warning.
  double Length(int column, double scale = 1.0) const;
  /// A footprint width in [0.3, 5] m.
  double Width(int column, double scale = 1.0) const;
  /// A coordinate within 1000 km of the origin [m].
  double Coordinate(int column, double scale = 1.0) const;
  /// A finite acceleration [m/s^2]; beyond +-10 m/s^2 a warning.
  double Acceleration(int column, double scale = 1.0) const;
  /// A frame number: an integer >= 0.
  int64_t Frame(int column) const;
  /// Counts a warning of `kind` (a short phrase: "speed above 40 m/s").
  void Warn(const std::string& kind) const;

 private:
  double Bounded(int column, double scale, double lo, double hi, const char* what,
                 const char* unit) const;

  const CsvStream& in_;
  Recording& recording_;
};

/// True when `a` and `b` are equal ignoring ASCII case (class names are matched without
/// case, as the datasets' own tools compare them); allocates nothing, as it runs per row.
bool EqualsIgnoringCase(std::string_view a, std::string_view b);

/// True when `name` (any case) is one of `known` (lower case).
bool IsKnownClass(std::string_view name, const std::vector<std::string>& known);

/// "car, truck, bus, motorcycle".
std::string ClassList(const std::vector<std::string>& known);

/// Throws InputError naming the file when the recording had no data rows at all (a file with
/// only a header).
void RequireRows(const CsvStream& in);

/// The grid a file's frames lie on: every row keeps the first row's offset between its time
/// and frame x period (one grid at the recording's rate).
class FrameGrid {
 public:
  explicit FrameGrid(double period_ms) : period_ms_(period_ms) {}
  /// Checks frame `frame` at `time_ms` against the grid (set by the first row); fails at
  /// `frame_column` of `in`'s current row otherwise.
  void Check(const CsvStream& in, int frame_column, int64_t frame, double time_ms);

 private:
  double period_ms_;
  bool set_ = false;
  double offset_ms_ = 0.0;  // time - frame * period of the first row
};

}  // namespace gdch
