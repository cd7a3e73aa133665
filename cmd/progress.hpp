// The progress line of a long run on a terminal: `[====>   ] 120/400
// 35.2/s  ETA 8s` on stderr, drawn after the first second, redrawn five times
// a second by a thread of its own and erased at the end; nothing with
// --quiet or when stderr is not a terminal. Error lines go through it too,
// so one mutex orders them and an error erases the bar first (the next tick
// draws it again below). A batch counts inputs; fit and offset count the
// pieces lib/ reports through splice::ProgressFn. The environment variable
// SPLICE_PROGRESS_AFTER=SECONDS moves the first draw (tests set 0).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include <splice/progress.hpp>

namespace splice::cmd {

class ProgressLine {
public:
    ProgressLine(std::size_t total, bool quiet);
    ~ProgressLine();
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    void done_one() { done_.fetch_add(1, std::memory_order_relaxed); }
    // What a lib/ computation reports (splice::ProgressFn).
    void update(std::size_t done, std::size_t total) {
        total_.store(total, std::memory_order_relaxed);
        done_.store(done, std::memory_order_relaxed);
    }
    ProgressFn callback() {
        return [this](std::size_t done, std::size_t total) { update(done, total); };
    }
    // An error line ("splice: " + message). A usage error (64) comes from
    // the options, so the same line would follow for every input of a
    // batch: it is printed once.
    void error(const std::string& message, int code);

private:
    void erase();
    void tick();

    std::atomic<std::size_t> total_;
    const bool enabled_;
    std::atomic<std::size_t> done_{0};
    std::set<std::string> usage_said_;
    std::mutex m_;
    std::condition_variable cv_;
    bool stop_ = false, drawn_ = false;
    std::thread ticker_;
};

}  // namespace splice::cmd
