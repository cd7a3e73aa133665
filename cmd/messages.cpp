#include "messages.hpp"

namespace splice::cmd {

using formats::Setting;

std::string_view option_of(Setting s) {
    switch (s) {
    case Setting::max_pixels: return "--max-pixels";
    case Setting::max_input_size: return "--max-input-size";
    case Setting::size: return "--width, --height or --zoom";
    case Setting::margin: return "--margin";
    case Setting::dpi: return "--dpi";
    case Setting::basis: return "--basis";
    case Setting::depfile: return "--depfile";
    }
    return formats::setting_name(s);
}

std::string message_of(const formats::Error& e) {
    if (const auto* s = dynamic_cast<const formats::SettingError*>(&e)) return s->worded(option_of);
    return e.what();
}

}  // namespace splice::cmd
