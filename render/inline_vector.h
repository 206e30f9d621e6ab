#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <type_traits>

namespace snell::render {

/// A vector of trivially copyable values that keeps its first N elements inline, so the span
/// lists of CSG tests (a few entries each, millions of tests) never touch the heap.
template <typename T, std::size_t N>
class InlineVector {
    static_assert(std::is_trivially_copyable_v<T>);

  public:
    InlineVector() = default;
    InlineVector(const InlineVector& other) { *this = other; }
    InlineVector& operator=(const InlineVector& other) {
        if (this == &other) return *this;
        clear();
        reserve(other.count);
        std::copy(other.data(), other.data() + other.count, data());
        count = other.count;
        return *this;
    }
    ~InlineVector() = default;

    T* data() { return heap ? heap.get() : store.items; }
    const T* data() const { return heap ? heap.get() : store.items; }
    std::size_t size() const { return count; }
    bool empty() const { return count == 0; }
    void clear() { count = 0; }
    /// Keeps the first n elements.
    void truncate(std::size_t n) { count = std::min(count, n); }
    T& operator[](std::size_t i) { return data()[i]; }
    const T& operator[](std::size_t i) const { return data()[i]; }
    T* begin() { return data(); }
    T* end() { return data() + count; }
    const T* begin() const { return data(); }
    const T* end() const { return data() + count; }
    T& back() { return data()[count - 1]; }
    const T& back() const { return data()[count - 1]; }

    void reserve(std::size_t n) {
        if (n <= capacity) return;
        std::size_t newCapacity = std::max(n, capacity * 2);
        std::unique_ptr<T[]> bigger(new T[newCapacity]);
        std::copy(data(), data() + count, bigger.get());
        heap = std::move(bigger);
        capacity = newCapacity;
    }
    void push_back(const T& v) {
        if (count == capacity) reserve(count + 1);
        data()[count++] = v;
    }
    /// Exchanges contents without a temporary copy: heap blocks change owner, inline
    /// elements are exchanged up to the shorter size and the rest moved across.
    void swap(InlineVector& other) {
        if (this == &other) return;
        if (heap && other.heap) {
            std::swap(heap, other.heap);
        } else if (heap || other.heap) {
            InlineVector& big = heap ? *this : other;
            InlineVector& small = heap ? other : *this;
            std::copy(small.store.items, small.store.items + small.count, big.store.items);
            small.heap = std::move(big.heap);
        } else {
            std::size_t common = std::min(count, other.count);
            std::swap_ranges(store.items, store.items + common, other.store.items);
            if (count > common)
                std::copy(store.items + common, store.items + count, other.store.items + common);
            else
                std::copy(other.store.items + common, other.store.items + other.count,
                          store.items + common);
        }
        std::swap(count, other.count);
        std::swap(capacity, other.capacity);
    }

  private:
    /// Inline slots left uninitialised: zeroing them cost more than the CSG span algebra
    /// itself (three lists per CSG test).
    union Storage {
        Storage() {}
        T items[N];
    };
    Storage store;
    std::unique_ptr<T[]> heap;
    std::size_t count = 0;
    std::size_t capacity = N;
};

}  // namespace snell::render
