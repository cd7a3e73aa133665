// The .pts figure directives (figure.hpp): members of pts_detail::Reader
// (pts_reader_internal.hpp), split from pts_reader.cpp.
#include "pts_reader_internal.hpp"

namespace splice::formats::pts_detail {

// A line whose directive is read as text (Where::text): `WORD [X Y] VALUE
// [ANCHOR]`, VALUE either "quoted" (\" and \\ inside; '#' and commas are
// the text's; ANCHOR may follow) or the rest of the line up to a '#'
// comment, blanks around it dropped. False for every other line.
bool Reader::text_directive(std::string_view line) {
    std::size_t i = 0, n = line.size();
    while (i < n && is_space(line[i])) ++i;
    std::size_t w = i;
    while (i < n && !is_space(line[i]) && line[i] != '#' && line[i] != '"' && line[i] != ',') ++i;
    std::string_view word = line.substr(w, i - w);
    const auto table = directives();
    auto row = std::find_if(table.begin(), table.end(), [&](const Directive& r) { return ascii_iequals(word, r.name); });
    if (row == table.end() || row->where != Where::text) return false;
    tokens_.clear();
    tokens_.push_back({word, w});
    if (row->parse == &Reader::note) {  // X and Y, separated as a point's numbers are
        for (int k = 0; k < 2; ++k) {
            while (i < n && is_space(line[i])) ++i;
            if (k == 1 && i < n && line[i] == ',')
                for (++i; i < n && is_space(line[i]);) ++i;
            std::size_t start = i;
            while (i < n && !is_space(line[i]) && line[i] != ',' && line[i] != '#' && line[i] != '"') ++i;
            if (start == i) fail({in_->line_number(), column_of(line_, i), name_of_current_},
                                 "directive \"text\" needs X Y and the text (text 1.5 2 \"a label\")");
            tokens_.push_back({line.substr(start, i - start), start});
        }
    }
    while (i < n && is_space(line[i])) ++i;
    value_pos_ = {in_->line_number(), column_of(line_, i), name_of_current_};
    after_value_.clear();
    if (i < n && line[i] == '"') {
        std::size_t open = i++;
        value_.clear();
        bool closed = false;
        while (i < n) {
            char c = line[i++];
            if (c == '\\' && i < n && (line[i] == '"' || line[i] == '\\')) value_ += line[i++];
            else if (c == '"') { closed = true; break; }
            else value_ += c;
        }
        if (!closed) fail({in_->line_number(), column_of(line_, open), name_of_current_},
                          "unterminated text: the closing '\"' is missing");
        std::size_t hash = line.find('#', i);
        std::string_view rest = line.substr(i, hash == std::string_view::npos ? std::string_view::npos : hash - i);
        for (std::size_t j = 0; j < rest.size();) {
            while (j < rest.size() && is_space(rest[j])) ++j;
            std::size_t start = j;
            while (j < rest.size() && !is_space(rest[j])) ++j;
            if (j > start) after_value_.push_back({rest.substr(start, j - start), i + start});
        }
    } else {
        std::size_t hash = line.find('#', i);
        std::string_view v = line.substr(i, hash == std::string_view::npos ? std::string_view::npos : hash - i);
        while (!v.empty() && is_space(v.back())) v.remove_suffix(1);
        if (v.empty()) fail(value_pos_, "directive " + quote(row->name) + " needs a value (\"\" for none)");
        value_ = std::string(v);
    }
    (this->*row->parse)(*row, defaults_);
    return true;
}

// Nothing may follow a quoted title, label or font name.
void Reader::no_anchor(const Directive& row) {
    if (!after_value_.empty())
        fail(pos_of(after_value_[0]), "unexpected " + quote(after_value_[0].text) + " after " + quote(row.name) + "'s text");
}

void Reader::figure_text(const Directive& row, Settings&) {
    no_anchor(row);
    std::string_view name = row.name;
    (name == "title" ? figure_.title : name == "xlabel" ? figure_.xlabel : figure_.ylabel) = value_;
}

void Reader::font(const Directive& row, Settings&) {
    no_anchor(row);
    figure_.font = value_;
    figure_.font_where = (name_of_current_ ? *name_of_current_ : in_->name()) + ":" + std::to_string(value_pos_.line) +
                         ":" + std::to_string(value_pos_.column);
}

void Reader::note(const Directive&, Settings&) {
    FigureNote n;
    n.at = {number(tokens_[1]), number(tokens_[2])};
    n.text = value_;
    if (!after_value_.empty()) {
        const Token& a = after_value_[0];
        auto anchor = parse_choice(kTextAnchorChoices, a.text, true);
        if (!anchor)
            fail(pos_of(a), "expected an anchor (" + choice_list(kTextAnchorChoices) + "), found " + quote(a.text));
        n.anchor = *anchor;
        if (after_value_.size() > 1)
            fail(pos_of(after_value_[1]), "unexpected " + quote(after_value_[1].text) + " after the anchor");
    }
    figure_.notes.push_back(std::move(n));
}

void Reader::legend(const Directive&, Settings&) {
    LegendCorner c = LegendCorner::top_right;
    if (tokens_.size() == 2) {
        auto v = parse_choice(kLegendCornerChoices, tokens_[1].text, true);
        if (!v)
            fail(pos_of(tokens_[1]),
                 "expected a corner (" + choice_list(kLegendCornerChoices) + "), found " + quote(tokens_[1].text));
        c = *v;
    }
    figure_.legend = c;
}

// font-size, marker-size, label-size: a size on the output.
void Reader::font_size(const Directive& row, Settings&) {
    auto v = parse_font_size(tokens_[1].text);
    if (!v)
        fail(pos_of(tokens_[1]), "expected a positive size up to 10000 with a unit px, pt, mm, cm or in (10pt), found " +
                                     quote(tokens_[1].text));
    std::string_view name = row.name;
    (name == "font-size" ? figure_.font_size : name == "marker-size" ? figure_.marker_size : figure_.label_size) = *v;
}

void Reader::palette(const Directive&, Settings&) {
    auto v = parse_choice(kPaletteChoices, tokens_[1].text, true);
    if (!v) fail(pos_of(tokens_[1]), "expected " + choice_list(kPaletteChoices) + ", found " + quote(tokens_[1].text));
    figure_.palette = *v;
}

void Reader::theme(const Directive&, Settings&) {
    auto v = parse_choice(kThemeChoices, tokens_[1].text, true);
    if (!v) fail(pos_of(tokens_[1]), "expected " + choice_list(kThemeChoices) + ", found " + quote(tokens_[1].text));
    figure_.theme = *v;
}

}  // namespace splice::formats::pts_detail
