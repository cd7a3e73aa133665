// The options of every command that reads curves: --basis, --tension,
// --closed/--open, --ends and --tolerance, declared once so that they mean the
// same everywhere. Precedence, one rule for all: a value given on the command
// line overrides the file's directive for every curve; what is not given is
// left to the file (then to the basis' default).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <splice/formats/pts_reader.hpp>

namespace splice::cmd {

struct CurveOptions {
    std::string basis;
    std::optional<double> tension;
    bool closed = false, open = false;
    std::string ends;
    std::optional<double> tolerance;  // curve → cubic approximation (and SVG arcs), input units
    std::vector<std::string> include_path;  // --include-path: more folders includes and SVG images may read

    // `base` (a batch's per-input options) with --include-path set.
    formats::PtsOptions reader_options(formats::PtsOptions base = {}) const;

    // What the readers apply over the file's directives.
    formats::Overrides overrides() const;
    // Whether any of them was given (render refuses them for SVG/PDF input).
    bool any() const;
};

// Declares the options on `sub`, writing into `o` (which must outlive parsing),
// --include-path among them.
void add_curve_options(CLI::App* sub, CurveOptions& o);

// --include-path DIR (repeatable, as a compiler's -I): a folder an `include`
// (and an SVG's linked <image>) may read besides the input's folder and the
// working directory (formats/include_files.hpp). add_curve_options declares
// it; a command without curve options (fit) calls this itself.
void add_include_path_option(CLI::App* sub, std::vector<std::string>& folders);

}  // namespace splice::cmd
