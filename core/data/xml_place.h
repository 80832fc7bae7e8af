// Locating what is wrong in an XML input: the element's line and its path from the root, and
// the checked reads of child elements and numbers every XML reader of gdch shares.
#pragma once

#include <pugixml.hpp>

#include <cstdint>
#include <string>

namespace gdch {

/// Where an element is in the text of file `name`.
class XmlPlace {
 public:
  /// `text` must outlive this object.
  XmlPlace(const std::string& text, std::string name) : text_(text), name_(std::move(name)) {}

  /// "NAME: line L: /commonRoad/dynamicObstacle[@id='7']/initialState/velocity"
  std::string Of(const pugi::xml_node& node) const;
  /// "NAME: line L" of a byte offset into the text.
  std::string AtOffset(ptrdiff_t offset) const;
  const std::string& name() const { return name_; }
  int Line(ptrdiff_t offset) const;

 private:
  const std::string& text_;
  std::string name_;
};

/// Parses `text` into `doc`; InputError "NAME: line L: malformed XML: ..." when it is not XML.
void ParseXml(const XmlPlace& at, const std::string& text, pugi::xml_document* doc);

/// The child `name` of `node`; InputError naming where it is missing.
pugi::xml_node XmlChild(const XmlPlace& at, const pugi::xml_node& node, const char* name);

/// A finite number in the element's text; InputError otherwise.
double XmlNumberIn(const XmlPlace& at, const pugi::xml_node& node);

/// <exact>v</exact> of a CommonRoad state value (an interval is refused).
double XmlExactIn(const XmlPlace& at, const pugi::xml_node& value);

/// A whole number attribute `name` of `node`; InputError when missing or not whole.
int64_t XmlWholeAttribute(const XmlPlace& at, const pugi::xml_node& node, const char* name);

}  // namespace gdch
