// An SVG's linked images (<image href="photo.png">), for `splice render`:
// librsvg is handed the document from memory, with no base to load anything
// from, so every reference it can draw is made a data: URI here, under the
// include policy of include_files.hpp.
//
// A reference is resolved against the SVG's own folder (standard input: the
// working directory), as rsvg-convert does, and read only when its real path
// is inside the SVG's folder, the working directory or a --include-path
// folder (never /proc or /sys, never the network: a URL with a scheme is
// not loaded). A PNG, JPEG, GIF, WebP or SVG file is inlined; anything that
// cannot be loaded or is refused by the policy is a located warning
// "FILE:LINE:COL: warning: <image> "REF": why" (an Error 65 with `strict`),
// and the image is left out as librsvg leaves out what it cannot load.
// data: URIs and same-document references (#id) are left as they are.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <splice/formats/include_files.hpp>

namespace splice::formats {

struct SvgImageOptions {
    std::vector<std::string> include_path;  // --include-path
    bool strict = false;
    std::function<void(const std::string&)> warn;  // null: "splice: WARNING" on stderr
    const IncludeFiles* files = nullptr;            // null: the real file system
    // When set, receives every image file read (as resolved, relative to the
    // working directory unless absolute), like PtsOptions::dependencies.
    std::vector<std::string>* dependencies = nullptr;
};

// `svg`: the document after prepare_xml (well-formed, UTF-8); `name`: the
// input's name as given ("-": standard input). Returns the document with
// its loadable references inlined (the same bytes when it links nothing).
std::string inline_svg_images(std::string svg, const std::string& name, const SvgImageOptions& options);

}  // namespace splice::formats
