#include "core/io/json_reader.h"

#include <cmath>
#include <cstdio>

namespace gdch::io {

std::string JoinPointer(const std::string& base, const std::string& key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~')
      escaped += "~0";
    else if (c == '/')
      escaped += "~1";
    else
      escaped += c;
  }
  return base + "/" + escaped;
}

std::string JoinPointer(const std::string& base, size_t index) {
  return base + "/" + std::to_string(index);
}

std::string Describe(const Json& value) {
  if (value.is_object()) return "an object";
  if (value.is_array()) return "an array";
  if (value.is_null()) return "null";
  std::string text = value.dump();
  if (text.size() > 48) text = text.substr(0, 45) + "...";
  return text;
}

namespace {

std::string FormatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

bool Bounds::Contains(double v) const {
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Bounds::Text() const {
  const bool has_lo = lo > -1e299, has_hi = hi < 1e299;
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + FormatNumber(lo) + ", " + FormatNumber(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + FormatNumber(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + FormatNumber(hi);
  return "";
}

double ExpectNumber(const Json& value, const std::string& pointer, const Bounds& bounds) {
  const std::string range = bounds.Text();
  const std::string expected = "expected a number" + (range.empty() ? "" : " " + range);
  if (!value.is_number()) throw InputError(pointer, expected + ", got " + Describe(value));
  const double v = value.get<double>();
  if (!std::isfinite(v)) throw InputError(pointer, expected + ", got a non-finite number");
  if (!bounds.Contains(v)) throw InputError(pointer, expected + ", got " + Describe(value));
  return v;
}

int ExpectInteger(const Json& value, const std::string& pointer, long lo, long hi) {
  const std::string expected =
      "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  bool integral = value.is_number_integer();
  if (value.is_number_float()) {
    const double d = value.get<double>();
    integral = std::isfinite(d) && d == std::floor(d) && std::abs(d) < 1e15;
  }
  if (!integral) throw InputError(pointer, expected + ", got " + Describe(value));
  const double d = value.get<double>();
  if (d < lo || d > hi) throw InputError(pointer, expected + ", got " + Describe(value));
  return static_cast<int>(d);
}

std::string ExpectString(const Json& value, const std::string& pointer, bool non_empty) {
  if (!value.is_string())
    throw InputError(pointer, std::string("expected a ") + (non_empty ? "non-empty " : "") +
                                  "string, got " + Describe(value));
  std::string s = value.get<std::string>();
  if (non_empty && s.empty()) throw InputError(pointer, "expected a non-empty string, got \"\"");
  return s;
}

const Json& ExpectArray(const Json& value, const std::string& pointer) {
  if (!value.is_array()) throw InputError(pointer, "expected an array, got " + Describe(value));
  return value;
}

std::vector<Vec2> ExpectPoints(const Json& value, const std::string& pointer, size_t min_points) {
  ExpectArray(value, pointer);
  if (value.size() < min_points)
    throw InputError(pointer, "expected at least " + std::to_string(min_points) +
                                  " points, got " + std::to_string(value.size()));
  std::vector<Vec2> points;
  points.reserve(value.size());
  for (size_t i = 0; i < value.size(); ++i) {
    const std::string p = JoinPointer(pointer, i);
    const Json& pt = value[i];
    if (!pt.is_array() || pt.size() != 2)
      throw InputError(p, "expected a point [x, y], got " + Describe(pt));
    points.emplace_back(ExpectNumber(pt[0], JoinPointer(p, size_t{0}), Bounds::Any()),
                        ExpectNumber(pt[1], JoinPointer(p, size_t{1}), Bounds::Any()));
  }
  return points;
}

ObjectReader::ObjectReader(const Json& value, std::string pointer)
    : value_(value), pointer_(std::move(pointer)) {
  if (!value_.is_object())
    throw InputError(pointer_.empty() ? "/" : pointer_, "expected an object, got " + Describe(value_));
}

bool ObjectReader::Has(const std::string& key) {
  known_.insert(key);
  return value_.contains(key);
}

const Json* ObjectReader::Get(const std::string& key) {
  known_.insert(key);
  auto it = value_.find(key);
  return it == value_.end() ? nullptr : &*it;
}

const Json& ObjectReader::Require(const std::string& key) {
  const Json* v = Get(key);
  if (!v) throw InputError(pointer_.empty() ? "/" : pointer_, "missing required key \"" + key + "\"");
  return *v;
}

double ObjectReader::Number(const std::string& key, double fallback, const Bounds& bounds) {
  const Json* v = Get(key);
  return v ? ExpectNumber(*v, PointerOf(key), bounds) : fallback;
}

int ObjectReader::Integer(const std::string& key, int fallback, long lo, long hi) {
  const Json* v = Get(key);
  return v ? ExpectInteger(*v, PointerOf(key), lo, hi) : fallback;
}

std::string ObjectReader::String(const std::string& key, const std::string& fallback) {
  const Json* v = Get(key);
  return v ? ExpectString(*v, PointerOf(key), false) : fallback;
}

bool ObjectReader::Bool(const std::string& key, bool fallback) {
  const Json* v = Get(key);
  if (!v) return fallback;
  if (!v->is_boolean())
    throw InputError(PointerOf(key), "expected true or false, got " + Describe(*v));
  return v->get<bool>();
}

std::string ObjectReader::Choice(const std::string& key, const std::string& fallback,
                                 const std::vector<std::string>& choices) {
  const Json* v = Get(key);
  if (!v) return fallback;
  std::string list;
  for (size_t i = 0; i < choices.size(); ++i) list += (i ? ", " : "") + choices[i];
  if (!v->is_string()) throw InputError(PointerOf(key), "expected one of " + list + ", got " + Describe(*v));
  const std::string s = v->get<std::string>();
  for (const std::string& c : choices)
    if (s == c) return s;
  throw InputError(PointerOf(key), "expected one of " + list + ", got " + Describe(*v));
}

void ObjectReader::Finish() const {
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    if (known_.count(it.key())) continue;
    std::string list;
    for (const std::string& k : known_) list += (list.empty() ? "" : ", ") + k;
    throw InputError(JoinPointer(pointer_, it.key()), "unknown key (known keys here: " + list + ")");
  }
}

}  // namespace gdch::io
