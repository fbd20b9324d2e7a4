#pragma once
// LINEAR filtering at the edges of cube faces (glspec21 3.8.6 to 3.8.8; ARB_texture_cube_map;
// ARB_seamless_cube_map). Without seamless filtering the face is filtered as a 2D image of its
// own: the wrap modes decide the texels beyond its edge (the face's other edge for REPEAT, the
// border color for CLAMP and CLAMP_TO_BORDER, the edge texel for CLAMP_TO_EDGE and
// MIRRORED_REPEAT). With seamless filtering those texels come from the neighbouring face.
#include <array>
#include <cstdint>
#include <vector>

#include "reference/cubemap/pixel_expectations.hpp"

namespace glassay::reference::cubemap {

enum class CubeWrap { ClampToEdge, Repeat, Clamp, MirroredRepeat, ClampToBorder };
inline constexpr CubeWrap kCubeWraps[] = {CubeWrap::ClampToEdge, CubeWrap::Repeat, CubeWrap::Clamp,
                                          CubeWrap::MirroredRepeat, CubeWrap::ClampToBorder};
const char* wrapName(CubeWrap w);  // "CLAMP_TO_EDGE"

using Rgba8 = std::array<std::uint8_t, 4>;

// Six square RGBA8 faces, texel (i, j) of face f at texels[f][j * size + i].
struct CubeImages {
    int size = 0;
    std::array<std::vector<Rgba8>, 6> texels;
    Rgba8 at(int face, int i, int j) const { return texels[face][size_t(j) * size + i]; }
};

// The wrap cases' faces: red rises with i, green with j, blue names the face, so a texel from
// the face's far edge (REPEAT), the border color or another face (seamless) each move the
// filtered value far outside the bound of the rule the case sets.
CubeImages rampCube(int size);
inline constexpr Rgba8 kRampBorder = {250, 5, 250, 128};  // TEXTURE_BORDER_COLOR, as bytes

// The seamless case's faces: every texel colored by its zone, the set of cube features it lies
// near. A texel within `kSeamBand` of one face edge has the color of that cube edge, near two
// edges the color of that cube corner, elsewhere the color of its face. A neighbourhood that
// stays inside one zone is constant across the seam, which is what seamless filtering must keep.
inline constexpr int kSeamBand = 2;
CubeImages zoneCube(int size);
// The zone of texel (i, j) of `face` (clamped into the face): a small id, equal for texels of
// the same edge or corner on any face.
int zoneOf(int face, int i, int j, int size);

// The interval (per channel, 8-bit units, before rounding) a LINEAR sample may take, for each
// face the direction may select, joined over those faces.
struct ColorInterval {
    std::array<double, 4> lo{}, hi{};
    bool empty = true;
    void join(const ColorInterval& o);
};

// The texels LINEAR may read around each face, as doubles, for indices -kPad .. size + kPad - 1:
// made once per drawing, so that each pixel's blend reads a table instead of applying the wrap
// mode, or finding the neighbouring face, texel by texel.
class FaceTexels {
  public:
    static constexpr int kPad = 2;  // sample positions reach at most 1 + 1 texel beyond an edge
    // Without seamless filtering: `wrap` on s and t, `border` where it gives the border.
    static FaceTexels wrapped(const CubeImages& img, CubeWrap wrap, const Rgba8& border);
    // With seamless filtering: beyond an edge, the neighbouring face's texel (see below).
    static FaceTexels seamless(const CubeImages& img);

    int size() const { return img_->size; }
    std::array<double, 4> at(int face, int i, int j) const {
        if (i < -kPad || j < -kPad || i >= size() + kPad || j >= size() + kPad) {
            const Rgba8 t = texel(face, i, j);
            return {double(t[0]), double(t[1]), double(t[2]), double(t[3])};
        }
        const int side = size() + 2 * kPad;
        return table_[(size_t(face) * side + size_t(j + kPad)) * side + size_t(i + kPad)];
    }

  private:
    FaceTexels(const CubeImages& img, bool seamless, CubeWrap wrap, const Rgba8& border);
    Rgba8 texel(int face, int i, int j) const;
    const CubeImages* img_;
    bool seamless_;
    CubeWrap wrap_;
    Rgba8 border_;
    std::vector<std::array<double, 4>> table_;
};

// Without seamless filtering, under wrap mode `wrap` on s and t. `weightSlack` (in texels)
// widens the sample position for the fixed-point weights an implementation may use.
ColorInterval linearWithoutSeamless(const CubeImages& img, CubeWrap wrap, const Rgba8& border,
                                    const CubeSample& px, double relative, double weightSlack);
// The same with the texels made once: `texels` is FaceTexels::wrapped(img, wrap, border).
ColorInterval linearWithoutSeamless(const FaceTexels& texels, CubeWrap wrap, const CubeSample& px,
                                    double relative, double weightSlack);

// With seamless filtering: where every texel of the 2x2 footprint (on every face the direction
// may select, the footprint taken across the edge into the neighbouring face) lies in one zone,
// the sample must be that zone's color; elsewhere nothing is checked.
struct SeamlessExpect {
    bool checked = false;
    Rgba8 color{};
    bool crossesEdge = false;    // the footprint leaves the face in s or in t
    bool crossesCorner = false;  // ... in both: the corner's fourth texel is the spec's choice
};
// With seamless filtering, exactly: the texels beyond an edge are the neighbouring face's, the
// one whose texel contains the direction of the missing texel's center (half a texel beyond the
// edge it lands inside the neighbour's edge texel, at the same place along the edge). Empty where
// the footprint leaves the face in both s and t: the corner's fourth texel is the
// implementation's choice (constrained only when the three agree: linearSeamless).
ColorInterval linearSeamlessExact(const CubeImages& img, const CubeSample& px, double relative,
                                  double weightSlack);
// The same with the texels made once: `texels` is FaceTexels::seamless(img).
ColorInterval linearSeamlessExact(const FaceTexels& texels, const CubeSample& px, double relative,
                                  double weightSlack);

SeamlessExpect linearSeamless(const CubeImages& zones, const CubeSample& px, double relative,
                              double weightSlack);

}  // namespace glassay::reference::cubemap
