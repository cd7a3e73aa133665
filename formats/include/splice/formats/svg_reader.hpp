// SVG input: shapes and paths of an SVG document as absolute M/L/C/Z.
//
// XML is parsed by pugixml after prepare_xml (xml_prepare.hpp), which render
// shares: UTF-8 checked, the internal subset's entities expanded within a
// bound, external entities never loaded; no external DTD, no XInclude, no
// file or network access. Supported (see docs/svg-input.md):
//   path (the whole path grammar, see path_data.hpp), rect (rx/ry rounding
//   with SVG 2's auto and clamping rules), circle, ellipse, line, polyline,
//   polygon; transform lists (matrix, translate, scale, rotate with centre,
//   skewX, skewY) composed through nested groups; lengths in px, in, cm, mm,
//   pt, pc, em, ex and % of the viewport (other CSS units, e.g. Q, vw, rem, are
//   invalid there as in librsvg and resvg: a warning, the attribute ignored).
// <use> is expanded in geometry mode (cycles reported, expansions bounded).
// Not (yet): CSS selectors from <style> (copied unchanged), the CSS
// `transform` property.
//
// Problems the SVG specification says to recover from (bad path data, a
// negative radius, odd polygon coordinates, an invalid transform, a bad
// length) are warnings "FILE:LINE:COL: warning: …" (LINE: the element's line;
// COL: inside the attribute for path data and points, else the element's
// column); with `strict` they are errors (65). XML that is not well formed
// is always an error.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include <splice/formats/min_path.hpp>
#include <splice/formats/input.hpp>
#include <splice/formats/output.hpp>
#include <splice/formats/curve_handler.hpp>

namespace splice::formats {

struct SvgOptions {
    bool strict = false;           // warnings are errors
    bool keep_transforms = false;  // SVG output: keep transform attributes, shapes in local coordinates
    double tolerance = 0;          // arc pieces within this distance (output units); 0: ≤ 90° only
    double arc_relative_tolerance = 0;  // > 0: arc pieces also within this × the arc's larger radius
    int precision = 0;             // significant digits for output numbers, 0: shortest
    // convert_svg: > 0 writes each shape's `d` through MinPathOut (min_path.hpp)
    // within this distance in the root's user units (with keep_transforms, in
    // the shape's own units); the worst measured distance goes to *minify_report.
    double max_error = 0;
    MinifyReport* minify_report = nullptr;
    bool measure_max_error = false;  // also measure each path's Hausdorff distance (convert -v)
    Overrides overrides;           // --basis etc.: polyline/polygon points through that basis, as in .pts
    // Inputs larger than this are refused before parsing (--max-input-size).
    std::size_t max_input_size = LineReader::kDefaultMaxInput;
    // Receives each warning, already located ("FILE:LINE:COL: warning: …").
    // Default: "splice: " + warning on stderr.
    std::function<void(const std::string&)> warn;
    // read_svg on a document at least this large (bytes, after preparation)
    // makes the handler's calls on a second thread, in the same order, while
    // the caller's thread parses on: the handler and `warn` are then called
    // from that thread only, one after the other, and both are done when
    // read_svg returns or throws. The calls, the messages and the exception
    // are those of one thread. SIZE_MAX: never.
    std::size_t threaded_from = 4u << 20;
};

// Geometry only: one curve per shape (name = id), in document order, with
// every transform applied; multi-subpath paths use next_subpath(closed).
void read_svg(LineReader& in, const SvgOptions& options, CurveHandler& handler);

// The document, structure kept: every shape becomes a <path> of absolute
// M/L/C/Z with its other attributes (ids, presentation attributes, style)
// unchanged; transforms are applied to the coordinates (unless
// keep_transforms). Elements that cannot be baked (text, image, use,
// anything referencing a url(), nested svg) keep the accumulated transform
// as an attribute.
void convert_svg(LineReader& in, const SvgOptions& options, Output& out);

// What render does before librsvg draws an SVG, so that both commands speak
// of one file alike: the document read as read_svg reads it (XML that is not
// well formed is Error 65 "FILE:LINE:COL: XML: …", bad path data and the
// other recoverable problems are the same located warnings, errors with
// `strict`), the geometry dropped. Returns the prepared bytes (prepare_xml)
// for librsvg.
std::string check_svg(LineReader& in, const SvgOptions& options);

}  // namespace splice::formats
