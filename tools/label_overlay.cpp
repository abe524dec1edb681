#include "tools/label_overlay.h"

#define STB_TRUETYPE_IMPLEMENTATION
#include <stb/stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace rk::cli {

namespace {

// UTF-8 to code points (RFC 3629); a malformed byte becomes U+FFFD.
std::vector<int> code_points(const std::string& s) {
    std::vector<int> out;
    for (std::size_t i = 0; i < s.size();) {
        const unsigned char b = static_cast<unsigned char>(s[i]);
        const int len = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xe ? 3 : (b >> 3) == 0x1e ? 4 : 0;
        if (len == 0 || i + std::size_t(len) > s.size()) {
            out.push_back(0xfffd);
            ++i;
            continue;
        }
        int cp = len == 1 ? b : b & (0x7f >> len);
        for (int k = 1; k < len; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + std::size_t(k)]) & 0x3f);
        out.push_back(cp);
        i += std::size_t(len);
    }
    return out;
}

struct Font {
    std::vector<unsigned char> data;
    stbtt_fontinfo info{};
};

const Font& label_font() {
    static const Font font = [] {
        Font f;
        std::ifstream in(label_font_path, std::ios::binary);
        f.data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        if (!in.good() && !in.eof()) f.data.clear();
        if (f.data.empty() || !stbtt_InitFont(&f.info, f.data.data(), stbtt_GetFontOffsetForIndex(f.data.data(), 0)))
            throw std::runtime_error(
                std::string(label_font_path) +
                ": cannot read the caption font (Debian package fonts-dejavu-core; tools/setup.sh)");
        return f;
    }();
    return font;
}

// Over-composites `a` (0..1) of `color` onto the pixel at (x, y_down), y counted from the top.
void composite(Image2D<glm::vec4>& img, int x, int y_down, glm::vec4 color, float a) {
    if (x < 0 || y_down < 0 || x >= img.width || y_down >= img.height || a <= 0.0f) return;
    glm::vec4& d = img.at(x, img.height - 1 - y_down);  // images are stored bottom row first
    d = glm::vec4(glm::vec3(color) * a, a) + d * (1.0f - a);
}

void draw_label(Image2D<glm::vec4>& img, const FrameLabel& label) {
    const Font& font = label_font();
    const float scale = stbtt_ScaleForPixelHeight(&font.info, float(label.size));
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&font.info, &ascent, &descent, &gap);
    const int baseline = label.y + int(std::lround(ascent * scale));
    const std::vector<int> text = code_points(label.text);

    // Pen positions first (advance and kerning, in font units scaled), for the box behind the text.
    std::vector<float> pen(text.size() + 1, float(label.x));
    for (std::size_t i = 0; i < text.size(); ++i) {
        int advance = 0, bearing = 0;
        stbtt_GetCodepointHMetrics(&font.info, text[i], &advance, &bearing);
        const int kern = i + 1 < text.size() ? stbtt_GetCodepointKernAdvance(&font.info, text[i], text[i + 1]) : 0;
        pen[i + 1] = pen[i] + scale * float(advance + kern);
    }
    const int pad = std::max(1, label.size / 6);
    for (int y = label.y - pad; y < label.y + label.size + pad; ++y)
        for (int x = label.x - pad; x < int(std::ceil(pen.back())) + pad; ++x)
            composite(img, x, y, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), 0.6f);

    for (std::size_t i = 0; i < text.size(); ++i) {
        int w = 0, h = 0, ox = 0, oy = 0;
        const float shift = pen[i] - std::floor(pen[i]);
        unsigned char* bitmap =
            stbtt_GetCodepointBitmapSubpixel(&font.info, scale, scale, shift, 0.0f, text[i], &w, &h, &ox, &oy);
        const int x0 = int(std::floor(pen[i])) + ox, y0 = baseline + oy;
        for (int j = 0; j < h; ++j)
            for (int k = 0; k < w; ++k)
                composite(img, x0 + k, y0 + j, glm::vec4(1.0f), float(bitmap[j * w + k]) / 255.0f);
        stbtt_FreeBitmap(bitmap, nullptr);
    }
}

}  // namespace

void draw_labels(RenderedFrame& frame) {
    for (const FrameLabel& label : frame.labels)
        if (label.size > 0 && !label.text.empty()) draw_label(frame.color, label);
}

}  // namespace rk::cli
