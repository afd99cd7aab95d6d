#pragma once
// Text helpers for the self-contained HTML reports: escaping and images embedded as data URIs
// (RFC 2397, base64 of RFC 4648 section 4), so that a report works offline as one file.

#include <string>

namespace baseplan::report {

/// `text` with &, <, >, " and ' replaced by their character references (safe in element content
/// and in quoted attribute values).
std::string htmlEscape(const std::string& text);

/// Standard base64 (alphabet A-Z a-z 0-9 + /, '=' padding, no line breaks) of `bytes`.
std::string base64(const std::string& bytes);

/// "data:<mime>;base64,<base64(bytes)>".
std::string dataUri(const std::string& bytes, const std::string& mime = "image/png");

}  // namespace baseplan::report
