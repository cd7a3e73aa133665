// The Bézier text format that `splice convert --to bezier` writes, read back.
//
// One cubic per line, "x0 y0 x1 y1 x2 y2 x3 y3" (blanks or single commas
// between numbers, the .pts number grammar); a blank line (or more) between
// curves; `#` starts a comment. Within a curve, a segment that does not start
// exactly where the previous one ended starts a new subpath; a subpath whose
// last end is bit-identical to its first start is closed. Every curve gets
// basis `bezier-spline`, and its control points are reported as that basis
// lists them (3k + 1 per subpath of k segments, joints once). Errors are Error(65) "FILE:LINE:COL: message".
#pragma once

#include <string_view>

#include <splice/formats/input.hpp>
#include <splice/formats/pts_reader.hpp>

namespace splice::formats {

void read_bezier(LineReader& in, CurveHandler& handler);

// Whether the first data line (not blank, not a comment) of `head` is exactly
// eight numbers: the sign of Bézier text. `head` is the input's first bytes.
bool looks_like_bezier(std::string_view head);

}  // namespace splice::formats
