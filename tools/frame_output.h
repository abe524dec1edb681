// Writing a rendered frame to its files: the main image(s) given by --out (.png: sRGB 8-bit,
// .exr: linear float RGBA plus the raw depth buffer as Z) and the AOVs asked for by --aov —
// extra channels of the EXR, and for PNG, JPEG, TIFF and HDR output one file each next to the
// main image, in its format (normal and position cannot go to HDR: a UsageError).
//
// Nothing half-written: every file of a frame is encoded in memory, written to a temporary in its
// destination folder with every write checked, and only when all of them succeeded are they
// renamed into place, once (tools/output/whole_files.h). A failure removes the
// temporaries, so a failed frame leaves no file at all.
#pragma once

#include "pipeline/techniques/pbr/tone_mapping.h"
#include "tools/output/image_output.h"
#include "scenes/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace rk::cli {

// The AOV names --aov accepts everywhere; scenes add their own (their channel groups).
//   depth     Z                 the raw depth-buffer value (window z, 0..1, cleared to 1)
//   normal    N.X N.Y N.Z       world-space shading normal
//   position  P.X P.Y P.Z       world-space position
//   albedo    albedo.R/G/B      base colour, linear
//   all       every AOV the frame has
const std::vector<std::string>& standard_aov_names();

// The AOV name of an EXR channel: "N.X" → "normal", "P.Y" → "position", "shadow.mask" →
// "shadow", "lit.R" → "lit", a name without a dot is its own AOV.
std::string aov_of_channel(const std::string& channel);

// The AOV names a frame provides (depth always, then its channels' groups in order).
std::vector<std::string> available_aovs(const RenderedFrame& frame);

// Checks before anything is rendered, so a bad --out costs no render and writes nothing:
// the extension (a UsageError) and the destination (a std::runtime_error, exit 1: a missing or
// read-only folder, a folder named as the file, a read-only file; symbolic links are followed).
void check_output_path(const std::string& path);

// The files `paths` (main outputs) and the AOVs named in `aovs` would write ("all" and
// multi-channel AOV groups are only known once rendered; write_frame checks those). A UsageError
// for an AOV the format cannot hold (normal or position to .hdr).
std::vector<std::string> planned_files(const std::vector<std::string>& paths, const std::vector<std::string>& aovs);

// A UsageError if two of `paths` name one file (after following links and "." / ".." parts).
void check_distinct_files(const std::vector<std::string>& paths);

// How the colour becomes a file. Display-referred outputs (PNG, JPEG, TIFF) get the exposure
// and the tone curve (pipeline/techniques/pbr/tone_mapping.h) applied to the straight colour
// (premultiplied alpha undone first, redone after); scene-referred ones (EXR, HDR) stay linear
// and unmapped. The defaults (none, EV 0) leave every pixel as rendered.
//
// `background` (--background R,G,B[,A]) is display-referred: it is laid under the frame (which
// was rendered transparent) after the exposure and the tone curve, so that 1,1,1 is 255 in a PNG
// whatever the curve. Under partly covered pixels (MSAA edges, BLEND materials) the frame's
// coverage α blends them: shown = tone(straight)·α + background·(1 − α), i.e. "over" in display
// light, as a viewer composites a transparent PNG. EXR and HDR get the same background values
// as linear values under the linear, unmapped frame (c + background·(1 − α)): with --tonemap none
// the PNG and the EXR agree.
struct OutputOptions {
    pbr::ToneMap tone_map = pbr::ToneMap::none;
    float exposure_ev = 0.0f;
    ExrOptions exr;               // compression, worldToCamera / worldToNDC
    bool straight_alpha = false;  // PNG/TIFF with an alpha channel (--background none)
    std::optional<glm::vec4> background;  // straight RGBA, laid under the frame (see above)
};

// The output formats by extension: .png (sRGB 8-bit), .exr (linear float + Z, AOVs), .jpg/.jpeg
// (sRGB 8-bit), .tif/.tiff (sRGB 8-bit RGBA), .hdr (Radiance RGBE, linear). The last three go
// through the OpenImageIO module.
bool is_output_extension(const std::string& path);
bool is_display_referred(const std::string& path);
// Every format but PNG is written through the OpenImageIO module (oiio_module.h).
bool needs_oiio_module(const std::string& path);

// The capDate of EXR output: with SOURCE_DATE_EPOCH set (seconds since 1970-01-01 UTC, the
// variable reproducible-builds tools honour) that time, so that two renders of one frame are the
// same bytes; without it none (OpenImageIO writes the time of writing). A UsageError for a value
// that is not a whole number of seconds >= 0.
std::optional<std::string> source_date_epoch_time();

// The colour a display-referred file shows: exposure and tone curve applied to the straight colour,
// then the background under it.
Image2D<glm::vec4> display_colour(const Image2D<glm::vec4>& color, const OutputOptions& output);

// Writes one frame to `paths` (already expanded from a sequence pattern) with the AOVs in
// `aovs` (validated against the frame: an AOV it does not have is a UsageError). `half` writes
// EXR colour and AOVs as half floats (Z stays float). Returns the files written.
std::vector<std::string> write_frame(const RenderedFrame& frame, const std::vector<std::string>& paths,
                                     const std::vector<std::string>& aovs, bool half, const OutputOptions& output = {});

// The file an AOV of PNG, JPEG, TIFF or HDR output goes to: "out/f.png" + "depth" → "out/f.depth.png".
std::string aov_png_path(const std::string& png_path, const std::string& suffix);

}  // namespace rk::cli
