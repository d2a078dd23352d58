#pragma once
// A thread-safe FIFO of fixed capacity that never blocks the producer: when the consumer stalls
// the oldest item makes room and a counter says how many were dropped. A live stream's frames go
// through one, so a GUI that stops painting cannot grow memory without bound.
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>

namespace parley {

template <typename T>
class BoundedQueue {
public:
    explicit BoundedQueue(std::size_t capacity) : capacity_(capacity ? capacity : 1) {}

    void push(T item) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (items_.size() == capacity_) {
            items_.pop_front();
            ++dropped_;
        }
        items_.push_back(std::move(item));
    }
    std::optional<T> pop() {
        std::lock_guard<std::mutex> lock(mutex_);
        if (items_.empty()) return std::nullopt;
        T item = std::move(items_.front());
        items_.pop_front();
        return item;
    }
    std::size_t size() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return items_.size();
    }
    std::size_t dropped() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return dropped_;
    }
    std::size_t capacity() const { return capacity_; }

private:
    mutable std::mutex mutex_;
    std::deque<T> items_;
    std::size_t capacity_;
    std::size_t dropped_ = 0;
};

}  // namespace parley
