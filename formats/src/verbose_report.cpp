#include <splice/formats/verbose_report.hpp>

#include <string>

#include <splice/formats/errors.hpp>
#include <splice/formats/number.hpp>

namespace splice::formats {
void ReportingHandler::begin_curve(const CurveInfo& info) {
    info_ = info;
    segments_ = 0;
    accuracy_.reset();
    inner_.begin_curve(info);
}

void ReportingHandler::end_curve() {
    // Built by appends (one operator+ chain trips a false -Wrestrict in g++ 12).
    std::string line = "splice: curve ";
    line += std::to_string(info_.index + 1);
    if (!info_.name.empty()) {
        line += ' ';
        line += quote(info_.name);
    }
    line += " (";
    line += info_.basis->name;
    line += "): ";
    line += std::to_string(segments_);
    line += " segments, ";
    if (accuracy_) {
        line += "tolerance ";
        line += number_string(accuracy_->tolerance, 6);
        line += ", worst error ";
        line += number_string(accuracy_->max_error, 6);
        line += " (";
        line += std::to_string(accuracy_->fitted);
        line += " approximated)";
    } else {
        line += "exact";
    }
    std::fprintf(stream_, "%s\n", line.c_str());
    inner_.end_curve();
}

}  // namespace splice::formats
