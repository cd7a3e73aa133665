#include <splice/formats/report.hpp>

#include <string>

#include <splice/formats/errors.hpp>
#include <splice/formats/number.hpp>

namespace splice::formats {
namespace {

std::string num(double v) {
    char buf[kMaxNumberChars];
    return std::string(buf, format_number(buf, v, 6));
}

}  // namespace

void ReportingHandler::begin_curve(const CurveInfo& info) {
    info_ = info;
    segments_ = 0;
    accuracy_.reset();
    inner_.begin_curve(info);
}

void ReportingHandler::end_curve() {
    std::string line = "splice: curve " + std::to_string(info_.index + 1);
    if (!info_.name.empty()) line += " " + quote(info_.name);
    line += " (" + std::string(info_.basis->name) + "): " + std::to_string(segments_) + " segments, ";
    if (accuracy_)
        line += "tolerance " + num(accuracy_->tolerance) + ", worst error " + num(accuracy_->max_error) + " (" +
                std::to_string(accuracy_->fitted) + " approximated)";
    else
        line += "exact";
    std::fprintf(stream_, "%s\n", line.c_str());
    inner_.end_curve();
}

}  // namespace splice::formats
