#include "output_options.hpp"

#include <memory>

#include "validators.hpp"

namespace splice::cmd {

void add_output_option(CLI::App* sub, std::string& output, bool folders) {
    sub->add_option("-o,--output", output,
                    std::string("output file, - for stdout (default)") +
                        (folders ? ", or a folder (DIR/ or an existing directory) for one output per input" : "") +
                        "; written atomically");
}

void add_precision_option(CLI::App* sub, int& precision, PrecisionDefault by_default) {
    const char* help =
        by_default == PrecisionDefault::shortest ? "significant digits (1-17); default: the shortest form that reads back exactly"
        : by_default == PrecisionDefault::flatten_grid
            ? "significant digits (1-17) of the vertices as computed; default: each vertex on the coarsest decimal grid "
              "that moves it by at most 1% of --flatness (the method aims at the rest)"
            : "significant digits (1-17); default: 8 in text, in JSON the shortest form that reads back exactly";
    sub->add_option("--precision", precision, help)
        ->check(whole_number_between(1, 17));
}

void add_json_flag(CLI::App* sub, bool& json, std::string_view schema, std::string_view note) {
    std::string help = "write JSON (schema " + std::string(schema) + ") instead";
    if (!note.empty()) help += "; " + std::string(note);
    sub->add_flag("--json", json, help);
}

void add_y_up_flag(CLI::App* sub, std::optional<bool>& y_up, const std::string& help) {
    // The bool only gives CLI11's flag its value check ("--y-up=maybe" is
    // refused); `each` sees every occurrence in order, so the last one wins.
    auto flag = std::make_shared<bool>(false);
    sub->add_flag("--y-up", *flag, help)->each([flag, &y_up](const std::string& value) {
        bool v = true;
        if (CLI::detail::lexical_cast(value, v)) y_up = v;
    });
}

}  // namespace splice::cmd
