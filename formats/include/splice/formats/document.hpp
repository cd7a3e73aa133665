// Document: converted curves held in memory, for the commands that need the
// whole picture (render, info, sample, flatten, distance). `convert` streams
// instead and never builds one.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <splice/formats/input.hpp>
#include <splice/formats/pts_reader.hpp>
#include <splice/formats/svg_reader.hpp>

namespace splice::formats {

struct Segment {
    CubicBezier c;      // a line is stored as the cubic with controls at 1/3, 2/3
    bool line = false;  // written as L by path writers
};

struct Subpath {
    std::vector<Segment> segments;
    bool closed = false;  // the last segment ends exactly at the first one's start
};

struct CurveRecord {
    CurveInfo info;
    std::vector<std::vector<double>> points;  // the control-point records, as read
    std::vector<Subpath> subpaths;
    std::optional<Accuracy> accuracy;  // set when the converter approximated
};

struct Document {
    std::vector<CurveRecord> curves;
    Figure figure;  // title, legend, text… (.pts input)
    Rect bounds() const;  // tight bounds of every segment
};

// A CurveHandler that builds a Document.
class DocumentBuilder : public CurveHandler {
public:
    // keep_points false: the control-point records are not stored (a render
    // that shows none of them; 3 million records of a 1e6-cubic curve are 170 MB).
    explicit DocumentBuilder(Document& doc, bool keep_points = true) : doc_(doc), keep_points_(keep_points) {}
    void begin_curve(const CurveInfo& info) override;
    void control_point(std::span<const double> record) override;
    void segment(const CubicBezier& c) override;
    void line(Vec2 a, Vec2 b) override;
    void next_subpath(bool closed) override;
    void accuracy(const Accuracy& a) override;
    void end_curve() override {}
    void figure(const Figure& f) override { doc_.figure = f; }

private:
    Document& doc_;
    bool keep_points_;
};

// The segments of a subpath, or of a whole curve (its subpaths one after the
// other), as cubics: the chains the analysis functions take.
std::vector<CubicBezier> cubics_of(const Subpath& s);
std::vector<CubicBezier> cubics_of(const CurveRecord& c);

// Replays a document into a handler (e.g. a writer), in order.
void replay(const Document& doc, CurveHandler& handler);

// Reads the curves of an input of the given kind (see sniff_input) into a
// handler: SVG by read_svg (warnings go to stderr), Bézier text by
// read_bezier (.pts overrides do not apply to it), .pts by read_pts with
// options.overrides and `pts` (includes). PDF and PNG hold no curves: Error(65).
void read_curves(LineReader& in, InputKind kind, const SvgOptions& options, CurveHandler& handler,
                 const PtsOptions& pts = {});

// Reads any input splice understands into a Document (read_curves; SVG arcs
// within overrides.tolerance). Throws Error like read_pts / read_svg.
Document read_document(LineReader& in, InputKind kind, const Overrides& overrides,
                       std::size_t max_input_size = LineReader::kDefaultMaxInput, const PtsOptions& pts = {},
                       bool keep_points = true);
// The same for a path ("-": stdin), its kind sniffed.
Document read_document(const std::string& path, const Overrides& overrides,
                       std::size_t max_input_size = LineReader::kDefaultMaxInput, const PtsOptions& pts = {},
                       bool keep_points = true);

}  // namespace splice::formats
