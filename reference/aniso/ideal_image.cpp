#include "reference/aniso/ideal_image.hpp"

#include <algorithm>
#include <cmath>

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

// One pixel of the definition (idealImageByDefinition): the mean of nx x ny bilinear samples,
// summed in exactly this order; on a grey texture red alone, copied to green and blue, with
// the texture's one alpha. The separable path below must round to the same floats; where it
// cannot promise that, it asks this function.
void supersampledPixel(const MipLevel& tex, const IdealBand& b, int x, int y, bool grey,
                       core::ImageF& out) {
    const int channels = grey ? 1 : 4;
    const int nx = samplesAlong(b.map.dx), ny = samplesAlong(b.map.dy);
    const double inv = 1.0 / (static_cast<double>(nx) * ny);
    double sum[4] = {0, 0, 0, 0};
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const glm::dvec2 uv = b.map.at(x + (i + 0.5) / nx, y + (j + 0.5) / ny);
            const double fu = std::floor(uv.x - 0.5), fv = std::floor(uv.y - 0.5);
            const double a = uv.x - 0.5 - fu, c = uv.y - 0.5 - fv;
            const int i0 = wrap(static_cast<int>(fu), tex.width), i1 = wrap(i0 + 1, tex.width);
            const int j0 = wrap(static_cast<int>(fv), tex.height), j1 = wrap(j0 + 1, tex.height);
            for (int ch = 0; ch < channels; ++ch)
                sum[ch] += (1 - a) * (1 - c) * tex.texel(i0, j0, ch) +
                           a * (1 - c) * tex.texel(i1, j0, ch) +
                           (1 - a) * c * tex.texel(i0, j1, ch) + a * c * tex.texel(i1, j1, ch);
        }
    if (grey) sum[1] = sum[2] = sum[0], sum[3] = tex.rgba[3] / inv;
    for (int ch = 0; ch < 4; ++ch) out.at(x, y, ch) = static_cast<float>(sum[ch] * inv);
}

// Along one axis of an axis-aligned footprint, for each pixel p: the total bilinear weight its
// n samples give each texel index first[p] + k (unwrapped), k < span. The sample coordinates
// are computed exactly as supersampledPixel computes them, so the weights are the exact sums
// of the same doubles (1 - a) and a.
struct AxisWeights {
    std::vector<int> first;
    std::vector<double> weight;  // pixel p's weights at p * span
    int span = 0;
    const double* of(int p) const { return &weight[static_cast<std::size_t>(p) * span]; }
};

AxisWeights axisWeights(double origin, double step, int samples, int p0, int p1) {
    AxisWeights w;
    const int n = samples, count = p1 - p0;
    std::vector<double> floors(static_cast<std::size_t>(count) * n), fracs(floors.size());
    w.first.resize(count);
    for (int p = 0; p < count; ++p) {
        double lo = 1e300, hi = -1e300;
        for (int i = 0; i < n; ++i) {
            const double t = origin + ((p0 + p) + (i + 0.5) / n) * step;
            const double f = std::floor(t - 0.5);
            floors[p * n + i] = f, fracs[p * n + i] = t - 0.5 - f;
            lo = std::min(lo, f), hi = std::max(hi, f);
        }
        w.first[p] = static_cast<int>(lo);
        w.span = std::max(w.span, static_cast<int>(hi - lo) + 2);
    }
    w.weight.assign(static_cast<std::size_t>(count) * w.span, 0.0);
    for (int p = 0; p < count; ++p) {
        double* out = &w.weight[static_cast<std::size_t>(p) * w.span];
        for (int i = 0; i < n; ++i) {
            const int k = static_cast<int>(floors[p * n + i]) - w.first[p];
            const double a = fracs[p * n + i];
            out[k] += 1 - a, out[k + 1] += a;
        }
    }
    return w;
}

// Where the footprint is axis-aligned (u depends on x alone, v on y alone: the products with
// the zero components add exact zeros), the sample sum of supersampledPixel is, in exact
// arithmetic, sum over rows and columns of rowWeight * columnWeight * texel: a few dozen terms
// instead of nx * ny samples. Both sums are of non-negative terms, so each differs from the
// exact value by at most (terms + depth) roundings relative; a pixel whose value lies that close
// to a rounding boundary of float is handed to supersampledPixel, so the image is bit for bit
// the definition's.
void separableBand(const MipLevel& tex, const IdealBand& b, int width, bool grey,
                   core::ImageF& out) {
    const int channels = grey ? 1 : 4;
    const int nx = samplesAlong(b.map.dx), ny = samplesAlong(b.map.dy);
    const AxisWeights cols = axisWeights(b.map.origin.x, b.map.dx.x, nx, 0, width);
    const AxisWeights rows = axisWeights(b.map.origin.y, b.map.dy.y, ny, b.y0, b.y1);
    const double inv = 1.0 / (static_cast<double>(nx) * ny);
    const double roundings =
        static_cast<double>(nx) * ny + 2 * nx + 2 * ny + cols.span + rows.span + 16;
    const double relativeBound = roundings * std::ldexp(1.0, -52);
    std::vector<int> colIndex(static_cast<std::size_t>(width) * cols.span);
    for (int x = 0; x < width; ++x)
        for (int k = 0; k < cols.span; ++k)
            colIndex[static_cast<std::size_t>(x) * cols.span + k] =
                wrap(cols.first[x] + k, tex.width);
    std::vector<const std::uint8_t*> rowTexels(rows.span);
    for (int y = b.y0; y < b.y1; ++y) {
        const double* wy = rows.of(y - b.y0);
        for (int k = 0; k < rows.span; ++k)
            rowTexels[k] =
                &tex.rgba[static_cast<std::size_t>(wrap(rows.first[y - b.y0] + k, tex.height)) *
                          tex.width * 4];
        for (int x = 0; x < width; ++x) {
            const double* wx = cols.of(x);
            const int* ci = &colIndex[static_cast<std::size_t>(x) * cols.span];
            bool exact = true;
            float value[4];
            for (int ch = 0; ch < channels; ++ch) {
                double s = 0;
                for (int r = 0; r < rows.span; ++r) {
                    double inner = 0;
                    for (int k = 0; k < cols.span; ++k)
                        inner += wx[k] * rowTexels[r][ci[k] * 4 + ch];
                    s += wy[r] * inner;
                }
                const double v = s * inv, margin = relativeBound * v;
                value[ch] = static_cast<float>(v);
                exact = exact && static_cast<float>(v - margin) == value[ch] &&
                        static_cast<float>(v + margin) == value[ch];
            }
            if (!exact) {
                supersampledPixel(tex, b, x, y, grey, out);
                continue;
            }
            if (grey) {
                value[1] = value[2] = value[0];
                value[3] = static_cast<float>(tex.rgba[3] / inv * inv);
            }
            for (int ch = 0; ch < 4; ++ch) out.at(x, y, ch) = value[ch];
        }
    }
}

}  // namespace

core::ImageF idealImageByDefinition(const MipLevel& level0, const std::vector<IdealBand>& bands,
                                    int width, int height) {
    core::ImageF out(width, height, 4, 0.0f);
    for (const IdealBand& b : bands)
        for (int y = b.y0; y < b.y1; ++y)
            for (int x = 0; x < width; ++x) supersampledPixel(level0, b, x, y, /*grey=*/false, out);
    return out;
}

core::ImageF idealImage(const MipLevel& level0, const std::vector<IdealBand>& bands, int width,
                        int height) {
    core::ImageF out(width, height, 4, 0.0f);
    const bool grey = isGrey(level0);
    for (const IdealBand& b : bands) {
        if (b.map.dy.x == 0 && b.map.dx.y == 0) {
            separableBand(level0, b, width, grey, out);
            continue;
        }
        for (int y = b.y0; y < b.y1; ++y)
            for (int x = 0; x < width; ++x) supersampledPixel(level0, b, x, y, grey, out);
    }
    return out;
}

}  // namespace glassay::reference::aniso
