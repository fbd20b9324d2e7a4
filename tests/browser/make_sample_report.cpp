// Writes a small report directory for the browser test: markup as GL_RENDERER and in messages,
// and cases with PNG (embedded) and EXR (linked) artifacts.
//   make_sample_report REPORT_DIR
#include <cstdio>
#include <exception>
#include <filesystem>

#include "reports/writers.hpp"

namespace {

using namespace glassay::reports;
using glassay::analysis::Image8;
using glassay::analysis::ImageF;

constexpr const char* kMarkup =
    "<script>document.body.dataset.pwned=1</script>"
    "<img src=x onerror=\"document.body.dataset.pwned=1\">";

Image8 checkerboard(int size, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    Image8 img(size, size, 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const bool on = ((x / 4) + (y / 4)) % 2 == 0;
            img.at(x, y, 0) = on ? r : 255 - r;
            img.at(x, y, 1) = on ? g : 255 - g;
            img.at(x, y, 2) = on ? b : 255 - b;
            img.at(x, y, 3) = y < size / 2 ? 255 : 128;  // half translucent
        }
    return img;
}

// Writes `images` as PNGs under cases/<id>/ and records them as artifacts.
void addImages(const std::filesystem::path& dir, CaseResult& c,
               std::initializer_list<std::pair<const char*, Image8>> images) {
    const std::filesystem::path caseDir = std::filesystem::path("cases") / c.id;
    std::filesystem::create_directories(dir / caseDir);
    for (const auto& [name, img] : images) {
        const auto relative = caseDir / (std::string(name) + ".png");
        writePng(dir / relative, img);
        c.artifacts[name] = relative.generic_string();
    }
}

RunResults sampleRun(const std::filesystem::path& dir) {
    RunResults r;
    Environment& e = r.environment;
    e.backend = "osmesa";
    e.gl_vendor = "Sample vendor & <b>co</b>";
    e.gl_renderer = kMarkup;
    e.gl_version = "2.1 sample";
    e.glsl_version = "1.20";
    e.extensions = {"GL_ARB_texture_cube_map", "GL_EXT_texture_filter_anisotropic", kMarkup};
    e.limits = {{"GL_MAX_TEXTURE_SIZE", 4096}, {"GL_MAX_VIEWPORT_DIMS", {4096, 4096}}};
    e.host = "sample-host";
    e.glassay_version = "0.0.0-sample";
    e.started = "2024-01-01T00:00:00Z";
    e.duration_s = 1.25;

    CaseResult fail;
    fail.id = "cubemap.seams";
    fail.feature = "cubemap";
    fail.description = "Cube map seams are filtered across faces";
    fail.status = Status::Fail;
    fail.message = std::string("max error 0.5 > 0.1 at (3, 4)\n") + kMarkup;
    fail.duration_s = 0.4;
    fail.metrics = {{"max_error", 0.5}, {"mean_error", 0.02}};
    fail.info = {{"note", kMarkup}};
    addImages(dir, fail,
              {{"actual", checkerboard(16, 200, 40, 40)},
               {"expected", checkerboard(16, 40, 200, 40)},
               {"error", checkerboard(16, 255, 255, 0)}});
    writeExr(dir / "cases" / fail.id / "actual.exr", ImageF(16, 16, 4, 0.5f));
    fail.artifacts["actual_float"] = "cases/" + fail.id + "/actual.exr";
    r.cases.push_back(fail);

    CaseResult pass;
    pass.id = "stencil.ops";
    pass.feature = "stencil";
    pass.description = "Stencil operations";
    pass.status = Status::Pass;
    pass.duration_s = 0.1;
    addImages(dir, pass, {{"actual", checkerboard(8, 30, 30, 220)}});
    r.cases.push_back(pass);

    CaseResult crash;
    crash.id = "aniso.max";
    crash.feature = "aniso";
    crash.status = Status::Crash;
    crash.message = "SIGSEGV \x01\x1b[0m in glTexParameterf";
    r.cases.push_back(crash);
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s REPORT_DIR\n", argv[0]);
        return 2;
    }
    try {
        const std::filesystem::path dir = argv[1];
        std::filesystem::create_directories(dir);
        const RunResults r = sampleRun(dir);
        writeResultsJson(dir, r);
        writeJunit(dir, r);
        writeHtml(dir, r);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "make_sample_report: %s\n", e.what());
        return 1;
    }
    return 0;
}
