#pragma once
// Internal to the output stage: text for XML and HTML files (the report page, ChimeraX markers).
#include <string>

namespace isocurate::detail {

/// Text safe inside XML/HTML elements and quoted attributes: the five predefined entities,
/// control characters dropped (XML 1.0 forbids most of them).
inline std::string markupEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20) out += c;
    }
  }
  return out;
}

}  // namespace isocurate::detail
