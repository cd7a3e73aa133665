// Diagnostic: a data problem found by lib, reported by index, never by file.
//
// lib knows nothing of files or lines. It names what is wrong (`field`: the
// .pts directive the problem is about, empty for the curve as a whole or
// "point" for a control point) and which element (`index`: point 7, knot 3),
// and the readers in formats/ turn that into FILE:LINE:COL.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace splice {

struct Diagnostic {
    std::string message;
    std::string field;        // "", "point", "tension", "degree", "basis", "knots", ...
    std::ptrdiff_t index = -1; // element index within field, -1 when not applicable
};

using MaybeDiagnostic = std::optional<Diagnostic>;

}  // namespace splice
