#pragma once

#include <cstddef>
#include <new>
#include <sys/mman.h>

namespace snell::support {

/// An allocator that maps pages straight from the kernel, so freed storage leaves the process
/// at once (malloc may keep freed blocks resident and reuse them only for later requests of a
/// fitting size). For large blocks that are freed while other large data is being built.
template <class T>
struct PageAllocator {
    using value_type = T;
    PageAllocator() = default;
    template <class U>
    PageAllocator(const PageAllocator<U>&) {}
    T* allocate(std::size_t n) {
        void* p = mmap(nullptr, n * sizeof(T), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                       -1, 0);
        if (p == MAP_FAILED) throw std::bad_alloc();
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t n) { munmap(p, n * sizeof(T)); }
    bool operator==(const PageAllocator&) const { return true; }
};

}  // namespace snell::support
