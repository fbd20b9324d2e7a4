#pragma once
// What the dot3 faults (faults_dot3.cpp: the combiner, faults_dot3_raster.cpp: the rasterizer)
// share: the GL calls they make around a draw, reached the way the draw was.
#include <span>

#include "fault.hpp"
#include "gl_headers.hpp"

namespace glassay::fault_injector::dot3 {

// The most texture units the faults look at.
inline constexpr int kMaxUnits = 8;

struct GlCalls {
    ep::glGetIntegerv::Fn getIntegerv;
    ep::glActiveTexture::Fn activeTexture;
    ep::glGetTexEnviv::Fn getTexEnviv;
    ep::glGetTexEnvfv::Fn getTexEnvfv;
    ep::glTexEnvi::Fn texEnvi;
    ep::glTexEnvf::Fn texEnvf;
    ep::glTexEnvfv::Fn texEnvfv;
    ep::glShadeModel::Fn shadeModel;
    bool ok() const {
        return getIntegerv && activeTexture && getTexEnviv && getTexEnvfv && texEnvi && texEnvf &&
               texEnvfv && shadeModel;
    }
};

template <class E>
GlCalls calls(const Next<E>& next) {
    return {next.template real<ep::glGetIntegerv>(), next.template real<ep::glActiveTexture>(),
            next.template real<ep::glGetTexEnviv>(), next.template real<ep::glGetTexEnvfv>(),
            next.template real<ep::glTexEnvi>(),     next.template real<ep::glTexEnvf>(),
            next.template real<ep::glTexEnvfv>(),    next.template real<ep::glShadeModel>()};
}

// Hooks of the rasterizer faults (faults_dot3_raster.cpp), which keep to draws with some unit in
// COMBINE, so other features' fixed-function draws are left alone.
std::span<const Hook> flatFirstVertexHooks();    // flat-shading-first-vertex
std::span<const Hook> colorScreenLinearHooks();  // color-screen-linear

}  // namespace glassay::fault_injector::dot3
