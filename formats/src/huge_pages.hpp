// Large buffers in 2 MiB pages where the kernel offers them (internal; not
// installed): a 64 MiB buffer then faults 32 times instead of 16,384, and each
// fault costs microseconds in a virtual machine. The advice is only advice:
// nothing changes where it is refused (transparent huge pages off), and
// nothing is checked. Header-only: input.cpp, image_diff.cpp, the PNG codec and
// tiles.cpp use it, in splice::formats and in the rsvg and poppler modules that
// compile the same tiles.cpp and PNG writer.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <utility>

namespace splice::formats {

inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

// Asks for huge pages over the 2 MiB-aligned inside of [data, data + size),
// when it holds a whole page (a std::vector's or std::string's reserved room,
// before it is first touched).
inline void advise_huge_pages(void* data, std::size_t size) {
#ifdef MADV_HUGEPAGE
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1), last = (begin + size) & ~(kHugePage - 1);
    if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
    (void)data, (void)size;
#endif
}

// n bytes straight from the kernel: zero until written, and pages never
// written are never touched (a compressor's worst-case bound costs nothing).
// From 2 MiB on, the mapping starts on a 2 MiB boundary and is advised as huge
// pages. Throws std::bad_alloc when the kernel refuses. Move-only.
class HugeBuffer {
public:
    HugeBuffer() = default;
    explicit HugeBuffer(std::size_t n) : size_(n < 1 ? 1 : n) {
        const bool huge = size_ >= kHugePage;
        const std::size_t mapped = huge ? size_ + kHugePage : size_;
        void* p = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED) throw std::bad_alloc();
        auto* at = static_cast<unsigned char*>(p);
        if (huge) {  // keep the aligned part, give the rest back
            const auto begin = reinterpret_cast<std::uintptr_t>(at);
            auto* aligned = reinterpret_cast<unsigned char*>((begin + kHugePage - 1) & ~(kHugePage - 1));
            if (aligned > at) ::munmap(at, static_cast<std::size_t>(aligned - at));
            const std::size_t used = (size_ + 4095) & ~std::size_t{4095};  // whole pages
            const std::size_t tail = mapped - static_cast<std::size_t>(aligned - at) - used;
            if (tail > 0) ::munmap(aligned + used, tail);
            at = aligned;
            advise_huge_pages(at, size_);
        }
        data_ = at;
    }
    // Scratch that the caller writes whole before reading (not zeroed): from
    // the heap, in whole 2 MiB pages as the mapping would be, so a batch of
    // small pictures reuses one block instead of faulting a fresh mapping's
    // pages for every picture.
    struct Scratch {};
    HugeBuffer(std::size_t n, Scratch) : size_(n < 1 ? 1 : n), heap_(true) {
        const std::size_t rounded = (size_ + kHugePage - 1) / kHugePage * kHugePage;
        data_ = static_cast<std::uint8_t*>(std::aligned_alloc(kHugePage, rounded));
        if (!data_) throw std::bad_alloc();
        advise_huge_pages(data_, rounded);
    }
    HugeBuffer(HugeBuffer&& o) noexcept
        : data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)), heap_(std::exchange(o.heap_, false)) {}
    HugeBuffer& operator=(HugeBuffer&& o) noexcept {
        if (this != &o) {
            release();
            data_ = std::exchange(o.data_, nullptr);
            size_ = std::exchange(o.size_, 0);
            heap_ = std::exchange(o.heap_, false);
        }
        return *this;
    }
    HugeBuffer(const HugeBuffer&) = delete;
    HugeBuffer& operator=(const HugeBuffer&) = delete;
    ~HugeBuffer() { release(); }

    std::uint8_t* get() const { return data_; }
    std::size_t size() const { return size_; }

private:
    void release() {
        if (data_ && heap_) std::free(data_);
        else if (data_) ::munmap(data_, size_);
        data_ = nullptr;
        heap_ = false;
    }
    std::uint8_t* data_ = nullptr;
    std::size_t size_ = 0;
    bool heap_ = false;  // Scratch: aligned_alloc'ed, else mapped
};

}  // namespace splice::formats
