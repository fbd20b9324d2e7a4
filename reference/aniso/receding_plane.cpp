#include "reference/aniso/receding_plane.hpp"

#include <algorithm>
#include <cmath>

namespace glassay::reference::aniso {

namespace {

// The piecewise-linear function through values[i] at i + 0.5, repeating with the array's
// length: bilinear reconstruction along one axis (glspec21 eq. 3.26, REPEAT).
class PeriodicLinear {
  public:
    explicit PeriodicLinear(const std::vector<int>& values)
        : v_(values.begin(), values.end()), cumulative_(values.size() + 1, 0.0) {
        const std::size_t n = v_.size();
        for (std::size_t m = 0; m < n; ++m)
            cumulative_[m + 1] = cumulative_[m] + 0.5 * (v_[m] + v_[(m + 1) % n]);
    }

    double at(double u) const {
        const double t = u - 0.5, k = std::floor(t), a = t - k;
        const auto [i0, i1] = pair(k);
        return v_[i0] + a * (v_[i1] - v_[i0]);
    }

    // The mean over [a, b]: exact, from the antiderivative.
    double mean(double a, double b) const { return mean(a, b, integral(a), integral(b)); }
    // The same, given integral(a) and integral(b): neighbouring pixels share an edge.
    double mean(double a, double b, double integralA, double integralB) const {
        if (std::abs(b - a) < 1e-6) return at(0.5 * (a + b));
        return (integralB - integralA) / (b - a);
    }

    // The integral from 0.5 (the first knot) to u.
    double integral(double u) const {
        const double t = u - 0.5, k = std::floor(t), a = t - k;
        const double n = static_cast<double>(v_.size());
        // k * (1 / n) is k / n exactly where n is a power of two (every texture here), and
        // cheaper than the division.
        const double periods = std::floor(powerOfTwo_ ? k * inverseSize_ : k / n);
        // k - periods * n is k mod n, the index pair() would find, without its integer division.
        const auto i0 = static_cast<std::size_t>(k - periods * n);
        const std::size_t i1 = i0 + 1 == v_.size() ? 0 : i0 + 1;
        return periods * cumulative_.back() + cumulative_[i0] + a * v_[i0] +
               0.5 * a * a * (v_[i1] - v_[i0]);
    }

  private:
    std::pair<std::size_t, std::size_t> pair(double k) const {
        const long n = static_cast<long>(v_.size());
        long i = static_cast<long>(k) % n;
        if (i < 0) i += n;
        return {static_cast<std::size_t>(i), static_cast<std::size_t>((i + 1) % n)};
    }

    std::vector<double> v_;
    std::vector<double> cumulative_;  // integral from knot 0 to knot m
    bool powerOfTwo_ = (v_.size() & (v_.size() - 1)) == 0;
    double inverseSize_ = 1.0 / static_cast<double>(v_.size());
};

}  // namespace

RecedingPlane RecedingPlane::forFramebuffer(int width, int height, double topRatio,
                                            double topMinor) {
    RecedingPlane p;
    p.horizonY = topRatio * height / (topRatio - 1.0);
    p.depth = p.horizonY;  // ratio 1 at the bottom centre
    p.scale = topMinor * (p.horizonY - height);
    p.centreX = width / 2.0;
    p.u0 = 0.37;
    p.v0 = 0.21;
    return p;
}

glm::dvec2 RecedingPlane::at(double x, double y, double slide) const {
    const glm::dvec3 h = homogeneous(x, y, slide);
    return {h.x / h.z, h.y / h.z};
}

glm::dvec3 RecedingPlane::homogeneous(double x, double y, double slide) const {
    const double w = horizonY - y;
    return {scale * (x - centreX) + u0 * w, scale * depth + (v0 + slide) * w, w};
}

double RecedingPlane::minorAt(double, double y) const {
    return scale / (horizonY - y);
}

double RecedingPlane::ratioAt(double x, double y) const {
    return std::sqrt((x - centreX) * (x - centreX) + depth * depth) / (horizonY - y);
}

GratingAndRows gratingAndRows(int size, int period, int gratingAmplitude, int rowAmplitude) {
    GratingAndRows t;
    t.size = size;
    t.grating.resize(size);
    t.rows.resize(size);
    for (int i = 0; i < size; ++i) {
        t.grating[i] = 128 + static_cast<int>(std::lround(
                                 gratingAmplitude * std::sin(2.0 * M_PI * (i + 0.5) / period)));
        t.rows[i] = i % 2 == 0 ? rowAmplitude : -rowAmplitude;
    }
    return t;
}

MipChain mipChainOf(const GratingAndRows& t) {
    MipChain chain;
    for (int w = t.size;; w /= 2) {
        MipLevel lv;
        lv.width = lv.height = std::max(1, w);
        const int box = t.size / lv.width;
        lv.rgba.assign(static_cast<std::size_t>(lv.width) * lv.height * 4, 255);
        for (int j = 0; j < lv.height; ++j)
            for (int i = 0; i < lv.width; ++i) {
                long sum = 0;
                for (int b = 0; b < box; ++b)
                    sum += box * t.grating[i * box + b] + t.rows[j * box + b] * box;
                const double mean = static_cast<double>(sum) / (box * box);
                const auto v = static_cast<std::uint8_t>(std::lround(mean));
                for (int c = 0; c < 3; ++c)
                    lv.rgba[(static_cast<std::size_t>(j) * lv.width + i) * 4 + c] = v;
            }
        chain.levels.push_back(std::move(lv));
        if (w <= 1) break;
    }
    return chain;
}

core::ImageF idealOfPlane(const GratingAndRows& t, const RecedingPlane& p, int width,
                              int height, double slide) {
    return idealsOfPlane(t, p, width, height, {slide})[0];
}

std::vector<core::ImageF> idealsOfPlane(const GratingAndRows& t, const RecedingPlane& p,
                                            int width, int height,
                                            const std::vector<double>& slides) {
    const PeriodicLinear grating(t.grating), rows(t.rows);
    std::vector<core::ImageF> out(slides.size(), core::ImageF(width, height, 1, 0.0f));
    std::vector<double> sum(width), left(width + 1), leftIntegral(width + 1),
        rowPart(slides.size());
    for (int y = 0; y < height; ++y) {
        std::fill(sum.begin(), sum.end(), 0.0);
        std::fill(rowPart.begin(), rowPart.end(), 0.0);
        for (int k = 0; k < kStrips; ++k) {
            const double ya = y + static_cast<double>(k) / kStrips;
            const double yb = y + static_cast<double>(k + 1) / kStrips;
            const double ym = 0.5 * (ya + yb);
            // v does not depend on x: the row pattern's share is one mean per strip.
            for (std::size_t s = 0; s < slides.size(); ++s)
                rowPart[s] += rows.mean(p.at(0, ya, slides[s]).y, p.at(0, yb, slides[s]).y);
            // u is affine along the strip's middle line: exact means between pixel edges.
            for (int x = 0; x <= width; ++x) {
                left[x] = p.at(x, ym).x;
                leftIntegral[x] = grating.integral(left[x]);
            }
            for (int x = 0; x < width; ++x)
                sum[x] += grating.mean(left[x], left[x + 1], leftIntegral[x], leftIntegral[x + 1]);
        }
        for (std::size_t s = 0; s < slides.size(); ++s)
            for (int x = 0; x < width; ++x)
                out[s].at(x, y) = static_cast<float>((sum[x] + rowPart[s]) / kStrips);
    }
    return out;
}

}  // namespace glassay::reference::aniso
