// The native twin of render_frames.mjs: the same requests through the same API
// (tools/web/web_api.h), the same files. The bit-identity test (test_wasm_frames.sh) compares
// the two folders byte for byte.
//   web_frame_dump OUT_DIR < requests       (NAME SCENE FRAME WIDTHxHEIGHT [TIME [PARAMETERS]] a line)
#include "tools/web/web_api.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace {

bool write_file(const std::string& path, const void* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: web_frame_dump OUT_DIR < requests\n";
        return 2;
    }
    const std::string dir = argv[1];
    int status = 0;
    std::string line;
    while (std::getline(std::cin, line)) {
        std::istringstream in(line);
        std::string name, scene, frame, size;
        std::string time = "0", parameters;
        int w = 0, h = 0;
        if (!(in >> name >> scene >> frame >> size)) continue;
        in >> time >> parameters;
        if (std::sscanf(size.c_str(), "%dx%d", &w, &h) != 2) {
            std::cerr << "web_frame_dump: " << name << ": bad size '" << size << "'\n";
            return 2;
        }
        if (rk_render(scene.c_str(), frame.c_str(), "", w, h, std::stod(time), parameters.c_str(), 1) != 0) {
            std::cerr << "web_frame_dump: " << name << ": " << rk_error() << "\n";
            status = 1;
            continue;
        }
        const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
        const std::uint8_t* png = rk_png();
        if (!write_file(dir + "/" + name + ".rgba", rk_color(), pixels * 16) ||
            !write_file(dir + "/" + name + ".depth", rk_depth(), rk_depth() ? pixels * 4 : 0) ||
            !write_file(dir + "/" + name + ".png", png, static_cast<std::size_t>(rk_png_size()))) {
            std::cerr << "web_frame_dump: cannot write into " << dir << "\n";
            return 1;
        }
        std::cout << name << " " << rk_frame_ms() << " ms\n";
    }
    return status;
}
