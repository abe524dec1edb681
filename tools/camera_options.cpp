#include "tools/camera_options.h"

#include "tools/cli_errors.h"
#include "tools/cli_options.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace rk::cli {

namespace {

// Sets the camera's fields that were given on the command line.
void apply_flags(const CameraFlags& f, Camera& c) {
    if (!f.eye.empty()) c.eye = parse_vec3("--eye", f.eye);
    if (!f.target.empty()) c.target = parse_vec3("--target", f.target);
    if (!f.up.empty()) c.up = parse_vec3("--up", f.up);
    if (f.fov) c.fov_y_degrees = *f.fov;
    if (f.near_plane) c.near_plane = *f.near_plane;
    if (f.far_plane) c.far_plane = *f.far_plane;
}

std::string text(const glm::vec3& v) {
    return format_number(v.x) + "," + format_number(v.y) + "," + format_number(v.z);
}

// The camera as GL would be given it; the message shows the values in effect (some may come
// from the automatic framing), so the user sees what to change.
void check(const Camera& c) {
    if (const std::string problem = c.problem(); !problem.empty())
        throw UsageError("invalid camera (--eye " + text(c.eye) + " --target " + text(c.target) + " --up " +
                         text(c.up) + " --fov " + format_number(c.fov_y_degrees) + " --near " +
                         format_number(c.near_plane) + " --far " + format_number(c.far_plane) + "): " + problem);
}

// What can be checked before the automatic framing uses them (a field of view of 0 would put
// the framed eye at infinity).
void check_flag_values(const CameraFlags& f) {
    if (f.fov && !(*f.fov > 0.0f && *f.fov < 180.0f))
        throw UsageError("--fov " + format_number(*f.fov) + ": the vertical field of view must be in (0, 180) degrees");
    if (f.near_plane && !(*f.near_plane > 0.0f))
        throw UsageError("--near " + format_number(*f.near_plane) + ": the near plane must be > 0");
    if (f.far_plane && !std::isfinite(*f.far_plane)) throw UsageError("--far: the far plane must be a finite distance");
    if (f.near_plane && f.far_plane && !(*f.far_plane > *f.near_plane))
        throw UsageError("--far " + format_number(*f.far_plane) + ": the far plane must be beyond --near " +
                         format_number(*f.near_plane));
}

void check_orbit_values(const CameraFlags& f) {
    if (f.azimuth && !std::isfinite(*f.azimuth)) throw UsageError("--azimuth must be a finite number of degrees");
    if (f.elevation && !(std::abs(*f.elevation) < 90.0f))
        throw UsageError("--elevation " + format_number(*f.elevation) +
                         ": the elevation must be in (-90, 90) degrees (straight up or down has no azimuth)");
    if (f.distance && !(*f.distance > 0.0f && std::isfinite(*f.distance)))
        throw UsageError("--distance must be a finite distance > 0");
    if (f.zoom && !(*f.zoom > 0.0f && std::isfinite(*f.zoom))) throw UsageError("--zoom must be a finite factor > 0");
    if (f.distance && f.zoom)
        throw UsageError("--distance and --zoom exclude each other (--zoom scales the framing's distance)");
    if (!f.eye.empty() && (f.azimuth || f.elevation || f.distance || f.zoom))
        throw UsageError("--eye cannot be combined with --azimuth/--elevation/--distance/--zoom (they place the eye)");
}

// An orbit's distance must survive float arithmetic: a huge --distance (or a tiny --zoom) puts
// the eye where the fitted depth range overflows, a huge --zoom puts it onto the target. Either
// is reported as what was asked, not as the camera's later symptom (up parallel to the view
// direction, eye = target).
void check_orbit_distance(const CameraFlags& f, const Camera& c, float d) {
    if (!f.distance && !f.zoom) return;
    if (c.problem().empty() && std::isfinite(c.near_plane) && std::isfinite(c.far_plane) && c.near_plane > 0.0f) return;
    const std::string flag =
        f.distance ? "--distance " + format_number(*f.distance) : "--zoom " + format_number(*f.zoom);
    throw UsageError(flag + ": the eye would be " + format_number(d) + " from the target, " +
                     (d > glm::length(c.target) + 1.0f ? "too far" : "too close") + " to render in float precision");
}

std::string camera_list(const Model& model) {
    if (model.cameras.empty()) return "it has no cameras";
    std::string list = "cameras:";
    for (std::size_t i = 0; i < model.cameras.size(); ++i)
        list += (i ? ", " : " ") + std::to_string(i) + " '" + model.cameras[i].name + "'";
    return list;
}

}  // namespace

void CameraFlags::add_to(CLI::App& cmd) {
    cmd.add_option("--eye", eye, "camera position x,y,z (world space)")->type_name("X,Y,Z")->group("Camera");
    cmd.add_option("--target", target, "point the camera looks at, x,y,z")->type_name("X,Y,Z")->group("Camera");
    cmd.add_option("--up", up, "up direction x,y,z (default 0,1,0)")->type_name("X,Y,Z")->group("Camera");
    cmd.add_option("--fov", fov, "vertical field of view in degrees, 0 < fov < 180 (default 45)")
        ->type_name("DEGREES")
        ->group("Camera");
    cmd.add_option("--near", near_plane, "near plane distance > 0 (models: fitted to the bounds)")
        ->type_name("N")
        ->group("Camera");
    cmd.add_option("--far", far_plane, "far plane distance > near (models: fitted to the bounds)")
        ->type_name("F")
        ->group("Camera");
    cmd.add_option("--camera", camera,
                   "a camera of the model (name or index, see `rasterkit info`)\n"
                   "or of the --scene (see `rasterkit scenes`)")
        ->type_name("NAME|INDEX")
        ->group("Camera");
    cmd.add_option("--azimuth", azimuth, "models: orbit camera, degrees about +Y from +Z towards +X (default 28.8)")
        ->type_name("DEG")
        ->group("Camera");
    cmd.add_option("--elevation", elevation, "models: orbit camera, degrees above the horizon, |e| < 90 (default 21.5)")
        ->type_name("DEG")
        ->group("Camera");
    cmd.add_option("--distance", distance, "models: orbit camera, distance from the target (default: framed)")
        ->type_name("D")
        ->group("Camera");
    cmd.add_option("--zoom", zoom, "models: orbit camera, the framing's distance divided by F (2 = twice as close)")
        ->type_name("F")
        ->group("Camera");
    cmd.add_flag("--print-camera", print_camera, "models: print the flags that reproduce the camera (stdout)")
        ->group("Camera");
}

bool CameraFlags::any_orbit() const { return azimuth || elevation || distance || zoom; }

float default_azimuth_degrees() { return glm::degrees(std::atan2(framing_direction.x, framing_direction.z)); }
float default_elevation_degrees() {
    return glm::degrees(std::asin(framing_direction.y / glm::length(framing_direction)));
}

std::string camera_flags_text(const Camera& c) {
    // 9 significant digits: every float prints as a decimal that parses back to the same float,
    // so the flags reproduce the camera bit for bit.
    const auto num = [](float v) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.9g", double(v));
        return std::string(buffer);
    };
    const auto vec = [&](const glm::vec3& v) { return num(v.x) + "," + num(v.y) + "," + num(v.z); };
    return "--eye " + vec(c.eye) + " --target " + vec(c.target) + " --up " + vec(c.up) + " --fov " +
           num(c.fov_y_degrees) + " --near " + num(c.near_plane) + " --far " + num(c.far_plane);
}

bool CameraFlags::any_look_at() const {
    return !eye.empty() || !target.empty() || !up.empty() || fov || near_plane || far_plane;
}

int find_model_camera(const Model& model, const std::string& name_or_index) {
    if (name_or_index.empty()) return -1;
    for (std::size_t i = 0; i < model.cameras.size(); ++i)
        if (model.cameras[i].name == name_or_index) return static_cast<int>(i);
    int index = -1;
    const char* end = name_or_index.data() + name_or_index.size();
    const auto [ptr, ec] = std::from_chars(name_or_index.data(), end, index);
    if (ec == std::errc() && ptr == end && index >= 0 && std::size_t(index) < model.cameras.size()) return index;
    throw UsageError("--camera " + name_or_index + ": " + model.path + " has no such camera (" + camera_list(model) +
                     ")");
}

ModelView model_view(const CameraFlags& flags, const Model& model, int gltf_camera, const BoundingSphere& sphere,
                     float reach, float aspect, Camera* printed) {
    if (gltf_camera >= 0) return gltf_camera_view(model.cameras[std::size_t(gltf_camera)], aspect);
    check_flag_values(flags);
    check_orbit_values(flags);
    // Framed for the default field of view, so that --fov alone zooms (a narrower field of view
    // from the same place), as a camera's zoom lens does.
    Camera c = framing_camera(model.bounds_min, model.bounds_max, aspect, 45.0f);
    const glm::vec3 offset = c.eye - c.target;
    apply_flags(flags, c);
    // Only a target given: keep the automatic camera's offset from it.
    if (flags.eye.empty() && !flags.target.empty()) c.eye = c.target + offset;
    float orbit_distance = 0.0f;
    if (flags.any_orbit()) {
        // The orbit about the target: d = (cos e sin a, sin e, cos e cos a) in the up-axis frame
        // (+Y up; the model was turned to +Y up by --up-axis).
        const float a = glm::radians(flags.azimuth.value_or(default_azimuth_degrees()));
        const float e = glm::radians(flags.elevation.value_or(default_elevation_degrees()));
        const float framed = glm::length(offset);
        const float d = flags.distance ? *flags.distance : framed / flags.zoom.value_or(1.0f);
        c.eye = c.target + d * glm::vec3(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a));
        orbit_distance = d;
    }
    if (!flags.near_plane || !flags.far_plane) {
        Camera fitted = c;
        fit_depth_range(fitted, sphere, reach);
        if (!flags.near_plane) c.near_plane = fitted.near_plane;
        if (!flags.far_plane) c.far_plane = std::max(fitted.far_plane, c.near_plane * 2.0f);
    }
    check_orbit_distance(flags, c, orbit_distance);
    check(c);
    if (printed) *printed = c;
    return look_at_view(c, aspect);
}

Camera scene_camera(const CameraFlags& flags) {
    if (flags.eye.empty() || flags.target.empty())
        throw UsageError(std::string(flags.eye.empty() ? "--eye" : "--target") +
                         " is needed: a built-in scene's camera is set with both --eye and --target "
                         "(or pick one of its cameras with --camera, see `rasterkit scenes`)");
    check_flag_values(flags);
    Camera c;
    apply_flags(flags, c);
    check(c);
    return c;
}

}  // namespace rk::cli
