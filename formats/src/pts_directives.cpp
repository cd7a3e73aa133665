// The .pts directives as the man page lists them: one row per entry of the
// reader's directive table (pts_reader.cpp), in its order.
#include <splice/formats/pts_reader.hpp>

namespace splice::formats {

std::span<const PtsDirectiveHelp> pts_directive_help() {
    static constexpr PtsDirectiveHelp rows[] = {
        {"curve", "[NAME]", "ends the current curve and starts one named NAME, with the file's defaults"},
        {"include", "FILE", "reads FILE's lines here (relative to the including file; inside the input's folder, the working directory or an --include-path folder; at most 16 deep, no cycles)"},
        {"basis", "NAME", "how the points become a curve (default catmull-rom; see splice convert --help)"},
        {"tension", "T", "Catmull-Rom's and cardinal's tension, Kochanek-Bartels' too (default 0.5)"},
        {"degree", "N", "the degree of a bezier-spline's pieces (1-3), of a bspline or nurbs (1-64; default 3)"},
        {"closed", "[BOOL]", "a closed loop; BOOL is true, yes, on or 1 (the default) or false, no, off or 0"},
        {"ends", "E", "interpolate or free; for interpolating natural, clamped or not-a-knot"},
        {"stroke", "COLOR", "the pen's color (#rgb, #rgba, #rrggbb, #rrggbbaa, a CSS name, none)"},
        {"fill", "COLOR", "the fill color (as stroke; default none)"},
        {"stroke-width", "W", "the pen's width (> 0): a number in input units, or with a unit: 1.5pt, 0.5mm, 2px (default 1.5pt)"},
        {"dash", "L [L ...]", "the dash pattern, in input units or with units (3pt 2pt), or none"},
        {"y-up", "[BOOL]", "y grows upwards in the whole figure (before the first curve and point; BOOL as for closed; "
                           "default: up when axes are drawn)"},
        {"frame", "X0 Y0 X1 Y1", "the drawn region in input units, whatever the curves reach (before the first curve)"},
        {"size", "W H", "the picture's size, as render -w W -h H: 8cm 5cm, 3in 2in, 400 300 (px; before the first curve)"},
        {"continuity", "C", "Kochanek-Bartels' continuity (default 0)"},
        {"bias", "B", "Kochanek-Bartels' bias (default 0)"},
        {"alpha", "A", "knot spacing of catmull-rom and cardinal: 0 uniform, 0.5 centripetal, 1 chordal"},
        {"tolerance", "TOL", "how far the cubics may be from a curve that is not cubic (> 0)"},
        {"knots", "T0 T1 ...", "the knot vector of a bspline or nurbs: points + degree + 1 non-decreasing numbers"},
        {"start-tangent", "DX DY", "the start derivative of an interpolating spline with ends clamped"},
        {"end-tangent", "DX DY", "the end derivative of an interpolating spline with ends clamped"},
        {"title", "TEXT", "the figure's title, above the plot (TEXT: \"quoted\" or the rest of the line)"},
        {"xlabel", "TEXT", "the x axis's title, below the plot"},
        {"ylabel", "TEXT", "the y axis's title, left of the plot, upright along it"},
        {"text", "X Y TEXT [ANCHOR]", "TEXT at the point (X, Y); ANCHOR after a \"quoted\" TEXT: center (default), north, west, north-east..."},
        {"legend", "[CORNER]", "a legend of the named curves inside the plot's top-right (default), top-left, bottom-right, bottom-left or best (the emptiest)"},
        {"font", "NAME", "the font of every text, a fontconfig name (\"Latin Modern Roman\", \"DejaVu Sans:bold\"; default DejaVu Sans)"},
        {"font-size", "SIZE", "the size of tick labels, axis titles and texts (10pt, 4mm, 14px; the title is 1.2 times it)"},
        {"marker-size", "SIZE", "--show's markers: a joint square's side (default 6pt); dots, handles and construction lines scale with it"},
        {"label-size", "SIZE", "the font size of --show labels (default 9pt, 12px)"},
        {"palette", "NAME", "tab10: curves without a stroke take matplotlib's ten colours in turn; none: the default colour"},
        {"theme", "T", "auto (from the background's luminance), light or dark: axes, labels and the default curve colour"},
    };
    return rows;
}

}  // namespace splice::formats
