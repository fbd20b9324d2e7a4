#pragma once
// The texture environment COMBINE of ARB_texture_env_combine, ARB/EXT_texture_env_dot3 and
// ARB_texture_env_crossbar (glspec21 3.8.13, tables 3.20 and 3.23-3.25), evaluated on intervals:
// what every conforming implementation may produce for one fragment.
#include <array>
#include <vector>

#include "reference/dot3/interval.hpp"

namespace glassay::reference::dot3 {

// COMBINE_RGB / COMBINE_ALPHA (glspec21 table 3.23). Dot3Rgb and Dot3Rgba are RGB-only.
enum class Function { Replace, Modulate, Add, AddSigned, Interpolate, Subtract, Dot3Rgb, Dot3Rgba };
// OPERANDn_RGB / OPERANDn_ALPHA (tables 3.24, 3.25; the alpha operands are the two alpha forms).
enum class Operand { SrcColor, OneMinusSrcColor, SrcAlpha, OneMinusSrcAlpha };
// SRCn_RGB / SRCn_ALPHA. TextureUnit is crossbar's TEXTUREn (Argument::unit names n).
enum class Source { Texture, TextureUnit, Constant, PrimaryColor, Previous };
// Which DOT3 tokens a stage uses: ARB_texture_env_dot3 applies RGB_SCALE and ALPHA_SCALE to the
// dot product, EXT_texture_env_dot3 (3.8.9 addition) says the results are not multiplied.
enum class TokenSet { Arb, Ext };

inline constexpr int kMaxUnits = 4;

struct Argument {
    Source source = Source::Texture;
    Operand operand = Operand::SrcColor;
    int unit = 0;  // for Source::TextureUnit
};

// One texture unit's environment with TEXTURE_ENV_MODE COMBINE. The defaults are the initial
// state (glspec21 3.8.13, last paragraph; table 6.2x).
struct Stage {
    Function rgb = Function::Modulate;
    Function alpha = Function::Modulate;
    std::array<Argument, 3> rgbArgs = {Argument{Source::Texture, Operand::SrcColor},
                                       Argument{Source::Previous, Operand::SrcColor},
                                       Argument{Source::Constant, Operand::SrcAlpha}};
    std::array<Argument, 3> alphaArgs = {Argument{Source::Texture, Operand::SrcAlpha},
                                         Argument{Source::Previous, Operand::SrcAlpha},
                                         Argument{Source::Constant, Operand::SrcAlpha}};
    double rgbScale = 1.0, alphaScale = 1.0;
    TokenSet tokens = TokenSet::Arb;
    ColorInterval constant = bytesColor(0, 0, 0, 0);  // TEXTURE_ENV_COLOR
};

// What one fragment brings to the environments: the filtered texture source color of every unit
// (table 3.20 already applied) and the primary color.
struct Fragment {
    std::array<ColorInterval, kMaxUnits> textures{};
    ColorInterval primary{};
};

// The choices the specs leave open.
struct Freedom {
    // Each stage's result (and the interpolated primary color) may be held at 8 bits; off gives
    // the exact value used for messages and heat maps.
    bool roundSteps = true;
    // EXT_texture_env_dot3 says "the RGB and ALPHA results of the texture function are not
    // multiplied" by the scales; for DOT3_RGB_EXT the alpha comes from COMBINE_ALPHA, not from the
    // dot product, and the text does not settle whether ALPHA_SCALE still applies to it. Cases
    // accept either reading and report which one the driver took.
    bool extDot3RgbScalesAlpha = true;
};

// The two-stage DOT3 bump mapping: unit 0 DOT3_RGB(PRIMARY_COLOR light vector, TEXTURE normal
// map) with alpha REPLACE(PRIMARY_COLOR), unit 1 MODULATE(TEXTURE base, PREVIOUS), the initial
// state.
std::vector<Stage> bumpThenModulate();

// One environment: the result (Cv, Av) of `stage` on texture unit `unit` given the previous
// environment's result, before any rounding.
ColorInterval evaluateStage(const Stage& stage, int unit, const Fragment& fragment,
                            const ColorInterval& previous, const Freedom& freedom);

// The whole chain: unit 0's previous is the primary color (3.8.13). Each stage's result is
// rounded per `freedom` (see precision.hpp).
ColorInterval evaluateChain(const std::vector<Stage>& stages, const Fragment& fragment,
                            const Freedom& freedom);

// evaluateChain in two steps, for callers that reuse the second: the primary color as the chain
// receives it (rounded per `freedom`), then the stages on a fragment whose primary color is that.
ColorInterval chainPrimary(const ColorInterval& primary, const Freedom& freedom);
ColorInterval evaluateChainFromRounded(const std::vector<Stage>& stages, const Fragment& fragment,
                                       const Freedom& freedom);

// The exact value of the chain for exact inputs (interval midpoints), no rounding.
std::array<double, 4> exactChain(const std::vector<Stage>& stages, const Fragment& fragment,
                                 const Freedom& freedom);

// One chain with what depends only on its stages and the freedom resolved once: each argument's
// source as a slot, its operand as a channel and an inversion, the scales DOT3 and the token set
// leave, the exact constants. expectChain evaluates it per pixel; evaluateStage,
// evaluateChainFromRounded and exactChain are made of it.
class ChainPlan {
  public:
    ChainPlan(const std::vector<Stage>& stages, const Freedom& freedom);
    ColorInterval fromRounded(const Fragment& fragment) const;    // evaluateChainFromRounded
    std::array<double, 4> exact(const Fragment& fragment) const;  // exactChain

    // One stage at `unit` on intervals, unrounded: what evaluateStage returns.
    static ColorInterval stage(const Stage& stage, int unit, const Fragment& fragment,
                               const ColorInterval& previous, const Freedom& freedom);

  private:
    using Point = std::array<double, 4>;
    // Slots 0..3: the texture units; then the stage's constant, the primary color, previous.
    enum Slot : unsigned char { kConstant = kMaxUnits, kPrimary, kPrevious, kSlots };
    struct Arg {
        unsigned char slot = 0;
        bool alpha = false;   // reads the source's alpha, not the channel being computed
        bool invert = false;  // ONE_MINUS_
    };
    struct Step {
        Function rgb = Function::Modulate, alpha = Function::Modulate;
        std::array<Arg, 3> rgbArgs{}, alphaArgs{};
        double rgbScale = 1.0, alphaScale = 1.0;
        ColorInterval constant{};
        Point pointConstant{};
    };
    static Step makeStep(const Stage& stage, int unit, const Freedom& freedom, bool exactConstants);
    static ColorInterval bounds(const Step& s,
                                const std::array<const ColorInterval*, kSlots>& slot);
    static Point exactStep(const Step& s, const std::array<Point, kSlots>& slot);

    std::vector<Step> steps_;
    bool roundSteps_ = true;
    unsigned unitsRead_ = 0;  // bit u: some argument reads texture unit u
};

}  // namespace glassay::reference::dot3
