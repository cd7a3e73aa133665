#include <splice/formats/number.hpp>

#include <charconv>

namespace splice::formats {

char* format_number(char* out, double value, int precision) {
    if (value == 0) {  // also turns -0 into 0
        *out = '0';
        return out + 1;
    }
    std::to_chars_result r = precision > 0
                                 ? std::to_chars(out, out + kMaxNumberChars, value, std::chars_format::general, precision)
                                 : std::to_chars(out, out + kMaxNumberChars, value);
    return r.ptr;
}

}  // namespace splice::formats
