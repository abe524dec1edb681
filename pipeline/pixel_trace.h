// Pixel history: what `rasterkit explain` records of one pixel's life through a frame
// (docs/explain.md), like RenderDoc's pixel history.
//
// A PixelTrace names target pixels; while it is active (PixelTraceScope), every RenderPass whose
// framebuffer has a target's size draws through the traced instantiations of the geometry and
// fragment stages: the same stages with a trace policy (GeometryTracer, FragmentTracer) whose
// hooks record, for the targets only, what became of each primitive (rejected, clipped by which
// plane, culled, binned) and of each fragment (depth, varyings, the early or late depth test,
// discard, the shader's outputs, the lookups into other passes, the colour before and after).
// The traced fragment stage shades with the reference lanes (rk::Quad) and the general blend
// path, which give the normal path's bits (tests/test_lane_paths.cpp), so the traced frame is the
// frame. The normal path is the same templates with the empty policy NoTrace: its hooks are
// empty inline functions and `if constexpr` blocks, so it has no per-fragment check at all; a
// RenderPass reads the active trace once per draw call.
#pragma once

#include "pipeline/render_state.h"
#include "raster/framebuffer.h"
#include "raster/lookup_trace.h"
#include "raster/setup.h"

#include <glm/glm.hpp>

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace rk {

// A pixel to follow: (x, y) in window coordinates (Image2D's rows, y up) of every pass whose
// framebuffer is width × height — passes with a colour attachment, or for `depth_only` targets
// (a shadow map's texels) passes without one.
struct TraceTarget {
    int width = 0, height = 0;
    int x = 0, y = 0;
    bool depth_only = false;
    std::string why;  // "the pixel", "shadow lookup", "reflection fetch"
};

// One fragment of a traced draw at a target pixel.
struct FragmentRecord {
    int pass = 0, draw = 0, target = 0;
    std::uint32_t record = 0;  // the set-up triangle (or piece of a clipped one)
    int primitive = -1;        // the draw's triangle it came from
    float z = 0.0f;            // interpolated window depth (clamped to the depth range)
    float inv_w = 0.0f;        // gl_FragCoord.w
    bool front_facing = false;
    std::vector<float> varyings;  // the interpolated varyings, in the struct's order
    bool early_depth = false;     // the depth test ran before the shader
    bool depth_tested = false;
    float depth_stored = 0.0f;    // the depth buffer's value the test compared with
    float depth_tested_value = 0.0f;  // the fragment's depth in the test (gl_FragDepth if written)
    bool depth_passed = false;
    bool shaded = false, discarded = false;
    glm::vec4 color0{0.0f}, color1{0.0f};  // source colours 0 and 1 (dual-source)
    float depth_out = 0.0f;
    bool color_written = false;
    glm::vec4 before{0.0f}, after{0.0f};  // colour attachment 0 around the blend
    std::string fate;                     // "written", "depth test failed", "discarded", ...
    std::vector<LookupEvent> lookups;
};

// One primitive of a traced draw whose triangle, before clipping, covers a target's centre.
struct PrimitiveRecord {
    int pass = 0, draw = 0, target = 0;
    int primitive = 0;
    std::array<glm::vec4, 3> clip{};  // gl_Position of its vertices
    std::string outcome;      // "rasterized", "rejected", "culled", "no sample covered"
    std::string detail;       // why: the plane, the facing, ...
    bool clipped = false;     // crossed a clip plane
    std::string clipped_by;   // the planes it crossed
    std::string removed_by;   // the plane that removes the point at the target's centre ("" = none)
    bool covers_centre = false;  // a binned piece covers the centre (the fill rule's test)
    std::vector<std::uint32_t> records;  // its binned pieces
};

struct DrawRecord {
    int pass = 0, draw = 0;
    std::string label;  // the fragment shader's type
    RenderState state;
    bool depth_only = false;
    int varyings = 0;
};

struct PassRecord {
    int index = 0;
    int width = 0, height = 0, samples = 1;
    bool color = false, color8 = false, srgb8 = false, depth = false;
    std::vector<int> targets;             // the targets traced in it
    std::vector<glm::vec4> final_color;   // per target, after the pass
    std::vector<float> final_depth;
    bool finished = false;
};

class PixelTrace {
public:
    explicit PixelTrace(std::vector<TraceTarget> targets) : targets_(std::move(targets)) {}

    const std::vector<TraceTarget>& targets() const { return targets_; }
    // The targets a framebuffer is traced for (empty: it is drawn the normal way).
    std::vector<int> targets_of(const Framebuffer& fb) const;

    // The recording side (RenderPass and the traced stages).
    int begin_pass(const Framebuffer& fb);
    void end_pass(int pass, const Framebuffer& fb);
    int begin_draw(int pass, std::string label, const RenderState& state, bool depth_only, int varyings);
    void add(PrimitiveRecord r);
    void add(FragmentRecord r);

    // The records, in the order the frame made them (per pass: target by target, then draw order).
    const std::vector<PassRecord>& passes() const { return passes_; }
    const std::vector<DrawRecord>& draws() const { return draws_; }
    std::vector<PrimitiveRecord> primitives() const;
    std::vector<FragmentRecord> fragments() const;

private:
    std::vector<TraceTarget> targets_;
    mutable std::mutex mutex_;
    std::vector<PassRecord> passes_;
    std::vector<DrawRecord> draws_;
    std::vector<PrimitiveRecord> primitives_;
    std::vector<FragmentRecord> fragments_;
};

// The trace RenderPass draws consult, one read per draw call; null: no tracing.
std::atomic<PixelTrace*>& active_pixel_trace();

// Makes `trace` the active trace for its lifetime (one at a time).
class PixelTraceScope {
public:
    explicit PixelTraceScope(PixelTrace& trace);
    ~PixelTraceScope();
    PixelTraceScope(const PixelTraceScope&) = delete;
    PixelTraceScope& operator=(const PixelTraceScope&) = delete;
};

// A traced draw: the trace, the draw's number, its targets' pixels, and which primitive each of
// its set-up records came from (filled by the geometry stage).
struct DrawTrace {
    PixelTrace* trace = nullptr;
    int pass = 0, draw = 0;
    std::vector<int> targets;
    std::vector<glm::ivec2> pixels;  // targets' (x, y), in targets' order
    // Record → primitive: batch b's records are slot records first_slot + k (k < slots) and
    // spill records spill_first + (k − slots).
    struct Piece {
        std::uint32_t batch, local;
        int primitive;
    };
    std::mutex mutex;
    std::vector<Piece> pieces;
    std::vector<std::array<std::uint32_t, 3>> batch_layout;  // first_slot, slots, spill_first
    std::vector<std::pair<std::uint32_t, PrimitiveRecord>> pending;  // (batch, record with local numbers)
    // Resolves `pieces` into records (after the geometry stage) and hands the primitives on.
    void resolve();
    int primitive_of(std::uint32_t record) const;
    std::vector<std::pair<std::uint32_t, int>> record_primitive;  // sorted by record
};

// ---- The policies ------------------------------------------------------------------------------

// The normal path: nothing is recorded, every hook compiles away.
struct NoTrace {
    static constexpr bool enabled = false;
};

// The geometry stage's hooks for one batch of a traced draw.
struct GeometryTracer {
    static constexpr bool enabled = true;
    DrawTrace* draw = nullptr;
    std::uint32_t batch = 0;
    std::vector<PrimitiveRecord> open;  // the current primitive's records, one per target it covers
    int primitive = -1;
    std::vector<DrawTrace::Piece> pieces;                          // this batch's, handed on at the end
    std::vector<std::pair<std::uint32_t, PrimitiveRecord>> done;
    ~GeometryTracer();

    // A primitive: which targets its unclipped triangle covers (2D homogeneous test).
    void begin(int prim, const glm::vec4 (&clip)[3], const float* const (&clip_distance)[3], int clip_distances,
               const RenderState& state);
    void rejected(std::uint32_t c0, std::uint32_t c1, std::uint32_t c2);
    void clipped(std::uint32_t c0, std::uint32_t c1, std::uint32_t c2);
    void culled(const WindowVertex (&w)[3], const RenderState& state);
    void binned(std::uint32_t local, const TriangleSetup& setup);
    void end(bool rasterized, bool culled);
    PrimitiveRecord& record_for(int target);
};

// The fragment stage's hooks: records fragments at the draw's target pixels.
struct FragmentTracer {
    static constexpr bool enabled = true;
    DrawTrace* draw = nullptr;
    const TriangleSetup* records = nullptr;  // the draw's record array, for record indices
};

}  // namespace rk
