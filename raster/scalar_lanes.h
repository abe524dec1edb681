// ScalarLanes<N>: N float lanes as a plain array, every operation a loop over the lanes with C++
// float arithmetic. Two lane types are made from it:
//   Quad = ScalarLanes<4>  one 2×2 quad of fragments, lanes (x, y), (x+1, y), (x, y+1), (x+1, y+1):
//                          the reference instantiation of the fragment stage and of every shader,
//                          readable in a debugger one fragment at a time;
//   Pack = ScalarLanes<8>  the portable eight-lane type where AVX2 is not available
//                          (raster/pack.h; with AVX2 Pack is one 256-bit register instead).
// The operations are those of raster/pack.h's Pack, lane by lane (the same IEEE results, NaN,
// ±inf, denormals and −0 included), so shader code written once for a lane type L gives the same
// bits with either.
#pragma once

#include <algorithm>
#include <cmath>

namespace rk {

template <int N>
struct ScalarMask {
    bool v[N];
    friend ScalarMask operator&(ScalarMask a, ScalarMask b) {
        ScalarMask r;
        for (int i = 0; i < N; ++i) r.v[i] = a.v[i] && b.v[i];
        return r;
    }
    friend ScalarMask operator|(ScalarMask a, ScalarMask b) {
        ScalarMask r;
        for (int i = 0; i < N; ++i) r.v[i] = a.v[i] || b.v[i];
        return r;
    }
    friend ScalarMask operator!(ScalarMask a) {
        ScalarMask r;
        for (int i = 0; i < N; ++i) r.v[i] = !a.v[i];
        return r;
    }
    // Bit i is lane i.
    unsigned bits() const {
        unsigned b = 0;
        for (int i = 0; i < N; ++i) b |= static_cast<unsigned>(v[i]) << i;
        return b;
    }
    static ScalarMask from_bits(unsigned bits) {
        ScalarMask r;
        for (int i = 0; i < N; ++i) r.v[i] = (bits >> i) & 1u;
        return r;
    }
    bool operator[](int i) const { return v[i]; }
};

template <int N>
struct ScalarInt {
    int v[N];
    ScalarInt() = default;
    ScalarInt(int x) {
        for (int& e : v) e = x;
    }
    template <class F>
    static ScalarInt map(F f) {
        ScalarInt r;
        for (int i = 0; i < N; ++i) r.v[i] = f(i);
        return r;
    }
    // + − · modulo 2^32, as the vector instructions compute them (in unsigned arithmetic: no overflow).
    static int wrap(unsigned x) { return static_cast<int>(x); }
    friend ScalarInt operator+(ScalarInt a, ScalarInt b) { return map([&](int i) { return wrap(unsigned(a.v[i]) + unsigned(b.v[i])); }); }
    friend ScalarInt operator-(ScalarInt a, ScalarInt b) { return map([&](int i) { return wrap(unsigned(a.v[i]) - unsigned(b.v[i])); }); }
    friend ScalarInt operator*(ScalarInt a, ScalarInt b) { return map([&](int i) { return wrap(unsigned(a.v[i]) * unsigned(b.v[i])); }); }
    friend ScalarInt operator^(ScalarInt a, ScalarInt b) { return map([&](int i) { return a.v[i] ^ b.v[i]; }); }
    // Logical shift right: the lanes as uint32.
    friend ScalarInt operator>>(ScalarInt a, int n) { return map([&](int i) { return wrap(unsigned(a.v[i]) >> n); }); }
    friend ScalarMask<N> operator<(ScalarInt a, ScalarInt b) {
        ScalarMask<N> m;
        for (int i = 0; i < N; ++i) m.v[i] = a.v[i] < b.v[i];
        return m;
    }
    friend ScalarMask<N> operator>(ScalarInt a, ScalarInt b) { return b < a; }
    int operator[](int i) const { return v[i]; }
};

template <int N>
struct ScalarLanes {
    static constexpr int width = N;
    float v[N];
    ScalarLanes() = default;
    ScalarLanes(float x) {
        for (float& e : v) e = x;
    }
    template <class F>
    static ScalarLanes map(F f) {
        ScalarLanes r;
        for (int i = 0; i < N; ++i) r.v[i] = f(i);
        return r;
    }
    static ScalarLanes load(const float* p) { return map([&](int i) { return p[i]; }); }
    void store(float* p) const {
        for (int i = 0; i < N; ++i) p[i] = v[i];
    }
    // Lanes 0 .. N/2 − 1 from a, N/2 .. N − 1 from b: two rows of a block (Pack: 4 + 4) or of a
    // quad (Quad: 2 + 2).
    static ScalarLanes load_rows(const float* a, const float* b) {
        return map([&](int i) { return i < N / 2 ? a[i] : b[i - N / 2]; });
    }
    void store_rows(float* a, float* b) const {
        for (int i = 0; i < N / 2; ++i) a[i] = v[i], b[i] = v[i + N / 2];
    }
    float operator[](int i) const { return v[i]; }

    friend ScalarLanes operator+(ScalarLanes a, ScalarLanes b) { return map([&](int i) { return a.v[i] + b.v[i]; }); }
    friend ScalarLanes operator-(ScalarLanes a, ScalarLanes b) { return map([&](int i) { return a.v[i] - b.v[i]; }); }
    friend ScalarLanes operator*(ScalarLanes a, ScalarLanes b) { return map([&](int i) { return a.v[i] * b.v[i]; }); }
    friend ScalarLanes operator/(ScalarLanes a, ScalarLanes b) { return map([&](int i) { return a.v[i] / b.v[i]; }); }
    friend ScalarLanes operator-(ScalarLanes a) { return map([&](int i) { return -a.v[i]; }); }
    ScalarLanes& operator+=(ScalarLanes b) { return *this = *this + b; }
    ScalarLanes& operator-=(ScalarLanes b) { return *this = *this - b; }
    ScalarLanes& operator*=(ScalarLanes b) { return *this = *this * b; }
    ScalarLanes& operator/=(ScalarLanes b) { return *this = *this / b; }

    template <class C>
    static ScalarMask<N> compare(ScalarLanes a, ScalarLanes b, C c) {
        ScalarMask<N> m;
        for (int i = 0; i < N; ++i) m.v[i] = c(a.v[i], b.v[i]);
        return m;
    }
    friend ScalarMask<N> operator<(ScalarLanes a, ScalarLanes b) { return compare(a, b, [](float x, float y) { return x < y; }); }
    friend ScalarMask<N> operator<=(ScalarLanes a, ScalarLanes b) { return compare(a, b, [](float x, float y) { return x <= y; }); }
    friend ScalarMask<N> operator>(ScalarLanes a, ScalarLanes b) { return compare(a, b, [](float x, float y) { return x > y; }); }
    friend ScalarMask<N> operator>=(ScalarLanes a, ScalarLanes b) { return compare(a, b, [](float x, float y) { return x >= y; }); }
    friend ScalarMask<N> operator==(ScalarLanes a, ScalarLanes b) { return compare(a, b, [](float x, float y) { return x == y; }); }
    friend ScalarMask<N> operator!=(ScalarLanes a, ScalarLanes b) { return compare(a, b, [](float x, float y) { return x != y; }); }
};

template <int N>
ScalarLanes<N> select(ScalarMask<N> m, ScalarLanes<N> a, ScalarLanes<N> b) {
    return ScalarLanes<N>::map([&](int i) { return m.v[i] ? a.v[i] : b.v[i]; });
}
template <int N>
ScalarInt<N> select(ScalarMask<N> m, ScalarInt<N> a, ScalarInt<N> b) {
    return ScalarInt<N>::map([&](int i) { return m.v[i] ? a.v[i] : b.v[i]; });
}
template <int N>
ScalarLanes<N> max(ScalarLanes<N> a, ScalarLanes<N> b) {
    return ScalarLanes<N>::map([&](int i) { return std::max(a.v[i], b.v[i]); });
}
template <int N>
ScalarLanes<N> min(ScalarLanes<N> a, ScalarLanes<N> b) {
    return ScalarLanes<N>::map([&](int i) { return std::min(a.v[i], b.v[i]); });
}
template <int N>
ScalarLanes<N> sqrt(ScalarLanes<N> a) {
    return ScalarLanes<N>::map([&](int i) { return std::sqrt(a.v[i]); });
}
template <int N>
ScalarLanes<N> floor(ScalarLanes<N> a) {
    return ScalarLanes<N>::map([&](int i) { return std::floor(a.v[i]); });
}
template <int N>
ScalarLanes<N> abs(ScalarLanes<N> a) {
    return ScalarLanes<N>::map([&](int i) { return std::fabs(a.v[i]); });
}
// Truncation toward zero of values already known to fit an int (static_cast<int>).
template <int N>
ScalarInt<N> to_int(ScalarLanes<N> a) {
    return ScalarInt<N>::map([&](int i) { return static_cast<int>(a.v[i]); });
}
template <int N>
ScalarLanes<N> to_float(ScalarInt<N> a) {
    return ScalarLanes<N>::map([&](int i) { return static_cast<float>(a.v[i]); });
}
// base[index[i]] per lane, for lanes in m; other lanes get `fallback`.
template <int N>
ScalarLanes<N> gather(const float* base, ScalarInt<N> index, ScalarMask<N> m, ScalarLanes<N> fallback) {
    return ScalarLanes<N>::map([&](int i) { return m.v[i] ? base[index.v[i]] : fallback.v[i]; });
}
// base[index[i]] and base[index[i] + 1] per lane (two neighbouring texels of a row).
template <int N>
void gather_pairs(const float* base, ScalarInt<N> index, ScalarLanes<N>& first, ScalarLanes<N>& second) {
    first = ScalarLanes<N>::map([&](int i) { return base[index.v[i]]; });
    second = ScalarLanes<N>::map([&](int i) { return base[index.v[i] + 1]; });
}
template <int N>
ScalarInt<N> max(ScalarInt<N> a, ScalarInt<N> b) {
    return ScalarInt<N>::map([&](int i) { return std::max(a.v[i], b.v[i]); });
}
template <int N>
ScalarInt<N> min(ScalarInt<N> a, ScalarInt<N> b) {
    return ScalarInt<N>::map([&](int i) { return std::min(a.v[i], b.v[i]); });
}
template <int N>
bool any(ScalarMask<N> m) {
    return m.bits() != 0;
}
template <int N>
bool all(ScalarMask<N> m) {
    return m.bits() == (1u << N) - 1u;
}

// One 2×2 quad: the reference lane type.
using Quad = ScalarLanes<4>;

}  // namespace rk
