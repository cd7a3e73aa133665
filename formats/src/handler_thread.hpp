// HandlerThread: a CurveHandler that makes the calls it is given on a second
// thread (the SVG reader for large documents, read_curves for large .pts
// files), so that reading and converting overlap with writing.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include <splice/formats/curve_handler.hpp>

namespace splice::formats {

// A CurveHandler on a second thread: the calls a reader makes are recorded
// in batches and made, in the same order, on a thread of their own, so the
// reader parses the next part of a large document while the handler (a writer
// formatting numbers, say) works on the last. Warnings travel in the same
// stream (said by `say` in their place), so stderr reads as without the
// thread. When the handler throws, it sees no further call and the exception
// is thrown again on the reader's thread at its next hand-over, or by
// finish(). Covers every call of a CurveHandler (the SVG reader's CurveSink
// and the .pts reader make them).
class HandlerThread final : public CurveHandler {
public:
    HandlerThread(CurveHandler& h, std::function<void(const std::string&)> say);
    ~HandlerThread() override;  // delivers what was recorded and waits (errors then dropped)
    HandlerThread(const HandlerThread&) = delete;
    HandlerThread& operator=(const HandlerThread&) = delete;
    void begin_curve(const CurveInfo& info) override;
    void control_point(std::span<const double> record) override;
    void accuracy(const Accuracy& a) override;
    void segment(const CubicBezier& c) override { push({Event::segment, false, c}); }
    void line(Vec2 a, Vec2 b) override { push({Event::line, false, {a, {}, {}, b}}); }
    void next_subpath(bool closed) override { push({Event::next, closed, {}}); }
    void end_curve() override { push({Event::end, false, {}}); }
    bool closes_late() const override { return late_; }
    void subpath_closed(bool closed) override { push({Event::closed, closed, {}}); }
    void figure(const Figure& f) override;
    void warning(std::string w);
    // Delivers everything recorded and waits for the handler; throws what it threw.
    void finish();

private:
    struct Event {
        enum Kind : unsigned char { begin, point, accuracy, segment, line, next, closed, end, warn, figure } kind;
        bool flag;
        CubicBezier c;  // begin, warn, accuracy, figure: c.p0.x is the index into infos / texts / accuracies / figures;
                        // point: c.p0.x, c.p0.y the first number in numbers and the count
    };
    struct Batch {
        std::vector<Event> events;
        std::vector<CurveInfo> infos;
        std::vector<std::string> texts;
        std::vector<double> numbers;
        std::vector<Accuracy> accuracies;
        std::vector<Figure> figures;
    };
    static constexpr std::size_t kBatch = 4096;
    void push(const Event& e) {
        cur_.events.push_back(e);
        if (cur_.events.size() >= kBatch) hand_over();
    }
    void hand_over();
    void stop();
    void run();
    void replay(const Batch& b);

    CurveHandler& h_;
    std::function<void(const std::string&)> say_;
    bool late_;
    Batch cur_;
    std::mutex m_;
    std::condition_variable cv_;
    std::deque<Batch> queue_;  // handed over, not yet replayed (at most kDepth)
    std::vector<Batch> spare_;  // replayed, for reuse
    static constexpr std::size_t kDepth = 2;
    bool done_ = false;
    std::exception_ptr error_;
    std::thread t_;
};

// Runs read(h, nullptr) on this thread when `threaded` is false or no thread
// can be had, else read(t, &t) with t a HandlerThread on h: the handler's
// calls made on a second thread, finished (and its error, when it failed
// first, thrown) before this returns or passes the reader's error on.
void read_on_handler_thread(bool threaded, CurveHandler& h, std::function<void(const std::string&)> say,
                            const std::function<void(CurveHandler&, HandlerThread*)>& read);

}  // namespace splice::formats
