#include "line_index.hpp"

#include <algorithm>

#include <splice/formats/errors.hpp>

namespace splice::formats {

std::vector<std::size_t> newline_offsets(std::string_view text) {
    std::vector<std::size_t> out;
    for (std::size_t i = text.find('\n'); i != std::string_view::npos; i = text.find('\n', i + 1)) out.push_back(i);
    return out;
}

std::pair<long long, long long> LineIndex::line_col(std::size_t offset) const {
    std::size_t off = std::min(offset, text_.size());
    if (!indexed_) {
        newlines_ = newline_offsets(text_);
        indexed_ = true;
    }
    auto before = std::lower_bound(newlines_.begin(), newlines_.end(), off);  // the newlines before off
    long long line = 1 + (before - newlines_.begin());
    std::size_t start = before == newlines_.begin() ? 0 : *(before - 1) + 1;
    if (start != col_start_ || off < col_off_) {
        col_start_ = col_off_ = start;
        col_ = 1;
    }
    col_ += column_of(text_.substr(col_off_), off - col_off_) - 1;
    col_off_ = off;
    return {line, col_};
}

}  // namespace splice::formats
