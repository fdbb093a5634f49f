#pragma once
// Internal: per-pixel buffers of a large map, backed by transparent huge pages where the kernel
// offers them on request (THP "madvise" mode, the common default).
//
// Why: a 3000 x 3000 px map makes arrays of 9-36 MB per robot. glibc serves blocks above its
// mmap threshold (at most 32 MB) with fresh mappings, so every such array costs a page fault
// per 4 KiB on first touch: measured on building-20 (20 robots), 750,000 faults and 2.0-2.7 s
// of kernel time in the actuation maps alone, against 250,000 faults and 0.6 s at half the
// pixels, where the blocks are still recycled. A 2 MiB page takes one fault for 512 of them.
// numpy does the same for its large arrays (madvise(MADV_HUGEPAGE) above 4 MiB).

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace actmap::detail {

/// Asks for huge pages on the whole 2 MiB pages inside [data, data + bytes) (a hint: nothing
/// happens where the kernel has none, or off Linux). Call it before the memory is first
/// touched: pages already faulted in stay small.
inline void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
    if (bytes < 4 * huge)
        return; // small buffers are recycled by malloc: nothing to gain
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + huge - 1) & ~(huge - 1);
    const std::uintptr_t last = (begin + bytes) & ~(huge - 1);
    if (last > first)
        madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
    (void)data;
    (void)bytes;
#endif
}

/// A vector of `n` copies of `value` whose memory was advised for huge pages before it was
/// filled (reserve() maps it untouched).
template <typename T> std::vector<T> pixel_buffer(std::size_t n, T value = T()) {
    std::vector<T> out;
    out.reserve(n);
    advise_huge_pages(out.data(), n * sizeof(T));
    out.assign(n, value);
    return out;
}

/// An empty vector with room for `n` elements, advised for huge pages (for a queue that
/// push_back fills: it never reallocates below `n`).
template <typename T> std::vector<T> pixel_queue(std::size_t n) {
    std::vector<T> out;
    out.reserve(n);
    advise_huge_pages(out.data(), n * sizeof(T));
    return out;
}

} // namespace actmap::detail
