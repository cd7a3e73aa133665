// format_number's digit writer (internal: number.cpp and its unit test; not
// installed).
#pragma once

#include <cstdint>

namespace splice::formats::detail {

// The eight digits of x < 10^8, leading zeros kept, at out[0..8).
void write8_digits(char* out, std::uint32_t x);

}  // namespace splice::formats::detail
