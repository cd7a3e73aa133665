// Lines and columns of byte offsets in one text (internal to formats/; not
// installed): the one offset → LINE:COL behind the SVG reader's messages,
// before (xml_prepare.cpp) and after (svg_document.cpp) entity expansion.
//
// Lines are 1-based and end at '\n'; columns are 1-based and count UTF-8
// characters (column_of). The newlines' offsets are found once, at the first
// question, unless handed over; a line is then a binary search. The column
// is counted on from the last offset asked for when that is on the same line
// and not after it, so messages in document order cost one pass over the
// text however many there are.
#pragma once

#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

namespace splice::formats {

// The offset of every '\n' in `text`, in order.
std::vector<std::size_t> newline_offsets(std::string_view text);

class LineIndex {
public:
    LineIndex() = default;
    // Over `text`, which must outlive the index and keep its size.
    explicit LineIndex(std::string_view text) : text_(text) {}
    // The same, with the newlines' offsets known already (newline_offsets(text)).
    LineIndex(std::string_view text, std::vector<std::size_t> newlines)
        : text_(text), newlines_(std::move(newlines)), indexed_(true) {}

    // Line and column of byte `offset` (an offset past the end: of the end).
    std::pair<long long, long long> line_col(std::size_t offset) const;

private:
    std::string_view text_;
    mutable std::vector<std::size_t> newlines_;
    mutable bool indexed_ = false;
    mutable std::size_t col_start_ = std::string_view::npos, col_off_ = 0;  // the last column counted
    mutable long long col_ = 1;
};

}  // namespace splice::formats
