// Writers for the analysis commands: sample tables, info reports, flattened
// polylines and distance reports. Numbers go through format_number; an
// infinite value (the curvature at a cusp) is written "unbounded" in text and
// CSV (NaN "undefined"), and null in JSON: no output contains "inf" or "nan".
//
//   table text   one row per line, numbers separated by spaces; a blank line
//                between curves
//   table csv    a header "curve,<columns>", then one row per line with the
//                curve's 1-based index first
//   table json   {"schema": "splice.sample/1", "columns": [...], "curves": [{"name": ..., "rows": [[...], ...]}]}
//   polylines    text: "x y" per vertex, a blank line between polylines;
//                svg: an SVG document with one <polyline> (or <polygon> when
//                closed) per subpath, framed like `convert`'s SVG;
//                json: {"schema": "splice.flatten/1", "curves": [{"name", "polylines": [{"closed", "points": [[x,y], ...]}]}]}
//
// Every JSON document starts with its "schema": NAME/VERSION, the version
// bumped when a field changes meaning or goes (docs/json.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <splice/choices.hpp>
#include <splice/analysis.hpp>
#include <splice/distance.hpp>
#include <splice/formats/output.hpp>

namespace splice::formats {

inline constexpr std::string_view kSampleSchema = "splice.sample/1";
inline constexpr std::string_view kInfoSchema = "splice.info/1";
inline constexpr std::string_view kFlattenSchema = "splice.flatten/1";
inline constexpr std::string_view kDistanceSchema = "splice.distance/1";

enum class TableFormat { text, csv, json };
inline constexpr Choice<TableFormat> kTableFormats[] = {
    {"text", TableFormat::text}, {"csv", TableFormat::csv}, {"json", TableFormat::json}};
std::optional<TableFormat> parse_table_format(std::string_view name);

class TableWriter {
public:
    TableWriter(Output& out, TableFormat format, std::vector<std::string> columns, int precision = 0);
    void begin_curve(const std::string& name);
    void row(std::span<const double> values);
    void end_curve();
    void finish();

private:
    void num(double v);
    Output& out_;
    TableFormat format_;
    std::vector<std::string> columns_;
    int precision_;
    long long curves_ = 0, rows_ = 0;
};

// ---- splice info ----------------------------------------------------------

struct JointReport {
    std::size_t index = 0, next = 0;  // the joint from segment `index` to segment `next` (0-based; next = first when closing)
    Joint joint;
};

struct CurveSummary {
    std::string name, basis;
    std::size_t points = 0, segments = 0, subpaths = 0;
    bool closed = false;
    Rect tight, control;
    double length = 0;
    std::vector<JointReport> joints;
    CurvatureExtreme max_kappa;
    double max_kappa_t = 0;
    FunctionCheck function;
};

// Text (a readable table per curve; numbers to `precision` significant digits,
// default 8) or JSON (shortest round-trip numbers unless precision is given).
void write_info(Output& out, const std::vector<CurveSummary>& curves, const ContinuityTolerance& tol, bool json,
                int precision = 0);

// ---- splice flatten -------------------------------------------------------

enum class PolylineFormat { text, svg, json };
inline constexpr Choice<PolylineFormat> kPolylineFormats[] = {
    {"text", PolylineFormat::text}, {"svg", PolylineFormat::svg}, {"json", PolylineFormat::json}};
std::optional<PolylineFormat> parse_polyline_format(std::string_view name);

struct PolylineCurve {
    std::string name;
    std::vector<std::vector<Vec2>> polylines;
    std::vector<bool> closed;
    bool y_up = false;  // its document's `y-up` (svg: the figure flipped, as convert's)
};

void write_polylines(Output& out, const std::vector<PolylineCurve>& curves, PolylineFormat format, int precision = 0);

// ---- splice distance ------------------------------------------------------

struct DistancePair {
    std::string name_a, name_b;
    HausdorffDistance distance;
};

struct DistanceReport {
    HausdorffDistance overall;
    std::vector<DistancePair> pairs;  // curve i of A with curve i of B, when the counts agree
    std::optional<double> tolerance;
};

// text: "distance D" (and "  within|exceeds tolerance T"), then "curve i D" per pair;
// json: {"schema", "distance", "from", "to", "from_input", "tolerance", "within", "curves": [...]}.
void write_distance(Output& out, const DistanceReport& report, bool json, int precision = 0);

}  // namespace splice::formats
