#include "progress.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

#include "batch.hpp"
#include <splice/formats/errors.hpp>

namespace splice::cmd {

using namespace splice::formats;
namespace {

using Clock = std::chrono::steady_clock;

// "1m05s", "42s".
std::string duration_text(double seconds) {
    long long s = static_cast<long long>(seconds + 0.5);
    char buf[32];
    if (s >= 3600) std::snprintf(buf, sizeof buf, "%lldh%02lldm", s / 3600, s / 60 % 60);
    else if (s >= 60) std::snprintf(buf, sizeof buf, "%lldm%02llds", s / 60, s % 60);
    else std::snprintf(buf, sizeof buf, "%llds", s);
    return buf;
}

}  // namespace

ProgressLine::ProgressLine(std::size_t total, bool quiet)
    : total_(total), enabled_(!quiet && isatty(STDERR_FILENO) == 1) {
    if (enabled_) ticker_ = std::thread([this] { tick(); });
}

ProgressLine::~ProgressLine() {
    {
        std::lock_guard<std::mutex> lock(m_);
        stop_ = true;
    }
    cv_.notify_all();
    if (ticker_.joinable()) ticker_.join();
    erase();
}

void ProgressLine::error(const std::string& message, int code) {
    std::lock_guard<std::mutex> lock(m_);
    if (code == kExitUsage && !usage_said_.insert(message).second) return;
    erase();
    std::fprintf(stderr, "splice: %s\n", one_line(message).c_str());
    std::fflush(stderr);
}

void ProgressLine::erase() {
    if (!drawn_) return;
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
    drawn_ = false;
}

void ProgressLine::tick() {
    std::unique_lock<std::mutex> lock(m_);
    const auto start = Clock::now();
    // SPLICE_PROGRESS_AFTER=SECONDS draws from the first tick after that (tests: 0).
    double after = 1.0;
    if (const char* env = std::getenv("SPLICE_PROGRESS_AFTER")) after = std::max(0.0, std::atof(env));
    while (!cv_.wait_for(lock, std::chrono::milliseconds(200), [this] { return stop_; })) {
        double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
        if (elapsed < after) continue;
        const std::size_t total = total_.load(std::memory_order_relaxed);
        const std::size_t done = std::min(done_.load(std::memory_order_relaxed), total);
        if (total == 0) continue;
        double rate = done / elapsed;
        constexpr int kWidth = 24;
        int filled = static_cast<int>(kWidth * static_cast<double>(done) / static_cast<double>(total));
        std::string bar(static_cast<std::size_t>(filled), '=');
        if (filled < kWidth) bar += '>';
        bar.resize(kWidth, ' ');
        std::string eta = rate > 0 ? duration_text(static_cast<double>(total - done) / rate) : "?";
        std::fprintf(stderr, "\r[%s] %zu/%zu  %.1f/s  ETA %s\033[K", bar.c_str(), done, total, rate, eta.c_str());
        std::fflush(stderr);
        drawn_ = true;
    }
}

}  // namespace splice::cmd
