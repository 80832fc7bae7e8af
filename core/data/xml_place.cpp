#include "core/data/xml_place.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "core/base/input_error.h"

namespace gdch {

namespace {

std::string PathOf(pugi::xml_node node) {
  std::string path;
  for (; node && node.type() == pugi::node_element; node = node.parent()) {
    std::string step = node.name();
    if (const pugi::xml_attribute id = node.attribute("id")) step += "[@id='" + std::string(id.value()) + "']";
    path = "/" + step + path;
  }
  return path;
}

}  // namespace

std::string XmlPlace::Of(const pugi::xml_node& node) const {
  return AtOffset(node.offset_debug()) + ": " + PathOf(node);
}

std::string XmlPlace::AtOffset(ptrdiff_t offset) const { return name_ + ": line " + std::to_string(Line(offset)); }

int XmlPlace::Line(ptrdiff_t offset) const {
  if (offset < 0) return 1;
  const size_t end = std::min(text_.size(), static_cast<size_t>(offset));
  return 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + static_cast<ptrdiff_t>(end), '\n'));
}

void ParseXml(const XmlPlace& at, const std::string& text, pugi::xml_document* doc) {
  const pugi::xml_parse_result parsed = doc->load_buffer(text.data(), text.size());
  if (!parsed) throw InputError(at.AtOffset(parsed.offset), std::string("malformed XML: ") + parsed.description());
}

pugi::xml_node XmlChild(const XmlPlace& at, const pugi::xml_node& node, const char* name) {
  const pugi::xml_node c = node.child(name);
  if (!c) throw InputError(at.Of(node), std::string("missing <") + name + ">");
  return c;
}

double XmlNumberIn(const XmlPlace& at, const pugi::xml_node& node) {
  const std::string text = node.text().get();
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  const char* tail = end;
  while (tail && *tail && std::isspace(static_cast<unsigned char>(*tail))) ++tail;
  const bool blank_tail = tail && *tail == '\0';
  if (text.empty() || end == text.c_str() || !blank_tail || !std::isfinite(v))
    throw InputError(at.Of(node), "expected a finite number, found \"" + text + "\"");
  return v;
}

double XmlExactIn(const XmlPlace& at, const pugi::xml_node& value) {
  if (const pugi::xml_node e = value.child("exact")) return XmlNumberIn(at, e);
  if (value.child("intervalStart")) throw InputError(at.Of(value), "an interval; gdch reads exact values only");
  throw InputError(at.Of(value), "missing <exact>");
}

int64_t XmlWholeAttribute(const XmlPlace& at, const pugi::xml_node& node, const char* name) {
  const pugi::xml_attribute a = node.attribute(name);
  char* end = nullptr;
  const long long v = a ? std::strtoll(a.value(), &end, 10) : 0;
  if (!a || end == a.value() || *end)
    throw InputError(at.Of(node), std::string("expected a whole number ") + name + ", found \"" + a.value() + "\"");
  return v;
}

}  // namespace gdch
