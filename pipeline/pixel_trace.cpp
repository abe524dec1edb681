#include "pipeline/pixel_trace.h"

#include "pipeline/fragment_trace.h"
#include "raster/clip.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rk {

std::atomic<PixelTrace*>& active_pixel_trace() {
    static std::atomic<PixelTrace*> trace{nullptr};
    return trace;
}

PixelTraceScope::PixelTraceScope(PixelTrace& trace) {
    PixelTrace* expected = nullptr;
    if (!active_pixel_trace().compare_exchange_strong(expected, &trace))
        throw std::logic_error("PixelTraceScope: another pixel trace is active");
}
PixelTraceScope::~PixelTraceScope() { active_pixel_trace().store(nullptr); }

std::vector<int> PixelTrace::targets_of(const Framebuffer& fb) const {
    std::vector<int> out;
    if (fb.samples != 1) return out;
    const bool color = fb.color || fb.color8;
    for (std::size_t k = 0; k < targets_.size(); ++k) {
        const TraceTarget& t = targets_[k];
        if (t.width == fb.width() && t.height == fb.height() && t.depth_only == !color) out.push_back(int(k));
    }
    return out;
}

int PixelTrace::begin_pass(const Framebuffer& fb) {
    const std::lock_guard<std::mutex> lock(mutex_);
    PassRecord p;
    p.index = static_cast<int>(passes_.size());
    p.width = fb.width();
    p.height = fb.height();
    p.samples = fb.samples;
    p.color = fb.color != nullptr;
    p.color8 = fb.color8 != nullptr;
    p.srgb8 = fb.srgb8;
    p.depth = fb.depth != nullptr;
    p.targets = targets_of(fb);
    passes_.push_back(p);
    return p.index;
}

void PixelTrace::end_pass(int pass, const Framebuffer& fb) {
    const std::lock_guard<std::mutex> lock(mutex_);
    PassRecord& p = passes_.at(std::size_t(pass));
    p.final_color.clear();
    p.final_depth.clear();
    for (int k : p.targets) {
        const TraceTarget& t = targets_[std::size_t(k)];
        p.final_color.push_back(detail::traced_color(fb, t.x, t.y));
        p.final_depth.push_back(fb.depth ? fb.depth->at(t.x, t.y) : 1.0f);
    }
    p.finished = true;
}

int PixelTrace::begin_draw(int pass, std::string label, const RenderState& state, bool depth_only, int varyings) {
    const std::lock_guard<std::mutex> lock(mutex_);
    DrawRecord d;
    d.pass = pass;
    d.draw = static_cast<int>(std::count_if(draws_.begin(), draws_.end(), [&](const DrawRecord& r) { return r.pass == pass; }));
    d.label = std::move(label);
    d.state = state;
    d.depth_only = depth_only;
    d.varyings = varyings;
    draws_.push_back(std::move(d));
    return draws_.back().draw;
}

void PixelTrace::add(PrimitiveRecord r) {
    const std::lock_guard<std::mutex> lock(mutex_);
    primitives_.push_back(std::move(r));
}
void PixelTrace::add(FragmentRecord r) {
    const std::lock_guard<std::mutex> lock(mutex_);
    fragments_.push_back(std::move(r));
}
// Pass by pass, target by target; for one target of one pass the records arrived in draw order
// (a pixel lies in one tile, which runs its draws and triangles in submission order).
template <class R>
static std::vector<R> in_order(std::vector<R> v) {
    std::stable_sort(v.begin(), v.end(), [](const R& a, const R& b) {
        return a.pass != b.pass ? a.pass < b.pass : a.target < b.target;
    });
    return v;
}
std::vector<PrimitiveRecord> PixelTrace::primitives() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return in_order(primitives_);
}
std::vector<FragmentRecord> PixelTrace::fragments() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return in_order(fragments_);
}

// ---- A draw's records ----------------------------------------------------------------------------

namespace {
std::uint32_t record_of(const std::array<std::uint32_t, 3>& layout, std::uint32_t local) {
    return local < layout[1] ? layout[0] + local : layout[2] + (local - layout[1]);
}
}  // namespace

void DrawTrace::resolve() {
    record_primitive.clear();
    for (const Piece& p : pieces) record_primitive.emplace_back(record_of(batch_layout.at(p.batch), p.local), p.primitive);
    std::sort(record_primitive.begin(), record_primitive.end());
    std::vector<PrimitiveRecord> out;
    for (auto& [batch, r] : pending) {
        for (std::uint32_t& rec : r.records) rec = record_of(batch_layout.at(batch), rec);
        out.push_back(std::move(r));
    }
    std::sort(out.begin(), out.end(), [](const PrimitiveRecord& a, const PrimitiveRecord& b) {
        return a.target != b.target ? a.target < b.target : a.primitive < b.primitive;
    });
    for (PrimitiveRecord& r : out) trace->add(std::move(r));
    pending.clear();
}

int DrawTrace::primitive_of(std::uint32_t record) const {
    const auto it = std::lower_bound(record_primitive.begin(), record_primitive.end(),
                                     std::pair<std::uint32_t, int>(record, -1));
    return it != record_primitive.end() && it->first == record ? it->second : -1;
}

// ---- The geometry stage's hooks -------------------------------------------------------------------

namespace {

const char* const plane_names[6] = {"left (x >= -w)", "right (x <= w)",  "bottom (y >= -w)",
                                    "top (y <= w)",   "near (z >= -w)", "far (z <= w)"};

std::string plane_name(int bit) {
    if (bit < 6) return plane_names[bit];
    return "gl_ClipDistance[" + std::to_string(bit - 6) + "] >= 0";
}

std::string planes_of(std::uint32_t code) {
    std::string s;
    for (int bit = 0; bit < 6 + max_clip_distances; ++bit)
        if (code >> bit & 1u) s += (s.empty() ? "" : ", ") + plane_name(bit);
    return s;
}

}  // namespace

PrimitiveRecord& GeometryTracer::record_for(int target) {
    for (PrimitiveRecord& r : open)
        if (r.target == target) return r;
    PrimitiveRecord r;
    r.pass = draw->pass;
    r.draw = draw->draw;
    r.target = target;
    r.primitive = primitive;
    if (!open.empty()) r.clip = open.front().clip;
    open.push_back(r);
    return open.back();
}

void GeometryTracer::begin(int prim, const glm::vec4 (&clip)[3], const float* const (&clip_distance)[3],
                           int clip_distances, const RenderState& state) {
    open.clear();
    primitive = prim;
    const Viewport& vp = state.raster.viewport;
    // Columns (x, y, w) of the clip-space vertices; b = M⁻¹ (x_d, y_d, 1) are the unnormalized
    // barycentrics of the point that projects to (x_d, y_d): inside the triangle, in front of the
    // eye, iff all b_i ≥ 0 (2D homogeneous rasterization, Olano & Greer 1997).
    const glm::dmat3 m(glm::dvec3(clip[0].x, clip[0].y, clip[0].w), glm::dvec3(clip[1].x, clip[1].y, clip[1].w),
                       glm::dvec3(clip[2].x, clip[2].y, clip[2].w));
    const double det = glm::determinant(m);
    if (!(det != 0.0) || !std::isfinite(det)) return;
    const glm::dmat3 inv = glm::inverse(m);
    for (std::size_t k = 0; k < draw->pixels.size(); ++k) {
        const double xd = ((draw->pixels[k].x + 0.5) - (vp.x + 0.5 * vp.width)) * 2.0 / vp.width;
        const double yd = ((draw->pixels[k].y + 0.5) - (vp.y + 0.5 * vp.height)) * 2.0 / vp.height;
        const glm::dvec3 b = inv * glm::dvec3(xd, yd, 1.0);
        if (b.x < 0.0 || b.y < 0.0 || b.z < 0.0 || b.x + b.y + b.z <= 0.0) continue;
        const glm::dvec3 l = b / (b.x + b.y + b.z);
        PrimitiveRecord& r = record_for(draw->targets[k]);
        r.clip = {clip[0], clip[1], clip[2]};
        const glm::dvec4 p = l.x * glm::dvec4(clip[0]) + l.y * glm::dvec4(clip[1]) + l.z * glm::dvec4(clip[2]);
        // The first plane (in the clipper's order) that the point at the centre is outside of.
        const double d[6] = {p.x + p.w, p.w - p.x, p.y + p.w, p.w - p.y, p.z + p.w, p.w - p.z};
        for (int i = 0; i < 6 && r.removed_by.empty(); ++i)
            if (d[i] < 0.0 && !(i >= 4 && state.raster.depth_clamp)) r.removed_by = plane_name(i);
        for (int i = 0; i < clip_distances && r.removed_by.empty(); ++i) {
            const double cd = l.x * clip_distance[0][i] + l.y * clip_distance[1][i] + l.z * clip_distance[2][i];
            if (cd < 0.0) r.removed_by = plane_name(6 + i);
        }
    }
}

void GeometryTracer::rejected(std::uint32_t c0, std::uint32_t c1, std::uint32_t c2) {
    for (PrimitiveRecord& r : open) {
        r.outcome = "rejected";
        r.detail = (c0 | c1 | c2) & outcode_invalid ? "a vertex position or clip distance is NaN or infinite"
                                                    : "all three vertices outside " + planes_of(c0 & c1 & c2);
    }
    end(false, false);
}

void GeometryTracer::clipped(std::uint32_t c0, std::uint32_t c1, std::uint32_t c2) {
    for (PrimitiveRecord& r : open) {
        r.clipped = true;
        r.clipped_by = planes_of(c0 | c1 | c2);
    }
}

void GeometryTracer::culled(const WindowVertex (&w)[3], const RenderState& state) {
    const double area = (double(w[1].x) - w[0].x) * (double(w[2].y) - w[0].y) -
                        (double(w[2].x) - w[0].x) * (double(w[1].y) - w[0].y);
    const bool ccw = area > 0.0;
    const bool front = ccw == (state.raster.front_face == FrontFace::ccw);
    const char* cull = state.raster.cull == CullFace::back    ? "GL_BACK"
                       : state.raster.cull == CullFace::front ? "GL_FRONT"
                                                              : "GL_FRONT_AND_BACK";
    for (PrimitiveRecord& r : open)
        r.detail = std::string(front ? "front-facing" : "back-facing") + " (" + (ccw ? "counter-clockwise" : "clockwise") +
                   " in window space, glFrontFace(" + (state.raster.front_face == FrontFace::ccw ? "GL_CCW" : "GL_CW") +
                   ")), glCullFace(" + cull + ")";
}

void GeometryTracer::binned(std::uint32_t local, const TriangleSetup& setup) {
    const PixelRect b = setup.bounds;
    for (std::size_t k = 0; k < draw->pixels.size(); ++k) {
        const glm::ivec2 p = draw->pixels[k];
        if (p.x < b.x0 || p.y < b.y0 || p.x >= b.x1 || p.y >= b.y1) continue;
        bool inside = true;
        for (const EdgeFunction& e : setup.edge) inside = inside && e.at(p.x, p.y) >= 0;
        if (!inside) continue;
        PrimitiveRecord& r = record_for(draw->targets[k]);
        r.covers_centre = true;
        r.records.push_back(local);
        pieces.push_back({batch, local, primitive});
    }
}

void GeometryTracer::end(bool rasterized, bool culled_) {
    for (PrimitiveRecord& r : open) {
        if (r.outcome.empty())
            r.outcome = rasterized ? (r.covers_centre ? "rasterized" : "rasterized, centre not covered (fill rule)")
                        : culled_  ? "culled"
                                   : (r.clipped && !r.removed_by.empty() ? "clipped away" : "no pixel centre covered");
        done.emplace_back(batch, std::move(r));
    }
    open.clear();
}

GeometryTracer::~GeometryTracer() {
    const std::lock_guard<std::mutex> lock(draw->mutex);
    draw->pieces.insert(draw->pieces.end(), pieces.begin(), pieces.end());
    for (auto& d : done) draw->pending.push_back(std::move(d));
}

}  // namespace rk
