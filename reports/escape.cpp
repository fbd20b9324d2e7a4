#include "reports/escape.hpp"

#include <cstdint>

namespace glassay::reports {
namespace {

constexpr char32_t kReplacement = 0xFFFD;

// Decodes the code point starting at s[i] and advances i past it. An invalid sequence yields
// kReplacement and consumes one byte, so decoding resynchronises on the next byte.
char32_t decodeNext(std::string_view s, std::size_t& i) {
    const auto lead = static_cast<unsigned char>(s[i]);
    if (lead < 0x80) {
        ++i;
        return lead;
    }
    std::size_t length = 0;
    char32_t cp = 0;
    char32_t smallest = 0;  // below this the encoding is overlong
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2, cp = lead & 0x1F, smallest = 0x80;
    } else if ((lead & 0xF0) == 0xE0) {
        length = 3, cp = lead & 0x0F, smallest = 0x800;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4, cp = lead & 0x07, smallest = 0x10000;
    } else {
        ++i;
        return kReplacement;
    }
    if (i + length > s.size()) {
        ++i;
        return kReplacement;
    }
    for (std::size_t k = 1; k < length; ++k) {
        const auto next = static_cast<unsigned char>(s[i + k]);
        if ((next & 0xC0) != 0x80) {
            ++i;
            return kReplacement;
        }
        cp = (cp << 6) | (next & 0x3F);
    }
    if (cp < smallest || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
        ++i;
        return kReplacement;
    }
    i += length;
    return cp;
}

void appendUtf8(std::string& out, char32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

// The Char production of XML 1.0. HTML uses the same rule: the rest are parse errors there.
bool isXmlChar(char32_t cp) {
    return cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp <= 0xD7FF) ||
           (cp >= 0xE000 && cp <= 0xFFFD) || (cp >= 0x10000 && cp <= 0x10FFFF);
}

// Decodes `s` and calls `emit(out, cp)` for every code point (invalid sequences as U+FFFD).
template <typename Emit>
std::string transformCodePoints(std::string_view s, Emit emit) {
    std::string out;
    out.reserve(s.size() + s.size() / 8);
    for (std::size_t i = 0; i < s.size();) emit(out, decodeNext(s, i));
    return out;
}

void appendMarkupChar(std::string& out, char32_t cp, bool escapeQuotes) {
    switch (cp) {
        case '&':
            out += "&amp;";
            return;
        case '<':
            out += "&lt;";
            return;
        case '>':
            out += "&gt;";
            return;
        case '"':
            out += escapeQuotes ? "&quot;" : "\"";
            return;
        case '\'':
            out += escapeQuotes ? "&#39;" : "'";
            return;
        default:
            appendUtf8(out, isXmlChar(cp) ? cp : kReplacement);
    }
}

}  // namespace

std::string toValidUtf8(std::string_view s) {
    return transformCodePoints(s, [](std::string& out, char32_t cp) { appendUtf8(out, cp); });
}

std::string escapeHtml(std::string_view s) {
    return transformCodePoints(
        s, [](std::string& out, char32_t cp) { appendMarkupChar(out, cp, /*escapeQuotes=*/true); });
}

std::string escapeXmlText(std::string_view s) {
    return transformCodePoints(s, [](std::string& out, char32_t cp) {
        appendMarkupChar(out, cp, /*escapeQuotes=*/false);
    });
}

std::string escapeXmlAttribute(std::string_view s) {
    return transformCodePoints(s, [](std::string& out, char32_t cp) {
        switch (cp) {
            case '\t':
                out += "&#9;";
                return;
            case '\n':
                out += "&#10;";
                return;
            case '\r':
                out += "&#13;";
                return;
            default:
                appendMarkupChar(out, cp, /*escapeQuotes=*/true);
        }
    });
}

std::string encodeUrlPath(std::string_view path) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string out;
    bool leading = true;  // a leading '/' would make "//host/..." a network-path reference
    for (const char ch : path) {
        const auto byte = static_cast<unsigned char>(ch);
        const bool unreserved = (byte >= 'A' && byte <= 'Z') || (byte >= 'a' && byte <= 'z') ||
                                (byte >= '0' && byte <= '9') || byte == '-' || byte == '.' ||
                                byte == '_' || byte == '~';
        if (unreserved || (byte == '/' && !leading)) {
            out += ch;
        } else {
            out += '%';
            out += kHex[byte >> 4];
            out += kHex[byte & 0xF];
        }
        leading = leading && byte == '/';
    }
    return out;
}

std::string quoteForMessage(std::string_view s, std::size_t maxChars) {
    std::string out;
    for (std::size_t i = 0; i < s.size();) {
        if (out.size() >= maxChars) {
            out += "...";
            break;
        }
        const char32_t cp = decodeNext(s, i);
        // C1 controls too: some terminals read U+009B as the start of an escape sequence.
        appendUtf8(out, (cp < 0x20 || (cp >= 0x7F && cp < 0xA0)) ? U'?' : cp);
    }
    return out;
}

}  // namespace glassay::reports
