// ByteBuffer: a std::vector<char> whose resize() does not zero the new bytes.
//
// The I/O buffers (Output's 1 MiB, LineReader's 256 KiB) are written before
// they are read; zeroing them was a large share of a small `convert`'s work
// and a page fault per 4 KiB touched for nothing (bench/RESULTS.md).
// With this allocator a large buffer stays untouched, unmapped memory until
// bytes are written into it.
#pragma once

#include <memory>
#include <new>
#include <vector>

namespace splice::formats {

template <class T>
struct DefaultInitAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    DefaultInitAllocator() = default;
    template <class U>
    DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
    // Value-initialisation (resize(n), vector(n)) becomes default-initialisation: no zeroing.
    template <class U>
    void construct(U* p) noexcept(noexcept(::new (static_cast<void*>(p)) U)) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        std::allocator_traits<std::allocator<T>>::construct(static_cast<std::allocator<T>&>(*this), p,
                                                            std::forward<Args>(args)...);
    }
};

using ByteBuffer = std::vector<char, DefaultInitAllocator<char>>;

}  // namespace splice::formats
