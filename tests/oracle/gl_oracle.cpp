// The OpenGL oracle (see gl_oracle.h): a headless OpenGL 4.5 core context on Mesa's EGL
// surfaceless platform, one framebuffer object per target size and format, and programs built
// from gl_oracle_shaders.cpp. Every piece of GlDraw state is set before every draw, so draws
// never see state left by an earlier draw or by sample().
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include "oracle/gl_oracle.h"
#include "oracle/gl_oracle_shaders.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace rk::oracle {
namespace {

// GlVertex is uploaded as is; its layout is the vertex format of the draw VAO.
static_assert(sizeof(GlVertex) == 80, "GlVertex must be 4 vec4 + float[8], tightly packed");

std::string hex(unsigned value) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04X", value);
    return buf;
}

const char* egl_error_name(EGLint error) {
    switch (error) {
        case EGL_SUCCESS: return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
        case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
        case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
        default: return "unknown EGL error";
    }
}

const char* gl_error_name(GLenum error) {
    switch (error) {
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
        case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
        default: return "unknown GL error";
    }
}

// "GL oracle: <call> failed: <EGL error> (0x....)<hint>", with eglGetError read right away.
[[noreturn]] void throw_egl(const std::string& call, const std::string& hint = "") {
    const EGLint error = eglGetError();
    throw std::runtime_error("GL oracle: " + call + " failed: " + egl_error_name(error) + " (" +
                             hex(static_cast<unsigned>(error)) + ")" + (hint.empty() ? "" : "; " + hint));
}

bool has_extension(const char* list, const std::string& name) {
    if (!list) return false;
    const std::string s = std::string(" ") + list + " ";
    return s.find(" " + name + " ") != std::string::npos;
}

void set_enabled(GLenum cap, bool on) {
    if (on) glEnable(cap);
    else glDisable(cap);
}

bool is_src1_factor(unsigned factor) {
    return factor == GL_SRC1_COLOR || factor == GL_ONE_MINUS_SRC1_COLOR || factor == GL_SRC1_ALPHA ||
           factor == GL_ONE_MINUS_SRC1_ALPHA;
}

enum class ColorFormat { rgba32f, rgba8, srgb8 };

GLenum internal_format(ColorFormat format) {
    switch (format) {
        case ColorFormat::rgba32f: return GL_RGBA32F;
        case ColorFormat::rgba8: return GL_RGBA8;
        case ColorFormat::srgb8: return GL_SRGB8_ALPHA8;
    }
    return GL_NONE;
}

const char* format_name(ColorFormat format) {
    switch (format) {
        case ColorFormat::rgba32f: return "GL_RGBA32F";
        case ColorFormat::rgba8: return "GL_RGBA8";
        case ColorFormat::srgb8: return "GL_SRGB8_ALPHA8";
    }
    return "?";
}

// A framebuffer object with one colour and one GL_DEPTH_COMPONENT32F renderbuffer.
struct RenderTarget {
    int width = 0, height = 0;
    ColorFormat format = ColorFormat::rgba32f;
    GLuint fbo = 0, color = 0, depth = 0;
    GLuint extra[3] = {0, 0, 0};  // GL_RGBA32F at GL_COLOR_ATTACHMENT1..3
};

// One sample() lookup as the fragment shader's std430 `struct Lookup` lays it out
// (GL 4.5 §7.6.2.2: vec2 aligned to 8, the struct to its largest member, stride 48).
struct LookupRecord {
    float uv[2];
    float lod;
    int32_t kind;  // 0 textureLod, 1 textureGrad, 2 textureProjLod, 3 shadow
    float dPdx[2];
    float dPdy[2];
    float q;
    float ref;
    float pad[2];
};
static_assert(sizeof(LookupRecord) == 48, "LookupRecord must match the std430 struct Lookup");

// Targets kept alive for reuse; beyond this many the least recently used one is deleted.
constexpr size_t max_cached_targets = 8;
// sample() lays its fragments out in rows of this many.
constexpr int sample_row_width = 256;

}  // namespace

struct GlOracle::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    std::mutex mutex;  // one caller at a time owns the context
    std::string renderer;
    // glPolygonOffsetClamp (GL 4.6 / ARB_polygon_offset_clamp) or glPolygonOffsetClampEXT
    // (EXT_polygon_offset_clamp), whichever the context exposes; null if neither.
    PFNGLPOLYGONOFFSETCLAMPPROC polygon_offset_clamp = nullptr;
    GLint max_renderbuffer_size = 0;
    GLuint vao = 0;        // GlVertex attributes 0..4 from vbo
    GLuint empty_vao = 0;  // no attributes: sample()'s gl_VertexID triangle
    GLuint vbo = 0, ssbo = 0;
    std::vector<RenderTarget> targets;  // least recently used first
    std::map<std::string, GLuint> programs;
    std::vector<std::string> debug_errors;  // filled by the KHR_debug callback, drained by check()

    void create_context();
    void destroy();
    void check(const std::string& where);
    GLuint compile(GLenum stage, const std::string& source, const std::string& what);
    GLuint program(const std::string& key, const std::string& vertex, const std::string& fragment);
    GLuint draw_program(const GlDraw& draw);
    RenderTarget& target(int width, int height, ColorFormat format);
    void apply_draw_state(const GlDraw& draw, const RenderTarget& target);
    void validate(const GlDraw& draw, size_t index) const;
    void read_back(const RenderTarget& target, int extra_draw_buffers, GlFrame& frame);
    void clear_and_draw(const GlFrameSpec& spec, const std::vector<GlDraw>& draws, const RenderTarget& target);
    void upload_texture(GLuint texture, const GlTexture& tex);
};

namespace {

// Errors and undefined behaviour reported through KHR_debug (GL 4.5 §20) are queued and turned
// into an exception by Impl::check(); throwing through the driver's stack would be unsafe.
void APIENTRY on_debug_message(GLenum, GLenum type, GLuint, GLenum, GLsizei length, const GLchar* message,
                               const void* user) {
    if (type != GL_DEBUG_TYPE_ERROR && type != GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR) return;
    auto* errors = static_cast<std::vector<std::string>*>(const_cast<void*>(user));
    errors->emplace_back(message, length >= 0 ? static_cast<size_t>(length) : std::strlen(message));
}

// Holds the oracle's mutex and makes its context current on the calling thread for the scope,
// releasing it afterwards so another thread may use the oracle next (EGL 1.5 §3.7.3: a context
// is current to at most one thread).
class CurrentContext {
public:
    CurrentContext(std::mutex& mutex, EGLDisplay display, EGLContext context)
        : lock_(mutex), display_(display) {
        if (eglGetCurrentContext() == context) return;
        if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
            throw_egl("eglMakeCurrent(EGL_NO_SURFACE)");
        made_current_ = true;
    }
    ~CurrentContext() {
        if (made_current_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    CurrentContext(const CurrentContext&) = delete;
    CurrentContext& operator=(const CurrentContext&) = delete;

private:
    std::lock_guard<std::mutex> lock_;
    EGLDisplay display_;
    bool made_current_ = false;
};

// Keeps Mesa's GL driver mapped until the process ends. libEGL_mesa dlopens it for the display
// and dlcloses it again at exit; the driver leaves two 56-byte blocks behind, and once it is
// unmapped LeakSanitizer can no longer name the module they came from ("<unknown module>"), so
// tests/sanitizers/lsan.supp could not suppress exactly them. dlopen with RTLD_NODELETE on the
// same file marks it never to be unloaded; nothing else changes (the driver is loaded anyway).
void keep_gl_driver_loaded() {
    static const bool done = [] {
        for (const char* path : {"/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so", "/usr/lib/dri/swrast_dri.so"})
            if (dlopen(path, RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE)) return true;
        return false;
    }();
    (void)done;
}

}  // namespace

void GlOracle::Impl::create_context() {
    keep_gl_driver_loaded();
    const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client_extensions, "EGL_MESA_platform_surfaceless"))
        throw std::runtime_error(
            "GL oracle: EGL client extension EGL_MESA_platform_surfaceless is not available (EGL client "
            "extensions: " + std::string(client_extensions && *client_extensions ? client_extensions : "none") +
            "); is libegl-mesa0 / libgl1-mesa-dri installed?");
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display)
        throw std::runtime_error(
            "GL oracle: eglGetProcAddress(\"eglGetPlatformDisplayEXT\") returned null; is libegl-mesa0 "
            "installed (EGL_EXT_platform_base)?");
    display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY)
        throw_egl("eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)",
                  "is libegl-mesa0 / libgl1-mesa-dri installed?");
    EGLint egl_major = 0, egl_minor = 0;
    if (!eglInitialize(display, &egl_major, &egl_minor))
        throw_egl("eglInitialize(surfaceless display)",
                  "is libgl1-mesa-dri installed (Mesa needs swrast_dri.so for llvmpipe)?");
    if (!has_extension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context") &&
        !has_extension(eglQueryString(display, EGL_EXTENSIONS), "EGL_MESA_configless_context"))
        throw std::runtime_error(
            "GL oracle: the surfaceless EGL display offers neither EGL_KHR_no_config_context nor "
            "EGL_MESA_configless_context, so no context without a config can be created");
    if (!eglBindAPI(EGL_OPENGL_API)) throw_egl("eglBindAPI(EGL_OPENGL_API)", "the EGL build lacks desktop GL");
    // A debug context makes KHR_debug report every error with a message (GL 4.5 §20.2); if the
    // driver refuses one, fall back to a plain context and glGetError alone.
    const EGLint debug_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE, EGL_NONE};
    const EGLint plain_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
    context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, debug_attribs);
    if (context == EGL_NO_CONTEXT) context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, plain_attribs);
    if (context == EGL_NO_CONTEXT)
        throw_egl("eglCreateContext(EGL_NO_CONFIG_KHR, OpenGL 4.5 core)",
                  "the driver offers no OpenGL 4.5 core profile (llvmpipe in Mesa >= 20 does)");
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
        throw_egl("eglMakeCurrent(EGL_NO_SURFACE, EGL_NO_SURFACE)", "surfaceless contexts need EGL_KHR_surfaceless_context");

    GLint gl_major = 0, gl_minor = 0, profile = 0, flags = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &gl_major);
    glGetIntegerv(GL_MINOR_VERSION, &gl_minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    if (gl_major * 10 + gl_minor < 45 || !(profile & GL_CONTEXT_CORE_PROFILE_BIT))
        throw std::runtime_error("GL oracle: asked for OpenGL 4.5 core, got " +
                                 std::to_string(gl_major) + "." + std::to_string(gl_minor) + " (" +
                                 reinterpret_cast<const char*>(glGetString(GL_VERSION)) + ")");
    renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));

    if (flags & GL_CONTEXT_FLAG_DEBUG_BIT) {
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // report inside the call that caused it
        glDebugMessageCallback(on_debug_message, &debug_errors);
    }

    // GL_ARB_polygon_offset_clamp (core in 4.6) names the entry point glPolygonOffsetClamp;
    // GL_EXT_polygon_offset_clamp names it glPolygonOffsetClampEXT. Mesa's eglGetProcAddress
    // returns a stub for any name, so the extension list decides, not the pointer.
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    bool arb_clamp = gl_major * 10 + gl_minor >= 46, ext_clamp = false;
    for (GLint i = 0; i < count; ++i) {
        const std::string name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
        arb_clamp = arb_clamp || name == "GL_ARB_polygon_offset_clamp";
        ext_clamp = ext_clamp || name == "GL_EXT_polygon_offset_clamp";
    }
    if (arb_clamp)
        polygon_offset_clamp =
            reinterpret_cast<PFNGLPOLYGONOFFSETCLAMPPROC>(eglGetProcAddress("glPolygonOffsetClamp"));
    else if (ext_clamp)
        polygon_offset_clamp =
            reinterpret_cast<PFNGLPOLYGONOFFSETCLAMPPROC>(eglGetProcAddress("glPolygonOffsetClampEXT"));

    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer_size);
    glGenVertexArrays(1, &vao);  // core profile draws need a bound VAO (GL 4.5 §10.3.1)
    glGenVertexArrays(1, &empty_vao);
    glGenBuffers(1, &vbo);
    glGenBuffers(1, &ssbo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    // Vertex format = GlVertex (GL 4.5 §10.3.2); attributes 3 and 4 carry clip_distance[0..7].
    const GLsizei stride = sizeof(GlVertex);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(GlVertex, position)));
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(GlVertex, color0)));
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(GlVertex, color1)));
    glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(GlVertex, clip_distance)));
    glVertexAttribPointer(4, 4, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(offsetof(GlVertex, clip_distance) + 4 * sizeof(float)));
    for (GLuint i = 0; i < 5; ++i) glEnableVertexAttribArray(i);
    // Tight rows for uploads and readbacks (GL 4.5 §8.4.4.1, §18.2).
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    check("context creation");
}

void GlOracle::Impl::destroy() {
    if (display == EGL_NO_DISPLAY) return;
    if (context != EGL_NO_CONTEXT && eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        for (auto& t : targets) {
            glDeleteFramebuffers(1, &t.fbo);
            glDeleteRenderbuffers(1, &t.color);
            glDeleteRenderbuffers(1, &t.depth);
            glDeleteRenderbuffers(3, t.extra);
        }
        for (auto& [key, p] : programs) glDeleteProgram(p);
        glDeleteBuffers(1, &vbo);
        glDeleteBuffers(1, &ssbo);
        glDeleteVertexArrays(1, &vao);
        glDeleteVertexArrays(1, &empty_vao);
        glFinish();
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    eglTerminate(display);
    display = EGL_NO_DISPLAY;
    context = EGL_NO_CONTEXT;
}

void GlOracle::Impl::check(const std::string& where) {
    std::string errors;
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError())
        errors += std::string(errors.empty() ? "" : ", ") + gl_error_name(e) + " (" + hex(e) + ")";
    for (const auto& m : debug_errors) errors += std::string(errors.empty() ? "" : "; ") + "debug: " + m;
    debug_errors.clear();
    if (!errors.empty()) throw std::runtime_error("GL oracle: GL error in " + where + ": " + errors);
}

GLuint GlOracle::Impl::compile(GLenum stage, const std::string& source, const std::string& what) {
    const GLuint shader = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0, length = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        glDeleteShader(shader);
        debug_errors.clear();  // the compile failure is reported here, with the log
        throw std::runtime_error("GL oracle: compiling the " + what + " failed:\n" + log.c_str() +
                                 "\n--- source ---\n" + source);
    }
    return shader;
}

GLuint GlOracle::Impl::program(const std::string& key, const std::string& vertex, const std::string& fragment) {
    if (auto it = programs.find(key); it != programs.end()) return it->second;
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex, "vertex shader");
    GLuint fs = 0;
    try {
        fs = compile(GL_FRAGMENT_SHADER, fragment, "fragment shader");
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    const GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);  // flagged; freed with the program
    glDeleteShader(fs);
    GLint ok = 0, length = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        glGetProgramiv(p, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
        glGetProgramInfoLog(p, length, nullptr, log.data());
        glDeleteProgram(p);
        debug_errors.clear();
        throw std::runtime_error("GL oracle: linking failed:\n" + std::string(log.c_str()) +
                                 "\n--- vertex shader ---\n" + vertex + "\n--- fragment shader ---\n" + fragment);
    }
    check("building program " + key.substr(0, 40));
    programs.emplace(key, p);
    return p;
}

GLuint GlOracle::Impl::draw_program(const GlDraw& draw) {
    const std::string key = std::string("draw|") + detail::interpolation_qualifier(draw.interpolation) + "|" +
                            std::to_string(draw.clip_distances) + "|" + (draw.dual_source ? "dual" : "single") +
                            "|" + draw.fragment_source;
    if (auto it = programs.find(key); it != programs.end()) return it->second;
    const std::string vertex = detail::draw_vertex_shader(draw.interpolation, draw.clip_distances);
    if (draw.fragment_source.empty())
        return program(key, vertex, detail::draw_fragment_shader(draw.interpolation, draw.dual_source));
    try {
        return program(key, vertex, detail::custom_fragment_shader(draw.interpolation, draw.fragment_source));
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(std::string(e.what()) +
                                 "\n(note: the oracle itself declares `in vec4 v_color0; in vec4 v_color1;` "
                                 "after #version; a custom fragment_source must not redeclare them)");
    }
}

RenderTarget& GlOracle::Impl::target(int width, int height, ColorFormat format) {
    for (size_t i = 0; i < targets.size(); ++i) {
        if (targets[i].width == width && targets[i].height == height && targets[i].format == format) {
            std::rotate(targets.begin() + static_cast<std::ptrdiff_t>(i),
                        targets.begin() + static_cast<std::ptrdiff_t>(i) + 1, targets.end());
            return targets.back();
        }
    }
    if (targets.size() >= max_cached_targets) {
        RenderTarget& old = targets.front();
        glDeleteFramebuffers(1, &old.fbo);
        glDeleteRenderbuffers(1, &old.color);
        glDeleteRenderbuffers(1, &old.depth);
        glDeleteRenderbuffers(3, old.extra);
        targets.erase(targets.begin());
    }
    RenderTarget t;
    t.width = width;
    t.height = height;
    t.format = format;
    glGenFramebuffers(1, &t.fbo);
    glGenRenderbuffers(1, &t.color);
    glGenRenderbuffers(1, &t.depth);
    glBindRenderbuffer(GL_RENDERBUFFER, t.color);
    glRenderbufferStorage(GL_RENDERBUFFER, internal_format(format), width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, t.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
    glGenRenderbuffers(3, t.extra);
    for (GLenum i = 0; i < 3; ++i) {
        glBindRenderbuffer(GL_RENDERBUFFER, t.extra[i]);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1 + i, GL_RENDERBUFFER, t.extra[i]);
    }
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        glDeleteFramebuffers(1, &t.fbo);
        glDeleteRenderbuffers(1, &t.color);
        glDeleteRenderbuffers(1, &t.depth);
        glDeleteRenderbuffers(3, t.extra);
        throw std::runtime_error("GL oracle: framebuffer " + std::to_string(width) + "x" + std::to_string(height) +
                                 " " + format_name(format) + " + GL_DEPTH_COMPONENT32F is incomplete (status " +
                                 hex(status) + ")");
    }
    check("creating the framebuffer");
    targets.push_back(t);
    return targets.back();
}

void GlOracle::Impl::validate(const GlDraw& d, size_t index) const {
    const std::string where = "GL oracle: draw " + std::to_string(index) + ": ";
    if (d.primitive != GL_TRIANGLES && d.primitive != GL_LINES && d.primitive != GL_POINTS)
        throw std::invalid_argument(where + "primitive must be GL_TRIANGLES, GL_LINES or GL_POINTS");
    const std::size_t per = d.primitive == GL_TRIANGLES ? 3 : d.primitive == GL_LINES ? 2 : 1;
    if (d.vertices.size() % per != 0)
        throw std::invalid_argument(where + "the primitive needs a multiple of " + std::to_string(per) +
                                    " vertices, got " + std::to_string(d.vertices.size()));
    if (d.clip_distances < 0 || d.clip_distances > 8)
        throw std::invalid_argument(where + "clip_distances must be in [0, 8], got " + std::to_string(d.clip_distances));
    if (d.scissor && (d.scissor_box[2] < 0 || d.scissor_box[3] < 0))
        throw std::invalid_argument(where + "scissor_box width/height must not be negative");
    if (d.polygon_offset && d.offset_clamp != 0.0f && !polygon_offset_clamp)
        throw std::runtime_error(where + "offset_clamp != 0 needs glPolygonOffsetClamp, but the context has neither "
                                         "GL_ARB_polygon_offset_clamp nor GL_EXT_polygon_offset_clamp");
    // GL 4.5 §17.3.6.2: SRC1 factors read the fragment shader's index-1 output; without one the
    // result is undefined, so this is a caller error rather than something to compare against.
    const bool src1 = is_src1_factor(d.src_rgb) || is_src1_factor(d.dst_rgb) || is_src1_factor(d.src_alpha) ||
                      is_src1_factor(d.dst_alpha);
    if (d.blend && src1 && !d.dual_source)
        throw std::invalid_argument(where + "a GL_*SRC1_* blend factor needs dual_source = true");
}

void GlOracle::Impl::apply_draw_state(const GlDraw& d, const RenderTarget& t) {
    // GL 4.5 §13.6.1 viewport, §13.6.1 depth range, §14.6.5 polygon offset, §14.6.1 culling,
    // §13.5 clip distances, §17.3.2 scissor, §13.4 provoking vertex, §17.3.6 blending, §17.4.2 masks.
    if (d.viewport[2] < 0 || d.viewport[3] < 0) glViewport(0, 0, t.width, t.height);
    else glViewport(d.viewport[0], d.viewport[1], d.viewport[2], d.viewport[3]);
    glDepthRange(d.depth_range[0], d.depth_range[1]);
    set_enabled(GL_DEPTH_TEST, d.depth_test);
    glDepthFunc(d.depth_func);
    glDepthMask(d.depth_write ? GL_TRUE : GL_FALSE);
    set_enabled(GL_DEPTH_CLAMP, d.depth_clamp);
    set_enabled(GL_CULL_FACE, d.cull);
    glCullFace(d.cull_face);
    glFrontFace(d.front_face);
    set_enabled(GL_POLYGON_OFFSET_FILL, d.polygon_offset);
    // glPolygonOffsetClamp with clamp 0 is exactly glPolygonOffset (ARB_polygon_offset_clamp).
    if (polygon_offset_clamp) polygon_offset_clamp(d.offset_factor, d.offset_units, d.offset_clamp);
    else glPolygonOffset(d.offset_factor, d.offset_units);
    for (int i = 0; i < 8; ++i) set_enabled(GL_CLIP_DISTANCE0 + static_cast<GLenum>(i), i < d.clip_distances);
    set_enabled(GL_SCISSOR_TEST, d.scissor);
    if (d.scissor) glScissor(d.scissor_box[0], d.scissor_box[1], d.scissor_box[2], d.scissor_box[3]);
    else glScissor(0, 0, t.width, t.height);
    glProvokingVertex(d.provoking_first ? GL_FIRST_VERTEX_CONVENTION : GL_LAST_VERTEX_CONVENTION);
    set_enabled(GL_BLEND, d.blend);
    glBlendEquationSeparate(d.equation_rgb, d.equation_alpha);
    glBlendFuncSeparate(d.src_rgb, d.dst_rgb, d.src_alpha, d.dst_alpha);
    glBlendColor(d.blend_color[0], d.blend_color[1], d.blend_color[2], d.blend_color[3]);
    glColorMaski(0, d.color_mask[0], d.color_mask[1], d.color_mask[2], d.color_mask[3]);
    for (GLuint i = 0; i < 3; ++i) {
        const bool* m = d.extra_color_mask[i];
        glColorMaski(1 + i, m[0], m[1], m[2], m[3]);
    }
    // GL 4.5 §17.3.9: linear -> sRGB encoding on write (and blending in linear) for sRGB targets.
    set_enabled(GL_FRAMEBUFFER_SRGB, t.format == ColorFormat::srgb8);
}

void GlOracle::Impl::read_back(const RenderTarget& t, int extra_draw_buffers, GlFrame& frame) {
    const size_t n = static_cast<size_t>(t.width) * static_cast<size_t>(t.height);
    frame.width = t.width;
    frame.height = t.height;
    frame.color.assign(n, glm::vec4(0.0f));
    frame.depth.assign(n, 0.0f);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, t.fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    // ReadPixels does no sRGB decoding when FRAMEBUFFER_SRGB is off, so an sRGB target reads
    // back its stored (encoded) bytes like an RGBA8 one.
    glDisable(GL_FRAMEBUFFER_SRGB);
    if (t.format == ColorFormat::rgba32f) {
        glReadPixels(0, 0, t.width, t.height, GL_RGBA, GL_FLOAT, frame.color.data());
    } else {
        // The stored bytes b, returned as b / 255.0f (correctly rounded): unorm8's value
        // (GL 4.5 §2.3.5.1), without depending on how the driver converts unorm to float.
        std::vector<unsigned char> bytes(n * 4);
        glReadPixels(0, 0, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
        for (size_t i = 0; i < n; ++i)
            for (int c = 0; c < 4; ++c) frame.color[i][c] = static_cast<float>(bytes[i * 4 + c]) / 255.0f;
    }
    glReadPixels(0, 0, t.width, t.height, GL_DEPTH_COMPONENT, GL_FLOAT, frame.depth.data());
    for (int i = 0; i < extra_draw_buffers; ++i) {
        frame.extra_color[i].assign(n, glm::vec4(0.0f));
        glReadBuffer(GL_COLOR_ATTACHMENT1 + static_cast<GLenum>(i));
        glReadPixels(0, 0, t.width, t.height, GL_RGBA, GL_FLOAT, frame.extra_color[i].data());
    }
    check("glReadPixels");
}

void GlOracle::Impl::upload_texture(GLuint texture, const GlTexture& tex) {
    if (tex.levels.empty() || tex.width < 1 || tex.height < 1)
        throw std::invalid_argument("GL oracle: GlTexture needs width, height >= 1 and at least one level");
    if (tex.compare && tex.format != TexelFormat::depth32f)
        throw std::invalid_argument("GL oracle: GlTexture::compare needs TexelFormat::depth32f");
    int full_chain = 1;
    for (int m = std::max(tex.width, tex.height); m > 1; m /= 2) ++full_chain;
    if (static_cast<int>(tex.levels.size()) > full_chain)
        throw std::invalid_argument("GL oracle: GlTexture has " + std::to_string(tex.levels.size()) +
                                    " levels, a " + std::to_string(tex.width) + "x" + std::to_string(tex.height) +
                                    " texture has at most " + std::to_string(full_chain));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture);
    GLenum internal = GL_RGBA32F, format = GL_RGBA;
    if (tex.format == TexelFormat::r32f) internal = GL_R32F, format = GL_RED;
    if (tex.format == TexelFormat::depth32f) internal = GL_DEPTH_COMPONENT32F, format = GL_DEPTH_COMPONENT;
    std::vector<float> single;
    for (size_t level = 0; level < tex.levels.size(); ++level) {
        // GL 4.5 §8.14.3: level l is max(1, floor(w / 2^l)) by max(1, floor(h / 2^l)).
        const int w = std::max(1, tex.width >> level), h = std::max(1, tex.height >> level);
        const auto& texels = tex.levels[level];
        if (texels.size() != static_cast<size_t>(w) * static_cast<size_t>(h))
            throw std::invalid_argument("GL oracle: GlTexture level " + std::to_string(level) + " must hold " +
                                        std::to_string(w) + "x" + std::to_string(h) + " texels, has " +
                                        std::to_string(texels.size()));
        const void* data = texels.data();
        if (format != GL_RGBA) {
            single.resize(texels.size());
            for (size_t i = 0; i < texels.size(); ++i) single[i] = texels[i].r;
            data = single.data();
        }
        glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(level), static_cast<GLint>(internal), w, h, 0, format,
                     GL_FLOAT, data);
    }
    // Base/max level bound the mip chain to the given levels, so the texture is complete for any
    // min filter (GL 4.5 §8.17) with exactly the levels supplied.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(tex.levels.size()) - 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, static_cast<GLint>(tex.wrap_s));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, static_cast<GLint>(tex.wrap_t));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(tex.min_filter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(tex.mag_filter));
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, &tex.border_color[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, tex.compare ? GL_COMPARE_REF_TO_TEXTURE : GL_NONE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, static_cast<GLint>(tex.compare_func));
    check("uploading the texture");
}

// ---------------------------------------------------------------- GlOracle

GlOracle& GlOracle::instance() {
    // A throwing constructor leaves the static uninitialised, so a later call tries again and
    // every caller gets the same precise message.
    static GlOracle oracle;
    return oracle;
}

GlOracle::GlOracle() : impl_(new Impl) {
    try {
        impl_->create_context();
        eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    } catch (...) {
        impl_->destroy();
        delete impl_;
        throw;
    }
}

GlOracle::~GlOracle() {
    impl_->destroy();
    delete impl_;
}

std::string GlOracle::renderer() const { return impl_->renderer; }

// Clears the bound target `t` as the frame says, then executes the draws into it.
void GlOracle::Impl::clear_and_draw(const GlFrameSpec& spec, const std::vector<GlDraw>& draws, const RenderTarget& t) {
    const GLenum draw_buffers[4] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                                    GL_COLOR_ATTACHMENT3};
    glDrawBuffers(1 + spec.extra_draw_buffers, draw_buffers);

    // GL 4.5 §17.4.3: Clear obeys the pixel ownership, scissor and the write masks (and sRGB
    // encoding), so put them in the state that clears everything, as written.
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    set_enabled(GL_FRAMEBUFFER_SRGB, t.format == ColorFormat::srgb8);
    glClearColor(spec.clear_color.r, spec.clear_color.g, spec.clear_color.b, spec.clear_color.a);
    glClearDepth(spec.clear_depth);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < spec.extra_draw_buffers; ++i)
        glClearBufferfv(GL_COLOR, 1 + i, &spec.extra_clear_color[i][0]);
    check("glClear");

    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    for (size_t i = 0; i < draws.size(); ++i) {
        const GlDraw& d = draws[i];
        const GLuint p = draw_program(d);
        apply_draw_state(d, t);
        check("setting the state of draw " + std::to_string(i));
        if (d.vertices.empty()) continue;
        glUseProgram(p);
        // The draw's own texture (GlDraw::texture) on unit 0, deleted right after the draw.
        GLuint tex = 0;
        struct TextureGuard {
            GLuint& t;
            ~TextureGuard() {
                if (t) glDeleteTextures(1, &t);
            }
        } guard{tex};
        if (d.texture) {
            glGenTextures(1, &tex);
            upload_texture(tex, *d.texture);
        }
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(d.vertices.size() * sizeof(GlVertex)),
                     d.vertices.data(), GL_STREAM_DRAW);
        glDrawArrays(static_cast<GLenum>(d.primitive), 0, static_cast<GLsizei>(d.vertices.size()));
        check("draw " + std::to_string(i));
    }
}

GlFrame GlOracle::render(const GlFrameSpec& spec, const std::vector<GlDraw>& draws) {
    if (spec.unorm8 && spec.srgb8) throw std::invalid_argument("GL oracle: GlFrameSpec: unorm8 and srgb8 are exclusive");
    if (spec.extra_draw_buffers < 0 || spec.extra_draw_buffers > 3)
        throw std::invalid_argument("GL oracle: GlFrameSpec: extra_draw_buffers must be in [0, 3]");
    for (size_t i = 0; i < draws.size(); ++i) impl_->validate(draws[i], i);
    CurrentContext current(impl_->mutex, impl_->display, impl_->context);
    Impl& gl = *impl_;
    if (spec.width < 1 || spec.height < 1 || spec.width > gl.max_renderbuffer_size ||
        spec.height > gl.max_renderbuffer_size)
        throw std::invalid_argument("GL oracle: target " + std::to_string(spec.width) + "x" +
                                    std::to_string(spec.height) + " outside [1, " +
                                    std::to_string(gl.max_renderbuffer_size) + "]");
    gl.check("render() entry");
    const ColorFormat format = spec.unorm8 ? ColorFormat::rgba8 : spec.srgb8 ? ColorFormat::srgb8 : ColorFormat::rgba32f;
    const RenderTarget& t = gl.target(spec.width, spec.height, format);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    gl.clear_and_draw(spec, draws, t);
    glFinish();
    GlFrame frame;
    gl.read_back(t, spec.extra_draw_buffers, frame);
    return frame;
}

std::vector<int> GlOracle::sample_counts(const GlFrameSpec& spec) {
    CurrentContext current(impl_->mutex, impl_->display, impl_->context);
    const ColorFormat format = spec.unorm8 ? ColorFormat::rgba8 : spec.srgb8 ? ColorFormat::srgb8 : ColorFormat::rgba32f;
    GLint n = 0;
    glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, internal_format(format), GL_NUM_SAMPLE_COUNTS, 1, &n);
    std::vector<GLint> counts(static_cast<size_t>(std::max(n, 0)));
    if (n > 0) glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, internal_format(format), GL_SAMPLES, n, counts.data());
    impl_->check("glGetInternalformativ(GL_SAMPLES)");
    return std::vector<int>(counts.begin(), counts.end());
}

namespace {

// Reads sample u_sample of the multisample colour and depth textures into draw buffers 0 and 1
// of a single-sample RGBA32F target, one fragment per pixel (a full-screen triangle). RGBA8
// colour is written as its byte value (texelFetch returns b / 255 as some float; rounding
// ·255 recovers b exactly), so the readback does not depend on the driver's unorm conversion.
constexpr const char* sample_fetch_vs = R"(#version 450 core
void main() {
    const vec2 p[3] = vec2[3](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
    gl_Position = vec4(p[gl_VertexID], 0.0, 1.0);
}
)";
constexpr const char* sample_fetch_fs = R"(#version 450 core
layout(binding = 0) uniform sampler2DMS u_color;
layout(binding = 1) uniform sampler2DMS u_depth;
uniform int u_sample;
uniform bool u_bytes;
layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_depth;
void main() {
    const ivec2 p = ivec2(gl_FragCoord.xy);
    const vec4 c = texelFetch(u_color, p, u_sample);
    o_color = u_bytes ? round(c * 255.0) : c;
    o_depth = vec4(texelFetch(u_depth, p, u_sample).r);
}
)";

}  // namespace

GlMultisampleFrame GlOracle::render_multisample(const GlFrameSpec& spec, int samples,
                                                const std::vector<GlDraw>& draws) {
    if (spec.srgb8) throw std::invalid_argument("GL oracle: render_multisample: sRGB targets are not read back");
    if (spec.extra_draw_buffers != 0)
        throw std::invalid_argument("GL oracle: render_multisample: no extra draw buffers");
    if (samples < 1) throw std::invalid_argument("GL oracle: render_multisample: samples must be >= 1");
    for (size_t i = 0; i < draws.size(); ++i) impl_->validate(draws[i], i);
    CurrentContext current(impl_->mutex, impl_->display, impl_->context);
    Impl& gl = *impl_;
    if (spec.width < 1 || spec.height < 1 || spec.width > gl.max_renderbuffer_size ||
        spec.height > gl.max_renderbuffer_size)
        throw std::invalid_argument("GL oracle: target outside [1, GL_MAX_RENDERBUFFER_SIZE]");
    gl.check("render_multisample() entry");
    const ColorFormat format = spec.unorm8 ? ColorFormat::rgba8 : ColorFormat::rgba32f;
    const int w = spec.width, h = spec.height;

    // The multisample target, deleted on every way out.
    struct MsTarget {
        GLuint fbo = 0, tex[2] = {0, 0};
        ~MsTarget() {
            glDeleteFramebuffers(1, &fbo);
            glDeleteTextures(2, tex);
        }
    } ms;
    glGenFramebuffers(1, &ms.fbo);
    glGenTextures(2, ms.tex);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, ms.tex[0]);
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, internal_format(format), w, h, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, ms.tex[1]);
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_DEPTH_COMPONENT32F, w, h, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, ms.fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, ms.tex[0], 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D_MULTISAMPLE, ms.tex[1], 0);
    gl.check("creating the " + std::to_string(samples) + "-sample textures");
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("GL oracle: the " + std::to_string(samples) + "-sample framebuffer is incomplete (" +
                                 hex(status) + ")");
    GLint actual = 0;
    glGetIntegerv(GL_SAMPLES, &actual);
    if (actual != samples)
        throw std::runtime_error("GL oracle: asked for " + std::to_string(samples) + " samples, GL made " +
                                 std::to_string(actual));
    glEnable(GL_MULTISAMPLE);
    RenderTarget t;
    t.width = w;
    t.height = h;
    t.format = format;
    t.fbo = ms.fbo;
    gl.clear_and_draw(spec, draws, t);

    GlMultisampleFrame f;
    f.width = w;
    f.height = h;
    f.samples = samples;
    for (int s = 0; s < samples; ++s) {
        GLfloat pos[2] = {0, 0};
        glGetMultisamplefv(GL_SAMPLE_POSITION, static_cast<GLuint>(s), pos);
        f.positions.emplace_back(pos[0], pos[1]);
    }
    gl.check("glGetMultisamplefv");

    // The resolve (GL 4.5 §18.3.1) into a single-sample target of the same format.
    const RenderTarget& single = gl.target(w, h, format);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, single.fbo);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl.check("glBlitFramebuffer");
    gl.read_back(single, 0, f.resolved);

    // Every sample through texelFetch into colour attachments 0 and 1 of an RGBA32F target.
    const RenderTarget& fetch = gl.target(w, h, ColorFormat::rgba32f);
    const GLuint p = gl.program("ms-fetch", sample_fetch_vs, sample_fetch_fs);
    glBindFramebuffer(GL_FRAMEBUFFER, fetch.fbo);
    const GLenum bufs[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, bufs);
    glViewport(0, 0, w, h);
    for (GLenum cap : {GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_SCISSOR_TEST, GL_POLYGON_OFFSET_FILL,
                       GL_FRAMEBUFFER_SRGB, GL_DEPTH_CLAMP})
        glDisable(cap);
    for (GLuint i = 0; i < 8; ++i) glDisable(GL_CLIP_DISTANCE0 + i);
    glColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glUseProgram(p);
    glUniform1i(glGetUniformLocation(p, "u_bytes"), format == ColorFormat::rgba8 ? 1 : 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, ms.tex[0]);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, ms.tex[1]);
    glBindVertexArray(gl.empty_vao);
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    f.sample_color.assign(n * static_cast<size_t>(samples), glm::vec4(0.0f));
    f.sample_depth.assign(n * static_cast<size_t>(samples), 0.0f);
    std::vector<glm::vec4> color(n), depth(n);
    for (int s = 0; s < samples; ++s) {
        glUniform1i(glGetUniformLocation(p, "u_sample"), s);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, color.data());
        glReadBuffer(GL_COLOR_ATTACHMENT1);
        glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, depth.data());
        gl.check("reading sample " + std::to_string(s));
        for (size_t i = 0; i < n; ++i) {
            const size_t k = i * static_cast<size_t>(samples) + static_cast<size_t>(s);
            f.sample_color[k] = format == ColorFormat::rgba8 ? color[i] / 255.0f : color[i];
            f.sample_depth[k] = depth[i].r;
        }
    }
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return f;
}

std::vector<glm::vec4> GlOracle::sample(const GlTexture& texture, const std::vector<GlSample>& samples) {
    for (size_t i = 0; i < samples.size(); ++i) {
        const bool shadow = samples[i].kind == GlSample::Kind::shadow;
        // GL 4.5 §8.23.1 / GLSL §8.9: a shadow sampler on a texture without compare mode (or a
        // plain sampler on one with it) gives undefined results.
        if (shadow != texture.compare)
            throw std::invalid_argument(
                "GL oracle: sample " + std::to_string(i) +
                (shadow ? ": a shadow lookup needs GlTexture::compare = true"
                        : ": a texture with compare = true takes only Kind::shadow lookups"));
    }
    CurrentContext current(impl_->mutex, impl_->display, impl_->context);
    Impl& gl = *impl_;
    gl.check("sample() entry");
    GLuint tex = 0;
    glGenTextures(1, &tex);
    struct TextureGuard {
        GLuint& t;
        ~TextureGuard() { glDeleteTextures(1, &t); }
    } guard{tex};
    gl.upload_texture(tex, texture);
    if (samples.empty()) return {};

    std::vector<LookupRecord> records(samples.size());
    for (size_t i = 0; i < samples.size(); ++i) {
        const GlSample& s = samples[i];
        LookupRecord& r = records[i];
        r = LookupRecord{};
        r.uv[0] = s.uv.x, r.uv[1] = s.uv.y;
        r.lod = s.lod;
        switch (s.kind) {
            case GlSample::Kind::texture_lod: r.kind = 0; break;
            case GlSample::Kind::texture_grad: r.kind = 1; break;
            case GlSample::Kind::texture_proj: r.kind = 2; break;
            case GlSample::Kind::shadow: r.kind = 3; break;
        }
        r.dPdx[0] = s.dPdx.x, r.dPdx[1] = s.dPdx.y;
        r.dPdy[0] = s.dPdy.x, r.dPdy[1] = s.dPdy.y;
        r.q = s.q;
        r.ref = s.ref;
    }
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, gl.ssbo);
    glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(records.size() * sizeof(LookupRecord)),
                 records.data(), GL_STREAM_DRAW);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, gl.ssbo);

    const int count = static_cast<int>(samples.size());
    const int width = std::min(count, sample_row_width);
    const int height = (count + width - 1) / width;
    const RenderTarget& t = gl.target(width, height, ColorFormat::rgba32f);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    const GLuint p = gl.program(texture.compare ? "sample|shadow" : "sample|color",
                                detail::fullscreen_vertex_shader(), detail::sample_fragment_shader(texture.compare));
    gl.apply_draw_state(GlDraw{}, t);  // GL defaults: no depth test, blend, cull, scissor, clip
    glUseProgram(p);
    glUniform1i(glGetUniformLocation(p, "u_count"), count);
    glUniform1i(glGetUniformLocation(p, "u_width"), width);
    glBindVertexArray(gl.empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    gl.check("the sampling draw");
    glFinish();

    GlFrame frame;
    gl.read_back(t, 0, frame);
    // Lookup i was fragment (i % width, i / width); the readback is row-major, bottom row first.
    frame.color.resize(samples.size());
    return frame.color;
}

}  // namespace rk::oracle
