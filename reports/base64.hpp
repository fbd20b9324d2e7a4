#pragma once
// Base64 (RFC 4648, section 4, with padding) for the report's data: URLs and nonces. Written here:
// none of the project's dependencies offers it except OpenImageIO, which the report must not
// need to load (png_codec.hpp).
#include <string>
#include <string_view>

namespace glassay::reports {

std::string base64Encode(std::string_view bytes);

}  // namespace glassay::reports
