// Text for the XML documents gdch writes (OpenSCENARIO, OpenDRIVE, CommonRoad).
#pragma once

#include <string>

namespace gdch {

/// `text` with the five characters XML reserves replaced by their entities, fit for element
/// content and double-quoted attribute values.
std::string XmlEscaped(const std::string& text);

/// A number as the shortest text that reads back as the same double.
std::string XmlNumber(double v);

/// A number as xs:decimal text (no exponent, at most 24 digits as libxml2 requires): XmlNumber's
/// text when it has no exponent (the same double back), else the number rounded to 15
/// decimals (tiny magnitudes; a huge one, beyond 1e9, would exceed 24 digits). For schemas that
/// type numbers xs:decimal (CommonRoad).
std::string XmlDecimal(double v);

}  // namespace gdch
