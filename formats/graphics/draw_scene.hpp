// Scenes drawn with Cairo (internal; not installed): what render_scene
// (graphics.hpp) calls. draw_scene.cpp says how.
#pragma once

#include <string>

#include <splice/formats/graphics.hpp>

namespace splice::formats::graphics {

// The scene as the target's whole file (PNG, PDF, PS, EPS or SVG) in `bytes`.
// Throws Failure (guarded.hpp).
void draw_scene(const Scene& scene, const RenderTarget& target, std::string& bytes);

// "cairo 1.16.0, FreeType 2.12.1": the libraries scenes are drawn with, as loaded.
std::string cairo_versions();

}  // namespace splice::formats::graphics
