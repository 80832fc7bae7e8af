// Internal to core/io: a checked reader over nlohmann::json that reports errors with the
// JSON pointer of the offending value and rejects unknown keys.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/base/input_error.h"
#include "core/geom/vec2.h"

namespace gdch::io {

using Json = nlohmann::ordered_json;

/// "/a/b" + "c" with RFC 6901 escaping of '~' and '/'.
std::string JoinPointer(const std::string& base, const std::string& key);
std::string JoinPointer(const std::string& base, size_t index);

/// Short human description of a JSON value for error messages: "high" (quoted), 3.5,
/// an object, an array, null.
std::string Describe(const Json& value);

/// Inclusive or exclusive numeric bounds, for messages like "a number in [-1, 1]".
struct Bounds {
  double lo = -1e300;
  double hi = 1e300;
  bool lo_open = false;
  bool hi_open = false;
  static Bounds Any() { return {}; }
  static Bounds Positive() { return {0.0, 1e300, true, false}; }
  static Bounds NonNegative() { return {0.0, 1e300, false, false}; }
  static Bounds Closed(double lo, double hi) { return {lo, hi, false, false}; }
  bool Contains(double v) const;
  std::string Text() const;
};

/// Throws InputError at `pointer` unless `value` is a finite number within `bounds`.
double ExpectNumber(const Json& value, const std::string& pointer, const Bounds& bounds);
/// Throws unless `value` is an integer within [lo, hi].
int ExpectInteger(const Json& value, const std::string& pointer, long lo, long hi);
/// Throws unless `value` is a string (non-empty when `non_empty`).
std::string ExpectString(const Json& value, const std::string& pointer, bool non_empty = true);
/// Throws unless `value` is an array of [x, y] pairs with at least `min_points` entries.
std::vector<Vec2> ExpectPoints(const Json& value, const std::string& pointer, size_t min_points);
/// Throws unless `value` is an array.
const Json& ExpectArray(const Json& value, const std::string& pointer);

/// Reads the members of one JSON object. Every accessor marks its key as known; Finish()
/// throws for any key of the object that no accessor asked for.
class ObjectReader {
 public:
  ObjectReader(const Json& value, std::string pointer);

  const std::string& pointer() const { return pointer_; }
  std::string PointerOf(const std::string& key) const { return JoinPointer(pointer_, key); }
  bool Has(const std::string& key);
  /// The member, or nullptr when absent (the key is still marked known).
  const Json* Get(const std::string& key);
  /// The member; throws "missing required key" when absent.
  const Json& Require(const std::string& key);

  double Number(const std::string& key, double fallback, const Bounds& bounds = Bounds::Any());
  int Integer(const std::string& key, int fallback, long lo, long hi);
  std::string String(const std::string& key, const std::string& fallback);
  bool Bool(const std::string& key, bool fallback);
  /// One of `choices`; throws listing the choices otherwise.
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices);

  /// Throws InputError for the first key not asked for, listing the known keys.
  void Finish() const;

 private:
  const Json& value_;
  std::string pointer_;
  std::set<std::string> known_;
};

}  // namespace gdch::io
