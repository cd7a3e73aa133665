#include "handler_thread.hpp"

#include <optional>
#include <system_error>

namespace splice::formats {

void read_on_handler_thread(bool threaded, CurveHandler& h, std::function<void(const std::string&)> say,
                            const std::function<void(CurveHandler&, HandlerThread*)>& read) {
    if (!threaded || std::thread::hardware_concurrency() < 2) return read(h, nullptr);
    std::optional<HandlerThread> t;
    try {
        t.emplace(h, std::move(say));
    } catch (const std::system_error&) {
        return read(h, nullptr);  // no thread to be had: the same work on this one
    }
    try {
        read(*t, &*t);
    } catch (...) {
        t->finish();  // what the handler got before: it throws first when it threw first
        throw;
    }
    t->finish();
}

HandlerThread::HandlerThread(CurveHandler& h, std::function<void(const std::string&)> say)
    : h_(h), say_(std::move(say)), late_(h.closes_late()) {
    cur_.events.reserve(kBatch);
    t_ = std::thread([this] { run(); });
}

HandlerThread::~HandlerThread() { stop(); }

void HandlerThread::begin_curve(const CurveInfo& info) {
    Event e{Event::begin, false, {}};
    e.c.p0.x = static_cast<double>(cur_.infos.size());
    cur_.infos.push_back(info);
    push(e);
}

void HandlerThread::control_point(std::span<const double> record) {
    Event e{Event::point, false, {}};
    e.c.p0 = {static_cast<double>(cur_.numbers.size()), static_cast<double>(record.size())};
    cur_.numbers.insert(cur_.numbers.end(), record.begin(), record.end());
    push(e);
}

void HandlerThread::accuracy(const Accuracy& a) {
    Event e{Event::accuracy, false, {}};
    e.c.p0.x = static_cast<double>(cur_.accuracies.size());
    cur_.accuracies.push_back(a);
    push(e);
}

void HandlerThread::figure(const Figure& f) {
    Event e{Event::figure, false, {}};
    e.c.p0.x = static_cast<double>(cur_.figures.size());
    cur_.figures.push_back(f);
    push(e);
}

void HandlerThread::warning(std::string w) {
    Event e{Event::warn, false, {}};
    e.c.p0.x = static_cast<double>(cur_.texts.size());
    cur_.texts.push_back(std::move(w));
    push(e);
}

void HandlerThread::hand_over() {
    std::unique_lock lock(m_);
    cv_.wait(lock, [this] { return queue_.size() < kDepth || error_; });
    if (error_) std::rethrow_exception(error_);  // the handler stopped: so does the reader
    queue_.push_back(std::move(cur_));
    if (!spare_.empty()) {
        cur_ = std::move(spare_.back());
        spare_.pop_back();
    } else {
        cur_ = Batch{};
        cur_.events.reserve(kBatch);
    }
    lock.unlock();
    cv_.notify_all();
}

void HandlerThread::stop() {
    if (!t_.joinable()) return;
    {
        std::lock_guard lock(m_);
        if (!cur_.events.empty() && !error_) queue_.push_back(std::move(cur_));
        cur_ = Batch{};
        done_ = true;
    }
    cv_.notify_all();
    t_.join();
}

void HandlerThread::finish() {
    stop();
    if (error_) std::rethrow_exception(error_);
}

void HandlerThread::run() {
    for (;;) {
        Batch b;
        {
            std::unique_lock lock(m_);
            cv_.wait(lock, [this] { return !queue_.empty() || done_; });
            if (queue_.empty()) return;
            b = std::move(queue_.front());
            queue_.pop_front();
        }
        cv_.notify_all();
        std::exception_ptr failed;
        try {
            replay(b);
        } catch (...) {
            failed = std::current_exception();
        }
        b.events.clear();
        b.infos.clear();
        b.texts.clear();
        b.numbers.clear();
        b.accuracies.clear();
        b.figures.clear();
        std::lock_guard lock(m_);
        if (failed) {
            error_ = failed;
            queue_.clear();  // the handler sees no call after the one that threw
            cv_.notify_all();
            return;
        }
        spare_.push_back(std::move(b));
    }
}

void HandlerThread::replay(const Batch& b) {
    for (const Event& e : b.events) {
        switch (e.kind) {
            case Event::begin: h_.begin_curve(b.infos[static_cast<std::size_t>(e.c.p0.x)]); break;
            case Event::point:
                h_.control_point(std::span<const double>(b.numbers).subspan(static_cast<std::size_t>(e.c.p0.x),
                                                                             static_cast<std::size_t>(e.c.p0.y)));
                break;
            case Event::accuracy: h_.accuracy(b.accuracies[static_cast<std::size_t>(e.c.p0.x)]); break;
            case Event::segment: h_.segment(e.c); break;
            case Event::line: h_.line(e.c.p0, e.c.p3); break;
            case Event::next: h_.next_subpath(e.flag); break;
            case Event::closed: h_.subpath_closed(e.flag); break;
            case Event::end: h_.end_curve(); break;
            case Event::warn: say_(b.texts[static_cast<std::size_t>(e.c.p0.x)]); break;
            case Event::figure: h_.figure(b.figures[static_cast<std::size_t>(e.c.p0.x)]); break;
        }
    }
}

}  // namespace splice::formats
