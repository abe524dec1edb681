// The fragment stage's trace hooks for one lane group (pipeline/pixel_trace.h): shade_lanes calls
// them at each step of a fragment's life. With the policy NoTrace they are empty (the normal
// path); with FragmentTracer they record the lanes that are target pixels, and hand their
// records to the trace when the group is done (the destructor, so that every early return of
// shade_lanes is a fragment's end).
#pragma once

#include "pipeline/pixel_trace.h"
#include "raster/blend.h"
#include "raster/color.h"
#include "raster/framebuffer.h"
#include "raster/lookup_trace.h"
#include "raster/pack.h"

#include <bit>
#include <cstdint>

namespace rk::detail {

template <class L, class Trace>
struct FragmentLaneTrace {
    template <class C, class G>
    FragmentLaneTrace(const Trace&, const C&, const TriangleSetup&, const G&, unsigned) {}
    void depth(const L&) {}
    void early(const L&, const L&, unsigned) {}
    void late(const L&, const L&, unsigned) {}
    void inputs(const L*, int, const L&, bool) {}
    void shader_begin() {}
    template <class Out>
    void shader_end(const Out&) {}
    template <class C>
    void before(const C&) {}
    template <class C>
    void after(const C&, unsigned) {}
    void no_color() {}
};

// The colour of attachment 0 at a pixel, as float (an RGBA8 target decoded, sRGB to linear).
inline glm::vec4 traced_color(const Framebuffer& fb, int x, int y) {
    if (fb.color) return fb.color->at(x, y);
    if (fb.color8) {
        const Rgba8 c = fb.color8->at(x, y);
        return fb.srgb8 ? srgb8_alpha8_to_linear(c) : rgba8_to_vec4(c);
    }
    return glm::vec4(0.0f);
}

template <class L>
struct FragmentLaneTrace<L, FragmentTracer> {
    static constexpr int n = lane_width<L>;
    const FragmentTracer& tracer;
    FragmentRecord rec[n];
    unsigned lanes = 0;  // bit i: lane i is a target pixel, covered
    LookupTrace lookups;

    template <class C, class G>
    FragmentLaneTrace(const FragmentTracer& tr, const C&, const TriangleSetup& t, const G& grp, unsigned bits)
        : tracer(tr) {
        for (int i = 0; i < n; ++i) {
            if (!(bits >> i & 1u)) continue;
            for (std::size_t k = 0; k < tr.draw->pixels.size(); ++k)
                if (tr.draw->pixels[k] == glm::ivec2(grp.x(i), grp.y(i))) {
                    lanes |= 1u << i;
                    FragmentRecord& r = rec[i];
                    r.pass = tr.draw->pass;
                    r.draw = tr.draw->draw;
                    r.target = tr.draw->targets[k];
                    r.record = static_cast<std::uint32_t>(&t - tr.records);
                    r.primitive = tr.draw->primitive_of(r.record);
                    r.front_facing = t.front_facing;
                    r.fate = "written";
                }
        }
    }
    ~FragmentLaneTrace() {
        for (int i = 0; i < n; ++i)
            if (lanes >> i & 1u) tracer.draw->trace->add(std::move(rec[i]));
    }
    template <class F>
    void each(F&& f) {
        for (int i = 0; i < n; ++i)
            if (lanes >> i & 1u) f(i, rec[i]);
    }
    void depth(const L& z) {
        each([&](int i, FragmentRecord& r) { r.z = r.depth_tested_value = lane(z, i); });
    }
    void test(const L& z, const L& stored, unsigned passed, bool early, const char* failed) {
        each([&](int i, FragmentRecord& r) {
            r.early_depth = early;
            r.depth_tested = true;
            r.depth_tested_value = lane(z, i);
            r.depth_stored = lane(stored, i);
            r.depth_passed = passed >> i & 1u;
            if (!r.depth_passed) {
                r.fate = failed;
                lanes &= ~(1u << i), tracer.draw->trace->add(std::move(r));
            }
        });
    }
    void early(const L& z, const L& stored, unsigned passed) {
        test(z, stored, passed, true, "depth test failed (early)");
    }
    void late(const L& z, const L& stored, unsigned passed) { test(z, stored, passed, false, "depth test failed (late)"); }
    void inputs(const L* v, int count, const L& inv_w, bool) {
        each([&](int i, FragmentRecord& r) {
            r.inv_w = lane(inv_w, i);
            for (int k = 0; k < count; ++k) r.varyings.push_back(lane(v[k], i));
        });
    }
    void shader_begin() {
        lookups.lanes = lanes;
        active_lookup_trace() = lanes ? &lookups : nullptr;
    }
    template <class Out>
    void shader_end(const Out& out) {
        active_lookup_trace() = nullptr;
        const unsigned discarded = mask_bits(out.discarded);
        each([&](int i, FragmentRecord& r) {
            r.shaded = true;
            r.color0 = lane(out.color0, i);
            r.color1 = lane(out.color1, i);
            r.depth_out = lane(out.depth, i);
            r.discarded = discarded >> i & 1u;
            for (LookupEvent& e : lookups.events)
                if (e.lane == i) r.lookups.push_back(e);
            if (r.discarded) {
                r.fate = "discarded";
                lanes &= ~(1u << i), tracer.draw->trace->add(std::move(r));
            }
        });
    }
    template <class C>
    void before(const C& c) {
        each([&](int, FragmentRecord& r) {
            const glm::ivec2 p = tracer.draw->pixels[index_of(r.target)];
            r.before = traced_color(c.fb, p.x, p.y);
        });
    }
    template <class C>
    void after(const C& c, unsigned bits) {
        each([&](int i, FragmentRecord& r) {
            if (!(bits >> i & 1u)) return;
            const glm::ivec2 p = tracer.draw->pixels[index_of(r.target)];
            r.color_written = true;
            r.after = traced_color(c.fb, p.x, p.y);
        });
    }
    void no_color() {
        each([&](int, FragmentRecord& r) { r.fate = "passed (colour writes off)"; });
    }
    std::size_t index_of(int target) const {
        for (std::size_t k = 0; k < tracer.draw->targets.size(); ++k)
            if (tracer.draw->targets[k] == target) return k;
        return 0;
    }
};

}  // namespace rk::detail
