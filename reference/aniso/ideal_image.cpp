#include "reference/aniso/ideal_image.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <thread>

namespace glassay::reference::aniso {

namespace {

int wrap(int i, int n) {
    const int m = i % n;
    return m < 0 ? m + n : m;
}

// Samples per pixel along one footprint axis: a quarter texel apart, at least 8.
int samplesAlong(glm::dvec2 axis) {
    return std::max(8, static_cast<int>(std::ceil(4.0 * glm::length(axis))));
}

// A texture whose red, green and blue agree everywhere and whose alpha is one value: its ideal
// is computed on red alone and copied, a quarter of the work.
bool isGrey(const MipLevel& t) {
    for (std::size_t i = 0; i < t.rgba.size(); i += 4)
        if (t.rgba[i + 1] != t.rgba[i] || t.rgba[i + 2] != t.rgba[i] || t.rgba[i + 3] != t.rgba[3])
            return false;
    return true;
}

void idealRows(const MipLevel& tex, const IdealBand& b, int width, int rowFirst, int rowLast,
               bool grey, analysis::ImageF& out) {
    const int channels = grey ? 1 : 4;
    const int nx = samplesAlong(b.map.dx), ny = samplesAlong(b.map.dy);
    const double inv = 1.0 / (static_cast<double>(nx) * ny);
    for (int y = rowFirst; y < rowLast; ++y)
        for (int x = 0; x < width; ++x) {
            double sum[4] = {0, 0, 0, 0};
            for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i) {
                    const glm::dvec2 uv = b.map.at(x + (i + 0.5) / nx, y + (j + 0.5) / ny);
                    const double fu = std::floor(uv.x - 0.5), fv = std::floor(uv.y - 0.5);
                    const double a = uv.x - 0.5 - fu, c = uv.y - 0.5 - fv;
                    const int i0 = wrap(static_cast<int>(fu), tex.width),
                              i1 = wrap(i0 + 1, tex.width);
                    const int j0 = wrap(static_cast<int>(fv), tex.height),
                              j1 = wrap(j0 + 1, tex.height);
                    for (int ch = 0; ch < channels; ++ch)
                        sum[ch] += (1 - a) * (1 - c) * tex.texel(i0, j0, ch) +
                                   a * (1 - c) * tex.texel(i1, j0, ch) +
                                   (1 - a) * c * tex.texel(i0, j1, ch) +
                                   a * c * tex.texel(i1, j1, ch);
                }
            if (grey) sum[1] = sum[2] = sum[0], sum[3] = tex.rgba[3] / inv;
            for (int ch = 0; ch < 4; ++ch) out.at(x, y, ch) = static_cast<float>(sum[ch] * inv);
        }
}

std::size_t hashTexture(const MipLevel& t) {
    std::size_t h = std::hash<int>()(t.width * 7919 + t.height);
    for (std::size_t i = 0; i < t.rgba.size(); i += 7) h = h * 1099511628211ULL ^ t.rgba[i];
    return h;
}

std::vector<double> keyOf(const std::vector<IdealBand>& bands, int width, int height) {
    std::vector<double> k = {static_cast<double>(width), static_cast<double>(height)};
    for (const auto& b : bands)
        k.insert(k.end(), {b.map.origin.x, b.map.origin.y, b.map.dx.x, b.map.dx.y, b.map.dy.x,
                           b.map.dy.y, static_cast<double>(b.y0), static_cast<double>(b.y1)});
    return k;
}

}  // namespace

analysis::ImageF idealImage(const MipLevel& level0, const std::vector<IdealBand>& bands, int width,
                            int height) {
    analysis::ImageF out(width, height, 4, 0.0f);
    // Row chunks across the hardware threads; every band's rows split the same way.
    const int threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
    const bool grey = isGrey(level0);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (const IdealBand& b : bands) {
                const int rows = b.y1 - b.y0;
                const int first = b.y0 + rows * t / threads, last = b.y0 + rows * (t + 1) / threads;
                idealRows(level0, b, width, first, last, grey, out);
            }
        });
    for (auto& th : pool) th.join();
    return out;
}

std::shared_ptr<const analysis::ImageF> IdealCache::get(const MipLevel& level0,
                                                        const std::vector<IdealBand>& bands,
                                                        int width, int height) {
    const auto key = keyOf(bands, width, height);
    const std::size_t th = hashTexture(level0);
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Entry& e : entries_)
        if (e.textureHash == th && e.key == key) return e.image;
    auto img = std::make_shared<const analysis::ImageF>(idealImage(level0, bands, width, height));
    entries_.push_back({key, th, img});
    return img;
}

}  // namespace glassay::reference::aniso
