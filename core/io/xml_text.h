// Text for the XML documents gdch writes (OpenSCENARIO, OpenDRIVE, CommonRoad).
#pragma once

#include <string>

namespace gdch {

/// `text` with the five characters XML reserves replaced by their entities, fit for element
/// content and double-quoted attribute values.
std::string XmlEscaped(const std::string& text);

/// A number as the shortest text that reads back as the same double.
std::string XmlNumber(double v);

/// A number as xs:decimal text (no exponent): the same double back, except that magnitudes
/// below 1e-12 are written as 0. For schemas that type numbers xs:decimal (CommonRoad).
std::string XmlDecimal(double v);

}  // namespace gdch
