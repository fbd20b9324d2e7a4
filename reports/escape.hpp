#pragma once
// Escaping for the report formats. Driver strings, messages and file contents can hold anything
// (markup, control characters, broken UTF-8), so every writer passes them through here.
#include <string>
#include <string_view>

namespace glassay::reports {

// Replaces every invalid UTF-8 sequence (overlong forms, surrogates, truncated sequences, bytes
// that cannot start a sequence) with U+FFFD; valid text is returned unchanged.
std::string toValidUtf8(std::string_view s);

// Text safe in HTML text and in quoted attribute values: & < > " ' become entities, the result is
// valid UTF-8 and control characters other than tab, newline and carriage return become U+FFFD.
std::string escapeHtml(std::string_view s);

// XML 1.0 character data. Characters XML 1.0 forbids (most C0 controls, U+FFFE, U+FFFF) cannot
// even be written as references, so they become U+FFFD.
std::string escapeXmlText(std::string_view s);
// As escapeXmlText, plus tab, newline and carriage return as character references so that
// attribute-value normalisation keeps them.
std::string escapeXmlAttribute(std::string_view s);

// Percent-encodes a relative path for an href, keeping '/' between segments. Because ':' is
// encoded too, the result can never be read as a URL with a scheme (javascript:, http:).
std::string encodeUrlPath(std::string_view path);

// One line for an error message: valid UTF-8, control characters (C0, DEL, C1) shown as '?', at
// most `maxChars` bytes (then "...").
std::string quoteForMessage(std::string_view s, std::size_t maxChars = 60);

}  // namespace glassay::reports
