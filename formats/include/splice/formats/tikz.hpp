// TikZ output (`splice render -f tikz`, .tex and .pgf names): the same Scene
// the Cairo drawer draws (scene.hpp, after add_axes), written as one
// tikzpicture for \input in a LaTeX document that loads tikz, or as a whole
// document pdflatex compiles by itself (TikzOptions::document).
//
//   - Coordinates are in PostScript points (TeX's bp, what a PDF page is
//     measured in), framed exactly as the PNG and the PDF: the picture is the
//     canvas's width x height px at 72/dpi bp per px (the PDF page's size),
//     y growing upwards from its bottom-left corner, clipped to it.
//   - Every curve is one \path with `.. controls (…) and (…) ..` for each
//     cubic and `--` for each line; colours are \definecolor'd rgb inside
//     the picture (local to it), with draw/fill/text opacity for alpha; pens
//     (line width, dash pattern) in bp as the PNG draws them, round caps and
//     joins; markers (points, joints, ticks) are paths at their place.
//   - Text (tick labels, titles, axis titles, legends, free text, the
//     lecture's labels) are \node's anchored at their baseline (base west /
//     base / base east by the item's align; the baseline placed below the
//     point by the item's valign, as the PNG's; `rotate` by its angle), set
//     in the document's own font at the item's size (\fontsize in bp; a
//     fontconfig family the PNG uses is not passed on: the paper's font is
//     the point); numbers in math mode so a minus is a minus, TeX's special
//     characters escaped.
//
// TeX holds no length beyond 16383.99 pt: a coordinate further than
// kTikzMaxBp from the corner is refused (Error 65 naming `name`), before
// anything is written.
#pragma once

#include <string>

#include <splice/formats/graphics.hpp>
#include <splice/formats/scene.hpp>

namespace splice::formats {

struct TikzOptions {
    // A whole document (article class, tikz, the page exactly the
    // picture's size) instead of the picture alone.
    bool document = false;
    std::string name;  // the input's display name, for messages and the header comment
};

constexpr double kTikzMaxBp = 16000;  // TeX's largest length is 16383.99998 pt = 16322.3 bp

std::string write_tikz(const Scene& scene, const RenderTarget& target, const TikzOptions& options);

}  // namespace splice::formats
