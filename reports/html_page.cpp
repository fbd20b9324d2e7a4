// The frame of every page glassay writes (index.html and the compare page): the head with its
// Content-Security-Policy, the footer and script, and small pieces both pages use.
#include <random>

#include <fmt/format.h>

#include "reports/base64.hpp"
#include "reports/escape.hpp"
#include "reports/html_parts.hpp"

namespace glassay::reports::html {

std::string makeNonce() {
    std::random_device random;
    std::string bytes;
    for (int i = 0; i < 16; ++i) bytes += static_cast<char>(random() & 0xFF);
    return base64Encode(bytes);
}

std::string orDash(std::string_view s) {
    return s.empty() ? "-" : escapeHtml(s);
}

// The page's only policy: nothing may load from outside (images are data: URIs) and only the
// style and script carrying this page's nonce may run, so markup that slipped through escaping
// stays inert.
void appendHead(std::string& out, const std::string& nonce, std::string_view title,
                std::string_view style) {
    fmt::format_to(std::back_inserter(out),
                   "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                   "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                   "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
                   "img-src data:; style-src 'nonce-{0}'; script-src 'nonce-{0}'; "
                   "base-uri 'none'; form-action 'none'\">\n"
                   "<title>{1}</title>\n<style nonce=\"{0}\">{2}</style>\n</head>\n",
                   nonce, title, style);
}

void appendFoot(std::string& out, std::string_view footer, const std::string& nonce,
                std::string_view script) {
    fmt::format_to(std::back_inserter(out),
                   "</main>\n<footer>{}</footer>\n<script nonce=\"{}\">{}</script>\n</body>\n"
                   "</html>\n",
                   footer, nonce, script);
}

void appendNote(std::string& out, std::string_view note) {
    fmt::format_to(std::back_inserter(out), "<p class=\"gate-note\">{}</p>\n", note);
}

bool appendNoneIfEmpty(std::string& out, std::size_t count) {
    if (count == 0) out += "<p class=\"empty\">None.</p>\n";
    return count == 0;
}

}  // namespace glassay::reports::html
