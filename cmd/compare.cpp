// splice compare: two PNGs → one line (or JSON) and an exit status, for
// golden-image tests in our CI and in users'.
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <splice/formats/errors.hpp>
#include <splice/formats/files.hpp>
#include <splice/formats/graphics.hpp>
#include <splice/formats/image_diff.hpp>
#include <splice/formats/output.hpp>

#include "commands.hpp"
#include "output_options.hpp"
#include "golden_runner.hpp"
#include "output_names.hpp"
#include "validators.hpp"

namespace splice::cmd {
namespace {

using namespace splice::formats;

struct CompareOptions {
    std::string actual, expected, diff, diff_positional;
    std::string diff_layout = "overlay";
    double threshold = 0;
    int channel_tolerance = 0;
    std::optional<long long> max_diff_pixels;
    std::optional<double> max_diff_ratio;
    bool ignore_antialiasing = false;
    std::vector<std::string> ignore;
    bool update = false, json = false;
    long long max_pixels = 100'000'000;
};

int run_compare(const CompareOptions& opts) {
    CompareOptions o = opts;
    if (!o.diff_positional.empty()) {
        if (!o.diff.empty() && o.diff != o.diff_positional)
            throw Error(kExitUsage, "the diff image is named twice (" + quote(o.diff_positional) + " and --diff " +
                                        quote(o.diff) + "): give one");
        o.diff = o.diff_positional;
    }
    if (o.actual == "-" && o.expected == "-")
        throw Error(kExitUsage, "standard input (-) is named for both images; it can be read only once: name a file for one");
    check_output_name(kCompareDiffOutputs, o.diff, "png");
    DiffOptions d;
    d.threshold = o.threshold;
    d.channel_tolerance = o.channel_tolerance;
    d.ignore_antialiasing = o.ignore_antialiasing;
    for (const auto& r : o.ignore) d.ignore.push_back(parse_ignore_rect(r, "--ignore"));
    DiffLimits limits;
    if (o.max_diff_pixels) limits.max_diff_pixels = *o.max_diff_pixels;
    if (o.max_diff_ratio) limits.max_diff_ratio = *o.max_diff_ratio;
    // `--diff -` puts the PNG on stdout: every word goes to stderr then. A
    // terminal is no place for PNG bytes (pipe it: `| display`).
    std::FILE* text = o.diff == "-" ? stderr : stdout;
    if (o.diff == "-" && ::isatty(STDOUT_FILENO))
        throw Error(kExitUsage, "--diff -: standard output is a terminal; pipe the PNG to a program or name a file");

    // The diff goes beside the inputs: never over one of them (an input
    // named twice, ACTUAL as EXPECTED, is harmless only without --update).
    refuse_overwriting(o.diff, {o.actual, o.expected});
    std::string actual_bytes = read_png_file(o.actual, o.max_pixels);
    // The two images decode at once (the second on this thread); the errors
    // keep their order: actual's first, as when one decode followed the other.
    std::future<Image> decoding = std::async(std::launch::async | std::launch::deferred, [&] {
        return decode_png(actual_bytes, display_name(o.actual), o.max_pixels);
    });
    const bool create = o.update && !file_exists(o.expected);
    Image expected;
    std::exception_ptr expected_error;
    if (!create) {
        try {
            expected = decode_png(read_png_file(o.expected, o.max_pixels), display_name(o.expected), o.max_pixels);
        } catch (...) {
            expected_error = std::current_exception();
        }
    }
    Image actual = decoding.get();
    if (create) {
        write_atomically(o.expected, actual_bytes, o.actual);
        std::fprintf(text, "created %s from %s\n", o.expected.c_str(), o.actual.c_str());
        return kExitOk;
    }
    if (expected_error) std::rethrow_exception(expected_error);
    DiffLayout layout = *parse_diff_layout(o.diff_layout);
    DiffResult r;
    Image sizes;  // actual's size for the report (its pixels may become the diff picture)
    sizes.width = actual.width;
    sizes.height = actual.height;
    if (o.diff.empty()) {
        r = diff_images(actual, expected, d);
    } else {
        r = diff_images_over(actual, expected, d, layout);  // actual is the diff picture now
        write_atomically(o.diff, encode_png(actual));
    }
    bool pass = within_limits(r, limits);
    if (o.json) std::fprintf(text, "%s\n", describe_json(r, pass, sizes, expected, d, limits).c_str());
    else std::fprintf(text, "%s\n", describe(r, pass, sizes, expected, limits).c_str());
    if (!pass && o.update) {
        write_atomically(o.expected, actual_bytes, o.actual);
        if (!o.json) std::fprintf(text, "updated %s from %s\n", o.expected.c_str(), o.actual.c_str());
        return kExitOk;
    }
    return pass ? kExitOk : kExitDifferent;
}

}  // namespace

void setup_compare(CLI::App& app) {
    auto o = std::make_shared<CompareOptions>();
    CLI::App* sub = app.add_subcommand(
        "compare",
        "Compare two PNG images (golden-image testing).\n\n"
        "Prints one line: equal/different, the number and ratio of differing pixels, the largest\n"
        "channel difference, RMSE and PSNR. Exit status 0 equal within the limits, 1 different (sizes that\n"
        "differ are always different), 65 invalid PNG, 66 missing file. By default any difference counts\n"
        "(pixelmatch and odiff default to --threshold 0.1; splice to 0, so that a changed figure never\n"
        "passes unnoticed); --channel-tolerance and --threshold (pixelmatch's YIQ distance) make small\n"
        "differences equal, --max-diff-pixels/--max-diff-ratio allow a few differing pixels.\n"
        "DIFF (or --diff): the inputs' size, changed pixels in red over a faded grey copy of EXPECTED\n"
        "(as pixelmatch draws it); --diff-layout panels puts expected | diff | actual side by side.\n"
        "--diff - writes the PNG to stdout and the line (or JSON) to stderr.\n\n"
        "Examples:\n"
        "  splice compare out/figure.png golden/figure.png out/figure.diff.png\n"
        "  splice compare actual.png expected.png --threshold 0.1 --ignore-antialiasing --max-diff-ratio 0.001\n"
        "  splice compare shot.png ref.png --ignore 0,0,200,20 --json | jq .pass\n"
        "  splice compare a.png b.png --diff - --diff-layout panels | display\n"
        "  splice compare new.png golden/new.png --update      # accept the new picture");
    sub->add_option("actual", o->actual, "the image just made")->required();
    sub->add_option("expected", o->expected, "the reference image")->required();
    sub->add_option("diff", o->diff_positional, "write the diff image here (as --diff; - for stdout)");
    sub->add_option("--diff", o->diff, "write the diff image (PNG; - for stdout)");
    sub->add_option("--diff-layout", o->diff_layout,
                    choice_list(kDiffLayouts) + ": the inputs' size (default) or expected | diff | actual")
        ->check(one_of(choice_names(kDiffLayouts)));
    sub->add_option("--threshold", o->threshold, "perceptual YIQ distance 0..1 under which pixels are equal (default 0)")
        ->check(number_between(0, 1));
    sub->add_option("--channel-tolerance", o->channel_tolerance, "largest channel difference 0..255 that is equal (default 0)")
        ->check(whole_number_between(0, 255));
    sub->add_option("--max-diff-pixels", o->max_diff_pixels, "pass with at most N differing pixels")
        ->check(non_negative_whole_number<long long>());
    sub->add_option("--max-diff-ratio", o->max_diff_ratio, "pass with at most this fraction (0..1) of differing pixels")
        ->check(number_between(0, 1));
    sub->add_flag("--ignore-antialiasing", o->ignore_antialiasing, "do not count anti-aliased edge pixels");
    sub->add_option("--ignore", o->ignore, "X,Y,W,H: a rectangle not to compare (repeatable)")->allow_extra_args(false);
    sub->add_flag("--update", o->update, "write ACTUAL over EXPECTED (atomically) when they differ or EXPECTED is missing");
    add_json_flag(sub, o->json, kCompareSchema, "the figures and the limits as one object");
    sub->add_option("--max-pixels", o->max_pixels, "refuse images with more pixels than this (default 100000000)")
        ->check(positive_whole_number<long long>());
    sub->callback([o] { g_status = run_compare(*o); });
}

}  // namespace splice::cmd
