#include "app/cli/cli.h"

#include "app/cli/cli_choices.h"
#include "app/cli/frame_output.h"
#include "app/io/file_extension.h"
#include "app/io/scene_json.h"
#include "app/scene/error.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <regex>
#include <string_view>

namespace app {
namespace {

constexpr const char* kDescription =
    "rendu: a CPU projective renderer, the OpenGL pipeline in plain C++ (lines, triangles, depth, projection,\n"
    "Phong lighting, textures).\n\n"
    "  rendu [SCENE]                          open the viewer (the built-in scene without SCENE); with no display,\n"
    "                                         render it headless to rendu-out.png\n"
    "  rendu --frames 1 --out OUT.png SCENE   render one image without a window\n"
    "  rendu --frames N --out DIR SCENE       render N frames into DIR/frame_0000.png ...\n"
    "  rendu --frames N --out 'DIR/f_%04d.png' SCENE\n"
    "                                         the same, named by the pattern: DIR/f_0000.png ...\n"
    "  rendu --frames N --frame-range A:B --out DIR SCENE\n"
    "                                         render only frames A to B-1 of the N-frame orbit (for job arrays)\n"
    "  rendu --frames N --out - SCENE | ffmpeg -f image2pipe -c:v ppm -i - orbit.mp4\n"
    "                                         stream the frames to stdout as binary PPM\n"
    "  rendu report [--quick] [--out DIR] [SCENE...]\n"
    "                                         image error against run time of each way to draw, measured against a\n"
    "                                         64-sample ground truth: tables, a plot, heat maps (rendu report --help)\n"
    "  rendu compare EXPECTED ACTUAL          screenshot tests: two images or two folders of frames, within a\n"
    "                                         tolerance or not, exit status as diff's (rendu compare --help)\n\n"
    "SCENE is a JSON scene (docs/scene.md). Exit status: 0 ok, 1 bad input or render failure, 2 bad usage.\n";

}  // namespace

std::pair<int, int> parse_size(const std::string& text, const std::string& option) {
    static const std::regex pattern(R"((\d{1,5})x(\d{1,5}))");
    std::smatch m;
    if (!std::regex_match(text, m, pattern)) throw UsageError(option + ": expected WxH, e.g. 640x480, got '" + text + "'");
    const int w = std::stoi(m[1]), h = std::stoi(m[2]);
    if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
        throw UsageError(option + ": " + text + " outside 1x1.." + std::to_string(kMaxImageSide) + "x" + std::to_string(kMaxImageSide));
    return {w, h};
}

namespace {

std::pair<int, int> parse_pixel(const std::string& text) {
    static const std::regex pattern(R"((\d{1,5}),(\d{1,5}))");
    std::smatch m;
    if (!std::regex_match(text, m, pattern)) throw UsageError("--trace-pixel: expected X,Y, e.g. 60,40, got '" + text + "'");
    return {std::stoi(m[1]), std::stoi(m[2])};
}

// A:B with 0 <= A < B <= frames.
std::pair<int, int> parse_frame_range(const std::string& text, int frames) {
    static const std::regex pattern(R"((\d{1,6}):(\d{1,6}))");
    std::smatch m;
    if (!std::regex_match(text, m, pattern)) throw UsageError("--frame-range: expected A:B (frames A to B-1), got '" + text + "'");
    const int a = std::stoi(m[1]), b = std::stoi(m[2]);
    if (b <= a || b > frames)
        throw UsageError("--frame-range " + text + ": needs 0 <= A < B <= N, the --frames count (" + std::to_string(frames) + ")");
    return {a, b};
}

// --ppm and --compression shape one format each: given with no output of that format, they would be ignored.
void check_format_options(const Options& o, const std::optional<FrameOutput>& output, bool ppm_given, bool compression_given) {
    std::vector<std::string> formats;  // the extensions of what this run writes
    if (output) {
        switch (output->kind()) {
            case FrameOutput::Kind::File:
            case FrameOutput::Kind::Pattern: formats.push_back(lower_extension(output->path_of(0))); break;
            case FrameOutput::Kind::Folder: formats.push_back(".png"); break;
            case FrameOutput::Kind::Stdout: break;
        }
    }
    for (const std::string& file : {o.depth_out, o.screenshot})
        if (!file.empty()) formats.push_back(lower_extension(file));
    const auto writes = [&](const char* ext) { return std::find(formats.begin(), formats.end(), ext) != formats.end(); };
    const bool binary_to_stdout = o.out_is_stdout() && o.ppm == PpmEncoding::Binary;  // what --out - writes anyway
    if (ppm_given && !writes(".ppm") && !binary_to_stdout)
        throw UsageError(o.out_is_stdout() ? "--out - writes binary PPM (P6), the flavour ffmpeg reads; drop --ppm ascii"
                                           : "--ppm shapes .ppm files, and this run writes none (--out and --depth-out name the files)");
    if (compression_given && !writes(".png"))
        throw UsageError("--compression shapes .png files, and this run writes none (--out and --depth-out name the files)");
}

}  // namespace

std::optional<Options> parse_cli(int argc, const char* const* argv) {
    Options o;
    CLI::App cli(kDescription, "rendu");
    cli.set_version_flag("--version", "rendu 0.1");
    cli.add_option("scene", o.input, "Scene (.json) or model file (.obj, .gltf, .glb); default: the built-in scene")->check(CLI::ExistingFile);
    cli.add_option("--frames", o.frames, "Render N frames headless (no window, no display needed) and exit")
        ->check(CLI::Range(1, 100000));
    cli.add_option("--out", o.out,
                   "Output: a .png, .jpg, .ppm, .bmp or .tga file when one frame is rendered; a folder (created; an existing one, or "
                   "a name ending in /) for frame_0000.png, frame_0001.png, ...; a frame pattern with one %d, %Nd or %0Nd "
                   "filled with each frame's index, as ffmpeg reads them (orbit/f_%04d.png; %% for a percent sign); or '-' "
                   "for every frame on stdout as binary PPM (P6), one after another");
    std::string frame_range;
    cli.add_option("--frame-range", frame_range,
                   "With --frames N: render only frames A to B-1 of the N-frame orbit (A:B, 0 <= A < B <= N); files keep "
                   "their index in the whole orbit, and each image is the same as in a full run");
    std::string size;
    cli.add_option("--size", size, "Image size WxH, overriding the scene's");
    cli.add_flag("--trace", o.trace,
                 "Print what the handout's code prints for each 2D primitive (pixels, weights, colours, depths, scanline "
                 "tables) and, for scenes of at most 16 triangles, each vertex through model, view, clip and NDC space to "
                 "its pixel and depth, with its Phong terms");
    std::vector<std::string> trace_pixels;
    cli.add_option("--trace-pixel", trace_pixels,
                   "Print the fragment at pixel X,Y (x right, y down from the top-left): its triangle, weights, depth, "
                   "Phong terms and colour (repeatable)")
        ->take_all()->allow_extra_args(false);
    cli.add_option("--depth-out", o.depth_out, "Also save the z-buffer of the first frame rendered as an image (.png, .jpg, .ppm, .bmp or .tga)");
    cli.add_flag("--aov-png", o.aov_png,
                 "With --aov: also write each buffer as a 16-bit PNG to look at (frame.depth.png, ...): depth and position "
                 "stretched over the covered range, normal as 0.5 + 0.5 n, uv clamped to 0..1, ids in colours of their own");
    const std::map<std::string, DepthView> depth_maps{{"handout", DepthView::Handout}, {"linear", DepthView::Linear}};
    cli.add_option("--depth-map", o.depth_mapping,
                   "z-buffer image: 'handout' = 255 (z + 1) / 2, 'linear' = view distance stretched over the covered range "
                   "(default)")
        ->transform(choice_of(depth_maps));
    const std::map<std::string, PpmEncoding> ppm_kinds{{"ascii", PpmEncoding::Ascii}, {"binary", PpmEncoding::Binary}};
    cli.add_option("--ppm", o.ppm, "PPM flavour for .ppm outputs: ascii (P3, as the handout; default) or binary (P6)")
        ->transform(choice_of(ppm_kinds));
    const std::map<std::string, PngCompression> png_kinds{{"fast", PngCompression::Fast}, {"small", PngCompression::Small}};
    cli.add_option("--compression", o.png_compression,
                   "PNG outputs: fast (zlib level 1, no row filter; the default) or small (level 9 and the Sub filter: "
                   "about 40% smaller files, 15 times slower to write)")
        ->transform(choice_of(png_kinds));
    cli.add_option("--data", o.data_dirs,
                   "Folder where a scene's relative file paths are looked up when they are not beside it (repeatable; "
                   "RENDU_DATA, a ':'-separated list, is searched after), e.g. the handout's seed data for "
                   "assets/scenes/handout_dino.json")
        ->check(CLI::ExistingDirectory)->take_all()->allow_extra_args(false);  // one folder per --data: SCENE may follow
    cli.add_option("--export-gltf", o.export_gltf,
                   "Write the scene's meshes, materials, camera and light as glTF 2.0 (.glb, or .gltf with embedded "
                   "buffers) with tinygltf's writer, and render nothing")
        ->excludes("--frames");
    cli.add_flag("-q,--quiet", o.quiet, "No progress or notes on stderr");
    add_render_options(cli, o.render);
    cli.add_option("--screenshot", o.screenshot, "Viewer: save the window, panels included, as PNG when it closes");
    cli.add_option("--quit-after", o.quit_after, "Viewer: close after N frames (with --screenshot: the picture of frame N)")
        ->check(CLI::Range(1, 10000000));
    cli.add_option("--replay", o.replay, "Viewer: play the mouse, key and window events of a script (docs/viewer.md)")
        ->check(CLI::ExistingFile);
    cli.add_option("--vsync", o.vsync, "Viewer: wait for the display's refresh, on (default) or off")
        ->transform(choice_of(on_off_choices()));
    cli.add_option("--scale", o.scale, "Viewer: resolution scale, CPU frame = window size times this (0.1 to 2, default 1)")
        ->check(CLI::Range(0.1f, 2.0f));
    std::string window;
    cli.add_option("--window", window, "Viewer: window size WxH (default 1280x720)");
    const std::map<std::string, ViewSource> sources{{"cpu", ViewSource::Cpu}, {"gl", ViewSource::Gl}, {"diff", ViewSource::Diff}};
    cli.add_option("--view-source", o.view_source,
                   "Viewer: show the CPU frame (cpu, default), the OpenGL reference (gl) or their difference (diff)")
        ->transform(choice_of(sources));
    cli.add_flag("--print-stats", o.print_stats, "Viewer: on close, print frame times and the CPU-vs-OpenGL difference on stdout");
    cli.add_flag("--continuous", o.continuous, "Viewer: render every frame, not only when something changed (to measure fps)");
    // An unknown option first: CLI11 would check the positional scene first, so that `--rasterizer scanline` said
    // "scene: File does not exist: scanline".
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "--") break;
        if (arg.size() < 3 || arg.substr(0, 2) != "--") continue;
        const std::string name(arg.substr(0, arg.find('=')));
        if (cli.get_option_no_throw(name) != nullptr) continue;
        std::string hint;
        for (const CLI::Option* known : cli.get_options()) {
            const std::string& long_name = known->get_lnames().empty() ? std::string() : known->get_lnames().front();
            const std::string given = name.substr(2);
            if (long_name.size() >= 4 && given.size() >= 4 && (given.rfind(long_name, 0) == 0 || long_name.rfind(given, 0) == 0)) {
                hint = " (did you mean --" + long_name + "?)";
                break;
            }
        }
        throw UsageError(name + " is not an option" + hint);
    }
    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << cli.help();
        return std::nullopt;
    } catch (const CLI::CallForVersion&) {
        std::cout << "rendu 0.1\n";
        return std::nullopt;
    } catch (const CLI::ParseError& e) {
        std::string message = e.what();
        for (char& ch : message) if (ch == '\n') ch = ' ';
        throw UsageError(message);
    }
    if (!size.empty()) o.size = parse_size(size);
    for (const std::string& text : trace_pixels) o.trace_pixels.push_back(parse_pixel(text));
    if (!window.empty()) o.window = parse_size(window, "--window");
    const bool viewer_only = o.has_viewer_options() || cli.count("--vsync") > 0 || cli.count("--scale") > 0;
    if (o.frames > 0 && viewer_only)
        throw UsageError("--screenshot, --quit-after, --replay, --vsync, --scale, --window, --view-source, --print-stats and "
                         "--continuous are for the viewer; drop --frames");
    if (!o.screenshot.empty() && !is_supported_output(o.screenshot))
        throw UsageError("--screenshot: use a " + std::string(kWrittenFormats) + " file");
    if (o.frames > 0 && o.out.empty())
        throw UsageError("--frames needs --out (a " + std::string(kWrittenFormats) +
                         " file for 1 frame, a folder, or a pattern such as frames/f_%04d.png)");
    if (!o.out.empty() && o.frames == 0) throw UsageError("--out needs --frames N");
    // The viewer prints no trace: without --frames they would be dropped, or printed only where no display is found.
    if (o.frames == 0 && (o.trace || !o.trace_pixels.empty()))
        throw UsageError("--trace and --trace-pixel print what a headless run draws: add --frames 1 --out FILE");
    if (!frame_range.empty()) {
        if (o.frames == 0) throw UsageError("--frame-range needs --frames N, the length of the whole orbit");
        o.frame_range = parse_frame_range(frame_range, o.frames);
    }
    std::optional<FrameOutput> output;
    if (o.frames > 0) output = o.frame_output();  // a name that cannot hold these frames is a usage error now
    if ((!o.render.aov.empty() || o.aov_png) && o.frames == 0)
        throw UsageError("--aov and --aov-png write files beside headless frames: add --frames N --out FILE");
    if (o.out_is_stdout() && !o.render.aov.empty())
        throw UsageError("--aov writes files beside each frame, and --out - writes none: give --out a file, folder or pattern");
    if (o.out_is_stdout() && (o.trace || !o.trace_pixels.empty()))
        throw UsageError("--out - writes the frames on stdout: --trace and --trace-pixel would mix text into them");
    if (!o.export_gltf.empty()) {
        const std::string ext = std::filesystem::path(o.export_gltf).extension().string();
        if (ext != ".glb" && ext != ".gltf") throw UsageError("--export-gltf: use a .glb or .gltf file");
        if (o.has_viewer_options()) throw UsageError("--export-gltf opens no viewer: drop the viewer's options");
    }
    if (!o.depth_out.empty() && !is_supported_output(o.depth_out))
        throw UsageError("--depth-out: use a " + std::string(kWrittenFormats) + " file");
    if (!o.depth_out.empty() && std::filesystem::path(o.depth_out).lexically_normal() == std::filesystem::path(o.out).lexically_normal())
        throw UsageError("--depth-out " + o.depth_out + " is the --out file too: the z-buffer image would replace the frame; name another file");
    check_format_options(o, output, cli.count("--ppm") > 0, cli.count("--compression") > 0);
    return o;
}

}  // namespace app
