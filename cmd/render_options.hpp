// render's option values that need more than a number check: --show and
// --dash. A bad value is a usage error (Error 64) naming the option.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <splice/formats/scene.hpp>

namespace splice::cmd {

// Parses "points,polygon,casteljau=0.5,…"; throws Error(64) naming the bad item.
formats::ShowList parse_show(const std::string& list);
// "points, polygon, joints, hull, tangents, comb, casteljau=U, osculating=U, labels, axes, grid".
const char* show_names();

// Parses a dash pattern "4,2" or "4 2" or "none"; throws Error(64).
std::vector<double> parse_dash(const std::string& text, const std::string& option);
// The same with units ("3pt,2pt"): all lengths in input units or all with a unit.
std::vector<formats::Length> parse_dash_lengths(const std::string& text, const std::string& option);

// --frame X0,Y0,X1,Y1 (render and convert): the drawn region, whatever the curves reach.
void add_frame_option(CLI::App* sub, std::vector<double>& frame);
// The region of a --frame value (its four numbers); throws Error(64) unless X0 < X1 and Y0 < Y1.
formats::CurveStyle::Region frame_option(const std::vector<double>& v);

}  // namespace splice::cmd
