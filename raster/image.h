// A 2D array of texels or pixels: the storage behind framebuffer attachments and textures.
//
// Rows are stored bottom row first, as OpenGL stores them (window y = 0 is the lowest row;
// texture t = 0 is the first row). Image files are written top row first, so the flip happens
// once, at output (tools/output/image_output.*). Because colour attachments are plain images, a
// pass can render into an image that a later pass samples as a texture.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace rk {

// The largest width or height of any image (GL_MAX_TEXTURE_SIZE / GL_MAX_RENDERBUFFER_SIZE of
// llvmpipe is 16384). Larger requests are refused with a clear error before allocating.
inline constexpr int max_image_size = 16384;

// Throws std::invalid_argument naming the size when it is not 1..max_image_size on each axis.
inline void check_image_size(int width, int height) {
    if (width < 1 || height < 1 || width > max_image_size || height > max_image_size)
        throw std::invalid_argument("image size " + std::to_string(width) + "x" + std::to_string(height) +
                                    " is outside 1x1 .. " + std::to_string(max_image_size) + "x" +
                                    std::to_string(max_image_size));
}

// The allocator of image storage: 64-byte (cache-line) aligned, so that a 64-pixel tile's rows
// start on a cache line and two threads rendering neighbouring tiles never write the same line.
template <class T>
struct CacheLineAllocator {
    using value_type = T;
    static constexpr std::align_val_t alignment{64};
    CacheLineAllocator() = default;
    template <class U>
    CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), alignment)); }
    void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, alignment); }
    template <class U>
    bool operator==(const CacheLineAllocator<U>&) const noexcept { return true; }
};

template <class T>
struct Image2D {
    int width = 0;
    int height = 0;
    std::vector<T, CacheLineAllocator<T>> texels;  // row-major, row 0 = bottom (GL window / texture order)

    Image2D() = default;
    Image2D(int w, int h, T fill = T{}) : width(w), height(h) {
        check_image_size(w, h);
        texels.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill);
    }

    T& at(int x, int y) { return texels[static_cast<std::size_t>(y) * width + x]; }
    const T& at(int x, int y) const { return texels[static_cast<std::size_t>(y) * width + x]; }
    T* row(int y) { return texels.data() + static_cast<std::size_t>(y) * width; }
    const T* row(int y) const { return texels.data() + static_cast<std::size_t>(y) * width; }
    void fill(const T& v) { std::fill(texels.begin(), texels.end(), v); }
    bool empty() const { return texels.empty(); }
};

}  // namespace rk
