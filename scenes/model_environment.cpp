#include "scenes/model_environment.h"

#include "scenes/image_files/image_output.h"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace rk {

Image2D<glm::vec4> read_environment(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open the environment file");
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.empty()) throw std::runtime_error(path + ": the environment file is empty");
    Image2D<glm::vec4> env;
    std::string error;
    if (!read_float_image(path, bytes, env, error))
        throw std::runtime_error(path + ": not a usable environment image: " + error);
    for (glm::vec4& t : env.texels) {
        if (t.r < 0.0f || t.g < 0.0f || t.b < 0.0f)
            throw std::runtime_error(path + ": the environment holds a negative radiance");
        t.a = 1.0f;
    }
    return env;
}

Image2D<glm::vec4> bounded_environment(Image2D<glm::vec4> env, int max_width) {
    while (env.width > max_width && env.height >= 2) {
        Image2D<glm::vec4> half(env.width / 2, env.height / 2);
        for (int y = 0; y < half.height; ++y)
            for (int x = 0; x < half.width; ++x)
                half.at(x, y) = 0.25f * (env.at(2 * x, 2 * y) + env.at(2 * x + 1, 2 * y) + env.at(2 * x, 2 * y + 1) +
                                         env.at(2 * x + 1, 2 * y + 1));
        env = std::move(half);
    }
    return env;
}

}  // namespace rk
