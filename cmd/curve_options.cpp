#include "curve_options.hpp"

#include <splice/basis.hpp>
#include <splice/ends.hpp>

#include "validators.hpp"

namespace splice::cmd {

formats::Overrides CurveOptions::overrides() const {
    formats::Overrides ov;
    if (!basis.empty()) ov.basis = basis;
    ov.tension = tension;
    if (closed) ov.closed = true;
    if (open) ov.closed = false;
    if (!ends.empty()) ov.ends = parse_choice(kEndsChoices, ends);  // checked against the same table
    ov.tolerance = tolerance;
    return ov;
}

bool CurveOptions::any() const { return !basis.empty() || tension || closed || open || !ends.empty() || tolerance; }

void add_curve_options(CLI::App* sub, CurveOptions& o) {
    std::vector<std::string> names;
    for (const auto& b : bases()) names.emplace_back(b.name);
    sub->add_option("--basis", o.basis, "spline basis for every curve (overrides the file)")
        ->check(one_of(names, true));
    sub->add_option("--tension", o.tension, "Catmull-Rom tension τ (default 0.5)")->check(finite_number());
    auto* closed = sub->add_flag("--closed", o.closed, "make every curve a closed loop");
    sub->add_flag("--open", o.open, "make every curve open (overrides `closed` in the file)")->excludes(closed);
    sub->add_option("--ends", o.ends,
                    "end handling: " + choice_list(kEndsChoices) +
                        " (default interpolate)")
        ->check(one_of(choice_names(kEndsChoices)));
    sub->add_option("--tolerance", o.tolerance,
                    "largest distance allowed between an approximated cubic and the exact curve, in input units "
                    "(default 1e-3 × the curve's bounding-box diagonal); used by bezier above degree 3, "
                    "rational-bezier, nurbs and bspline above degree 3, and for SVG arcs, circles, ellipses and rounded rects (default there: pieces "
                    "of at most 90°, error 2.7e-4 × radius; for distance 1e-9 × radius)")
        ->check(positive_number());
    add_include_path_option(sub, o.include_path);
}

void add_include_path_option(CLI::App* sub, std::vector<std::string>& folders) {
    sub->add_option("--include-path", folders,
                    "DIR: a folder `include` and SVG <image> may also read (repeatable; by default only the "
                    "input's folder and the working directory)")
        ->type_name("DIR")
        ->allow_extra_args(false)
        ->check(CLI::ExistingDirectory);
}

formats::PtsOptions CurveOptions::reader_options(formats::PtsOptions base) const {
    base.include_path = include_path;
    return base;
}

}  // namespace splice::cmd
