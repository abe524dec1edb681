// A growable array of trivially copyable records whose storage is not initialised: the geometry
// stage writes each record once, in parallel, into slots it owns, so zero-filling them first
// (as std::vector::resize does) would only cost a pass over the memory. The storage is kept
// across frames (clear() keeps the capacity), so a pass page-faults it only once.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <memory>
#include <type_traits>

namespace rk {

template <class T>
class RecordArray {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

public:
    RecordArray() = default;
    ~RecordArray() { release(); }
    RecordArray(const RecordArray&) = delete;
    RecordArray& operator=(const RecordArray&) = delete;

    // Makes size() = n. Records below the old size keep their values; the others are unset
    // until written.
    void resize_uninitialized(std::size_t n) {
        if (n > capacity_) {
            const std::size_t cap = std::max(n, capacity_ + capacity_ / 2);
            T* p = std::allocator<T>().allocate(cap);  // C++20: implicitly creates the records
            if (size_) std::memcpy(static_cast<void*>(p), data_, size_ * sizeof(T));
            release();
            data_ = p;
            capacity_ = cap;
        }
        size_ = n;
    }
    void clear() { size_ = 0; }

    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }
    T* data() { return data_; }
    const T* data() const { return data_; }
    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }

private:
    void release() {
        if (data_) std::allocator<T>().deallocate(data_, capacity_);
        data_ = nullptr;
        capacity_ = 0;
    }
    T* data_ = nullptr;
    std::size_t size_ = 0, capacity_ = 0;
};

}  // namespace rk
